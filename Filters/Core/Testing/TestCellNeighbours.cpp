// The neighbours of a cell array's values (MeshNeighbours::OfCells, Docs/FORMAT.md "Attribute
// section"): a cell's lower-id translates and their parallelograms, across the kinds of a
// polygonal mesh and in an unstructured grid, and the chain when the cells are not translates.
#include "AocTestSupport.h"
#include "ArrayCompanion.h"
#include "MeshNeighbours.h"

#include <cstdint>
#include <vector>

namespace
{
using Ids = std::vector<std::uint32_t>;

Ids NeighboursOf(const aoc::MeshNeighbours& neighbours, std::size_t cell)
{
  return Ids(neighbours.Ids.begin() + neighbours.Offsets[cell],
    neighbours.Ids.begin() + neighbours.Offsets[cell + 1]);
}

Ids ParallelogramsOf(const aoc::MeshNeighbours& neighbours, std::size_t cell)
{
  return Ids(neighbours.Parallelograms.begin() + 3 * neighbours.ParallelogramOffsets[cell],
    neighbours.Parallelograms.begin() + 3 * neighbours.ParallelogramOffsets[cell + 1]);
}

void AddCell(aoc::CellArray& cells, const std::vector<aoc::CellArray::Value>& points)
{
  cells.Connectivity.insert(cells.Connectivity.end(), points.begin(), points.end());
  cells.Offsets.push_back(static_cast<aoc::CellArray::Value>(cells.Connectivity.size()));
}

/// A vertex cell on point 0, then 3 x 3 quads over 4 x 4 points numbered x fastest: quad (x, y) is
/// cell 1 + 3 y + x, a translate of every quad it shares a point with; the vertex is no translate
/// of the quad holding its point (another size).
void TestQuadGrid()
{
  aoc::Topology mesh;
  mesh.NumberOfPoints = 16;
  AddCell(mesh.Verts, { 0 });
  for (int y = 0; y < 3; ++y)
  {
    for (int x = 0; x < 3; ++x)
    {
      const int p = 4 * y + x;
      AddCell(mesh.Polys, { p, p + 1, p + 5, p + 4 });
    }
  }
  const aoc::MeshNeighbours neighbours =
    aoc::MeshNeighbours::OfCells(mesh, aoc::PointCells::Of(mesh));
  AOC_CHECK(neighbours.Tuples() == 10);
  AOC_CHECK(NeighboursOf(neighbours, 0).empty());
  AOC_CHECK(NeighboursOf(neighbours, 1).empty());
  AOC_CHECK((NeighboursOf(neighbours, 2) == Ids{ 1 }));
  // Quad (1, 1) touches (0, 0), (1, 0), (2, 0) and (0, 1), shifted by 5, 4, 3 and 1 ids: it keeps
  // the 3 nearest. Its parallelograms: (1, 0) and (0, 1) with (0, 0) (shifts 4 + 1), (2, 0) and
  // (0, 1) with (1, 0) (3 + 1, the smallest).
  AOC_CHECK((NeighboursOf(neighbours, 5) == Ids{ 2, 3, 4 }));
  AOC_CHECK((ParallelogramsOf(neighbours, 5) == Ids{ 3, 4, 2 }));
  // Quad (2, 2): of (1, 1) and (2, 1) with (1, 0) (shifts 5 + 4), (1, 1) and (1, 2) with (0, 1)
  // (5 + 1), (2, 1) and (1, 2) with (1, 1) (4 + 1), the last.
  AOC_CHECK((NeighboursOf(neighbours, 9) == Ids{ 5, 6, 8 }));
  AOC_CHECK((ParallelogramsOf(neighbours, 9) == Ids{ 6, 8, 5 }));
  AOC_CHECK(ParallelogramsOf(neighbours, 2).empty());
}

/// Two hexahedra in a row of an unstructured grid: the second is the first shifted by one.
void TestHexahedra()
{
  aoc::Topology grid;
  grid.Kind = aoc::MeshKind::UnstructuredGrid;
  grid.NumberOfPoints = 12;
  for (int x = 0; x < 2; ++x)
  {
    AddCell(grid.Cells, { x, x + 1, x + 4, x + 3, x + 6, x + 7, x + 10, x + 9 });
    grid.CellTypes.push_back(12);
  }
  const aoc::MeshNeighbours neighbours =
    aoc::MeshNeighbours::OfCells(grid, aoc::PointCells::Of(grid));
  AOC_CHECK(neighbours.Tuples() == 2);
  AOC_CHECK(NeighboursOf(neighbours, 0).empty());
  AOC_CHECK((NeighboursOf(neighbours, 1) == Ids{ 0 }));
  AOC_CHECK(!neighbours.HasParallelograms());
}

/// 3 x 3 x 2 hexahedra numbered x fastest: the middle one of the upper layer touches 13 below it,
/// and keeps the 3 of the smallest shifts (1, 3 and 4 ids: the hexahedra before it in its layer).
void TestHexahedronKeepsItsNearestTranslates()
{
  aoc::Topology grid;
  grid.Kind = aoc::MeshKind::UnstructuredGrid;
  grid.NumberOfPoints = 48;
  for (int z = 0; z < 2; ++z)
  {
    for (int y = 0; y < 3; ++y)
    {
      for (int x = 0; x < 3; ++x)
      {
        const int p = x + 4 * y + 16 * z;
        AddCell(grid.Cells, { p, p + 1, p + 5, p + 4, p + 16, p + 17, p + 21, p + 20 });
        grid.CellTypes.push_back(12);
      }
    }
  }
  const aoc::MeshNeighbours neighbours =
    aoc::MeshNeighbours::OfCells(grid, aoc::PointCells::Of(grid));
  AOC_CHECK((NeighboursOf(neighbours, 13) == Ids{ 10, 11, 12 }));
  AOC_CHECK((NeighboursOf(neighbours, 4) == Ids{ 1, 2, 3 }));
}

/// A fan of triangles round point 0 and lines from it: no cell is a translate of another, so the
/// values keep the chain (the cell before), and a point in every cell costs no more than the
/// nearest cells of it.
void TestUntranslatedCellsTakeTheChain()
{
  aoc::Topology fan;
  const int triangles = 5000;
  fan.NumberOfPoints = triangles + 2;
  for (int k = 1; k <= triangles; ++k)
  {
    AddCell(fan.Polys, { 0, k, k + 1 });
    AddCell(fan.Lines, { 0, k });
  }
  const aoc::MeshNeighbours neighbours =
    aoc::MeshNeighbours::OfCells(fan, aoc::PointCells::Of(fan));
  const aoc::MeshNeighbours chain = aoc::MeshNeighbours::Chain(2 * triangles);
  AOC_CHECK(neighbours.Offsets == chain.Offsets);
  AOC_CHECK(neighbours.Ids == chain.Ids);
  AOC_CHECK(!neighbours.HasParallelograms());
}

/// Polygons (k, k+1, k+1, k+2) list a point twice: each is its two predecessors translated (by
/// 1 and 2), each named once though its points' rows hold it twice.
void TestCellListingAPointTwice()
{
  aoc::Topology strip;
  const int polygons = 10;
  strip.NumberOfPoints = polygons + 2;
  for (int k = 0; k < polygons; ++k)
  {
    AddCell(strip.Polys, { k, k + 1, k + 1, k + 2 });
  }
  const aoc::MeshNeighbours neighbours =
    aoc::MeshNeighbours::OfCells(strip, aoc::PointCells::Of(strip));
  AOC_CHECK((NeighboursOf(neighbours, 1) == Ids{ 0 }));
  for (std::uint32_t k = 2; k < polygons; ++k)
  {
    AOC_CHECK_MSG(
      (NeighboursOf(neighbours, k) == Ids{ k - 2, k - 1 }), "polygon " + std::to_string(k));
  }
}

void TestNoCells()
{
  aoc::Topology empty;
  empty.NumberOfPoints = 3;
  const aoc::MeshNeighbours neighbours =
    aoc::MeshNeighbours::OfCells(empty, aoc::PointCells::Of(empty));
  AOC_CHECK(neighbours.Tuples() == 0);
  AOC_CHECK(neighbours.Ids.empty());
}
}

int main()
{
  TestQuadGrid();
  TestHexahedra();
  TestHexahedronKeepsItsNearestTranslates();
  TestUntranslatedCellsTakeTheChain();
  TestCellListingAPointTwice();
  TestNoCells();
  return aoctest::Finish("TestCellNeighbours");
}
