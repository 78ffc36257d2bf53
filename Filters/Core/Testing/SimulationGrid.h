// The project's unstructured-grid simulation (Scripts/generate-simulation.py's .npz: positions
// and VTK offsets/connectivity/types), read for the codec core tests.
#ifndef AocSimulationGrid_h
#define AocSimulationGrid_h

#include "AffineOctreeCodec.h"
#include "NpzArchive.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace aoctest
{

struct SimulationGrid
{
  aoc::Topology Grid;
  std::vector<std::vector<float>> Frames;
};

inline SimulationGrid ReadSimulationGrid(const std::filesystem::path& path)
{
  aoctree::NpzReader archive(path.string());
  SimulationGrid simulation;
  aoc::Topology& grid = simulation.Grid;
  grid.Kind = aoc::MeshKind::UnstructuredGrid;
  aoctree::NpyHeader header;
  const std::vector<double> positions = archive.ReadFloatArray("positions", &header);
  grid.NumberOfPoints = header.Shape[1];
  grid.Cells.Offsets = aoc::NarrowCellValues(archive.ReadIntegerArray("offsets"), "offsets");
  grid.Cells.Connectivity =
    aoc::NarrowCellValues(archive.ReadIntegerArray("connectivity"), "connectivity");
  for (std::int64_t type : archive.ReadIntegerArray("types"))
  {
    grid.CellTypes.push_back(static_cast<std::uint8_t>(type));
  }
  grid.Validate();
  const std::size_t values = 3 * grid.NumberOfPoints;
  for (std::size_t f = 0; f < header.Shape[0]; ++f)
  {
    simulation.Frames.emplace_back(
      positions.begin() + f * values, positions.begin() + (f + 1) * values);
  }
  return simulation;
}

} // namespace aoctest

#endif
