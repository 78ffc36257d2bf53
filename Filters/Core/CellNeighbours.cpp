// MeshNeighbours::OfCells. A cell's value is predicted from its translates: the cells of the
// same point pattern shifted by a constant id (in a mesh generated from a structured one, the same
// element one step along x, y, z or a diagonal). Cells sharing a face are no match: the elements
// of a split hexahedron or a tetrahedral grid have different shapes, and a linear element's
// stress depends on its shape. The beam's cell von Mises at REL 1e-5: 63,104 bytes from the
// faces, 61,970 from the cell before, 58,122 from up to 8 translates, 55,552 with the mean of
// all their parallelograms, 48,765 with the one of the smallest shifts, 47,969 from the 3
// nearest translates and theirs.
#include "MeshNeighbours.h"

#include "ArrayCompanion.h"

#include <algorithm>

namespace aoc
{

namespace
{
/// The candidates for a cell's translates: at most this many of the highest-id cells below it
/// holding each of its points (a point held by every cell must not make the lists quadratic).
constexpr std::size_t NearestCellsOfAPoint = 32;
/// Cells of more points (polygons, polyhedra) have no translates, so that the lists cost a bounded
/// time a cell, duplicates included.
constexpr std::size_t MostPointsOfATranslatedCell = 8;
/// A cell keeps its nearest translates, those of the smallest shifts (a hexahedron of a grid has
/// 13 below it, the beam's tetrahedra up to 6): the beam's cell von Mises at REL 1e-5 took 47,379
/// bytes with 2, 47,969 with 3, 48,176 with 4, 48,765 with 8; the hexahedral beam's (the same
/// generator, --element hex) 11,302 / 11,116 / 11,264 / 11,337, the beam with its cells
/// shuffled 58,035 / 57,849 / 58,809 / 60,204.
constexpr std::size_t MostTranslates = 3;

std::int64_t Distance(std::int64_t shift)
{
  return shift < 0 ? -shift : shift;
}

/// The point lists of the cells, in the order of cell arrays.
struct CellPoints
{
  std::vector<const CellArray::Value*> Begin, End;

  explicit CellPoints(const Topology& topology)
  {
    const auto add = [&](const CellArray& cells)
    {
      for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
      {
        this->Begin.push_back(cells.Connectivity.data() + cells.Offsets[c]);
        this->End.push_back(cells.Connectivity.data() + cells.Offsets[c + 1]);
      }
    };
    ForEachCellArray(topology, add);
  }

  std::size_t Size(std::size_t cell) const
  {
    return static_cast<std::size_t>(this->End[cell] - this->Begin[cell]);
  }

  /// Whether cell `other`'s list is cell `cell`'s less `shift` at every place.
  bool Shifted(std::size_t cell, std::size_t other, std::int64_t shift) const
  {
    if (this->Size(cell) != this->Size(other))
    {
      return false;
    }
    for (std::size_t k = 0; k < this->Size(cell); ++k)
    {
      if (std::int64_t{ this->Begin[cell][k] } - this->Begin[other][k] != shift)
      {
        return false;
      }
    }
    return true;
  }

  /// The constant by which cell `other`'s ids are below cell `cell`'s (both not empty).
  std::int64_t Shift(std::size_t cell, std::size_t other) const
  {
    return std::int64_t{ this->Begin[cell][0] } - this->Begin[other][0];
  }
};

}

MeshNeighbours MeshNeighbours::OfCells(const Topology& topology, const PointCells& holders)
{
  const CellPoints points(topology);
  const std::size_t cells = points.Begin.size();
  MeshNeighbours neighbours;
  neighbours.Offsets.reserve(cells + 1);
  neighbours.ParallelogramOffsets.reserve(cells + 1);
  // Candidates already met for the current cell (marked with its id + 1).
  std::vector<std::uint32_t> seen(cells, 0);
  std::vector<std::uint32_t> translates;
  std::size_t translated = 0;
  for (std::uint32_t cell = 0; cell < cells; ++cell)
  {
    const CellArray::Value* const end =
      points.Size(cell) <= MostPointsOfATranslatedCell ? points.End[cell] : points.Begin[cell];
    for (const CellArray::Value* p = points.Begin[cell]; p != end; ++p)
    {
      const std::uint32_t* row = holders.Cells.data() + holders.Offsets[*p];
      const std::uint32_t* below =
        std::lower_bound(row, holders.Cells.data() + holders.Offsets[*p + 1], cell);
      // The nearest distinct cells below, from the nearest down: a cell listing the point twice
      // is in the row twice, side by side, and counts once.
      std::size_t met = 0;
      for (const std::uint32_t* k = below; k != row && met < NearestCellsOfAPoint;)
      {
        --k;
        if (k + 1 != below && k[1] == *k)
        {
          continue;
        }
        ++met;
        if (seen[*k] != cell + 1)
        {
          seen[*k] = cell + 1;
          if (points.Shifted(cell, *k, points.Shift(cell, *k)))
          {
            translates.push_back(*k);
          }
        }
      }
    }
    // The nearest: the smallest shifts, the higher id of two as near.
    const auto nearer = [&](std::uint32_t x, std::uint32_t y)
    {
      const std::int64_t sx = Distance(points.Shift(cell, x)), sy = Distance(points.Shift(cell, y));
      return sx != sy ? sx < sy : x > y;
    };
    const std::size_t kept = std::min(translates.size(), MostTranslates);
    std::partial_sort(translates.begin(), translates.begin() + kept, translates.end(), nearer);
    translates.resize(kept);
    std::sort(translates.begin(), translates.end());
    const std::size_t first = neighbours.Ids.size();
    neighbours.Ids.insert(neighbours.Ids.end(), translates.begin(), translates.end());
    translates.clear();
    const std::size_t last = neighbours.Ids.size();
    translated += last > first ? 1 : 0;
    // The parallelogram: translates a, b by s_a, s_b, and c by s_a + s_b among a's neighbours,
    // so that E(cell) ~ E(a) + E(b) - E(c) on a smooth field; of those, the one of the smallest
    // |s_a| + |s_b| (the first of two as small), a tighter one predicting better than their mean
    // (the beam's cell von Mises at REL 1e-5: 48,765 bytes against 55,552).
    std::int64_t smallest = -1;
    std::uint32_t parallelogram[3] = {};
    for (std::size_t i = first; i < last; ++i)
    {
      for (std::size_t j = i + 1; j < last; ++j)
      {
        const std::uint32_t a = neighbours.Ids[i], b = neighbours.Ids[j];
        const std::int64_t size = Distance(points.Shift(cell, a)) + Distance(points.Shift(cell, b));
        if (smallest >= 0 && size >= smallest)
        {
          continue;
        }
        const std::int64_t shift = points.Shift(cell, a) + points.Shift(cell, b);
        const std::uint32_t begin = neighbours.Offsets[a], end = neighbours.Offsets[a + 1];
        const auto c = std::find_if(neighbours.Ids.begin() + begin,
          neighbours.Ids.begin() + end,
          [&](std::uint32_t other) { return points.Shifted(cell, other, shift); });
        if (c != neighbours.Ids.begin() + end)
        {
          smallest = size;
          parallelogram[0] = a;
          parallelogram[1] = b;
          parallelogram[2] = *c;
        }
      }
    }
    if (smallest >= 0)
    {
      neighbours.Parallelograms.insert(
        neighbours.Parallelograms.end(), parallelogram, parallelogram + 3);
    }
    neighbours.Offsets.push_back(static_cast<std::uint32_t>(neighbours.Ids.size()));
    neighbours.ParallelogramOffsets.push_back(
      static_cast<std::uint32_t>(neighbours.Parallelograms.size() / 3));
  }
  if (2 * translated < cells)
  {
    // Not a mesh of translated cells: a cell's neighbour is the cell before (as until 10.0),
    // which the numbering of most meshes makes a nearby cell.
    return Chain(cells);
  }
  if (neighbours.Parallelograms.empty())
  {
    neighbours.ParallelogramOffsets = { 0 };
  }
  return neighbours;
}

} // namespace aoc
