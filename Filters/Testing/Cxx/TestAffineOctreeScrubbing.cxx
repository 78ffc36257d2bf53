// Scrubbing and aborting, as a ParaView user does with the time slider and the abort button.
// After one pass, the encoder, the reader and the decoder answer every time step, in a random
// order, with the bits of a fresh sequential run, processing fewer frames per request than the
// checkpoint spacing their memory budget chose. An abort asked for mid-walk (from a progress
// observer, as ParaView's abort button does) stops the walk early with an empty output marked
// ABORTED, does not mark the filter modified, and the next request continues from the frames
// already walked. A periodic motion, whose frames the codec predicts from a period back, scrubs
// the same.
#include "DeformingMeshSource.h"
#include "PipelineTestSupport.h"

#include "vtkAffineOctreeDecoder.h"
#include "vtkAffineOctreeEncoder.h"
#include "vtkAffineOctreeReader.h"
#include "vtkAffineOctreeWriter.h"

#include "vtkCommand.h"
#include "vtkInformation.h"

#include <algorithm>
#include <functional>
#include <random>
#include <string>

namespace
{

/// A sheet of 300 x 300 points: its codec state is megabytes, so a budget of a few MiB gives a
/// checkpoint spacing above 1.
constexpr int SheetSide = 300;

std::vector<Frame> Sequential(vtkAlgorithm* algorithm, DeformingMeshSource* source)
{
  std::vector<Frame> frames;
  for (int f = 0; f < source->GetNumberOfFrames(); ++f)
  {
    vtkPolyData* output = UpdateAt(algorithm, source->TimeOf(f));
    frames.push_back(Frame{ PointsOf(output), PacketOf(output) });
  }
  return frames;
}

std::vector<int> ShuffledFrames(int count)
{
  std::vector<int> order(count);
  for (int f = 0; f < count; ++f)
  {
    order[f] = f;
  }
  std::mt19937 random(14);
  std::shuffle(order.begin(), order.end(), random);
  return order;
}

std::string WriteFile(DeformingMeshSource* source, const std::string& path)
{
  vtkNew<vtkAffineOctreeWriter> writer;
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(path.c_str());
  CHECK(writer->Write() == 1, "write " << path);
  return path;
}

/// A budget, in MiB, that holds about a quarter of the series' states (at least 1 MiB).
int QuarterBudget(vtkIdType stateBytes, int frames)
{
  return std::max(1, static_cast<int>((stateBytes * frames / 4) >> 20));
}

/// Requests every frame in a random order from `algorithm` (already walked once) and checks
/// bits, packets and the frames processed per request, read through `processed`.
template<class Algorithm, class Counter>
void ScrubRandomly(Algorithm* algorithm,
  DeformingMeshSource* source,
  const std::vector<Frame>& fresh,
  int spacing,
  Counter processed,
  const std::string& name)
{
  CHECK(spacing > 1, name << ": the budget gives a spacing above 1, not " << spacing);
  int largestStep = 0;
  for (int target : ShuffledFrames(source->GetNumberOfFrames()))
  {
    const vtkIdType before = processed();
    vtkPolyData* output = UpdateAt(algorithm, source->TimeOf(target));
    const int step = static_cast<int>(processed() - before);
    largestStep = std::max(largestStep, step);
    CHECK(SameBits(PointsOf(output), fresh[target].Points),
      name << ": frame " << target << " out of order equals a fresh sequential run");
    CHECK(PacketOf(output) == fresh[target].Packet, name << ": frame " << target << " packet");
    CHECK(step < spacing,
      name << ": frame " << target << " cost " << step << " frames, spacing " << spacing);
  }
  std::cout << name << ": spacing " << spacing << ", at most " << largestStep
            << " frames per random request\n";
}

void TestEncoderScrubbing(DeformingMeshSource* source, int mode)
{
  const std::string name = std::string("encoder ") + (mode ? "predictive" : "paper");
  vtkNew<vtkAffineOctreeEncoder> fresh;
  fresh->SetInputConnection(source->GetOutputPort());
  fresh->SetMode(mode);
  fresh->SetCheckpointMemoryBudget(0);
  const std::vector<Frame> reference = Sequential(fresh, source);
  CHECK(fresh->GetNumberOfCheckpoints() == 0, "no budget, no checkpoint");

  // The state size, from a pass with room for every frame.
  vtkNew<vtkAffineOctreeEncoder> probe;
  probe->SetInputConnection(source->GetOutputPort());
  probe->SetMode(mode);
  probe->SetCheckpointMemoryBudget(1024);
  UpdateAt(probe, source->TimeOf(0));
  const vtkIdType stateBytes = probe->GetCheckpointBytes();
  std::cout << name << ": checkpoint of " << stateBytes << " bytes ("
            << stateBytes / (SheetSide * SheetSide) << " per point)\n";

  vtkNew<vtkAffineOctreeEncoder> encoder;
  encoder->SetInputConnection(source->GetOutputPort());
  encoder->SetMode(mode);
  const int budget = QuarterBudget(stateBytes, source->GetNumberOfFrames());
  encoder->SetCheckpointMemoryBudget(budget);
  Sequential(encoder, source);
  CHECK(encoder->GetCheckpointBytes() <= (static_cast<vtkIdType>(budget) << 20),
    name << ": checkpoints " << encoder->GetCheckpointBytes() << " bytes, budget " << budget
         << " MiB");
  ScrubRandomly(
    static_cast<vtkAffineOctreeEncoder*>(encoder),
    source,
    reference,
    encoder->GetCheckpointSpacing(),
    [&] { return encoder->GetNumberOfProcessedFrames(); },
    name);
}

void TestReaderAndDecoderScrubbing(DeformingMeshSource* source, const std::string& directory)
{
  const std::string path = WriteFile(source, directory + "/scrubbing.aoc");

  vtkNew<vtkAffineOctreeReader> freshReader;
  freshReader->SetFileName(path.c_str());
  freshReader->SetCheckpointMemoryBudget(0);
  const std::vector<Frame> reference = Sequential(freshReader, source);

  vtkNew<vtkAffineOctreeReader> probe;
  probe->SetFileName(path.c_str());
  vtkNew<vtkAffineOctreeDecoder> probeDecoder;
  probeDecoder->SetInputConnection(probe->GetOutputPort());
  UpdateAt(probeDecoder, source->TimeOf(0));
  const int budget = QuarterBudget(probeDecoder->GetCheckpointBytes(), source->GetNumberOfFrames());

  vtkNew<vtkAffineOctreeReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetCheckpointMemoryBudget(budget);
  Sequential(reader, source);
  ScrubRandomly(
    static_cast<vtkAffineOctreeReader*>(reader),
    source,
    reference,
    reader->GetCheckpointSpacing(),
    [&] { return reader->GetNumberOfDecodedFrames(); },
    "reader");

  // The decoder filter behind a reader without checkpoints of its own.
  vtkNew<vtkAffineOctreeReader> plainReader;
  plainReader->SetFileName(path.c_str());
  plainReader->SetCheckpointMemoryBudget(0);
  vtkNew<vtkAffineOctreeDecoder> decoder;
  decoder->SetInputConnection(plainReader->GetOutputPort());
  decoder->SetCheckpointMemoryBudget(budget);
  Sequential(decoder, source);
  ScrubRandomly(
    static_cast<vtkAffineOctreeDecoder*>(decoder),
    source,
    reference,
    decoder->GetCheckpointSpacing(),
    [&] { return decoder->GetNumberOfProcessedFrames(); },
    "decoder");

  // A budget change keeps the reader's file open but starts the checkpoints afresh.
  reader->SetCheckpointMemoryBudget(0);
  UpdateAt(reader, source->TimeOf(source->GetNumberOfFrames() - 1));
  const vtkIdType before = reader->GetNumberOfDecodedFrames();
  UpdateAt(reader, source->TimeOf(1));
  CHECK(reader->GetCheckpointSpacing() == 0, "no budget, no spacing");
  CHECK(reader->GetNumberOfDecodedFrames() - before == 2,
    "without checkpoints frame 1 decodes from frame 0, decoded "
      << reader->GetNumberOfDecodedFrames() - before);
}

/// The sheet's motion repeating every 5 frames: the frames of the second period, predicted from a
/// period back (the codec's long-term references), cost a fraction of the first period's, and
/// the encoder, the reader and the decoder scrub them as they do any sequence.
void TestPeriodicScrubbing(DeformingMeshSource* source, const std::string& directory)
{
  constexpr int Period = 5;
  source->SetMotionPeriod(Period);
  vtkNew<vtkAffineOctreeEncoder> encoder;
  encoder->SetInputConnection(source->GetOutputPort());
  encoder->SetMode(vtkAffineOctreeEncoder::PREDICTIVE);
  const std::vector<Frame> frames = Sequential(encoder, source);
  std::size_t first = 0, repeated = 0;
  for (int f = 1; f < Period; ++f)
  {
    first += frames[f].Packet.size();
    repeated += frames[f + Period].Packet.size();
  }
  CHECK(10 * repeated < first,
    "periodic: frames " << Period + 1 << ".." << 2 * Period - 1 << " take " << repeated
                        << " bytes, frames 1.." << Period - 1 << " " << first);
  TestEncoderScrubbing(source, vtkAffineOctreeEncoder::PREDICTIVE);
  TestReaderAndDecoderScrubbing(source, directory);
  source->SetMotionPeriod(0);
}

/// Aborts its subject from a progress event once Frames() reaches AbortAt, as ParaView's abort
/// button does (its click is handled while the progress is shown).
class AbortAtProgress : public vtkCommand
{
public:
  static AbortAtProgress* New() { return new AbortAtProgress; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    if (this->Frames() == this->AbortAt)
    {
      vtkAlgorithm::SafeDownCast(caller)->SetAbortExecute(1);
    }
  }
  std::function<vtkIdType()> Frames;
  vtkIdType AbortAt = 0;
};

bool MarkedAborted(vtkAlgorithm* algorithm)
{
  vtkInformation* information = algorithm->GetOutputInformation(0);
  return information->Has(vtkAlgorithm::ABORTED()) && information->Get(vtkAlgorithm::ABORTED());
}

/// Aborts a walk to the last frame after 3 frames; checks it stopped there, the output is empty
/// and marked aborted, and the next request processes only the frames not yet walked.
template<class Counter>
void CheckAbortMidWalk(vtkAlgorithm* algorithm,
  DeformingMeshSource* source,
  const std::vector<Frame>& fresh,
  Counter processed,
  const std::string& name)
{
  const int last = source->GetNumberOfFrames() - 1;
  const vtkIdType before = processed();
  vtkNew<AbortAtProgress> aborter;
  aborter->Frames = processed;
  aborter->AbortAt = before + 3;
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ProgressEvent, aborter);
  const vtkMTimeType modified = algorithm->GetMTime();
  vtkPolyData* output = UpdateAt(algorithm, source->TimeOf(last));
  CHECK(processed() - before == 3,
    name << ": the abort stopped the walk after 3 frames, not " << processed() - before);
  CHECK(output->GetNumberOfPoints() == 0, name << ": an aborted walk leaves the output empty");
  CHECK(MarkedAborted(algorithm), name << ": the output is marked ABORTED");
  CHECK(algorithm->GetMTime() == modified, name << ": aborting does not mark the filter modified");
  algorithm->RemoveObserver(tag);
  // VTK 9.2 leaves clearing the flag to whoever aborted.
  algorithm->SetAbortExecute(0);
  CHECK(algorithm->GetMTime() == modified, name << ": clearing the abort does not either");

  output = UpdateAt(algorithm, source->TimeOf(last));
  CHECK(processed() - before == last + 1,
    name << ": the next request continues from frame 2 (processed " << processed() - before - 3
         << " more frames, expected " << last - 2 << ")");
  CHECK(SameBits(PointsOf(output), fresh[last].Points),
    name << ": the continued walk reaches the bits of a fresh run");
  CHECK(!MarkedAborted(algorithm), name << ": the completed request is not marked aborted");
}

void TestAbort(DeformingMeshSource* source, const std::string& directory)
{
  vtkNew<vtkAffineOctreeEncoder> fresh;
  fresh->SetInputConnection(source->GetOutputPort());
  const std::vector<Frame> reference = Sequential(fresh, source);

  vtkNew<vtkAffineOctreeEncoder> encoder;
  encoder->SetInputConnection(source->GetOutputPort());
  CheckAbortMidWalk(
    encoder, source, reference, [&] { return encoder->GetNumberOfProcessedFrames(); }, "encoder");

  const std::string path = WriteFile(source, directory + "/abort.aoc");
  vtkNew<vtkAffineOctreeReader> reader;
  reader->SetFileName(path.c_str());
  CheckAbortMidWalk(
    reader, source, reference, [&] { return reader->GetNumberOfDecodedFrames(); }, "reader");

  vtkNew<vtkAffineOctreeReader> decoderInput;
  decoderInput->SetFileName(path.c_str());
  vtkNew<vtkAffineOctreeDecoder> decoder;
  decoder->SetInputConnection(decoderInput->GetOutputPort());
  CheckAbortMidWalk(
    decoder, source, reference, [&] { return decoder->GetNumberOfProcessedFrames(); }, "decoder");
}

}

int main(int argc, char* argv[])
{
  const std::string directory = argc > 1 ? argv[1] : ".";
  vtkNew<DeformingMeshSource> source;
  source->SetRows(SheetSide);
  source->SetColumns(SheetSide);
  for (int mode : { vtkAffineOctreeEncoder::PAPER, vtkAffineOctreeEncoder::PREDICTIVE })
  {
    TestEncoderScrubbing(source, mode);
  }
  TestReaderAndDecoderScrubbing(source, directory);
  TestPeriodicScrubbing(source, directory);
  TestAbort(source, directory);
  if (Failures)
  {
    std::cerr << Failures << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  std::cout << "all checks passed\n";
  return EXIT_SUCCESS;
}
