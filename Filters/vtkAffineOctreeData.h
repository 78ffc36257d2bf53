// Conversions between VTK point sets (vtkPolyData, vtkUnstructuredGrid, any vtkPointSet with
// fixed cells) / field data and the VTK-free codec core, shared by the AffineOctree filters,
// reader and writer; the points and cells conversions are exported for the aoctree command-line
// tool too (vtkAffineOctreeArrays.h converts the arrays). Not wrapped: plain functions of the
// module.
#ifndef vtkAffineOctreeData_h
#define vtkAffineOctreeData_h

#include "AffineOctreeCodec.h"
#include "AffineOctreeFiltersModule.h" // for export macro
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

class vtkCellArray;
class vtkDataObject;
class vtkFieldData;
class vtkInformation;
class vtkPointSet;
class vtkUnsignedCharArray;

namespace vtkAffineOctreeData
{
// Field-data array names written by the encoder and the reader, read by the decoder and writer.
constexpr const char* PacketArrayName = "AffineOctreePacket";
constexpr const char* ParametersArrayName = "AffineOctreeParameters";
constexpr const char* FrameArrayName = "AffineOctreeFrame";
constexpr const char* BytesArrayName = "AffineOctreeBytes";
constexpr const char* MatricesArrayName = "AffineOctreeMatrices";
constexpr const char* DirectVerticesArrayName = "AffineOctreeDirectVertices";
constexpr const char* MaxErrorArrayName = "AffineOctreeMaxError";
constexpr const char* RootCubeEdgeArrayName = "AffineOctreeRootCubeEdge";
constexpr const char* IntraArrayName = "AffineOctreeIntra";
constexpr const char* TopologyBytesArrayName = "AffineOctreeTopologyBytes";
constexpr const char* PositionBytesArrayName = "AffineOctreePositionBytes";
/// One value per encoded array, in the order of AffineOctreeArrayNames ("point pressure", ...).
constexpr const char* ArrayBytesArrayName = "AffineOctreeArrayBytes";
constexpr const char* ArrayNamesArrayName = "AffineOctreeArrayNames";
constexpr const char* ReconstructionErrorArrayName = "ReconstructionError";

/// The cells of `mesh` in the core's layout: the four cell arrays of a vtkPolyData, the cells,
/// types and polyhedron face streams of a vtkUnstructuredGrid, and those of any other point set
/// (vtkStructuredGrid, ...) as an unstructured grid's. Throws aoc::CodecError for a null mesh.
AFFINEOCTREEFILTERS_EXPORT aoc::Topology ExtractTopology(vtkPointSet* mesh);
/// Whether ExtractTopology(mesh) would equal `topology`, checked in place (no copy of the cells);
/// false for meshes it does not check that way (polyhedra, point sets other than vtkPolyData and
/// vtkUnstructuredGrid).
bool SameTopology(vtkPointSet* mesh, const aoc::Topology& topology);
/// The kind of data set a stream of `kind` is given back as: VTK_POLY_DATA or
/// VTK_UNSTRUCTURED_GRID.
AFFINEOCTREEFILTERS_EXPORT int DataSetTypeOf(aoc::MeshKind kind);
/// The kind of mesh `mesh` is coded as (an unstructured grid for point sets other than
/// vtkPolyData).
AFFINEOCTREEFILTERS_EXPORT aoc::MeshKind MeshKindOf(vtkPointSet* mesh);
/// A new, empty data set of DataSetTypeOf(kind).
AFFINEOCTREEFILTERS_EXPORT vtkSmartPointer<vtkPointSet> NewMesh(aoc::MeshKind kind);
/// Replaces the cells of `mesh` by `topology`. Throws aoc::CodecError if `mesh` is not of
/// DataSetTypeOf(topology.Kind).
AFFINEOCTREEFILTERS_EXPORT void AssignTopology(const aoc::Topology& topology, vtkPointSet* mesh);

/// AssignTopology() for a series of frames: gives each mesh the VTK cell arrays (and cell types)
/// made for the frame before when the topology holds the same cells, checked value by value.
/// A decoder's topology changes at intra frames only; remaking the arrays every frame cost a
/// second copy of the connectivity (64 bytes a vertex for a triangle mesh) and its page faults.
class AFFINEOCTREEFILTERS_EXPORT TopologyAssigner
{
public:
  /// As AssignTopology().
  void Assign(const aoc::Topology& topology, vtkPointSet* mesh);

private:
  vtkSmartPointer<vtkCellArray> Verts, Lines, Polys, Strips, Cells;
  vtkSmartPointer<vtkUnsignedCharArray> Types;
};
/// The point coordinates of `mesh` as float triples; `scratch` holds a converted copy when the
/// points are not stored as float.
AFFINEOCTREEFILTERS_EXPORT const float* PointCoordinates(vtkPointSet* mesh,
  std::vector<float>& scratch);
/// Replaces the points of `mesh` by float triples.
AFFINEOCTREEFILTERS_EXPORT void AssignPoints(const std::vector<float>& coordinates,
  vtkPointSet* mesh);

/// The codec parameters set by the encoder's and the writer's properties; `mode` is a CodingMode
/// value, `threads` CodecParameters::Threads.
aoc::CodecParameters MakeParameters(double maximumError,
  int quantizationBits,
  int keyframeInterval,
  int mode,
  int threads);

void AddPacket(const std::vector<std::uint8_t>& packet, vtkFieldData* fieldData);
/// False if `fieldData` has no packet array.
bool FindPacket(vtkFieldData* fieldData, const std::uint8_t*& packet, std::size_t& size);
void AddParameters(const aoc::CodecParameters& parameters, vtkFieldData* fieldData);
/// False if `fieldData` has no (well-formed) parameters array.
bool FindParameters(vtkFieldData* fieldData, aoc::CodecParameters& parameters);
/// Adds one single-value array per statistic (the encoder knows all of them), and the bytes of
/// each of the frame's `attributes`.
void AddStatistics(int frame,
  const aoc::FrameStatistics& statistics,
  const aoc::AttributeSet& attributes,
  vtkFieldData* fieldData);
/// Adds the statistics a packet alone tells (frame, bytes, intra), for decoded data.
void AddPacketStatistics(int frame, std::size_t bytes, bool intra, vtkFieldData* fieldData);

/// Why `encoder` would code a frame of `points` points and `next` arrays intra although the
/// schedule does not ask for it, for the warning that names the frame (call before coding it):
/// the arrays changed (aoc::DescribeLayoutChange), or else the vertex count or connectivity did.
std::string DescribeIntraCause(const aoc::FrameEncoder& encoder,
  std::uint64_t points,
  const aoc::AttributeSet& next);
/// "absolute", "relative" or "lossless" (the kinds of the array bound tables).
const char* BoundKindName(aoc::ArrayBound::Kind kind);

/// Puts a new data object of `type` (VTK_POLY_DATA, ...) in `outputInformation` unless it holds
/// one of that type already (for RequestDataObject).
void EnsureOutputType(vtkInformation* outputInformation, int type);

/// Adds the arrays the codec keeps in field data ("AffineOctree..." names) of `from` to `to`.
void PassCodecFieldData(vtkFieldData* from, vtkFieldData* to);

/// The time steps of a pipeline information object (empty if it is not temporal), and snapping a
/// requested time to one of them.
class TimeSteps
{
public:
  void Read(vtkInformation* information);
  void Write(vtkInformation* information) const;
  bool IsTemporal() const { return !this->Values.empty(); }
  /// A dataset without time steps is a one-frame sequence.
  int NumberOfFrames() const
  {
    return this->Values.empty() ? 1 : static_cast<int>(this->Values.size());
  }
  double TimeOf(int frame) const { return this->Values.empty() ? 0.0 : this->Values[frame]; }
  /// The last frame whose time is at or before `time` (the first one for earlier times).
  int FrameAt(double time) const;
  /// The frame `information` asks for with UPDATE_TIME_STEP; frame 0 when it asks for none.
  int RequestedFrame(vtkInformation* information) const;
  /// Sets (or, for non-temporal data, removes) UPDATE_TIME_STEP on an input information.
  void RequestFrame(int frame, vtkInformation* information) const;

  const std::vector<double>& GetValues() const { return this->Values; }

private:
  std::vector<double> Values;
};

/// With a keyframe interval K > 0 frames 0, K, 2K... are intra; with K = 0 only frame 0.
inline int ScheduledKeyframeAtOrBefore(int frame, int keyframeInterval)
{
  return keyframeInterval > 0 ? frame - frame % keyframeInterval : 0;
}

/// Detects input data that belongs to another frame than the one asked for: data stamped
/// (DATA_TIME_STEP) with another time, or the very data delivered for another frame and not
/// regenerated since -- which happens when an upstream algorithm reports TIME_STEPS without
/// TIME_RANGE, so that the executive never re-executes it for a new time.
class FrameCheck
{
public:
  bool Accept(const TimeSteps& steps, int frame, vtkDataObject* data);

private:
  int LastFrame = -1;
  const vtkDataObject* LastData = nullptr;
  vtkMTimeType LastUpdateTime = 0;
};

/// Where a time walk starts: a codec restarts at `restartFrame` (an intra frame at or before
/// `targetFrame`) unless its state after `lastFrame` (-1: none) lies between the two.
struct WalkPlan
{
  int FirstFrame = 0;
  bool Reset = true;
};
WalkPlan PlanWalk(int targetFrame, int restartFrame, int lastFrame);
}

#endif
