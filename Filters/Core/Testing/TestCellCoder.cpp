// Unstructured-grid connectivity: exact round trips of every VTK cell type family (alone, in the
// topology stream, and through the codec in both modes), validation messages that name the cell,
// and clean refusal of truncated or corrupt streams.
#include "AffineOctreeCodec.h"
#include "AocCodecTestSupport.h"
#include "AocTestSupport.h"
#include "TopologyCoder.h"
#include "UnstructuredGrids.h"

#include <iostream>
#include <random>
#include <string>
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
  const aoc::Topology grid = aoctest::MixedCellGrid(5);
  const std::vector<std::uint8_t> bytes = aoc::EncodeTopology(grid);
  int refused = 0;
  for (std::size_t cut = 0; cut < bytes.size(); ++cut)
  {
    try
    {
      aoc::DecodeTopology({ bytes.data(), cut }).Validate();
    }
    catch (const aoc::CodecError&)
    {
      ++refused;
    }
  }
  AOC_CHECK_MSG(refused > 0, "no truncation was refused");
  AOC_CHECK_THROWS(aoc::DecodeTopology({ bytes.data(), bytes.size() / 2 }), "topology stream");

  // Whatever a corrupt stream decodes to is a valid topology or a CodecError, never a crash.
  std::mt19937 random(29);
  int corruptRefused = 0;
  for (int trial = 0; trial < 600; ++trial)
  {
    std::vector<std::uint8_t> corrupt = bytes;
    corrupt[random() % corrupt.size()] ^= static_cast<std::uint8_t>(1 + random() % 255);
    try
    {
      aoc::DecodeTopology({ corrupt.data(), corrupt.size() }).Validate();
    }
    catch (const aoc::CodecError&)
    {
      ++corruptRefused;
    }
  }
  AOC_CHECK_MSG(corruptRefused > 0, "no corruption was refused");

  // Counts beyond what the stream's bytes can hold are refused before anything is allocated.
  {
    aoc::RangeEncoder coder;
    aoc::AdaptiveGolombModel kind, header, counts;
    kind.Encode(coder, 1);
    header.Encode(coder, 10);
    counts.Encode(coder, 1000000000ull);
    counts.Encode(coder, 0);
    const std::vector<std::uint8_t> stream = coder.Finish();
    AOC_CHECK_THROWS(aoc::DecodeTopology({ stream.data(), stream.size() }),
      "topology stream declares 1000000000 cells of 0 point ids, more than its size can hold");
  }

  // A stream naming a mesh kind beyond the unstructured grid.
  aoc::RangeEncoder coder;
  aoc::AdaptiveGolombModel kind;
  kind.Encode(coder, 2);
  const std::vector<std::uint8_t> unknownKind = coder.Finish();
  AOC_CHECK_THROWS(aoc::DecodeTopology({ unknownKind.data(), unknownKind.size() }),
    "topology stream declares mesh kind 2");
}

} // namespace

int main()
{
  TestEveryCellTypeFamilyRoundTrips();
  TestBothModesKeepCellsAndBound();
  TestTopologyChangeIsIntra();
  TestValidationNamesTheCell();
  TestCorruptStreamsAreRefused();
  return aoctest::Finish("TestCellCoder");
}
