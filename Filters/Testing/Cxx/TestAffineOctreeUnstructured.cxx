// Unstructured grids with point, cell and field arrays through the encoder, decoder, writer and
// reader: the output is a vtkUnstructuredGrid with the input's cells, types and polyhedron faces;
// every array is there, of the same class, components, component names and active-attribute
// roles; integer, char, bit, string, id and ghost arrays are exact, floating-point ones within
// their bound (FieldError x each component's range over the frames so far, or the array's own
// absolute or lossless bound), NaN and infinities exact; decoded paths equal the encoder's
// reconstruction bit for bit.
//
// Usage: TestAffineOctreeUnstructured OUTPUT_DIRECTORY
#include "DeformingGridSource.h"
#include "PipelineTestSupport.h"

#include "vtkAffineOctreeDecoder.h"
#include "vtkAffineOctreeEncoder.h"
#include "vtkAffineOctreeReader.h"
#include "vtkAffineOctreeWriter.h"

#include "vtkCellArray.h"
#include "vtkDataArraySelection.h"
#include "vtkSmartPointer.h"

#include <fstream>
#include <map>
#include <sstream>

namespace
{
constexpr double FieldError = 1e-3;
constexpr double PressureBound = 0.05;

/// Per array, per component: the range of the finite input values over the frames seen so far.
using Ranges = std::map<std::string, std::vector<std::pair<double, double>>>;

void TrackRanges(vtkFieldData* data, const std::string& prefix, Ranges& ranges)
{
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = data->GetArray(a);
    if (!array || (array->GetDataType() != VTK_FLOAT && array->GetDataType() != VTK_DOUBLE))
    {
      continue;
    }
    auto& range = ranges[prefix + array->GetName()];
    range.resize(array->GetNumberOfComponents(),
      { std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() });
    for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      {
        const double value = array->GetComponent(t, c);
        if (std::isfinite(value))
        {
          range[c].first = std::min(range[c].first, value);
          range[c].second = std::max(range[c].second, value);
        }
      }
    }
  }
}

void TrackRanges(vtkDataSet* input, Ranges& ranges)
{
  TrackRanges(input->GetPointData(), "point ", ranges);
  TrackRanges(input->GetCellData(), "cell ", ranges);
  TrackRanges(input->GetFieldData(), "field ", ranges);
}

/// The absolute bound of component `c` of a floating-point array; -1 for lossless.
double BoundOf(const std::string& key, const std::string& name, int c, const Ranges& ranges)
{
  if (name == "energy")
  {
    return -1.0;
  }
  if (name == "pressure")
  {
    return PressureBound;
  }
  const auto& range = ranges.at(key)[c];
  return range.second >= range.first ? FieldError * (range.second - range.first) : 0.0;
}

std::vector<double> ValuesOf(vtkDataArray* array)
{
  std::vector<double> values;
  if (array)
  {
    for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
    {
      values.push_back(array->GetComponent(
        i / array->GetNumberOfComponents(), static_cast<int>(i % array->GetNumberOfComponents())));
    }
  }
  return values;
}

bool SameValues(vtkAbstractArray* a, vtkAbstractArray* b)
{
  if (!a || !b || a->GetNumberOfValues() != b->GetNumberOfValues() ||
    a->GetDataType() != b->GetDataType())
  {
    return false;
  }
  if (auto* strings = vtkStringArray::SafeDownCast(a))
  {
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      if (strings->GetValue(i) != vtkStringArray::SafeDownCast(b)->GetValue(i))
      {
        return false;
      }
    }
    return true;
  }
  if (auto* bits = vtkBitArray::SafeDownCast(a))
  {
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      if (bits->GetValue(i) != vtkBitArray::SafeDownCast(b)->GetValue(i))
      {
        return false;
      }
    }
    return true;
  }
  return std::memcmp(a->GetVoidPointer(0),
           b->GetVoidPointer(0),
           static_cast<std::size_t>(a->GetNumberOfValues()) * a->GetDataTypeSize()) == 0;
}

std::vector<vtkIdType> IdsOf(vtkDataArray* array)
{
  std::vector<vtkIdType> ids;
  for (vtkIdType i = 0; array && i < array->GetNumberOfValues(); ++i)
  {
    ids.push_back(static_cast<vtkIdType>(array->GetComponent(i, 0)));
  }
  return ids;
}

void CheckCells(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, const std::string& what)
{
  CHECK(IdsOf(input->GetCells()->GetOffsetsArray()) == IdsOf(output->GetCells()->GetOffsetsArray()),
    what << ": the cell offsets are the input's");
  CHECK(IdsOf(input->GetCells()->GetConnectivityArray()) ==
      IdsOf(output->GetCells()->GetConnectivityArray()),
    what << ": the connectivity is the input's");
  CHECK(IdsOf(input->GetCellTypesArray()) == IdsOf(output->GetCellTypesArray()),
    what << ": the cell types are the input's, in order");
  CHECK(IdsOf(input->GetFaces()) == IdsOf(output->GetFaces()),
    what << ": the polyhedron face streams are the input's");
  CHECK(IdsOf(input->GetFaceLocations()) == IdsOf(output->GetFaceLocations()),
    what << ": the polyhedron face locations are the input's");
}

/// Every array of `input` is in `output` with its layout and roles, exact or within its bound.
void CheckArrays(vtkFieldData* input,
  vtkFieldData* output,
  const std::string& location,
  const Ranges& ranges,
  bool withErrorArrays,
  const std::string& what)
{
  for (int a = 0; a < input->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* in = input->GetAbstractArray(a);
    const std::string name = in->GetName();
    const std::string label = what + ": " + location + " array '" + name + "'";
    vtkAbstractArray* out = output->GetAbstractArray(name.c_str());
    CHECK(out, label << " is in the output");
    if (!out)
    {
      continue;
    }
    CHECK(std::string(out->GetClassName()) == in->GetClassName(),
      label << " is a " << in->GetClassName() << ", not a " << out->GetClassName());
    CHECK(out->GetNumberOfComponents() == in->GetNumberOfComponents() &&
        out->GetNumberOfTuples() == in->GetNumberOfTuples(),
      label << " keeps its components and tuples");
    for (int c = 0; c < in->GetNumberOfComponents(); ++c)
    {
      const char* inName = in->GetComponentName(c);
      const char* outName = out->GetComponentName(c);
      CHECK((!inName && !outName) || (inName && outName && std::string(inName) == outName),
        label << " keeps the name of component " << c);
    }
    auto* inAttributes = vtkDataSetAttributes::SafeDownCast(input);
    auto* outAttributes = vtkDataSetAttributes::SafeDownCast(output);
    for (int role = 0; inAttributes && role < vtkDataSetAttributes::NUM_ATTRIBUTES; ++role)
    {
      const bool wasActive = inAttributes->GetAbstractAttribute(role) == in;
      const bool isActive = outAttributes && outAttributes->GetAbstractAttribute(role) == out;
      CHECK(wasActive == isActive,
        label << (wasActive ? " stays" : " does not become") << " the active "
              << vtkDataSetAttributes::GetAttributeTypeAsString(role));
    }
    const bool floating = in->GetDataType() == VTK_FLOAT || in->GetDataType() == VTK_DOUBLE;
    if (!floating || BoundOf(location + " " + name, name, 0, ranges) < 0)
    {
      CHECK(SameValues(in, out), label << " is exact");
      continue;
    }
    const std::vector<double> inValues = ValuesOf(vtkDataArray::SafeDownCast(in));
    const std::vector<double> outValues = ValuesOf(vtkDataArray::SafeDownCast(out));
    const int components = in->GetNumberOfComponents();
    std::vector<double> tupleErrors(static_cast<std::size_t>(in->GetNumberOfTuples()), 0.0);
    bool withinBound = inValues.size() == outValues.size(), nonFiniteExact = true;
    double worst = 0.0;
    for (std::size_t i = 0; withinBound && i < inValues.size(); ++i)
    {
      const int c = static_cast<int>(i % components);
      if (!std::isfinite(inValues[i]))
      {
        nonFiniteExact = nonFiniteExact &&
          (std::isnan(inValues[i]) ? std::isnan(outValues[i]) : inValues[i] == outValues[i]);
        continue;
      }
      const double error = std::abs(outValues[i] - inValues[i]);
      const double bound = BoundOf(location + " " + name, name, c, ranges);
      withinBound = error <= bound * (1.0 + 1e-9);
      worst = std::max(worst, error / std::max(bound, 1e-300));
      tupleErrors[i / components] = std::max(tupleErrors[i / components], error);
    }
    CHECK(withinBound, label << " is within its bound (worst error / bound " << worst << ")");
    CHECK(nonFiniteExact, label << " keeps its NaN and infinite values exactly");
    if (withErrorArrays && location != "field")
    {
      const std::vector<double> reported = ValuesOf(vtkDataArray::SafeDownCast(
        output->GetAbstractArray((name + "ReconstructionError").c_str())));
      bool matches = reported.size() == tupleErrors.size();
      for (std::size_t t = 0; matches && t < reported.size(); ++t)
      {
        matches = std::abs(reported[t] - tupleErrors[t]) <= 1e-12 * std::max(1.0, tupleErrors[t]);
      }
      CHECK(matches, label << " has its per-tuple error in " << name << "ReconstructionError");
    }
  }
}

void CheckFrame(vtkUnstructuredGrid* input,
  vtkDataObject* outputObject,
  const Ranges& ranges,
  bool withErrorArrays,
  const std::string& what)
{
  auto* output = vtkUnstructuredGrid::SafeDownCast(outputObject);
  CHECK(output,
    what << ": the output is a vtkUnstructuredGrid, not a "
         << (outputObject ? outputObject->GetClassName() : "null"));
  if (!output)
  {
    return;
  }
  CHECK(
    output->GetNumberOfPoints() == input->GetNumberOfPoints(), what << ": every point is there");
  CheckCells(input, output, what);
  CheckArrays(
    input->GetPointData(), output->GetPointData(), "point", ranges, withErrorArrays, what);
  CheckArrays(input->GetCellData(), output->GetCellData(), "cell", ranges, withErrorArrays, what);
  CheckArrays(input->GetFieldData(), output->GetFieldData(), "field", ranges, false, what);
}

/// The points and every array of a frame, deep-copied, for bit-for-bit comparisons.
vtkSmartPointer<vtkUnstructuredGrid> Snapshot(vtkDataObject* output)
{
  auto copy = vtkSmartPointer<vtkUnstructuredGrid>::New();
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(output))
  {
    copy->DeepCopy(grid);
  }
  return copy;
}

/// Points, cells and every point, cell and (non-codec) field array of `b` equal `a`'s bits.
void CheckSameBits(vtkUnstructuredGrid* a, vtkDataObject* bObject, const std::string& what)
{
  auto* b = vtkUnstructuredGrid::SafeDownCast(bObject);
  CHECK(b, what << ": the output is a vtkUnstructuredGrid");
  if (!b)
  {
    return;
  }
  CHECK(SameValues(a->GetPoints()->GetData(), b->GetPoints()->GetData()),
    what << ": the points are the encoder's bit for bit");
  CheckCells(a, b, what);
  using Pair = std::pair<vtkFieldData*, vtkFieldData*>;
  for (const Pair& data :
    { Pair(a->GetPointData(), b->GetPointData()), Pair(a->GetCellData(), b->GetCellData()) })
  {
    for (int i = 0; i < data.first->GetNumberOfArrays(); ++i)
    {
      const std::string name = data.first->GetArrayName(i);
      if (name.find("ReconstructionError") != std::string::npos)
      {
        continue;
      }
      CHECK(
        SameValues(data.first->GetAbstractArray(i), data.second->GetAbstractArray(name.c_str())),
        what << ": array '" << name << "' is the encoder's bit for bit");
    }
  }
  for (const char* name : { "TimeValue", "run" })
  {
    CHECK(SameValues(
            a->GetFieldData()->GetAbstractArray(name), b->GetFieldData()->GetAbstractArray(name)),
      what << ": field array '" << name << "' is the encoder's bit for bit");
  }
}

std::string ReadBytes(const std::string& path)
{
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << stream.rdbuf();
  return bytes.str();
}

void SetBounds(vtkAffineOctreeEncoder* encoder)
{
  encoder->SetFieldError(FieldError);
  encoder->AddArrayBound("pressure", "absolute", PressureBound);
  encoder->AddArrayBound("energy", "lossless", 0.0);
}

void TestRoundTrips(const std::string& directory, int mode)
{
  const std::string modeName = mode == vtkAffineOctreeEncoder::PAPER ? "paper" : "predictive";
  vtkNew<DeformingGridSource> source;
  vtkNew<vtkAffineOctreeEncoder> encoder;
  vtkNew<MessageObserver> messages;
  messages->Watch(encoder);
  encoder->SetMode(mode);
  encoder->SetInputConnection(source->GetOutputPort());
  SetBounds(encoder);
  vtkNew<vtkAffineOctreeDecoder> decoder;
  decoder->SetInputConnection(encoder->GetOutputPort());

  Ranges ranges;
  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> encoded;
  for (int f = 0; f < source->GetNumberOfFrames(); ++f)
  {
    vtkNew<vtkUnstructuredGrid> input;
    source->Generate(f, input);
    TrackRanges(input, ranges);
    const std::string what = modeName + " encoder frame " + std::to_string(f);
    encoder->UpdateTimeStep(source->TimeOf(f));
    CheckFrame(input, encoder->GetOutputDataObject(0), ranges, true, what);
    encoded.push_back(Snapshot(encoder->GetOutputDataObject(0)));
    decoder->UpdateTimeStep(source->TimeOf(f));
    CheckSameBits(encoded.back(),
      decoder->GetOutputDataObject(0),
      modeName + " decoder frame " + std::to_string(f));
  }
  CHECK(messages->Errors.empty() && messages->Warnings.empty(),
    modeName << ": the encoder neither fails nor warns ("
             << (messages->Errors.empty() ? "" : messages->Errors.front()) << ")");

  // The encoder's packets written as they are, and the writer encoding the grid itself with the
  // same settings, make the same file; the reader gives back the encoder's frames.
  const std::string fromEncoder = directory + "/grid_" + modeName + "_encoded.aoc";
  const std::string fromWriter = directory + "/grid_" + modeName + "_written.aoc";
  vtkNew<vtkAffineOctreeWriter> packetWriter;
  packetWriter->SetInputConnection(encoder->GetOutputPort());
  packetWriter->SetFileName(fromEncoder.c_str());
  CHECK(packetWriter->Write() == 1, modeName << ": the encoder's packets are written");
  vtkNew<vtkAffineOctreeWriter> encodingWriter;
  encodingWriter->SetInputConnection(source->GetOutputPort());
  encodingWriter->SetFileName(fromWriter.c_str());
  encodingWriter->SetMode(mode);
  encodingWriter->SetFieldError(FieldError);
  encodingWriter->AddArrayBound("pressure", "absolute", PressureBound);
  encodingWriter->AddArrayBound("energy", "lossless", 0.0);
  CHECK(encodingWriter->Write() == 1, modeName << ": the writer encodes the grid");
  CHECK(ReadBytes(fromEncoder) == ReadBytes(fromWriter),
    modeName << ": the writer's own encoding is the encoder's, byte for byte");

  vtkNew<vtkAffineOctreeReader> reader;
  reader->SetFileName(fromWriter.c_str());
  for (int f = 0; f < source->GetNumberOfFrames(); ++f)
  {
    reader->UpdateTimeStep(source->TimeOf(f));
    CheckSameBits(
      encoded[f], reader->GetOutputDataObject(0), modeName + " reader frame " + std::to_string(f));
  }
  // Random access after the file was read once: the same frame again.
  reader->UpdateTimeStep(source->TimeOf(3));
  CheckSameBits(encoded[3], reader->GetOutputDataObject(0), modeName + " reader, back to frame 3");
}

void TestSelectionAndChanges(const std::string& directory)
{
  vtkNew<DeformingGridSource> source;
  source->SetNewArrayFrame(4);
  vtkNew<vtkAffineOctreeEncoder> encoder;
  vtkNew<MessageObserver> messages;
  messages->Watch(encoder);
  encoder->SetInputConnection(source->GetOutputPort());
  encoder->GetPointDataArraySelection()->DisableArray("code");
  encoder->GetCellDataArraySelection()->DisableArray("label");
  for (int f = 0; f < 6; ++f)
  {
    encoder->UpdateTimeStep(source->TimeOf(f));
  }
  auto* output = vtkUnstructuredGrid::SafeDownCast(encoder->GetOutputDataObject(0));
  CHECK(output && !output->GetPointData()->GetAbstractArray("code") &&
      !output->GetCellData()->GetAbstractArray("label"),
    "deselected arrays are not in the output");
  CHECK(output && output->GetPointData()->GetArray("Damage") &&
      output->GetPointData()->GetArray("temperature"),
    "the other arrays, and the one added at frame 4, are");
  CHECK(messages->HasWarning("point array 'code'") && messages->HasWarning("cell array 'label'"),
    "the dropped arrays are named in a warning");
  CHECK(messages->HasWarning("Frame 4: the arrays changed (point array 'Damage' added)"),
    "an array added mid-series makes an intra frame with a warning naming the frame");
  CHECK(messages->Errors.empty(), "neither is an error");
  auto* names = output ? vtkStringArray::SafeDownCast(
                           output->GetFieldData()->GetAbstractArray("AffineOctreeArrayNames"))
                       : nullptr;
  auto* bytes = output ? output->GetFieldData()->GetArray("AffineOctreeArrayBytes") : nullptr;
  CHECK(names && bytes && names->GetNumberOfValues() == bytes->GetNumberOfValues() &&
      names->GetValue(0) == "point displacement",
    "the field data gives the bytes of each array, named");

  // The writer encoding the series itself warns alike.
  vtkNew<vtkAffineOctreeWriter> writer;
  vtkNew<MessageObserver> writerMessages;
  writerMessages->Watch(writer);
  writer->SetInputConnection(source->GetOutputPort());
  const std::string changing = directory + "/grid_changing.aoc";
  writer->SetFileName(changing.c_str());
  CHECK(writer->Write() == 1, "a series whose arrays change is written");
  CHECK(writerMessages->HasWarning("Frame 4: the arrays changed (point array 'Damage' added)"),
    "the writer names the frame whose arrays changed");
  vtkDataArraySelection* selection = encoder->GetPointDataArraySelection();
  CHECK(selection->ArrayExists("displacement") && selection->ArrayIsEnabled("displacement") &&
      !selection->ArrayIsEnabled("code"),
    "the selection lists the input's arrays, selected unless disabled");

  messages->Clear();
  encoder->AddArrayBound("pressure", "sideways", 1.0);
  CHECK(messages->HasError("The bound of array 'pressure' has the kind 'sideways'"),
    "an unknown bound kind is refused, naming the array");
  encoder->AddArrayBound("pressure", "relative", 2.0);
  CHECK(messages->HasError("'pressure'") && messages->Errors.size() == 2,
    "a relative bound above 1 is refused, naming the array");
  CHECK(encoder->GetNumberOfArrayBounds() == 0, "refused bounds leave the table as it was");
  encoder->SetFieldError(5.0);
  CHECK(encoder->GetFieldError() == 1.0 && messages->HasWarning("FieldError 5"),
    "FieldError is clamped to [0, 1] with a warning");
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestAffineOctreeUnstructured OUTPUT_DIRECTORY\n";
    return EXIT_FAILURE;
  }
  TestRoundTrips(argv[1], vtkAffineOctreeEncoder::PREDICTIVE);
  TestRoundTrips(argv[1], vtkAffineOctreeEncoder::PAPER);
  TestSelectionAndChanges(argv[1]);
  if (Failures)
  {
    std::cerr << Failures << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  std::cout << "unstructured grids and arrays: all checks passed\n";
  return EXIT_SUCCESS;
}
