// Unstructured-grid connectivity: exact round trips of every VTK cell type family (alone, in the
// topology stream, and through the codec in both modes), the position bound on the project's
// simulation (Data/beam_strike.npz), validation messages that name the cell, and clean refusal of
// truncated or corrupt streams. Usage: TestCellCoder DATA_FOLDER
#include "AffineOctreeCodec.h"
#include "AocCodecTestSupport.h"
#include "AocTestSupport.h"
#include "CellEdges.h"
#include "SimulationGrid.h"
#include "TopologyCoder.h"
#include "TopologyCorruption.h"
#include "TopologyParts.h"
#include "UnstructuredGrids.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{

void TestEveryCellTypeFamilyRoundTrips()
{
  const aoc::Topology grid = aoctest::MixedCellGrid(6);
  grid.Validate();
  const std::vector<std::uint8_t> bytes = aoc::EncodeTopology(grid);
  const aoc::Topology decoded = aoc::DecodeTopology({ bytes.data(), bytes.size() });
  AOC_CHECK(decoded == grid);
  AOC_CHECK(decoded.Kind == aoc::MeshKind::UnstructuredGrid);
  std::cout << "mixed grid: " << grid.Cells.NumberOfCells() << " cells, "
            << grid.Cells.Connectivity.size() << " ids, " << grid.PolyhedronFaces.NumberOfCells()
            << " polyhedra: " << bytes.size() << " bytes\n";

  // The same cells as polygonal data's polys are another topology: the kind is part of it.
  aoc::Topology asPolys;
  asPolys.NumberOfPoints = grid.NumberOfPoints;
  asPolys.Polys = grid.Cells;
  const std::vector<std::uint8_t> polyBytes = aoc::EncodeTopology(asPolys);
  AOC_CHECK(aoc::DecodeTopology({ polyBytes.data(), polyBytes.size() }) == asPolys);
  AOC_CHECK(polyBytes != bytes);

  // A tensor-grid block (coded against the cell before), with cells that break the pattern:
  // one with its ids in another order, one pointing elsewhere, and an empty cell in a run.
  aoc::Topology block = aoctest::HexBlock(7, 4, 3);
  std::swap(block.Cells.Connectivity[8 * 10], block.Cells.Connectivity[8 * 10 + 5]);
  block.Cells.Connectivity[8 * 30 + 3] = 0;
  aoctest::AddCell(block, 0, {});
  aoctest::AddCell(block, 12, aoctest::LatticeHexCorners(8, 5, 6, 3, 2));
  block.Validate();
  const std::vector<std::uint8_t> blockBytes = aoc::EncodeTopology(block);
  AOC_CHECK(aoc::DecodeTopology({ blockBytes.data(), blockBytes.size() }) == block);
  std::cout << "hexahedral block of " << block.Cells.NumberOfCells()
            << " cells, the pattern broken 4 times: " << blockBytes.size() << " bytes\n";

  // A grid without cells, and one of cells without points.
  const aoc::Topology empty = aoctest::LatticeGrid(3);
  const std::vector<std::uint8_t> emptyBytes = aoc::EncodeTopology(empty);
  AOC_CHECK(aoc::DecodeTopology({ emptyBytes.data(), emptyBytes.size() }) == empty);
  aoc::Topology emptyCells = aoctest::LatticeGrid(1);
  aoctest::AddCell(emptyCells, 0, {});
  aoctest::AddCell(emptyCells, 0, {});
  const std::vector<std::uint8_t> emptyCellBytes = aoc::EncodeTopology(emptyCells);
  AOC_CHECK(aoc::DecodeTopology({ emptyCellBytes.data(), emptyCellBytes.size() }) == emptyCells);
}

void TestBothModesKeepCellsAndBound()
{
  const int side = 6;
  const aoc::Topology grid = aoctest::MixedCellGrid(side);
  std::vector<std::vector<float>> frames;
  for (int f = 0; f < 8; ++f)
  {
    frames.push_back(aoctest::LatticeFrame(grid.NumberOfPoints, side, f));
  }
  for (aoc::CodingMode mode : { aoc::CodingMode::Paper, aoc::CodingMode::Predictive })
  {
    double worst = 0.0;
    const std::string broken =
      aoctest::VerifyRoundTrip(aoctest::CodecSettings(mode, 0.004), frames, { grid }, &worst);
    AOC_CHECK_MSG(broken.empty(), std::string(aoc::CodingModeName(mode)) + ": " + broken);
    AOC_CHECK(worst <= 1.0);
  }
}

using EdgeList = std::vector<std::pair<std::int64_t, std::int64_t>>;

/// The edges ForEachCellEdge visits for one cell of `type` over `ids`, in visiting order.
EdgeList EdgesOfOneCell(std::uint8_t type, const std::vector<std::int64_t>& ids)
{
  aoc::Topology topology = aoctest::LatticeGrid(4);
  aoctest::AddCell(topology, type, ids);
  EdgeList edges;
  aoc::ForEachCellEdge(
    topology, [&edges](std::int64_t a, std::int64_t b) { edges.emplace_back(a, b); });
  return edges;
}

std::set<std::pair<std::int64_t, std::int64_t>> Undirected(const EdgeList& edges)
{
  std::set<std::pair<std::int64_t, std::int64_t>> set;
  for (auto [a, b] : edges)
  {
    set.emplace(std::min(a, b), std::max(a, b));
  }
  return set;
}

void TestCellEdgesFollowTheCellType()
{
  AOC_CHECK((EdgesOfOneCell(10, { 10, 11, 12, 13 }) ==
    EdgeList{ { 10, 11 }, { 11, 12 }, { 12, 10 }, { 10, 13 }, { 11, 13 }, { 12, 13 } }));
  const EdgeList hexahedron = EdgesOfOneCell(12, aoctest::HexCorners(4, 0, 0, 0));
  AOC_CHECK(hexahedron.size() == 12 && Undirected(hexahedron).size() == 12);
  AOC_CHECK(Undirected(hexahedron).count({ 0, 16 }) == 1); // a vertical edge
  AOC_CHECK(Undirected(hexahedron).count({ 0, 21 }) == 0); // a body diagonal is not one
  // A quadratic tetrahedron's edges run through their mid-edge points: 0-4-1, ..., 2-9-3.
  const EdgeList quadratic = EdgesOfOneCell(24, { 30, 31, 32, 33, 40, 41, 42, 43, 44, 45 });
  AOC_CHECK(quadratic.size() == 12);
  AOC_CHECK(
    Undirected(quadratic).count({ 30, 40 }) == 1 && Undirected(quadratic).count({ 31, 40 }) == 1);
  AOC_CHECK(
    Undirected(quadratic).count({ 32, 45 }) == 1 && Undirected(quadratic).count({ 33, 45 }) == 1);
  AOC_CHECK(Undirected(quadratic).count({ 30, 31 }) == 0);
  AOC_CHECK((EdgesOfOneCell(7, { 1, 2, 3, 4, 5 }) ==
    EdgeList{ { 1, 2 }, { 2, 3 }, { 3, 4 }, { 4, 5 }, { 5, 1 } }));
  AOC_CHECK((EdgesOfOneCell(6, { 1, 2, 3, 4 }) ==
    EdgeList{ { 1, 2 }, { 1, 3 }, { 2, 3 }, { 2, 4 }, { 3, 4 } }));
  // Types without a table (here a Lagrange hexahedron of order 2) join consecutive ids.
  const EdgeList lagrange =
    EdgesOfOneCell(72, aoctest::LatticeRun(aoctest::LatticeGrid(4), 0, 27, 1));
  AOC_CHECK((lagrange.size() == 26 && lagrange.front() == EdgeList::value_type{ 0, 1 }));
  AOC_CHECK(EdgesOfOneCell(1, { 5 }).empty() && EdgesOfOneCell(2, { 5, 6, 7 }).empty());
  AOC_CHECK(EdgesOfOneCell(0, {}).empty());

  // A polyhedron's edges are those of its faces: a cube's six quads give each of its 12 edges
  // twice.
  aoc::Topology cube = aoctest::LatticeGrid(4);
  aoctest::AddCubePolyhedron(cube, aoctest::HexCorners(4, 0, 0, 0));
  EdgeList faces;
  aoc::ForEachCellEdge(
    cube, [&faces](std::int64_t a, std::int64_t b) { faces.emplace_back(a, b); });
  AOC_CHECK(faces.size() == 24 && Undirected(faces) == Undirected(hexahedron));

  // Polygonal data's cells are not unstructured-grid cells.
  aoc::Topology surface;
  surface.NumberOfPoints = 3;
  surface.Polys = aoc::UniformCells({ 0, 1, 2 }, 3);
  int visits = 0;
  aoc::ForEachCellEdge(surface, [&visits](std::int64_t, std::int64_t) { ++visits; });
  AOC_CHECK(visits == 0);
}

void TestSimulationKeepsTheBound(const aoctest::SimulationGrid& simulation)
{
  const aoc::Topology& grid = simulation.Grid;
  const std::vector<std::vector<float>>& frames = simulation.Frames;
  for (aoc::CodingMode mode : { aoc::CodingMode::Paper, aoc::CodingMode::Predictive })
  {
    for (double maximumError : { 0.01, 0.001 })
    {
      double worst = 0.0;
      const std::string what =
        std::string(aoc::CodingModeName(mode)) + " mode, ME " + std::to_string(maximumError);
      const std::string broken = aoctest::VerifyRoundTrip(
        aoctest::CodecSettings(mode, maximumError), frames, { grid }, &worst);
      AOC_CHECK_MSG(broken.empty(), what + ": " + broken);
      AOC_CHECK_MSG(worst <= 1.0, what + ": error / bound " + std::to_string(worst));
      std::cout << "beam_strike, " << what << ": worst error / bound " << worst << "\n";
    }
  }
}

/// The predictive coder predicts an intra frame's point from its earlier mesh neighbours (with
/// none, from the point before it): the cells' edges change what the simulation's first frame
/// costs. At a coarse bound they make it cheaper; at fine bounds the mean of the earlier
/// neighbours (all on one side of the point) loses to the previous point of this lattice-numbered
/// mesh, which the figures printed show.
void TestPredictionUsesCellEdges(const aoctest::SimulationGrid& simulation)
{
  aoc::Topology loose = aoctest::LatticeGrid(0);
  loose.NumberOfPoints = simulation.Grid.NumberOfPoints;
  for (std::uint64_t p = 0; p < loose.NumberOfPoints; ++p)
  {
    aoctest::AddCell(loose, 1, { static_cast<std::int64_t>(p) });
  }
  const auto intraPositionBytes = [&simulation](const aoc::Topology& topology, double bound)
  {
    aoc::FrameEncoder encoder(aoctest::CodecSettings(aoc::CodingMode::Predictive, bound));
    const std::vector<std::uint8_t> packet =
      encoder.Encode(simulation.Frames[0].data(), topology, true);
    return packet.size() - aoc::EncodeTopology(topology).size();
  };
  for (double bound : { 0.01, 0.001, 0.0001 })
  {
    const std::size_t withEdges = intraPositionBytes(simulation.Grid, bound);
    const std::size_t withoutEdges = intraPositionBytes(loose, bound);
    std::cout << "beam_strike frame 0, predictive mode, ME " << bound << ": positions take "
              << withEdges << " bytes with the cells' edges, " << withoutEdges
              << " as loose vertices\n";
    AOC_CHECK(bound < 0.01 || withEdges < withoutEdges);
  }
}

void TestTopologyChangeIsIntra()
{
  const int side = 5;
  const aoc::Topology before = aoctest::MixedCellGrid(side);
  // Element deletion: the last cells are gone from frame 3 on.
  aoc::Topology after = before;
  after.Cells.Offsets.resize(after.Cells.Offsets.size() - 4);
  after.Cells.Connectivity.resize(static_cast<std::size_t>(after.Cells.Offsets.back()));
  after.CellTypes.resize(after.Cells.NumberOfCells());
  after.Validate();
  std::vector<std::vector<float>> frames;
  std::vector<aoc::Topology> topologies;
  for (int f = 0; f < 6; ++f)
  {
    frames.push_back(aoctest::LatticeFrame(before.NumberOfPoints, side, f));
    topologies.push_back(f < 3 ? before : after);
  }
  for (aoc::CodingMode mode : { aoc::CodingMode::Paper, aoc::CodingMode::Predictive })
  {
    const aoc::CodecParameters parameters = aoctest::CodecSettings(mode, 0.004);
    const std::string broken = aoctest::VerifyRoundTrip(parameters, frames, topologies);
    AOC_CHECK_MSG(broken.empty(), std::string(aoc::CodingModeName(mode)) + ": " + broken);
    const aoctest::EncodedSequence encoded =
      aoctest::EncodeSequence(parameters, frames, topologies);
    AOC_CHECK(encoded.Intra[3] && !encoded.Intra[2] && !encoded.Intra[4]);
  }
}

void TestValidationNamesTheCell()
{
  aoc::Topology wrongSize = aoctest::LatticeGrid(3);
  aoctest::AddCell(wrongSize, 10, { 0, 1, 3, 9 });
  aoctest::AddCell(wrongSize, 12, { 0, 1, 4, 3, 9, 10, 13 });
  AOC_CHECK_THROWS(
    wrongSize.Validate(), "cell 1 (VTK_HEXAHEDRON (12)) has 7 point ids; that type has 8");

  aoc::Topology unknownType = aoctest::LatticeGrid(3);
  aoctest::AddCell(unknownType, 10, { 0, 1, 3, 9 });
  aoctest::AddCell(unknownType, 19, { 0, 1 });
  AOC_CHECK_THROWS(unknownType.Validate(), "cell 1 has type 19, which is not a VTK cell type");

  aoc::Topology outside = aoctest::LatticeGrid(3);
  aoctest::AddCell(outside, 10, { 0, 1, 3, 27 });
  AOC_CHECK_THROWS(
    outside.Validate(), "cell 0 (VTK_TETRA (10)) refers to point 27, outside [0, 27)");

  aoc::Topology missingTypes = aoctest::LatticeGrid(3);
  aoctest::AddCell(missingTypes, 10, { 0, 1, 3, 9 });
  missingTypes.CellTypes.clear();
  AOC_CHECK_THROWS(missingTypes.Validate(), "an unstructured grid of 1 cells has 0 cell types");

  aoc::Topology noFaces = aoctest::LatticeGrid(3);
  aoctest::AddCell(noFaces, 42, { 0, 1, 3, 9 });
  AOC_CHECK_THROWS(noFaces.Validate(), "cell 0 (VTK_POLYHEDRON (42)) has no face stream");

  aoc::Topology shortFace = aoctest::LatticeGrid(3);
  aoctest::AddPolyhedron(shortFace, { 0, 1, 3, 9 }, { { 0, 1, 2 }, { 0, 1, 3 } });
  shortFace.PolyhedronFaces.Connectivity[5] = 9; // the second face now claims 9 ids
  AOC_CHECK_THROWS(shortFace.Validate(),
    "cell 0 (VTK_POLYHEDRON (42)) face 1 runs past the end of its face stream");

  aoc::Topology faceOutside = aoctest::LatticeGrid(3);
  aoctest::AddPolyhedron(faceOutside, { 0, 1, 3, 9 }, { { 0, 1, -1 - 30 } });
  AOC_CHECK_THROWS(faceOutside.Validate(),
    "cell 0 (VTK_POLYHEDRON (42)) face 0 refers to point 30, outside [0, 27)");

  aoc::Topology extraStream = aoctest::LatticeGrid(3);
  aoctest::AddPolyhedron(extraStream, { 0, 1, 3, 9 }, { { 0, 1, 2 } });
  extraStream.CellTypes[0] = 10;
  AOC_CHECK_THROWS(
    extraStream.Validate(), "PolyhedronFaces holds 1 face streams for 0 polyhedron cells");

  aoc::Topology mixedKinds = aoctest::LatticeGrid(3);
  mixedKinds.Polys = aoc::UniformCells({ 0, 1, 2 }, 3);
  AOC_CHECK_THROWS(mixedKinds.Validate(), "an unstructured grid holds its cells in Cells");

  aoc::Topology polyDataWithCells;
  polyDataWithCells.NumberOfPoints = 3;
  aoctest::AddCell(polyDataWithCells, 5, { 0, 1, 2 });
  AOC_CHECK_THROWS(polyDataWithCells.Validate(), "its unstructured-grid cells must be empty");

  // The encoder refuses an invalid grid with the same message.
  aoc::FrameEncoder encoder(aoc::CodecParameters{});
  const std::vector<float> positions = aoctest::LatticeFrame(27, 3, 0);
  AOC_CHECK_THROWS(encoder.Encode(positions.data(), wrongSize, false), "cell 1 (VTK_HEXAHEDRON");
}

void TestCorruptStreamsAreRefused()
{
  aoctest::CheckCorruptionHandling(aoctest::MixedCellGrid(5), "mixed grid");
  aoctest::CheckCorruptionHandling(aoctest::HexBlock(6, 5, 4), "hexahedral block");

  // Counts beyond what the stream's bytes can hold are refused before anything is allocated.
  {
    aoc::RangeEncoder coder;
    aoc::AdaptiveGolombModel kind, header, counts;
    kind.Encode(coder, 1);
    header.Encode(coder, 10);
    counts.Encode(coder, 1000000000ull);
    counts.Encode(coder, 0);
    const std::vector<std::uint8_t> stream = aoc::JoinTopologyStreams({ coder.Finish() });
    AOC_CHECK_THROWS(aoc::DecodeTopology({ stream.data(), stream.size() }),
      "topology stream declares 1000000000 cells of 0 point ids, more than its size can hold");
  }

  // Lagged coding holds up to 16 ids a symbol, the other codings one: a header declaring more
  // ids than one a symbol passes only if lagged coding follows.
  {
    aoc::RangeEncoder coder;
    aoc::AdaptiveGolombModel kind, header, counts, idCoding;
    kind.Encode(coder, 1);
    header.Encode(coder, 8);
    counts.Encode(coder, 1);
    counts.Encode(coder, 30000);
    aoc::BitModel previous, second;
    coder.Encode(previous, 0);
    coder.Encode(second, 0);
    aoc::BitTreeModel type(8);
    type.Encode(coder, 4); // one poly-line of 30000 ids
    aoc::SignedIntegerModel size;
    size.Encode(coder, 30000);
    idCoding.Encode(coder, 0);
    const std::vector<std::uint8_t> stream = aoc::JoinTopologyStreams({ coder.Finish() });
    AOC_CHECK_THROWS(aoc::DecodeTopology({ stream.data(), stream.size() }),
      "topology stream declares 30000 point ids, more than its size can hold");
  }

  // A stream naming a mesh kind beyond the unstructured grid.
  aoc::RangeEncoder coder;
  aoc::AdaptiveGolombModel kind;
  kind.Encode(coder, 2);
  const std::vector<std::uint8_t> unknownKind = aoc::JoinTopologyStreams({ coder.Finish() });
  AOC_CHECK_THROWS(aoc::DecodeTopology({ unknownKind.data(), unknownKind.size() }),
    "topology stream declares mesh kind 2");
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: " << argv[0] << " DATA_FOLDER\n";
    return 2;
  }
  TestEveryCellTypeFamilyRoundTrips();
  TestBothModesKeepCellsAndBound();
  TestCellEdgesFollowTheCellType();
  const aoctest::SimulationGrid simulation =
    aoctest::ReadSimulationGrid(std::filesystem::path(argv[1]) / "beam_strike.npz");
  TestSimulationKeepsTheBound(simulation);
  TestPredictionUsesCellEdges(simulation);
  TestTopologyChangeIsIntra();
  TestValidationNamesTheCell();
  TestCorruptStreamsAreRefused();
  return aoctest::Finish("TestCellCoder");
}
