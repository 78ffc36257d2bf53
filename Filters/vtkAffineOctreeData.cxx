#include "vtkAffineOctreeData.h"

#include "vtkAffineOctreeArrays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataObjectTypes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vtkAffineOctreeData
{
namespace
{
/// Appends the ids [first, last) (vtkIdType, 32- or 64-bit storage) to a core cell array's
/// 32-bit values: the one place where VTK's ids narrow. Throws aoc::CodecError if one does not
/// fit (a mesh of 2^31 points or connectivity entries).
template<typename Id>
void AppendIds(const Id* first, const Id* last, std::vector<aoc::CellArray::Value>& result)
{
  result.reserve(result.size() + static_cast<std::size_t>(last - first));
  for (const Id* id = first; id != last; ++id)
  {
    result.push_back(aoc::NarrowCellValue(static_cast<std::int64_t>(*id), "a cell array"));
  }
}

/// The values of a cell array's offsets or connectivity (32- or 64-bit storage), without an
/// intermediate copy.
void CopyIds(vtkDataArray* ids, std::vector<aoc::CellArray::Value>& result)
{
  result.clear();
  const vtkIdType count = ids->GetNumberOfValues();
  if (auto* wide = vtkTypeInt64Array::FastDownCast(ids))
  {
    AppendIds(wide->GetPointer(0), wide->GetPointer(0) + count, result);
  }
  else if (auto* narrow = vtkTypeInt32Array::FastDownCast(ids))
  {
    result.assign(narrow->GetPointer(0), narrow->GetPointer(0) + count);
  }
  else
  {
    std::vector<std::int64_t> values(static_cast<std::size_t>(count));
    for (vtkIdType i = 0; i < count; ++i)
    {
      values[i] = static_cast<std::int64_t>(ids->GetComponent(i, 0));
    }
    AppendIds(values.data(), values.data() + values.size(), result);
  }
}

void ExtractCells(vtkCellArray* cells, aoc::CellArray& result)
{
  result.Offsets.assign(1, 0);
  result.Connectivity.clear();
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return;
  }
  CopyIds(cells->GetOffsetsArray(), result.Offsets);
  CopyIds(cells->GetConnectivityArray(), result.Connectivity);
}

const std::vector<aoc::CellArray::Value>& OffsetsOf(const aoc::CellArray& cells)
{
  static const std::vector<aoc::CellArray::Value> emptyOffsets{ 0 };
  return cells.Offsets.empty() ? emptyOffsets : cells.Offsets;
}

/// Whether `array` is an ArrayType holding exactly `values`.
template<typename ArrayType, typename Values>
bool SameValues(vtkDataArray* array, const Values& values)
{
  auto* typed = ArrayType::FastDownCast(array);
  return typed && typed->GetNumberOfValues() == static_cast<vtkIdType>(values.size()) &&
    std::equal(values.begin(), values.end(), typed->GetPointer(0));
}

/// `previous` if it holds exactly `cells`, else new arrays holding them.
vtkSmartPointer<vtkCellArray> MakeCells(const aoc::CellArray& cells, vtkCellArray* previous)
{
  const std::vector<aoc::CellArray::Value>& offsetValues = OffsetsOf(cells);
  if (previous && SameValues<vtkTypeInt64Array>(previous->GetOffsetsArray(), offsetValues) &&
    SameValues<vtkTypeInt64Array>(previous->GetConnectivityArray(), cells.Connectivity))
  {
    return previous;
  }
  vtkNew<vtkTypeInt64Array> offsets;
  vtkNew<vtkTypeInt64Array> connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(offsetValues.size()));
  std::copy(offsetValues.begin(), offsetValues.end(), offsets->GetPointer(0));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(cells.Connectivity.size()));
  std::copy(cells.Connectivity.begin(), cells.Connectivity.end(), connectivity->GetPointer(0));
  auto result = vtkSmartPointer<vtkCellArray>::New();
  result->SetData(offsets, connectivity);
  return result;
}

/// Whether ExtractCells() would give `values` for `cells`, compared in place.
bool SameCells(vtkCellArray* cells, const aoc::CellArray& values)
{
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return values.NumberOfCells() == 0 && values.Connectivity.empty();
  }
  const std::vector<aoc::CellArray::Value>& offsets = OffsetsOf(values);
  return cells->IsStorage64Bit()
    ? SameValues<vtkTypeInt64Array>(cells->GetOffsetsArray(), offsets) &&
      SameValues<vtkTypeInt64Array>(cells->GetConnectivityArray(), values.Connectivity)
    : SameValues<vtkTypeInt32Array>(cells->GetOffsetsArray(), offsets) &&
      SameValues<vtkTypeInt32Array>(cells->GetConnectivityArray(), values.Connectivity);
}

void ExtractCellTypes(vtkUnstructuredGrid* grid, std::vector<std::uint8_t>& types)
{
  vtkUnsignedCharArray* typeArray = grid->GetCellTypesArray();
  const vtkIdType cells = grid->GetNumberOfCells();
  types.resize(static_cast<std::size_t>(cells));
  for (vtkIdType cell = 0; cell < cells; ++cell)
  {
    types[cell] = typeArray ? typeArray->GetValue(cell) : grid->GetCellType(cell);
  }
}

/// VTK 9.2 keeps the face streams of all polyhedra in one array (GetFaces) and, per cell, where
/// its stream starts (GetFaceLocations, -1 for other cells); the core keeps one entry per
/// polyhedron.
void ExtractPolyhedronFaces(vtkUnstructuredGrid* grid, aoc::CellArray& result)
{
  result.Offsets.assign(1, 0);
  result.Connectivity.clear();
  vtkIdTypeArray* faces = grid->GetFaces();
  vtkIdTypeArray* locations = grid->GetFaceLocations();
  if (!faces || !locations)
  {
    return;
  }
  const vtkIdType cells = std::min(grid->GetNumberOfCells(), locations->GetNumberOfValues());
  const vtkIdType size = faces->GetNumberOfValues();
  for (vtkIdType cell = 0; cell < cells; ++cell)
  {
    vtkIdType at = locations->GetValue(cell);
    if (at < 0 || grid->GetCellType(cell) != VTK_POLYHEDRON)
    {
      continue;
    }
    const vtkIdType start = at;
    const vtkIdType numberOfFaces = at < size ? faces->GetValue(at++) : 0;
    for (vtkIdType face = 0; face < numberOfFaces && at < size; ++face)
    {
      at += 1 + faces->GetValue(at);
    }
    at = std::min(at, size);
    AppendIds(faces->GetPointer(start), faces->GetPointer(0) + at, result.Connectivity);
    result.Offsets.push_back(static_cast<aoc::CellArray::Value>(result.Connectivity.size()));
  }
}

void AssignGridCells(const aoc::Topology& topology,
  vtkUnstructuredGrid* grid,
  vtkSmartPointer<vtkCellArray>& cells,
  vtkSmartPointer<vtkUnsignedCharArray>& types)
{
  if (!types || !SameValues<vtkUnsignedCharArray>(types, topology.CellTypes))
  {
    types = vtkSmartPointer<vtkUnsignedCharArray>::New();
    types->SetNumberOfValues(static_cast<vtkIdType>(topology.CellTypes.size()));
    std::copy(topology.CellTypes.begin(), topology.CellTypes.end(), types->GetPointer(0));
  }
  cells = MakeCells(topology.Cells, cells);
  if (topology.PolyhedronFaces.NumberOfCells() == 0)
  {
    grid->SetCells(types, cells, nullptr, nullptr);
    return;
  }
  vtkNew<vtkIdTypeArray> locations;
  vtkNew<vtkIdTypeArray> faces;
  locations->SetNumberOfValues(types->GetNumberOfValues());
  faces->SetNumberOfValues(static_cast<vtkIdType>(topology.PolyhedronFaces.Connectivity.size()));
  std::copy(topology.PolyhedronFaces.Connectivity.begin(),
    topology.PolyhedronFaces.Connectivity.end(),
    faces->GetPointer(0));
  std::size_t polyhedron = 0;
  for (vtkIdType cell = 0; cell < types->GetNumberOfValues(); ++cell)
  {
    const bool isPolyhedron = types->GetValue(cell) == VTK_POLYHEDRON &&
      polyhedron < topology.PolyhedronFaces.NumberOfCells();
    locations->SetValue(cell, isPolyhedron ? topology.PolyhedronFaces.Offsets[polyhedron++] : -1);
  }
  grid->SetCells(types, cells, locations, faces);
}

template<typename ArrayType, typename ValueType>
void AddValue(const char* name, ValueType value, vtkFieldData* fieldData)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfValues(1);
  array->SetValue(0, value);
  fieldData->AddArray(array);
}
}

bool SameTopology(vtkPointSet* mesh, const aoc::Topology& topology)
{
  if (!mesh || static_cast<std::uint64_t>(mesh->GetNumberOfPoints()) != topology.NumberOfPoints ||
    MeshKindOf(mesh) != topology.Kind)
  {
    return false;
  }
  if (auto* polyData = vtkPolyData::SafeDownCast(mesh))
  {
    return SameCells(polyData->GetVerts(), topology.Verts) &&
      SameCells(polyData->GetLines(), topology.Lines) &&
      SameCells(polyData->GetPolys(), topology.Polys) &&
      SameCells(polyData->GetStrips(), topology.Strips);
  }
  // Polyhedra (face streams) and point sets converted to cells are left to ExtractTopology().
  auto* grid = vtkUnstructuredGrid::SafeDownCast(mesh);
  return grid && topology.PolyhedronFaces.NumberOfCells() == 0 &&
    std::find(topology.CellTypes.begin(), topology.CellTypes.end(), VTK_POLYHEDRON) ==
    topology.CellTypes.end() &&
    SameValues<vtkUnsignedCharArray>(grid->GetCellTypesArray(), topology.CellTypes) &&
    SameCells(grid->GetCells(), topology.Cells);
}

aoc::Topology ExtractTopology(vtkPointSet* mesh)
{
  if (!mesh)
  {
    throw aoc::CodecError("no mesh to take the cells of");
  }
  aoc::Topology topology;
  topology.NumberOfPoints = static_cast<std::uint64_t>(mesh->GetNumberOfPoints());
  topology.Kind = MeshKindOf(mesh);
  if (auto* polyData = vtkPolyData::SafeDownCast(mesh))
  {
    ExtractCells(polyData->GetVerts(), topology.Verts);
    ExtractCells(polyData->GetLines(), topology.Lines);
    ExtractCells(polyData->GetPolys(), topology.Polys);
    ExtractCells(polyData->GetStrips(), topology.Strips);
    return topology;
  }
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(mesh))
  {
    ExtractCells(grid->GetCells(), topology.Cells);
    ExtractCellTypes(grid, topology.CellTypes);
    ExtractPolyhedronFaces(grid, topology.PolyhedronFaces);
    return topology;
  }
  // Other point sets (structured grids, ...): their cells one by one.
  const vtkIdType cells = mesh->GetNumberOfCells();
  vtkNew<vtkIdList> ids;
  topology.CellTypes.reserve(static_cast<std::size_t>(cells));
  for (vtkIdType cell = 0; cell < cells; ++cell)
  {
    topology.CellTypes.push_back(static_cast<std::uint8_t>(mesh->GetCellType(cell)));
    mesh->GetCellPoints(cell, ids);
    AppendIds(ids->begin(), ids->end(), topology.Cells.Connectivity);
    topology.Cells.Offsets.push_back(
      static_cast<aoc::CellArray::Value>(topology.Cells.Connectivity.size()));
  }
  return topology;
}

int DataSetTypeOf(aoc::MeshKind kind)
{
  return kind == aoc::MeshKind::UnstructuredGrid ? VTK_UNSTRUCTURED_GRID : VTK_POLY_DATA;
}

aoc::MeshKind MeshKindOf(vtkPointSet* mesh)
{
  return vtkPolyData::SafeDownCast(mesh) ? aoc::MeshKind::PolyData
                                         : aoc::MeshKind::UnstructuredGrid;
}

vtkSmartPointer<vtkPointSet> NewMesh(aoc::MeshKind kind)
{
  if (kind == aoc::MeshKind::UnstructuredGrid)
  {
    return vtkSmartPointer<vtkUnstructuredGrid>::New();
  }
  return vtkSmartPointer<vtkPolyData>::New();
}

void AssignTopology(const aoc::Topology& topology, vtkPointSet* mesh)
{
  TopologyAssigner().Assign(topology, mesh);
}

void TopologyAssigner::Assign(const aoc::Topology& topology, vtkPointSet* mesh)
{
  if (!mesh || mesh->GetDataObjectType() != DataSetTypeOf(topology.Kind))
  {
    throw aoc::CodecError(std::string("the stream holds ") +
      (topology.Kind == aoc::MeshKind::UnstructuredGrid ? "an unstructured grid"
                                                        : "polygonal data") +
      ", which cannot be given back as a " + (mesh ? mesh->GetClassName() : "null mesh"));
  }
  if (auto* polyData = vtkPolyData::SafeDownCast(mesh))
  {
    this->Verts = MakeCells(topology.Verts, this->Verts);
    this->Lines = MakeCells(topology.Lines, this->Lines);
    this->Polys = MakeCells(topology.Polys, this->Polys);
    this->Strips = MakeCells(topology.Strips, this->Strips);
    polyData->SetVerts(this->Verts);
    polyData->SetLines(this->Lines);
    polyData->SetPolys(this->Polys);
    polyData->SetStrips(this->Strips);
    return;
  }
  AssignGridCells(topology, vtkUnstructuredGrid::SafeDownCast(mesh), this->Cells, this->Types);
}

const float* PointCoordinates(vtkPointSet* mesh, std::vector<float>& scratch)
{
  vtkPoints* points = mesh->GetPoints();
  if (!points || points->GetNumberOfPoints() == 0)
  {
    scratch.clear();
    return scratch.data();
  }
  if (auto* floats = vtkFloatArray::FastDownCast(points->GetData()))
  {
    return floats->GetPointer(0);
  }
  const vtkIdType count = points->GetNumberOfPoints();
  scratch.resize(3 * static_cast<std::size_t>(count));
  double point[3];
  for (vtkIdType i = 0; i < count; ++i)
  {
    points->GetPoint(i, point);
    for (int c = 0; c < 3; ++c)
    {
      scratch[3 * i + c] = static_cast<float>(point[c]);
    }
  }
  return scratch.data();
}

void AssignPoints(const std::vector<float>& coordinates, vtkPointSet* mesh)
{
  vtkNew<vtkFloatArray> data;
  data->SetNumberOfComponents(3);
  data->SetNumberOfTuples(static_cast<vtkIdType>(coordinates.size() / 3));
  std::copy(coordinates.begin(), coordinates.end(), data->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(data);
  mesh->SetPoints(points);
}

aoc::CodecParameters MakeParameters(double maximumError,
  int quantizationBits,
  int keyframeInterval,
  int mode,
  int threads)
{
  aoc::CodecParameters parameters;
  parameters.MaximumError = maximumError;
  parameters.QuantizationBits = quantizationBits;
  parameters.KeyframeInterval = keyframeInterval;
  parameters.Mode = static_cast<aoc::CodingMode>(mode);
  parameters.Threads = threads;
  return parameters;
}

void AddPacket(const std::vector<std::uint8_t>& packet, vtkFieldData* fieldData)
{
  vtkNew<vtkUnsignedCharArray> array;
  array->SetName(PacketArrayName);
  array->SetNumberOfValues(static_cast<vtkIdType>(packet.size()));
  std::copy(packet.begin(), packet.end(), array->GetPointer(0));
  fieldData->AddArray(array);
}

bool FindPacket(vtkFieldData* fieldData, const std::uint8_t*& packet, std::size_t& size)
{
  auto* array = fieldData
    ? vtkUnsignedCharArray::SafeDownCast(fieldData->GetAbstractArray(PacketArrayName))
    : nullptr;
  if (!array || array->GetNumberOfComponents() != 1)
  {
    return false;
  }
  packet = array->GetPointer(0);
  size = static_cast<std::size_t>(array->GetNumberOfValues());
  return true;
}

void AddParameters(const aoc::CodecParameters& parameters, vtkFieldData* fieldData)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(ParametersArrayName);
  array->SetNumberOfComponents(4);
  array->SetComponentName(0, "MaximumError");
  array->SetComponentName(1, "QuantizationBits");
  array->SetComponentName(2, "KeyframeInterval");
  array->SetComponentName(3, "Mode");
  const double values[4] = { parameters.MaximumError,
    static_cast<double>(parameters.QuantizationBits),
    static_cast<double>(parameters.KeyframeInterval),
    static_cast<double>(parameters.Mode) };
  array->InsertNextTuple(values);
  fieldData->AddArray(array);
}

bool FindParameters(vtkFieldData* fieldData, aoc::CodecParameters& parameters)
{
  auto* array = fieldData
    ? vtkDataArray::SafeDownCast(fieldData->GetAbstractArray(ParametersArrayName))
    : nullptr;
  if (!array || array->GetNumberOfComponents() != 4 || array->GetNumberOfTuples() < 1)
  {
    return false;
  }
  const double* values = array->GetTuple(0);
  parameters.MaximumError = values[0];
  parameters.QuantizationBits = static_cast<int>(values[1]);
  parameters.KeyframeInterval = static_cast<int>(values[2]);
  parameters.Mode = static_cast<aoc::CodingMode>(static_cast<int>(values[3]));
  return true;
}

void AddStatistics(int frame,
  const aoc::FrameStatistics& statistics,
  const aoc::AttributeSet& attributes,
  vtkFieldData* fieldData)
{
  AddPacketStatistics(frame, statistics.Bytes, statistics.Intra, fieldData);
  AddValue<vtkTypeInt64Array>(
    MatricesArrayName, static_cast<vtkTypeInt64>(statistics.Matrices), fieldData);
  AddValue<vtkTypeInt64Array>(
    DirectVerticesArrayName, static_cast<vtkTypeInt64>(statistics.DirectVertices), fieldData);
  AddValue<vtkDoubleArray>(MaxErrorArrayName, statistics.MaxError, fieldData);
  AddValue<vtkDoubleArray>(RootCubeEdgeArrayName, statistics.RootCubeEdge, fieldData);
  AddValue<vtkTypeInt64Array>(
    TopologyBytesArrayName, static_cast<vtkTypeInt64>(statistics.TopologyBytes), fieldData);
  AddValue<vtkTypeInt64Array>(
    PositionBytesArrayName, static_cast<vtkTypeInt64>(statistics.PositionBytes), fieldData);
  if (statistics.Arrays.size() != attributes.Arrays.size() || attributes.Arrays.empty())
  {
    return;
  }
  vtkNew<vtkTypeInt64Array> bytes;
  bytes->SetName(ArrayBytesArrayName);
  vtkNew<vtkStringArray> names;
  names->SetName(ArrayNamesArrayName);
  for (std::size_t i = 0; i < attributes.Arrays.size(); ++i)
  {
    bytes->InsertNextValue(static_cast<vtkTypeInt64>(statistics.Arrays[i].Bytes));
    names->InsertNextValue(std::string(aoc::ArrayLocationName(attributes.Arrays[i].Location)) +
      " " + attributes.Arrays[i].Name);
  }
  fieldData->AddArray(bytes);
  fieldData->AddArray(names);
}

void AddPacketStatistics(int frame, std::size_t bytes, bool intra, vtkFieldData* fieldData)
{
  AddValue<vtkIntArray>(FrameArrayName, frame, fieldData);
  AddValue<vtkTypeInt64Array>(BytesArrayName, static_cast<vtkTypeInt64>(bytes), fieldData);
  AddValue<vtkIntArray>(IntraArrayName, intra ? 1 : 0, fieldData);
}

std::string DescribeIntraCause(const aoc::FrameEncoder& encoder,
  std::uint64_t points,
  const aoc::AttributeSet& next)
{
  const std::string layoutChange =
    aoc::DescribeLayoutChange(encoder.ReconstructedAttributes(), next);
  if (!layoutChange.empty())
  {
    return "the arrays changed (" + layoutChange + "); the frame is intra coded";
  }
  return "the vertex count or connectivity changed (" +
    std::to_string(encoder.CurrentTopology().NumberOfPoints) + " -> " + std::to_string(points) +
    " points); the frame is intra coded";
}

void EnsureOutputType(vtkInformation* outputInformation, int type)
{
  vtkDataObject* output = vtkDataObject::GetData(outputInformation);
  if (!output || output->GetDataObjectType() != type)
  {
    vtkSmartPointer<vtkDataObject> created;
    created.TakeReference(vtkDataObjectTypes::NewDataObject(type));
    outputInformation->Set(vtkDataObject::DATA_OBJECT(), created);
  }
}

const char* BoundKindName(aoc::ArrayBound::Kind kind)
{
  switch (kind)
  {
    case aoc::ArrayBound::Kind::Absolute:
      return "absolute";
    case aoc::ArrayBound::Kind::Lossless:
      return "lossless";
    case aoc::ArrayBound::Kind::Relative:
      break;
  }
  return "relative";
}

void PassCodecFieldData(vtkFieldData* from, vtkFieldData* to)
{
  for (int i = 0; from && i < from->GetNumberOfArrays(); ++i)
  {
    if (vtkAffineOctreeArrays::IsCodecArrayName(from->GetArrayName(i)))
    {
      to->AddArray(from->GetAbstractArray(i));
    }
  }
}

void TimeSteps::Read(vtkInformation* information)
{
  this->Values.clear();
  auto* key = vtkStreamingDemandDrivenPipeline::TIME_STEPS();
  if (information && information->Has(key))
  {
    const double* values = information->Get(key);
    this->Values.assign(values, values + information->Length(key));
  }
}

void TimeSteps::Write(vtkInformation* information) const
{
  if (this->Values.empty())
  {
    information->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    information->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    return;
  }
  information->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(),
    this->Values.data(),
    static_cast<int>(this->Values.size()));
  const double range[2] = { this->Values.front(), this->Values.back() };
  information->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
}

int TimeSteps::FrameAt(double time) const
{
  if (this->Values.empty() || !std::isfinite(time))
  {
    return 0;
  }
  // Tolerate the rounding of times that went through text (state files, Python).
  const double tolerance = 1e-9 * std::max(1.0, std::abs(time));
  const auto after = std::upper_bound(this->Values.begin(), this->Values.end(), time + tolerance);
  return after == this->Values.begin() ? 0 : static_cast<int>(after - this->Values.begin()) - 1;
}

int TimeSteps::RequestedFrame(vtkInformation* information) const
{
  auto* key = vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP();
  return information->Has(key) ? this->FrameAt(information->Get(key)) : 0;
}

void TimeSteps::RequestFrame(int frame, vtkInformation* information) const
{
  if (this->Values.empty())
  {
    information->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  else
  {
    information->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), this->Values[frame]);
  }
}

bool FrameCheck::Accept(const TimeSteps& steps, int frame, vtkDataObject* data)
{
  if (!steps.IsTemporal() || !data)
  {
    return true;
  }
  vtkInformation* information = data->GetInformation();
  if (information->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    const double delivered = information->Get(vtkDataObject::DATA_TIME_STEP());
    const double requested = steps.TimeOf(frame);
    if (std::abs(delivered - requested) > 1e-9 * std::max(1.0, std::abs(requested)))
    {
      return false;
    }
  }
  if (frame != this->LastFrame && data == this->LastData &&
    data->GetUpdateTime() == this->LastUpdateTime)
  {
    return false;
  }
  this->LastFrame = frame;
  this->LastData = data;
  this->LastUpdateTime = data->GetUpdateTime();
  return true;
}

WalkPlan PlanWalk(int targetFrame, int restartFrame, int lastFrame)
{
  if (lastFrame >= restartFrame && lastFrame <= targetFrame)
  {
    return WalkPlan{ lastFrame + 1, false };
  }
  return WalkPlan{ restartFrame, true };
}
}
