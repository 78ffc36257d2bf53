// The octree both sides derive from the previous reconstruction: the root cube and the split of a
// cell's vertices into its eight octants. Encoder and decoder must call exactly these functions.
#ifndef AffineOctreeOctreePartition_h
#define AffineOctreeOctreePartition_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoc
{

/// The tight bounding cube of a frame: its minimum corner and the longest bounding-box edge.
struct RootCube
{
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Edge = 0.0;
  /// Edge used to normalize coordinates: a degenerate (single point) frame still gets a unit cube.
  double NormalizationScale() const { return this->Edge > 0.0 ? this->Edge : 1.0; }
};

class WorkerPool;

RootCube ComputeRootCube(const float* positions, std::size_t numberOfPoints);
/// The same cube of finite positions, measured on `pool`'s threads for large frames.
RootCube ComputeRootCube(const float* positions, std::size_t numberOfPoints, WorkerPool& pool);

/// Coordinates of every vertex in the root cube's frame, [0,1]^3 for the frame the cube bounds.
std::vector<double> Normalize(const float* positions,
  std::size_t numberOfPoints,
  const RootCube& cube);

/// Maps a normalized position back to world coordinates, rounded to the float32 that is stored.
inline float Denormalize(double normalized, const RootCube& cube, int axis)
{
  return static_cast<float>(cube.Origin[axis] + cube.NormalizationScale() * normalized);
}

/// An octree cell: the vertex ids in [Begin, End) of the shared index array, its minimum corner
/// and edge in normalized coordinates, and its depth below the root.
struct OctreeCell
{
  std::size_t Begin = 0, End = 0;
  double Corner[3] = { 0.0, 0.0, 0.0 };
  double Size = 1.0;
  int Depth = 0;
  std::size_t Count() const { return this->End - this->Begin; }
};

/// Reorders ids[cell.Begin, cell.End) by octant (bit 0: x above the centre, 1: y, 2: z) and
/// returns the eight children in octant order, empty ones included.
std::array<OctreeCell, 8> SplitCell(const OctreeCell& cell,
  const std::vector<double>& normalized,
  std::vector<std::uint32_t>& ids);

/// Cells at this depth are never split: their vertices are stored directly.
constexpr int MaximumOctreeDepth = 20;

} // namespace aoc

#endif
