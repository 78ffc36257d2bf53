#include "OctreePartition.h"

#include <algorithm>

namespace aoc
{

RootCube ComputeRootCube(const float* positions, std::size_t numberOfPoints)
{
  RootCube cube;
  if (numberOfPoints == 0)
  {
    return cube;
  }
  // The box of the floats themselves, widened at the end: float to double is exact and keeps
  // the order (NaN and the zeros' signs included), so this is the box of the doubles, without a
  // conversion on every step of the dependency chain (the encoder measures every predicted
  // frame's reference this way).
  float lo[3], hi[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    lo[axis] = hi[axis] = positions[axis];
  }
  for (std::size_t i = 1; i < numberOfPoints; ++i)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const float value = positions[3 * i + axis];
      lo[axis] = std::min(lo[axis], value);
      hi[axis] = std::max(hi[axis], value);
    }
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    cube.Origin[axis] = lo[axis];
    cube.Edge = std::max(cube.Edge, static_cast<double>(hi[axis]) - lo[axis]);
  }
  return cube;
}

std::vector<double> Normalize(const float* positions,
  std::size_t numberOfPoints,
  const RootCube& cube)
{
  std::vector<double> normalized(3 * numberOfPoints);
  const double scale = cube.NormalizationScale();
  for (std::size_t i = 0; i < numberOfPoints; ++i)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      normalized[3 * i + axis] = (positions[3 * i + axis] - cube.Origin[axis]) / scale;
    }
  }
  return normalized;
}

std::array<OctreeCell, 8> SplitCell(const OctreeCell& cell,
  const std::vector<double>& normalized,
  std::vector<std::uint32_t>& ids)
{
  const double half = 0.5 * cell.Size;
  const double centre[3] = { cell.Corner[0] + half, cell.Corner[1] + half, cell.Corner[2] + half };
  auto octantOf = [&](std::uint32_t id)
  {
    int octant = 0;
    for (int axis = 0; axis < 3; ++axis)
    {
      if (normalized[3 * static_cast<std::size_t>(id) + axis] >= centre[axis])
      {
        octant |= 1 << axis;
      }
    }
    return octant;
  };

  std::size_t counts[8] = { 0 };
  for (std::size_t i = cell.Begin; i < cell.End; ++i)
  {
    ++counts[octantOf(ids[i])];
  }
  std::array<OctreeCell, 8> children;
  std::size_t start = cell.Begin;
  for (int octant = 0; octant < 8; ++octant)
  {
    OctreeCell& child = children[octant];
    child.Begin = start;
    child.End = start + counts[octant];
    start = child.End;
    child.Size = half;
    child.Depth = cell.Depth + 1;
    for (int axis = 0; axis < 3; ++axis)
    {
      child.Corner[axis] = cell.Corner[axis] + ((octant >> axis) & 1 ? half : 0.0);
    }
  }
  // A stable counting sort keeps both sides' vertex order identical within each octant.
  std::vector<std::uint32_t> sorted(ids.begin() + cell.Begin, ids.begin() + cell.End);
  std::size_t next[8];
  for (int octant = 0; octant < 8; ++octant)
  {
    next[octant] = children[octant].Begin;
  }
  for (std::uint32_t id : sorted)
  {
    ids[next[octantOf(id)]++] = id;
  }
  return children;
}

} // namespace aoc
