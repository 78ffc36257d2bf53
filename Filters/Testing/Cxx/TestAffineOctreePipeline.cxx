// The AffineOctree VTK classes in a pipeline: DeformingMeshSource -> encoder -> writer -> reader
// (-> decoder). Checks the error bound of every vertex of every frame, bit-identity of every
// decoded path with the encoder's reconstruction, random access against sequential encoding, how
// many upstream executions the caching costs, and the messages for bad input and bad files, in
// both coding modes.
#include "DeformingMeshSource.h"
#include "PipelineTestSupport.h"

#include "vtkAffineOctreeDecoder.h"
#include "vtkAffineOctreeEncoder.h"
#include "vtkAffineOctreeReader.h"
#include "vtkAffineOctreeWriter.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataArraySelection.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace
{
double FieldValue(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* array = mesh->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : std::nan("");
}

std::vector<vtkIdType> CellValues(vtkCellArray* cells)
{
  std::vector<vtkIdType> values;
  for (vtkDataArray* array : { cells->GetOffsetsArray(), cells->GetConnectivityArray() })
  {
    for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
    {
      values.push_back(static_cast<vtkIdType>(array->GetTuple1(i)));
    }
    values.push_back(-1);
  }
  return values;
}

bool SameCells(vtkPolyData* a, vtkPolyData* b)
{
  return CellValues(a->GetPolys()) == CellValues(b->GetPolys()) &&
    CellValues(a->GetLines()) == CellValues(b->GetLines()) &&
    CellValues(a->GetVerts()) == CellValues(b->GetVerts()) &&
    CellValues(a->GetStrips()) == CellValues(b->GetStrips());
}

/// Edge of the tight bounding cube of a frame: the unit ME is measured in.
double CubeEdge(const std::vector<float>& points)
{
  double low[3] = { 1e300, 1e300, 1e300 }, high[3] = { -1e300, -1e300, -1e300 };
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    low[i % 3] = std::min(low[i % 3], static_cast<double>(points[i]));
    high[i % 3] = std::max(high[i % 3], static_cast<double>(points[i]));
  }
  return std::max({ high[0] - low[0], high[1] - low[1], high[2] - low[2] });
}

const char* ModeName(int mode)
{
  return mode == vtkAffineOctreeEncoder::PAPER ? "paper" : "predictive";
}

/// The Mode component of the "AffineOctreeParameters" field data (the mode a packet was coded in).
int ModeOf(vtkPolyData* mesh)
{
  vtkDataArray* parameters = mesh->GetFieldData()->GetArray("AffineOctreeParameters");
  return parameters && parameters->GetNumberOfComponents() == 4
    ? static_cast<int>(parameters->GetComponent(0, 3))
    : -1;
}

/// Frames the encoder must run for `requests`, by the documented rule: continue from the cached
/// frame when it lies between the restart keyframe and the target, else restart at the keyframe.
int ExpectedEncodedFrames(const std::vector<int>& requests, int keyframeInterval)
{
  int cached = -1, total = 0;
  for (int target : requests)
  {
    const int keyframe = keyframeInterval > 0 ? target - target % keyframeInterval : 0;
    const int first = (cached >= keyframe && cached <= target) ? cached + 1 : keyframe;
    total += target - first + 1;
    cached = target;
  }
  return total;
}

std::vector<Frame> EncodeSequentially(DeformingMeshSource* source,
  int mode,
  double maximumError,
  int keyframeInterval)
{
  vtkNew<vtkAffineOctreeEncoder> encoder;
  encoder->SetInputConnection(source->GetOutputPort());
  encoder->SetMode(mode);
  encoder->SetMaximumError(maximumError);
  encoder->SetKeyframeInterval(keyframeInterval);
  std::vector<Frame> frames;
  source->Modified(); // its cached output must not hide an execution
  const int executionsBefore = source->GetExecutionCount();
  for (int f = 0; f < source->GetNumberOfFrames(); ++f)
  {
    vtkPolyData* output = UpdateAt(encoder, source->TimeOf(f));
    frames.push_back(Frame{ PointsOf(output), PacketOf(output) });
  }
  CHECK(source->GetExecutionCount() - executionsBefore == source->GetNumberOfFrames(),
    "sequential encoding executes the source once per frame, not "
      << source->GetExecutionCount() - executionsBefore);
  CHECK(encoder->GetNumberOfProcessedFrames() == source->GetNumberOfFrames(),
    "sequential encoding encodes each frame once, not " << encoder->GetNumberOfProcessedFrames());
  return frames;
}

void TestErrorBound(DeformingMeshSource* source, int mode, double maximumError)
{
  vtkNew<vtkAffineOctreeEncoder> encoder;
  encoder->SetInputConnection(source->GetOutputPort());
  encoder->SetMode(mode);
  encoder->SetMaximumError(maximumError);
  std::vector<float> previous;
  for (int f = 0; f < source->GetNumberOfFrames(); ++f)
  {
    vtkPolyData* output = UpdateAt(encoder, source->TimeOf(f));
    vtkNew<vtkPolyData> original;
    source->Generate(f, original);
    const std::vector<float> expected = PointsOf(original);
    const std::vector<float> actual = PointsOf(output);
    CHECK(actual.size() == expected.size(), "frame " << f << " has every vertex");
    CHECK(SameCells(output, original), "frame " << f << " keeps the input cells");
    CHECK(output->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == source->TimeOf(f),
      "frame " << f << " output time");
    const bool intra = FieldValue(output, "AffineOctreeIntra") != 0;
    CHECK(intra == (f == 0), "frame " << f << " intra flag with keyframe interval 0");
    CHECK(ModeOf(output) == mode, "frame " << f << " is coded in " << ModeName(mode) << " mode");
    // Paper intra frames are lossless, predictive ones within ME of their own root cube;
    // predicted frames are within ME of the previous root cube.
    const double intraBound =
      mode == vtkAffineOctreeEncoder::PAPER ? 0.0 : maximumError * CubeEdge(actual);
    const double bound = (f == 0 ? intraBound : maximumError * CubeEdge(previous)) * (1.0 + 1e-5);
    double worst = 0.0;
    auto* errors =
      vtkFloatArray::SafeDownCast(output->GetPointData()->GetArray("ReconstructionError"));
    CHECK(errors && errors->GetNumberOfValues() == output->GetNumberOfPoints(),
      "frame " << f << " has a ReconstructionError value per point");
    for (std::size_t v = 0; v < std::min(actual.size(), expected.size()) / 3; ++v)
    {
      const double distance = std::sqrt(std::pow(actual[3 * v] - expected[3 * v], 2.0) +
        std::pow(actual[3 * v + 1] - expected[3 * v + 1], 2.0) +
        std::pow(actual[3 * v + 2] - expected[3 * v + 2], 2.0));
      worst = std::max(worst, distance);
      if (errors)
      {
        CHECK(std::abs(errors->GetValue(v) - distance) <= 1e-5 * (1.0 + distance),
          "frame " << f << " vertex " << v << " ReconstructionError " << errors->GetValue(v)
                   << " vs measured " << distance);
      }
    }
    CHECK(worst <= bound,
      ModeName(mode) << " frame " << f << " max vertex error " << worst << " within " << bound);
    CHECK(FieldValue(output, "AffineOctreeMaxError") <= maximumError * (1.0 + 1e-5),
      "frame " << f << " reported max error");
    CHECK(FieldValue(output, "AffineOctreeBytes") == PacketOf(output).size(),
      "frame " << f << " reported bytes equal the packet size");
    previous = actual;
  }
  std::cout << "error bound (" << ModeName(mode) << "): " << source->GetNumberOfFrames()
            << " frames within ME " << maximumError << " of the root cube\n";
}

void TestRandomAccess(DeformingMeshSource* source, int mode, int keyframeInterval)
{
  const std::vector<Frame> sequential = EncodeSequentially(source, mode, 0.01, keyframeInterval);
  vtkNew<vtkAffineOctreeEncoder> encoder;
  encoder->SetCheckpointMemoryBudget(0); // checkpoints: TestAffineOctreeScrubbing
  encoder->SetInputConnection(source->GetOutputPort());
  encoder->SetMode(mode);
  encoder->SetKeyframeInterval(keyframeInterval);
  const std::vector<int> requests{ 7, 3, 9, 0, 11, 10, 4, 5, 5, 2 };
  const int executionsBefore = source->GetExecutionCount();
  for (int target : requests)
  {
    vtkPolyData* output = UpdateAt(encoder, source->TimeOf(target));
    CHECK(SameBits(PointsOf(output), sequential[target].Points),
      "K=" << keyframeInterval << ": frame " << target << " out of order equals sequential");
    CHECK(PacketOf(output) == sequential[target].Packet,
      "K=" << keyframeInterval << ": frame " << target << " packet out of order equals sequential");
  }
  const int expected = ExpectedEncodedFrames(requests, keyframeInterval);
  CHECK(encoder->GetNumberOfProcessedFrames() == expected,
    "K=" << keyframeInterval << ": encoded " << encoder->GetNumberOfProcessedFrames()
         << " frames, expected " << expected);
  // The repeated request (5, 5) is served by the pipeline without executing anything.
  const int executions = source->GetExecutionCount() - executionsBefore;
  CHECK(executions == expected,
    "K=" << keyframeInterval << ": source executed " << executions << " times, expected "
         << expected);

  // A time between two steps snaps to the earlier one and reuses the cached state.
  const vtkIdType encodedBefore = encoder->GetNumberOfProcessedFrames();
  vtkPolyData* between = UpdateAt(encoder, source->TimeOf(2) + 0.1);
  CHECK(SameBits(PointsOf(between), sequential[2].Points),
    "a time between steps snaps to the earlier one");
  CHECK(encoder->GetNumberOfProcessedFrames() == encodedBefore,
    "snapping to the cached frame encodes nothing");

  // A property change discards the cache.
  encoder->SetMaximumError(0.02);
  UpdateAt(encoder, source->TimeOf(2));
  CHECK(encoder->GetNumberOfProcessedFrames() ==
      encodedBefore + ExpectedEncodedFrames({ 2 }, keyframeInterval),
    "a property change restarts from the keyframe");
  std::cout << "random access (" << ModeName(mode) << ", K=" << keyframeInterval
            << "): " << requests.size() << " requests, " << expected << " frames encoded\n";
}

std::string PipelineFile(const std::string& directory, int mode, int keyframeInterval)
{
  return directory + "/pipeline_" + ModeName(mode) + "_k" + std::to_string(keyframeInterval) +
    ".aoc";
}

void TestFileRoundTrip(DeformingMeshSource* source,
  const std::string& directory,
  int mode,
  int keyframeInterval)
{
  const std::vector<Frame> sequential = EncodeSequentially(source, mode, 0.01, keyframeInterval);
  const std::string path = PipelineFile(directory, mode, keyframeInterval);
  std::remove(path.c_str());

  vtkNew<vtkAffineOctreeEncoder> encoder;
  encoder->SetInputConnection(source->GetOutputPort());
  encoder->SetMode(mode);
  encoder->SetKeyframeInterval(keyframeInterval);
  UpdateAt(encoder, source->TimeOf(5)); // leave the encoder's cache mid-sequence
  vtkNew<vtkAffineOctreeWriter> writer;
  vtkNew<MessageObserver> writerMessages;
  writerMessages->Watch(writer);
  writer->SetInputConnection(encoder->GetOutputPort());
  writer->SetFileName(path.c_str());
  const int executionsBefore = source->GetExecutionCount();
  CHECK(writer->Write() == 1, "write " << path);
  CHECK(writerMessages->Errors.empty(),
    "no writer error: " << (writerMessages->Errors.empty() ? "" : writerMessages->Errors[0]));
  if (writerMessages->Errors.size())
  {
    return; // nothing to read back
  }
  CHECK(writer->GetBytesWritten() > 0, "bytes written reported");
  CHECK(source->GetExecutionCount() - executionsBefore == source->GetNumberOfFrames(),
    "writing walks the source once, executed " << source->GetExecutionCount() - executionsBefore);

  vtkNew<vtkAffineOctreeReader> reader;
  reader->SetCheckpointMemoryBudget(0); // checkpoints: TestAffineOctreeScrubbing
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  CHECK(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == source->GetNumberOfFrames(),
    "reader reports every time step");
  for (int f = 0; f < info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()); ++f)
  {
    CHECK(info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS())[f] == source->TimeOf(f),
      "time value of frame " << f);
  }
  vtkNew<vtkAffineOctreeDecoder> decoder;
  decoder->SetCheckpointMemoryBudget(0); // checkpoints: TestAffineOctreeScrubbing
  decoder->SetInputConnection(encoder->GetOutputPort());
  vtkNew<vtkAffineOctreeDecoder> fileDecoder;
  fileDecoder->SetInputConnection(reader->GetOutputPort());
  for (int f = 0; f < source->GetNumberOfFrames(); ++f)
  {
    vtkNew<vtkPolyData> original;
    source->Generate(f, original);
    vtkPolyData* read = UpdateAt(reader, source->TimeOf(f));
    CHECK(SameBits(PointsOf(read), sequential[f].Points),
      "reader frame " << f << " equals the encoder's");
    CHECK(SameCells(read, original), "reader frame " << f << " cells");
    CHECK(PacketOf(read) == sequential[f].Packet, "reader frame " << f << " packet");
    CHECK(ModeOf(read) == mode,
      "reader frame " << f << " reports the encoder's " << ModeName(mode) << " mode");
    CHECK(read->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == source->TimeOf(f),
      "reader frame " << f << " time");
    vtkPolyData* decoded = UpdateAt(decoder, source->TimeOf(f));
    CHECK(SameBits(PointsOf(decoded), sequential[f].Points),
      "decoder frame " << f << " equals the encoder's");
    CHECK(SameCells(decoded, original), "decoder frame " << f << " cells from the packets");
    vtkPolyData* fileDecoded = UpdateAt(fileDecoder, source->TimeOf(f));
    CHECK(
      SameBits(PointsOf(fileDecoded), sequential[f].Points), "decoder of the reader, frame " << f);
  }
  CHECK(reader->GetNumberOfDecodedFrames() == source->GetNumberOfFrames(),
    "sequential reading decodes each packet once, decoded " << reader->GetNumberOfDecodedFrames());

  // Random access on the reader and the decoder: same frames, decoding from the keyframe.
  const std::vector<int> requests{ 9, 2, 6, 6, 11, 0, 8 };
  const vtkIdType readBefore = reader->GetNumberOfDecodedFrames();
  const vtkIdType decodedBefore = decoder->GetNumberOfProcessedFrames();
  for (int target : requests)
  {
    CHECK(SameBits(PointsOf(UpdateAt(reader, source->TimeOf(target))), sequential[target].Points),
      "reader random access, frame " << target);
    CHECK(SameBits(PointsOf(UpdateAt(decoder, source->TimeOf(target))), sequential[target].Points),
      "decoder random access, frame " << target);
  }
  // The first request continues from the state left by the sequential pass (frame 11).
  std::vector<int> afterSequential{ source->GetNumberOfFrames() - 1 };
  afterSequential.insert(afterSequential.end(), requests.begin(), requests.end());
  const int expectedDecodes = ExpectedEncodedFrames(afterSequential, keyframeInterval) -
    ExpectedEncodedFrames({ source->GetNumberOfFrames() - 1 }, keyframeInterval);
  CHECK(reader->GetNumberOfDecodedFrames() - readBefore == expectedDecodes,
    "reader random access decoded " << reader->GetNumberOfDecodedFrames() - readBefore
                                    << " packets, expected " << expectedDecodes);
  CHECK(decoder->GetNumberOfProcessedFrames() - decodedBefore == expectedDecodes,
    "decoder random access decoded " << decoder->GetNumberOfProcessedFrames() - decodedBefore
                                     << " packets, expected " << expectedDecodes);

  // The writer encodes plain input itself, to the same bytes as the (all-thread) encoder, here
  // on a single thread.
  const std::string selfEncoded = directory + "/self_encoded_" + ModeName(mode) + "_k" +
    std::to_string(keyframeInterval) + ".aoc";
  vtkNew<vtkAffineOctreeWriter> encodingWriter;
  encodingWriter->SetInputConnection(source->GetOutputPort());
  encodingWriter->SetMode(mode);
  encodingWriter->SetNumberOfThreads(1);
  encodingWriter->SetKeyframeInterval(keyframeInterval);
  encodingWriter->SetFileName(selfEncoded.c_str());
  CHECK(encodingWriter->Write() == 1, "write " << selfEncoded);
  vtkNew<vtkAffineOctreeReader> selfReader;
  selfReader->SetFileName(selfEncoded.c_str());
  for (int f = 0; f < source->GetNumberOfFrames(); ++f)
  {
    vtkPolyData* read = UpdateAt(selfReader, source->TimeOf(f));
    CHECK(SameBits(PointsOf(read), sequential[f].Points), "self-encoded file frame " << f);
    CHECK(PacketOf(read) == sequential[f].Packet, "self-encoded file packet " << f);
    CHECK(ModeOf(read) == mode, "self-encoded file frame " << f << " mode");
  }
  std::cout << "file round trip (" << ModeName(mode) << ", K=" << keyframeInterval
            << "): " << writer->GetBytesWritten() << " bytes, every frame bit-identical\n";
}

void WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string ReadBytes(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

void TestBadFiles(DeformingMeshSource* source, const std::string& directory)
{
  vtkNew<vtkAffineOctreeReader> reader;
  vtkNew<MessageObserver> messages;
  messages->Watch(reader);

  const std::string missing = directory + "/does_not_exist.aoc";
  reader->SetFileName(missing.c_str());
  reader->Update();
  CHECK(messages->HasError("does_not_exist.aoc"), "a missing file is reported by name");

  const std::string garbage = directory + "/garbage.aoc";
  WriteBytes(garbage, std::string(256, 'x'));
  messages->Clear();
  reader->SetFileName(garbage.c_str());
  reader->Update();
  CHECK(messages->HasError("garbage.aoc"), "a file that is not .aoc is reported by name");
  CHECK(!vtkAffineOctreeReader::CanReadFile(garbage.c_str()), "CanReadFile rejects garbage");

  // A truncated file reads up to the damage, with a warning; nothing is made up after it.
  const std::string good = PipelineFile(directory, vtkAffineOctreeEncoder::PREDICTIVE, 4);
  const std::string bytes = ReadBytes(good);
  const std::string truncated = directory + "/truncated.aoc";
  WriteBytes(truncated, bytes.substr(0, bytes.size() / 2));
  messages->Clear();
  reader->SetFileName(truncated.c_str());
  reader->UpdateInformation();
  CHECK(!messages->Warnings.empty() || !messages->Errors.empty(), "a truncated file is reported");
  CHECK(reader->GetNumberOfFrames() < source->GetNumberOfFrames(),
    "a truncated file has fewer frames (" << reader->GetNumberOfFrames() << ")");

  // A corrupted packet (flipped byte mid-file) is an error naming the frame, never garbage.
  std::string corrupted = bytes;
  corrupted[corrupted.size() / 2] = static_cast<char>(corrupted[corrupted.size() / 2] ^ 0x5a);
  const std::string corruptedPath = directory + "/corrupted.aoc";
  WriteBytes(corruptedPath, corrupted);
  messages->Clear();
  reader->SetFileName(corruptedPath.c_str());
  reader->UpdateInformation();
  const int frames = reader->GetNumberOfFrames();
  bool reported = !messages->Warnings.empty() || !messages->Errors.empty();
  for (int f = 0; f < frames && !reported; ++f)
  {
    reader->UpdateTimeStep(source->TimeOf(f));
    reported = messages->HasError("frame");
  }
  CHECK(reported, "a corrupted byte is reported (as damage or a frame error)");
  std::cout << "bad files: " << messages->Errors.size() + messages->Warnings.size()
            << " message(s) for the corrupted file\n";

  // The writer never leaves a partial file: a failed write keeps the existing file intact.
  vtkNew<DeformingMeshSource> nanSource;
  nanSource->SetNaNFrame(4);
  vtkNew<vtkAffineOctreeWriter> writer;
  vtkNew<MessageObserver> writerMessages;
  writerMessages->Watch(writer);
  writer->SetInputConnection(nanSource->GetOutputPort());
  writer->SetFileName(good.c_str());
  CHECK(writer->Write() == 0, "writing a NaN frame fails");
  CHECK(writerMessages->HasError("Frame 4"), "the writer names the NaN frame");
  CHECK(ReadBytes(good) == bytes, "a failed write leaves the existing file untouched");
}

/// Write() returns 0 whenever frame 0 cannot be encoded, by the writer or by an encoder upstream
/// (whose failure stops the pipeline before the writer's own code runs), and writes nothing.
void TestWriterFirstFrameFailures(const std::string& directory)
{
  vtkNew<DeformingMeshSource> nanSource;
  nanSource->SetNaNFrame(0);
  // A frame of the same mesh with one more triangle, whose last id is `id`.
  const auto withTriangleTo = [&](vtkIdType id)
  {
    vtkNew<vtkPolyData> mesh;
    nanSource->Generate(1, mesh);
    vtkNew<vtkCellArray> cells;
    cells->DeepCopy(mesh->GetPolys());
    const vtkIdType triangle[3] = { 0, 1, id };
    cells->InsertNextCell(3, triangle);
    mesh->SetPolys(cells);
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(mesh);
    return vtkSmartPointer<vtkTrivialProducer>(producer.Get());
  };
  const auto badIdsSource = withTriangleTo(100000);
  const auto negativeIdsSource = withTriangleTo(-1);

  const std::pair<const char*, vtkAlgorithm*> inputs[] = { { "NaN", nanSource },
    { "an id out of range", badIdsSource },
    { "a negative id", negativeIdsSource } };
  for (const auto& input : inputs)
  {
    for (bool upstreamEncoder : { false, true })
    {
      const std::string what = std::string("frame 0 with ") + input.first +
        (upstreamEncoder ? ", encoded upstream" : ", encoded by the writer");
      vtkNew<vtkAffineOctreeEncoder> encoder;
      vtkNew<MessageObserver> encoderMessages;
      encoderMessages->Watch(encoder);
      encoder->SetInputConnection(input.second->GetOutputPort());
      vtkNew<vtkAffineOctreeWriter> writer;
      vtkNew<MessageObserver> messages;
      messages->Watch(writer);
      writer->SetInputConnection(
        upstreamEncoder ? encoder->GetOutputPort() : input.second->GetOutputPort());
      const std::string path = directory + "/first_frame_fails.aoc";
      std::remove(path.c_str());
      writer->SetFileName(path.c_str());
      CHECK(writer->Write() == 0, what << ": Write() returns 0");
      CHECK(messages->HasError("Frame 0"), what << ": the writer reports frame 0");
      CHECK(!std::ifstream(path).good(), what << ": no file is written");
    }
  }
}

void TestBadInput()
{
  vtkNew<MessageObserver> messages;

  vtkNew<DeformingMeshSource> nanSource;
  nanSource->SetNaNFrame(3);
  vtkNew<vtkAffineOctreeEncoder> encoder;
  messages->Watch(encoder);
  encoder->SetInputConnection(nanSource->GetOutputPort());
  UpdateAt(encoder, nanSource->TimeOf(2));
  CHECK(messages->Errors.empty(), "frames before the NaN encode");
  UpdateAt(encoder, nanSource->TimeOf(5));
  CHECK(messages->HasError("Frame 3"), "a NaN coordinate is reported with its frame");

  // An input failing mid-walk ends the walk with an error (the executive would otherwise retry).
  messages->Clear();
  vtkNew<DeformingMeshSource> failing;
  failing->SetFailFrame(4);
  vtkNew<MessageObserver> sourceMessages;
  sourceMessages->Watch(failing);
  vtkNew<vtkAffineOctreeEncoder> failingEncoder;
  messages->Watch(failingEncoder);
  failingEncoder->SetInputConnection(failing->GetOutputPort());
  UpdateAt(failingEncoder, failing->TimeOf(7));
  CHECK(sourceMessages->HasError("Frame 4"), "the source failed at frame 4");
  CHECK(messages->HasError("Frame 4"), "the encoder names the frame its input failed at");
  vtkNew<vtkAffineOctreeWriter> failingWriter;
  vtkNew<MessageObserver> writerMessages;
  writerMessages->Watch(failingWriter);
  failingWriter->SetInputConnection(failing->GetOutputPort());
  const std::string unwritten = "never_written.aoc";
  failingWriter->SetFileName(unwritten.c_str());
  CHECK(failingWriter->Write() == 0, "a write whose input fails fails");
  CHECK(writerMessages->HasError("Frame 4"), "the writer names the frame its input failed at");
  CHECK(!std::ifstream(unwritten).good(), "a failed write leaves no file");

  messages->Clear();
  vtkNew<DeformingMeshSource> changing;
  changing->SetTopologyChangeFrame(6);
  changing->SetWithPointArray(true);
  vtkNew<vtkAffineOctreeEncoder> changeEncoder;
  changeEncoder->SetCheckpointMemoryBudget(0); // checkpoints: TestAffineOctreeScrubbing
  messages->Watch(changeEncoder);
  changeEncoder->SetInputConnection(changing->GetOutputPort());
  vtkPolyData* output = UpdateAt(changeEncoder, changing->TimeOf(8));
  CHECK(messages->HasWarning("Frame 6"), "a vertex-count change is reported with its frame");
  CHECK(messages->Errors.empty(), "a vertex-count change is not an error");
  CHECK(output->GetPointData()->GetArray("Temperature") &&
      output->GetPointData()->GetArray("Temperature")->GetNumberOfTuples() ==
        output->GetNumberOfPoints(),
    "the point array travels across the topology change");
  vtkNew<vtkPolyData> original;
  changing->Generate(8, original);
  CHECK(output->GetNumberOfPoints() == original->GetNumberOfPoints() && SameCells(output, original),
    "the frames after the change have the new topology");
  // Random access after the change restarts at the learned intra frame, not at frame 0.
  UpdateAt(changeEncoder, changing->TimeOf(2));
  const vtkIdType before = changeEncoder->GetNumberOfProcessedFrames();
  UpdateAt(changeEncoder, changing->TimeOf(7));
  CHECK(changeEncoder->GetNumberOfProcessedFrames() - before == 2,
    "restart from the intra frame 6 encodes frames 6 and 7 only");
  // An array deselected is dropped with a warning naming it, once.
  messages->Clear();
  vtkNew<vtkAffineOctreeEncoder> droppingEncoder;
  messages->Watch(droppingEncoder);
  droppingEncoder->SetInputConnection(changing->GetOutputPort());
  droppingEncoder->GetPointDataArraySelection()->DisableArray("Temperature");
  vtkPolyData* dropped = UpdateAt(droppingEncoder, changing->TimeOf(3));
  CHECK(dropped && !dropped->GetPointData()->GetArray("Temperature"),
    "a deselected array is not in the output");
  int temperatureWarnings = 0;
  for (const std::string& warning : messages->Warnings)
  {
    temperatureWarnings += warning.find("point array 'Temperature'") != std::string::npos;
  }
  CHECK(temperatureWarnings == 1, "the dropped array is named once, not per frame");

  messages->Clear();
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkAffineOctreeEncoder> gridEncoder;
  messages->Watch(gridEncoder);
  gridEncoder->SetInputData(grid);
  gridEncoder->Update();
  CHECK(messages->HasError("Frame 0: the input has no points"), "an empty grid is explained");

  // A single non-temporal dataset is a one-frame sequence: lossless in paper mode, within ME
  // of its own root cube in predictive mode.
  messages->Clear();
  vtkNew<vtkPolyData> still;
  nanSource->Generate(0, still);
  vtkNew<vtkAffineOctreeEncoder> stillEncoder;
  messages->Watch(stillEncoder);
  stillEncoder->SetInputData(still);
  stillEncoder->SetModeToPaper();
  stillEncoder->Update();
  CHECK(messages->Errors.empty(), "a non-temporal input encodes");
  CHECK(stillEncoder->GetOutput()->GetNumberOfPoints() == still->GetNumberOfPoints() &&
      SameBits(PointsOf(stillEncoder->GetPolyDataOutput()), PointsOf(still)),
    "a one-frame sequence is intra coded losslessly in paper mode");
  stillEncoder->SetModeToPredictive();
  stillEncoder->Update();
  vtkPolyData* predicted = stillEncoder->GetPolyDataOutput();
  CHECK(messages->Errors.empty(), "a non-temporal input encodes in predictive mode");
  CHECK(ModeOf(predicted) == vtkAffineOctreeEncoder::PREDICTIVE, "predictive mode is used");
  CHECK(predicted->GetNumberOfPoints() == still->GetNumberOfPoints(),
    "a one-frame sequence keeps its points in predictive mode");
  const std::vector<float> stillPoints = PointsOf(still), predictedPoints = PointsOf(predicted);
  double intraWorst = 0.0;
  for (std::size_t v = 0; v < std::min(stillPoints.size(), predictedPoints.size()) / 3; ++v)
  {
    intraWorst = std::max(intraWorst,
      std::sqrt(std::pow(predictedPoints[3 * v] - stillPoints[3 * v], 2.0) +
        std::pow(predictedPoints[3 * v + 1] - stillPoints[3 * v + 1], 2.0) +
        std::pow(predictedPoints[3 * v + 2] - stillPoints[3 * v + 2], 2.0)));
  }
  CHECK(intraWorst <= stillEncoder->GetMaximumError() * CubeEdge(predictedPoints) * (1.0 + 1e-5),
    "a predictive intra frame is within ME of its own root cube, worst " << intraWorst);

  messages->Clear();
  vtkNew<vtkAffineOctreeDecoder> decoder;
  messages->Watch(decoder);
  decoder->SetInputData(still);
  decoder->Update();
  CHECK(messages->HasError("AffineOctreePacket"), "the decoder explains input without packets");
}
}

int main(int argc, char* argv[])
{
  const std::string directory = argc > 1 ? argv[1] : ".";
  vtkNew<DeformingMeshSource> source;
  vtkNew<vtkAffineOctreeEncoder> defaults;
  CHECK(defaults->GetMode() == vtkAffineOctreeEncoder::PREDICTIVE &&
      defaults->GetNumberOfThreads() == 0,
    "the encoder defaults to predictive mode on all threads");
  vtkNew<vtkAffineOctreeWriter> writerDefaults;
  CHECK(writerDefaults->GetMode() == vtkAffineOctreeEncoder::PREDICTIVE &&
      writerDefaults->GetNumberOfThreads() == 0,
    "the writer defaults to predictive mode on all threads");
  for (int mode : { vtkAffineOctreeEncoder::PAPER, vtkAffineOctreeEncoder::PREDICTIVE })
  {
    TestErrorBound(source, mode, 0.01);
    TestErrorBound(source, mode, 0.002);
    TestRandomAccess(source, mode, 0);
    TestRandomAccess(source, mode, 4);
    TestFileRoundTrip(source, directory, mode, 0);
    TestFileRoundTrip(source, directory, mode, 4);
  }
  TestBadFiles(source, directory);
  TestBadInput();
  TestWriterFirstFrameFailures(directory);
  if (Failures)
  {
    std::cerr << Failures << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  std::cout << "all checks passed\n";
  return EXIT_SUCCESS;
}
