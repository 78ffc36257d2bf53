// The unstructured-grid connectivity coder against zstd at level 19 on the arrays VTK 9 holds
// (int64 offsets and connectivity, uint8 types): on the project's tetrahedral simulation (Data/)
// and on a block of hexahedra numbered as simulation codes number them, it must take several
// times fewer bytes. Usage: TestCellCompression DATA_FOLDER
#include "AffineOctreeCodec.h"
#include "AocTestSupport.h"
#include "SimulationGrid.h"
#include "TopologyCoder.h"
#include "UnstructuredGrids.h"

#include <zstd.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace
{

/// zstd-19 of the offsets, the connectivity and the types, back to back, as a file would hold
/// them.
std::size_t RawArraysWithZstd19(const aoc::Topology& topology)
{
  const aoc::CellArray& cells = topology.Cells;
  std::vector<std::uint8_t> raw;
  const auto append = [&raw](const void* data, std::size_t size)
  {
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    raw.insert(raw.end(), bytes, bytes + size);
  };
  append(cells.Offsets.data(), 8 * cells.Offsets.size());
  append(cells.Connectivity.data(), 8 * cells.Connectivity.size());
  append(topology.CellTypes.data(), topology.CellTypes.size());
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
  CheckFactor(aoctest::ReadSimulationGrid(simulation).Grid, "tetrahedra (beam_strike)", 3.0);
  CheckFactor(aoctest::HexBlock(40, 12, 8), "hexahedra (40 x 12 x 8 block)", 4.0);
  return aoctest::Finish("TestCellCompression");
}
