// Lossless connectivity coding: exact round trips of random, adversarial and (when the shared
// data are present) real meshes, and clean refusal of truncated or corrupt streams.
#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"
#include "AocTestSupport.h"
#include "NpzArchive.h"
#include "TopologyCoder.h"
#include "TopologyCorruption.h"
#include "WorkerPool.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace
{

void AddCell(aoc::CellArray& cells, std::initializer_list<std::int64_t> ids)
{
  cells.Connectivity.insert(cells.Connectivity.end(), ids.begin(), ids.end());
  cells.Offsets.push_back(static_cast<std::int64_t>(cells.Connectivity.size()));
}

std::vector<std::uint8_t> CheckRoundTrip(const aoc::Topology& topology, const char* what)
{
  const std::vector<std::uint8_t> bytes = aoc::EncodeTopology(topology);
  const aoc::Topology decoded = aoc::DecodeTopology({ bytes.data(), bytes.size() });
  AOC_CHECK_MSG(decoded == topology, what);
  return bytes;
}

/// The two triangles of quad (i, j) of an nx x ny grid whose points are numbered row by row.
void AddQuad(aoc::Topology& topology, int nx, int i, int j)
{
  const std::int64_t a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
  AddCell(topology.Polys, { a, b, d });
  AddCell(topology.Polys, { a, d, c });
}

/// A triangulated nx x ny grid, two triangles per quad, consistently oriented, its quads in the
/// order of `rows` (each row left to right; all rows in order if empty).
aoc::Topology Grid(int nx, int ny, std::vector<int> rows = {})
{
  aoc::Topology topology;
  topology.NumberOfPoints = static_cast<std::uint64_t>(nx + 1) * (ny + 1);
  if (rows.empty())
  {
    for (int j = 0; j < ny; ++j)
    {
      rows.push_back(j);
    }
  }
  for (int j : rows)
  {
    for (int i = 0; i < nx; ++i)
    {
      AddQuad(topology, nx, i, j);
    }
  }
  return topology;
}

/// The same grid with its quads column by column: the points are numbered across the sweep.
aoc::Topology ColumnMajorGrid(int nx, int ny)
{
  aoc::Topology topology;
  topology.NumberOfPoints = static_cast<std::uint64_t>(nx + 1) * (ny + 1);
  for (int i = 0; i < nx; ++i)
  {
    for (int j = 0; j < ny; ++j)
    {
      AddQuad(topology, nx, i, j);
    }
  }
  return topology;
}

double BitsPerTriangle(const std::vector<std::uint8_t>& bytes, const aoc::Topology& topology)
{
  return 8.0 * bytes.size() / topology.Polys.NumberOfCells();
}

void TestRandomCellsOfAllKinds()
{
  std::mt19937 random(5);
  aoc::Topology topology;
  topology.NumberOfPoints = 700;
  aoc::CellArray* kinds[] = { &topology.Verts, &topology.Lines, &topology.Polys, &topology.Strips };
  for (aoc::CellArray* cells : kinds)
  {
    for (int c = 0; c < 400; ++c)
    {
      const int size = static_cast<int>(random() % 9); // 0..8, empty cells included
      for (int k = 0; k < size; ++k)
      {
        cells->Connectivity.push_back(random() % 700);
      }
      cells->Offsets.push_back(static_cast<std::int64_t>(cells->Connectivity.size()));
    }
  }
  CheckRoundTrip(topology, "random cells of all four kinds");

  aoc::Topology onlyPolygons;
  onlyPolygons.NumberOfPoints = topology.NumberOfPoints;
  onlyPolygons.Polys = topology.Polys;
  CheckRoundTrip(onlyPolygons, "random polygons of 0..8 points");
}

void TestSurfacesAndDegenerateCells()
{
  const aoc::Topology grid = Grid(60, 40);
  const std::vector<std::uint8_t> gridBytes = CheckRoundTrip(grid, "grid in scan order");
  // A surface traversed in order costs far less than the ~17 bits/triangle of independent
  // deltas: the shared edges name most ids.
  const double bitsPerTriangle = BitsPerTriangle(gridBytes, grid);
  AOC_CHECK_MSG(bitsPerTriangle < 1.0, std::to_string(bitsPerTriangle) + " bits/triangle");

  // Two fronts advancing in turn (rows 0, 20, 1, 21, ...): triangles attach to open edges that
  // are not the latest, named by their recency rank.
  std::vector<int> interleaved;
  for (int j = 0; j < 20; ++j)
  {
    interleaved.insert(interleaved.end(), { j, j + 20 });
  }
  const aoc::Topology twoFronts = Grid(60, 40, interleaved);
  const double twoFrontsBits = BitsPerTriangle(CheckRoundTrip(twoFronts, "two fronts"), twoFronts);
  AOC_CHECK_MSG(twoFrontsBits < 1.0, std::to_string(twoFrontsBits) + " bits/triangle");

  // Swept across its point numbering, each new point is the parallelogram completion (in ids)
  // of the triangle across the edge it attaches to.
  const aoc::Topology columns = ColumnMajorGrid(60, 40);
  const double columnBits = BitsPerTriangle(CheckRoundTrip(columns, "column-major grid"), columns);
  AOC_CHECK_MSG(columnBits < 2.0, std::to_string(columnBits) + " bits/triangle");

  // The same surface with its triangles shuffled and rotated: a worse order, still exact.
  std::mt19937 random(9);
  std::vector<std::size_t> order(grid.Polys.NumberOfCells());
  for (std::size_t c = 0; c < order.size(); ++c)
  {
    order[c] = c;
  }
  std::shuffle(order.begin(), order.end(), random);
  aoc::Topology shuffled;
  shuffled.NumberOfPoints = grid.NumberOfPoints;
  for (std::size_t c : order)
  {
    const aoc::CellArray::Value* ids = grid.Polys.Connectivity.data() + 3 * c;
    const int rotation = static_cast<int>(random() % 3);
    AddCell(shuffled.Polys, { ids[rotation], ids[(rotation + 1) % 3], ids[(rotation + 2) % 3] });
  }
  CheckRoundTrip(shuffled, "shuffled, rotated grid");

  // Non-manifold input: a fan of 300 triangles on one edge (more than an adjacency list is
  // scanned), a 500-triangle fan around one point, duplicate and flipped triangles, repeated ids.
  aoc::Topology odd = Grid(10, 10);
  odd.NumberOfPoints = 2000;
  for (std::int64_t k = 0; k < 300; ++k)
  {
    AddCell(odd.Polys, { 3, 4, 200 + k });
  }
  for (std::int64_t k = 0; k < 500; ++k)
  {
    AddCell(odd.Polys, { 1000, 1001 + k, 1002 + k });
  }
  AddCell(odd.Polys, { 5, 6, 17 });
  AddCell(odd.Polys, { 5, 6, 17 });
  AddCell(odd.Polys, { 6, 5, 17 });
  AddCell(odd.Polys, { 7, 7, 7 });
  AddCell(odd.Polys, { 8, 8, 9 });
  AddCell(odd.Polys, { 9, 9 });
  AddCell(odd.Polys, { 9 });
  AddCell(odd.Polys, {});
  AddCell(odd.Polys, { 1999, 0, 1999, 0, 1999 });
  AddCell(odd.Lines, { 3, 4, 3, 4 });
  AddCell(odd.Strips, { 0, 1, 11, 12, 22, 23 });
  AddCell(odd.Verts, { 1500 });
  AddCell(odd.Verts, { 1500 });
  CheckRoundTrip(odd, "non-manifold fans, duplicates and degenerate cells");

  aoc::Topology empty;
  CheckRoundTrip(empty, "empty topology");
  aoc::Topology noCells;
  noCells.NumberOfPoints = 12345;
  CheckRoundTrip(noCells, "points without cells");

  // Many more points than ids: the plain delta path.
  aoc::Topology sparse;
  sparse.NumberOfPoints = 4000000;
  AddCell(sparse.Verts, { 3999999 });
  AddCell(sparse.Polys, { 0, 2000000, 3999999 });
  AddCell(sparse.Lines, { 17, 18 });
  CheckRoundTrip(sparse, "a few cells over many points");
}

/// `topology`'s triangles (all of them triangles) with the first `first` moved to the end.
aoc::Topology StartingAtTriangle(const aoc::Topology& topology, std::size_t first)
{
  aoc::Topology rotated = topology;
  const auto& ids = topology.Polys.Connectivity;
  std::rotate_copy(ids.begin(),
    ids.begin() + static_cast<std::ptrdiff_t>(3 * first),
    ids.end(),
    rotated.Polys.Connectivity.begin());
  return rotated;
}

/// A torus of rows x columns quads (both directions wrapped) as the benchmark numbers it (point
/// (i, j) is i * columns + j), listed quad by quad, row by row.
aoc::Topology Torus(int rows, int columns)
{
  aoc::Topology topology;
  topology.NumberOfPoints = static_cast<std::uint64_t>(rows) * columns;
  for (int i = 0; i < rows; ++i)
  {
    for (int j = 0; j < columns; ++j)
    {
      const std::int64_t next = (i + 1) % rows;
      const std::int64_t a = std::int64_t{ i } * columns + j;
      const std::int64_t b = next * columns + j;
      const std::int64_t c = next * columns + (j + 1) % columns;
      const std::int64_t d = std::int64_t{ i } * columns + (j + 1) % columns;
      AddCell(topology.Polys, { a, b, c });
      AddCell(topology.Polys, { a, c, d });
    }
  }
  return topology;
}

void TestListStartingInsideARow()
{
  // Rows of 300 quads (180,000 triangles: 2 parts, the second starting inside a row as well):
  // starting one triangle into the first row, or inside the second, the greedy choice of coding
  // had settled in a pattern 5.3x as costly (4,883 -> 25,789 bytes).
  const aoc::Topology torus = Torus(300, 300);
  const std::size_t inOrder = CheckRoundTrip(torus, "torus in row order").size();
  for (const std::size_t first : { 1, 601 })
  {
    const std::string what = "torus starting at triangle " + std::to_string(first);
    const std::size_t bytes = CheckRoundTrip(StartingAtTriangle(torus, first), what.c_str()).size();
    std::cout << what << ": " << bytes << " bytes, " << inOrder << " in row order\n";
    AOC_CHECK_MSG(10 * bytes <= 11 * inOrder,
      what + ": " + std::to_string(bytes) + " bytes, " + std::to_string(inOrder) + " in row order");
  }
  // Rows of 2000 quads settled in the costlier pattern even in row order (37,807 bytes).
  const aoc::Topology longRows = Torus(100, 2000);
  const double bits = BitsPerTriangle(CheckRoundTrip(longRows, "rows of 2000 quads"), longRows);
  AOC_CHECK_MSG(bits < 0.2, "rows of 2000 quads: " + std::to_string(bits) + " bits/triangle");
}

/// Checks that `bytes` are the stream pinned as `size` bytes of CRC-32 `crc` (printing them when
/// not, to pin a new stream).
/// `topology`'s triangles in an order of their own (Fisher-Yates with mt19937's draws, which the
/// standard fixes, unlike std::shuffle's): most ids are then far from every list of candidates.
aoc::Topology Shuffled(const aoc::Topology& topology, unsigned seed)
{
  aoc::Topology shuffled = topology;
  std::vector<aoc::CellArray::Value>& ids = shuffled.Polys.Connectivity;
  std::mt19937 random(seed);
  for (std::size_t t = ids.size() / 3; t > 1; --t)
  {
    const std::size_t other = random() % t;
    std::swap_ranges(ids.begin() + static_cast<std::ptrdiff_t>(3 * (t - 1)),
      ids.begin() + static_cast<std::ptrdiff_t>(3 * t),
      ids.begin() + static_cast<std::ptrdiff_t>(3 * other));
  }
  return shuffled;
}

/// A fan of `blades` triangles around a point after the points of an nx x ny grid, then that
/// grid: the fan's point has more edges than an adjacency list is scanned for, so the whole grid
/// is coded with the lists that stop short (the adjacency is wide).
aoc::Topology FanThenGrid(int blades, int nx, int ny)
{
  const aoc::Topology grid = Grid(nx, ny);
  aoc::Topology topology;
  const auto hub = static_cast<std::int64_t>(grid.NumberOfPoints);
  topology.NumberOfPoints = grid.NumberOfPoints + 1 + static_cast<std::uint64_t>(blades) + 1;
  for (int k = 0; k < blades; ++k)
  {
    AddCell(topology.Polys, { hub, hub + 1 + k, hub + 2 + k });
  }
  topology.Polys.Connectivity.insert(topology.Polys.Connectivity.end(),
    grid.Polys.Connectivity.begin(),
    grid.Polys.Connectivity.end());
  for (std::size_t c = 1; c < grid.Polys.Offsets.size(); ++c)
  {
    topology.Polys.Offsets.push_back(3 * blades + grid.Polys.Offsets[c]);
  }
  return topology;
}

void CheckPinned(const std::vector<std::uint8_t>& bytes,
  std::size_t size,
  std::uint32_t crc,
  const std::string& what)
{
  const std::uint32_t actual = aoc::Crc32(bytes.data(), bytes.size());
  char line[96];
  std::snprintf(line, sizeof line, "%zu bytes, CRC-32 0x%08X", bytes.size(), actual);
  AOC_CHECK_MSG(bytes.size() == size && actual == crc, what + ": " + line);
}

/// The streams of format 8.0's reference encoder, pinned: the coder's speed and memory work must
/// leave every byte as it was. Row order, and starts inside a row where the encoder's two lanes
/// part (the trial lane wins), rows where they never do, a split mesh (five streams), a mix of
/// kinds, and column order.
void TestPinnedBytes()
{
  aoc::Topology mixed = Grid(20, 20);
  AddCell(mixed.Lines, { 0, 5, 9 });
  AddCell(mixed.Verts, { 7 });
  AddCell(mixed.Polys, { 3, 4, 25, 24 });
  const struct
  {
    const char* What;
    aoc::Topology Mesh;
    std::size_t Size;
    std::uint32_t Crc;
  } pinned[] = {
    { "torus 300 x 300", Torus(300, 300), 4883, 0x4A0E4071 },
    { "torus 300 x 300 from triangle 1", StartingAtTriangle(Torus(300, 300), 1), 4896, 0xBA9AF03F },
    { "torus 300 x 300 from triangle 601",
      StartingAtTriangle(Torus(300, 300), 601),
      4898,
      0x70D955DA },
    { "torus 100 x 2000", Torus(100, 2000), 7151, 0xA62C89E8 },
    { "torus 500 x 300", Torus(500, 300), 8228, 0xC2001976 },
    { "grid with lines, verts and a quad", mixed, 163, 0x4E5C7A97 },
    { "column-major grid", ColumnMajorGrid(40, 30), 352, 0x9BEF1D5C },
    // Format 9.0's reference encoder (main d1a6777): ids priced as escapes, and a wide adjacency.
    { "torus 60 x 60, triangles shuffled", Shuffled(Torus(60, 60), 13), 16495, 0x1FDD1BF9 },
    { "fan of 150 triangles, then a 30 x 30 grid", FanThenGrid(150, 30, 30), 711, 0x38BF030A },
  };
  aoc::WorkerPool pool(2);
  for (const auto& mesh : pinned)
  {
    CheckPinned(aoc::EncodeTopology(mesh.Mesh, pool), mesh.Size, mesh.Crc, mesh.What);
  }
}

void TestTruncatedAndCorruptStreams()
{
  aoc::Topology topology = Grid(20, 20);
  AddCell(topology.Lines, { 0, 5, 9 });
  AddCell(topology.Verts, { 7 });
  aoctest::CheckCorruptionHandling(topology, "grid");
  // Streams that name open edges by rank and predict points across edges.
  aoctest::CheckCorruptionHandling(
    Grid(20, 20, { 0, 10, 1, 11, 2, 12, 3, 13, 4, 14 }), "two fronts");
  aoctest::CheckCorruptionHandling(ColumnMajorGrid(20, 20), "column-major grid");

  // A header declaring far more ids than the stream can hold is refused before any allocation.
  const std::uint8_t huge[] = { 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF };
  AOC_CHECK_THROWS(aoc::DecodeTopology({ huge, sizeof huge }), "topology");
}

void TestSharedMeshes(const std::filesystem::path& folder)
{
  // Each a little above what the coder reaches, so that a loss of compression shows; and the
  // stream pinned as TestPinnedBytes' are.
  const struct
  {
    const char* Name;
    double BitsLimit;
    std::size_t Size;
    std::uint32_t Crc;
  } meshes[] = { { "chicken_crossing", 13.0, 9091, 0x9829AFC5 },
    { "cow_elastic", 8.9, 6352, 0xFFF5E6EA },
    { "dance", 5.3, 9182, 0xAAD86CC1 },
    { "horse_gallop", 8.05, 16758, 0xC86199B3 },
    { "horse_collapse", 7.75, 16149, 0x609E2567 },
    { "elephant_gallop", 7.9, 82574, 0xD0CDF136 } };
  for (const auto& [name, bitsLimit, size, crc] : meshes)
  {
    const std::filesystem::path path = folder / name / (std::string(name) + ".npz");
    if (!std::filesystem::exists(path))
    {
      std::cout << "skipping the " << name << " round trip: " << path << " is absent\n";
      continue;
    }
    aoctree::NpzReader archive(path.string());
    const std::vector<std::int64_t> faces = archive.ReadIntegerArray("faces");
    aoc::Topology topology;
    topology.NumberOfPoints = archive.OpenArray("positions").Shape[1];
    topology.Polys = aoc::UniformCells(aoc::NarrowCellValues(faces, "faces"), 3);
    const std::vector<std::uint8_t> bytes = CheckRoundTrip(topology, name);
    const double bits = BitsPerTriangle(bytes, topology);
    std::cout << name << ": " << bytes.size() << " bytes, " << bits << " bits/triangle\n";
    AOC_CHECK_MSG(
      bits < bitsLimit, std::string(name) + ": " + std::to_string(bits) + " bits/triangle");
    CheckPinned(bytes, size, crc, name);
  }
}

} // namespace

int main(int argc, char** argv)
{
  TestRandomCellsOfAllKinds();
  TestSurfacesAndDegenerateCells();
  TestListStartingInsideARow();
  TestPinnedBytes();
  TestTruncatedAndCorruptStreams();
  TestSharedMeshes(aoctest::SharedDataFolder(argc, argv));
  return aoctest::Finish("TestTopologyCoder");
}
