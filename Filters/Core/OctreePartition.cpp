#include "OctreePartition.h"

#include "WorkerPool.h"

#include <algorithm>

namespace aoc
{

namespace
{
/// The box of the floats themselves, widened at the end: float to double is exact and keeps the
/// order (NaN and the zeros' signs included), so this is the box of the doubles, without a
/// conversion on every step of the dependency chain (the encoder measures every predicted frame's
/// reference this way).
struct FloatBox
{
  float Lo[3], Hi[3];

  /// The box of vertices [begin, end), begin < end; of equal coordinates (zeros of either sign)
  /// the first is kept, as std::min and std::max keep it.
  static FloatBox Of(const float* positions, std::size_t begin, std::size_t end)
  {
    FloatBox box;
    for (int axis = 0; axis < 3; ++axis)
    {
      box.Lo[axis] = box.Hi[axis] = positions[3 * begin + axis];
    }
    for (std::size_t i = begin + 1; i < end; ++i)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        const float value = positions[3 * i + axis];
        box.Lo[axis] = std::min(box.Lo[axis], value);
        box.Hi[axis] = std::max(box.Hi[axis], value);
      }
    }
    return box;
  }

  /// Adds the box of the finite vertices that follow this box's: the box of both, as if measured
  /// at once (a NaN could hide the values after it from one part and not from the whole).
  void Append(const FloatBox& next)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      this->Lo[axis] = std::min(this->Lo[axis], next.Lo[axis]);
      this->Hi[axis] = std::max(this->Hi[axis], next.Hi[axis]);
    }
  }

  RootCube Cube() const
  {
    RootCube cube;
    for (int axis = 0; axis < 3; ++axis)
    {
      cube.Origin[axis] = this->Lo[axis];
      cube.Edge = std::max(cube.Edge, static_cast<double>(this->Hi[axis]) - this->Lo[axis]);
    }
    return cube;
  }
};

}

RootCube ComputeRootCube(const float* positions, std::size_t numberOfPoints)
{
  return numberOfPoints == 0 ? RootCube() : FloatBox::Of(positions, 0, numberOfPoints).Cube();
}

RootCube ComputeRootCube(const float* positions, std::size_t numberOfPoints, WorkerPool& pool)
{
  if (numberOfPoints == 0)
  {
    return RootCube();
  }
  std::vector<FloatBox> boxes = ResultsOfParts<FloatBox>(pool,
    numberOfPoints,
    [positions](std::size_t begin, std::size_t end)
    { return FloatBox::Of(positions, begin, end); });
  for (std::size_t part = 1; part < boxes.size(); ++part)
  {
    boxes.front().Append(boxes[part]);
  }
  return boxes.front().Cube();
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
