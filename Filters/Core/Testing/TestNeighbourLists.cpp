// The predictive mode's mesh neighbour lists: each point's edge neighbours sorted and once,
// from every cell kind, and the same lists whatever the thread count (a mesh large enough to be
// split over the threads, with the other kinds beside its triangles).
#include "AffineOctreeCodec.h"
#include "AocTestSupport.h"
#include "NeighbourLists.h"
#include "NeighbourPartEnds.h"
#include "TorusMesh.h"
#include "WorkerPool.h"

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace
{

struct Lists
{
  std::vector<std::uint32_t> Offsets;
  std::vector<std::uint32_t> Neighbours;
  bool operator==(const Lists& other) const
  {
    return this->Offsets == other.Offsets && this->Neighbours == other.Neighbours;
  }
};

Lists Build(const aoc::Topology& topology, int threads)
{
  aoc::WorkerPool pool(threads);
  Lists lists;
  aoc::BuildNeighbourLists(topology, pool, lists.Offsets, lists.Neighbours);
  return lists;
}

void AddCell(aoc::CellArray& cells, const std::vector<std::int64_t>& ids)
{
  cells.Connectivity.insert(cells.Connectivity.end(), ids.begin(), ids.end());
  cells.Offsets.push_back(static_cast<std::int64_t>(cells.Connectivity.size()));
}

/// The lists from std::set, pair by pair: lines and strips link consecutive ids (strips also
/// those two apart), polygons close their ring, an unstructured grid's tetrahedra link every pair.
Lists Reference(const aoc::Topology& topology)
{
  std::vector<std::set<std::uint32_t>> sets(topology.NumberOfPoints);
  auto link = [&sets](std::int64_t a, std::int64_t b)
  {
    if (a != b)
    {
      sets[a].insert(static_cast<std::uint32_t>(b));
      sets[b].insert(static_cast<std::uint32_t>(a));
    }
  };
  auto forEachCell = [](const aoc::CellArray& cells, auto&& visit)
  {
    for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
    {
      visit(std::vector<std::int64_t>(cells.Connectivity.begin() + cells.Offsets[c],
        cells.Connectivity.begin() + cells.Offsets[c + 1]));
    }
  };
  forEachCell(topology.Lines,
    [&](const std::vector<std::int64_t>& ids)
    {
      for (std::size_t k = 1; k < ids.size(); ++k)
      {
        link(ids[k - 1], ids[k]);
      }
    });
  forEachCell(topology.Polys,
    [&](const std::vector<std::int64_t>& ids)
    {
      for (std::size_t k = 0; ids.size() > 1 && k < ids.size(); ++k)
      {
        link(ids[k], ids[(k + 1) % ids.size()]);
      }
    });
  forEachCell(topology.Strips,
    [&](const std::vector<std::int64_t>& ids)
    {
      for (std::size_t k = 1; k < ids.size(); ++k)
      {
        link(ids[k - 1], ids[k]);
        if (k >= 2)
        {
          link(ids[k - 2], ids[k]);
        }
      }
    });
  forEachCell(topology.Cells,
    [&](const std::vector<std::int64_t>& ids)
    {
      for (std::size_t i = 0; i < ids.size(); ++i)
      {
        for (std::size_t j = i + 1; j < ids.size(); ++j)
        {
          link(ids[i], ids[j]);
        }
      }
    });
  Lists lists;
  lists.Offsets.push_back(0);
  for (const std::set<std::uint32_t>& neighbours : sets)
  {
    lists.Neighbours.insert(lists.Neighbours.end(), neighbours.begin(), neighbours.end());
    lists.Offsets.push_back(static_cast<std::uint32_t>(lists.Neighbours.size()));
  }
  return lists;
}

/// A closed torus of nu x nv points (two triangles a grid quad), a quad, a triangle repeating
/// an id, a triangle given twice, lines and a strip, and points no cell names.
aoc::Topology MixedSurface(int nu, int nv)
{
  aoc::Topology topology = aoctest::TorusTopology(nu, nv);
  const auto torusPoints = static_cast<std::int64_t>(topology.NumberOfPoints);
  topology.NumberOfPoints += 10;
  const std::int64_t t = torusPoints;
  AddCell(topology.Polys, { t, t + 1, t + 2, t + 3 });
  AddCell(topology.Polys, { t + 4, t + 4, t + 5 });
  AddCell(topology.Polys, { 0, 1, t + 6 });
  AddCell(topology.Polys, { 0, 1, t + 6 });
  AddCell(topology.Lines, { t + 6, t + 7, 5 });
  AddCell(topology.Lines, { t + 7, t + 7 });
  AddCell(topology.Strips, { 3, t + 8, 4, 2 * nv + 9 });
  return topology;
}

void TestSmallMesh()
{
  // Below the split size: one part.
  const aoc::Topology topology = MixedSurface(30, 20);
  const Lists lists = Build(topology, 2);
  AOC_CHECK(lists == Reference(topology));
  // Point 0 of the torus: its six triangle neighbours and the repeated triangle's third point.
  AOC_CHECK((std::vector<std::uint32_t>(lists.Neighbours.begin() + lists.Offsets[0],
               lists.Neighbours.begin() + lists.Offsets[1]) ==
    std::vector<std::uint32_t>{ 1, 19, 20, 21, 580, 599, 600 + 6 }));
  // The last point is named by no cell.
  AOC_CHECK(lists.Offsets[topology.NumberOfPoints] == lists.Offsets[topology.NumberOfPoints - 1]);
}

void TestSplitMeshMatchesOneThread()
{
  // 100,010 points, above the split size: the lists of 1, 2 and 3 parts (uneven ranges) agree.
  const aoc::Topology topology = MixedSurface(500, 200);
  const Lists reference = Reference(topology);
  for (const int threads : { 1, 2, 3 })
  {
    AOC_CHECK_MSG(Build(topology, threads) == reference, "threads " + std::to_string(threads));
  }
  // Closed torus: every torus point has 6 neighbours, 600,000 ids in all, plus the extras'.
  AOC_CHECK(reference.Offsets[1] - reference.Offsets[0] == 7);
  AOC_CHECK(reference.Offsets[200] - reference.Offsets[199] == 6);
}

void TestUnstructuredGrid()
{
  aoc::Topology grid;
  grid.Kind = aoc::MeshKind::UnstructuredGrid;
  grid.NumberOfPoints = 6;
  constexpr std::uint8_t tetra = 10;
  AddCell(grid.Cells, { 0, 1, 2, 3 });
  AddCell(grid.Cells, { 1, 2, 3, 5 });
  grid.CellTypes = { tetra, tetra };
  const Lists lists = Build(grid, 2);
  AOC_CHECK(lists == Reference(grid));
  AOC_CHECK((lists.Offsets == std::vector<std::uint32_t>{ 0, 3, 7, 11, 15, 15, 18 }));
}

void TestEmptyTopology()
{
  const Lists lists = Build(aoc::Topology(), 2);
  AOC_CHECK((lists.Offsets == std::vector<std::uint32_t>{ 0 }));
  AOC_CHECK(lists.Neighbours.empty());
}

/// Counts of a byte and past it (a fan's centre) come back as they were set, in any order read:
/// set vertex after vertex, or range by range as the blocks' threads set them (SetInRange, each
/// range's wide counts added in order, as BuildGroups does).
void TestPartEndsPastOneByte()
{
  const auto coded = [](std::uint32_t v) { return v % 300; };
  const auto block = [](std::uint32_t v) { return v % 300 + (v % 3 == 0 ? v : 0); };
  aoc::NeighbourPartEnds ends;
  ends.Reset(700);
  for (std::uint32_t v = 0; v < 700; ++v)
  {
    ends.Set(v, coded(v), block(v));
  }
  aoc::NeighbourPartEnds ranges;
  ranges.Reset(700);
  const std::uint32_t rangeEnds[] = { 250, 520, 700 };
  std::vector<std::vector<aoc::NeighbourPartEnds::WideCounts>> wide(3);
  // The last range first, as a thread may finish its range before another's.
  for (int r = 2; r >= 0; --r)
  {
    for (std::uint32_t v = r == 0 ? 0 : rangeEnds[r - 1]; v < rangeEnds[r]; ++v)
    {
      ranges.SetInRange(v, coded(v), block(v), wide[r]);
    }
  }
  for (const std::vector<aoc::NeighbourPartEnds::WideCounts>& range : wide)
  {
    ranges.AddWide(range);
  }
  for (const aoc::NeighbourPartEnds* set : { &ends, &ranges })
  {
    for (std::uint32_t k = 0; k < 700; ++k)
    {
      const std::uint32_t v = (k * 211) % 700;
      AOC_CHECK_MSG(
        set->Coded(v) == coded(v) && set->Block(v) == block(v), "vertex " + std::to_string(v));
    }
  }
}

} // namespace

int main()
{
  TestSmallMesh();
  TestSplitMeshMatchesOneThread();
  TestUnstructuredGrid();
  TestEmptyTopology();
  TestPartEndsPastOneByte();
  return aoctest::Finish("TestNeighbourLists");
}
