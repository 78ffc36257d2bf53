// The unstructured-grid connectivity coder against zstd at level 19 on the arrays VTK 9 holds
// (int64 offsets and connectivity, uint8 types): on the project's tetrahedral simulation (Data/)
// and on a block of hexahedra, both numbered as simulation codes number tensor grids, and on the
// same tetrahedra numbered without that structure (cells in a shuffled order; points renumbered
// at random, cells sorted by their lowest id, as some meshers leave them), it must take fewer
// bytes by the factors asserted. Usage: TestCellCompression DATA_FOLDER
#include "AffineOctreeCodec.h"
#include "AocTestSupport.h"
#include "SimulationGrid.h"
#include "TopologyCoder.h"
#include "UnstructuredGrids.h"

#include <zstd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace
{

/// zstd-19 of the offsets, the connectivity and the types, back to back, as a VTK file holds
/// them: 64-bit ids (vtkIdType), whatever width the codec keeps them in memory.
std::size_t RawArraysWithZstd19(const aoc::Topology& topology)
{
  const aoc::CellArray& cells = topology.Cells;
  std::vector<std::uint8_t> raw;
  const auto appendIds = [&raw](const auto& ids)
  {
    for (const auto id : ids)
    {
      const auto wide = static_cast<std::int64_t>(id);
      const auto* bytes = reinterpret_cast<const std::uint8_t*>(&wide);
      raw.insert(raw.end(), bytes, bytes + sizeof(wide));
    }
  };
  appendIds(cells.Offsets);
  appendIds(cells.Connectivity);
  raw.insert(raw.end(), topology.CellTypes.begin(), topology.CellTypes.end());
  std::vector<std::uint8_t> compressed(ZSTD_compressBound(raw.size()));
  const std::size_t size =
    ZSTD_compress(compressed.data(), compressed.size(), raw.data(), raw.size(), 19);
  AOC_CHECK(!ZSTD_isError(size));
  return size;
}

void CheckFactor(const aoc::Topology& topology, const std::string& what, double minimumFactor)
{
  const std::vector<std::uint8_t> coded = aoc::EncodeTopology(topology);
  AOC_CHECK_MSG(aoc::DecodeTopology({ coded.data(), coded.size() }) == topology, what);
  const std::size_t zstd = RawArraysWithZstd19(topology);
  const double factor = static_cast<double>(zstd) / coded.size();
  std::cout << what << ": " << topology.Cells.NumberOfCells() << " cells over "
            << topology.NumberOfPoints << " points: " << coded.size() << " bytes, zstd-19 " << zstd
            << " bytes: " << factor << " x fewer\n";
  AOC_CHECK_MSG(factor >= minimumFactor, what + ": " + std::to_string(factor) + " x");
}

/// The cells of a grid of one cell type in the order of `order`.
aoc::Topology Reordered(const aoc::Topology& grid, const std::vector<std::size_t>& order)
{
  aoc::Topology reordered = grid;
  reordered.Cells.Connectivity.clear();
  for (std::size_t c : order)
  {
    reordered.Cells.Connectivity.insert(reordered.Cells.Connectivity.end(),
      grid.Cells.Connectivity.begin() + grid.Cells.Offsets[c],
      grid.Cells.Connectivity.begin() + grid.Cells.Offsets[c + 1]);
  }
  return reordered;
}

aoc::Topology CellsShuffled(const aoc::Topology& grid)
{
  std::vector<std::size_t> order(grid.Cells.NumberOfCells());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  return Reordered(grid, order);
}

aoc::Topology PointsRenumbered(const aoc::Topology& grid)
{
  std::vector<std::int64_t> number(grid.NumberOfPoints);
  std::iota(number.begin(), number.end(), 0);
  std::shuffle(number.begin(), number.end(), std::mt19937(11));
  aoc::Topology renumbered = grid;
  for (aoc::CellArray::Value& id : renumbered.Cells.Connectivity)
  {
    id = number[id];
  }
  const auto lowest = [&renumbered](std::size_t c)
  {
    const auto begin = renumbered.Cells.Connectivity.begin();
    return *std::min_element(
      begin + renumbered.Cells.Offsets[c], begin + renumbered.Cells.Offsets[c + 1]);
  };
  std::vector<std::size_t> order(grid.Cells.NumberOfCells());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(),
    order.end(),
    [&lowest](std::size_t a, std::size_t b) { return lowest(a) < lowest(b); });
  return Reordered(renumbered, order);
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: " << argv[0] << " DATA_FOLDER\n";
    return 2;
  }
  // Each a little below what the coder reaches, so that a loss of compression shows.
  const std::filesystem::path simulation = std::filesystem::path(argv[1]) / "beam_strike.npz";
  const aoc::Topology tetrahedra = aoctest::ReadSimulationGrid(simulation).Grid;
  CheckFactor(tetrahedra, "tetrahedra (beam_strike)", 30.0);
  CheckFactor(aoctest::HexBlock(40, 12, 8), "hexahedra (40 x 12 x 8 block)", 80.0);
  CheckFactor(CellsShuffled(tetrahedra), "tetrahedra (beam_strike, cells shuffled)", 2.0);
  CheckFactor(PointsRenumbered(tetrahedra), "tetrahedra (beam_strike, points renumbered)", 1.7);
  return aoctest::Finish("TestCellCompression");
}
