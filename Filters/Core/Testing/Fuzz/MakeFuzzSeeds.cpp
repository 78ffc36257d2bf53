// Writes the fuzzer's seed corpus: small .aoc files and raw packet streams (the two input shapes
// FuzzAocFile.cpp understands) covering every cell kind and cell type, keyframes, direct vertices,
// escapes, a topology change and point, cell and field arrays of every coder. Usage:
// MakeFuzzSeeds OUTPUT_FOLDER (Scripts/fuzz.sh --regenerate-seeds).
#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"

#include "SyntheticSequences.h"
#include "UnstructuredGrids.h"
#include <algorithm> // SyntheticSequences.h needs it and does not include it

#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{

struct Sequence
{
  std::string Name;
  aoc::CodecParameters Parameters;
  std::vector<aoc::Topology> Topologies; // one per frame
  std::vector<std::vector<float>> Frames;
  /// One per frame, or none.
  std::vector<aoc::AttributeSet> Attributes;
};

void WriteSeeds(const std::string& folder, const Sequence& sequence)
{
  aoc::FrameEncoder encoder(sequence.Parameters);
  aoc::FileWriter writer;
  writer.Open(folder + "/" + sequence.Name + ".aoc", sequence.Parameters);
  // The packet-stream shape of FuzzAocFile.cpp: [f64 ME][u8 bits][u8 mode], then packets.
  std::vector<std::uint8_t> stream;
  std::uint64_t maximumErrorBits;
  std::memcpy(&maximumErrorBits, &sequence.Parameters.MaximumError, sizeof(maximumErrorBits));
  for (int shift = 0; shift < 64; shift += 8)
  {
    stream.push_back(static_cast<std::uint8_t>(maximumErrorBits >> shift));
  }
  stream.push_back(static_cast<std::uint8_t>(sequence.Parameters.QuantizationBits));
  stream.push_back(static_cast<std::uint8_t>(sequence.Parameters.Mode));
  const aoc::AttributeSet none;
  for (std::size_t f = 0; f < sequence.Frames.size(); ++f)
  {
    const int interval = sequence.Parameters.KeyframeInterval;
    aoc::FrameStatistics statistics;
    const std::vector<std::uint8_t> packet = encoder.Encode(sequence.Frames[f].data(),
      sequence.Topologies[f],
      sequence.Attributes.empty() ? none : sequence.Attributes[f],
      interval > 0 && f % interval == 0,
      &statistics);
    writer.WriteFrame(0.5 * f, packet, statistics.Intra);
    stream.push_back(static_cast<std::uint8_t>(packet.size()));
    stream.push_back(static_cast<std::uint8_t>(packet.size() >> 8));
    stream.insert(stream.end(), packet.begin(), packet.end());
  }
  writer.Commit();
  std::ofstream(folder + "/" + sequence.Name + ".packets", std::ios::binary)
    .write(
      reinterpret_cast<const char*>(stream.data()), static_cast<std::streamsize>(stream.size()));
}

aoc::CodecParameters Parameters(double maximumError, int bits, int keyframeInterval)
{
  aoc::CodecParameters parameters;
  parameters.MaximumError = maximumError;
  parameters.QuantizationBits = bits;
  parameters.KeyframeInterval = keyframeInterval;
  return parameters;
}

/// Frames 3 f of the deforming sphere, each repeated `repeats` times (repeats are still frames).
Sequence Sphere(const std::string& name,
  const aoc::CodecParameters& parameters,
  int frames,
  int repeats = 1)
{
  const aoctest::SphereMesh sphere(4, 6);
  Sequence sequence{ name, parameters, {}, {}, {} };
  for (int f = 0; f < frames * repeats; ++f)
  {
    sequence.Topologies.push_back(sphere.Mesh);
    sequence.Frames.push_back(sphere.Frame(3 * (f / repeats)));
  }
  return sequence;
}

/// The sphere with arrays of every kind of coder: a float32 point vector (with a NaN), a lossless
/// float64 cell array, an int32 cell array and a bit cell array that hold still for a frame, and
/// a string field array.
Sequence SphereWithArrays()
{
  aoc::CodecParameters parameters = Parameters(0.01, 16, 3);
  parameters.Fields.Overrides["pressure"] = { aoc::ArrayBound::Kind::Lossless, 0.0 };
  Sequence sequence = Sphere("sphere-arrays", parameters, 5);
  const aoctest::SphereMesh sphere(4, 6);
  const std::size_t points = sphere.Mesh.NumberOfPoints, cells = sphere.Mesh.Polys.NumberOfCells();
  for (int f = 0; f < 5; ++f)
  {
    const int phase = f == 2 ? 1 : f;
    aoc::AttributeSet set;
    aoc::DataArray velocity;
    velocity.Name = "velocity";
    velocity.Components = 3;
    velocity.ComponentNames = { "x", "y", "z" };
    velocity.Roles = aoc::ArrayRole::Vectors;
    velocity.Tuples = points;
    std::vector<float> values(3 * points);
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      values[i] = i == 5 ? NAN : static_cast<float>(std::sin(0.3 * i + f));
    }
    velocity.Values.resize(4 * values.size());
    std::memcpy(velocity.Values.data(), values.data(), velocity.Values.size());
    set.Arrays.push_back(velocity);
    aoc::DataArray pressure;
    pressure.Name = "pressure";
    pressure.Location = aoc::ArrayLocation::Cell;
    pressure.Type = aoc::ValueType::Float64;
    pressure.Tuples = cells;
    for (std::size_t c = 0; c < cells; ++c)
    {
      const double value = 1e5 + 10.0 * c * phase;
      pressure.Values.resize(8 * (c + 1));
      std::memcpy(pressure.Values.data() + 8 * c, &value, 8);
    }
    set.Arrays.push_back(pressure);
    aoc::DataArray material = pressure;
    material.Name = "material";
    material.Type = aoc::ValueType::Int32;
    material.Values.assign(4 * cells, 0);
    for (std::size_t c = 0; c < cells; ++c)
    {
      material.Values[4 * c] = static_cast<std::uint8_t>(c % 3 + phase);
    }
    set.Arrays.push_back(material);
    aoc::DataArray ghost = material;
    ghost.Name = "vtkGhostType";
    ghost.Type = aoc::ValueType::Bit;
    ghost.Values.assign(cells, 0);
    ghost.Values[phase % cells] = 1;
    set.Arrays.push_back(ghost);
    aoc::DataArray label;
    label.Name = "label";
    label.Location = aoc::ArrayLocation::Field;
    label.Type = aoc::ValueType::String;
    label.Strings = { "sphere", "phase " + std::to_string(phase) };
    label.Tuples = 2;
    set.Arrays.push_back(label);
    sequence.Attributes.push_back(set);
  }
  return sequence;
}

/// A few points carrying every cell kind, moving rigidly then jumping (forces escapes).
Sequence MixedCells()
{
  aoc::Topology topology;
  topology.NumberOfPoints = 9;
  topology.Verts.Connectivity = { 8 };
  topology.Verts.Offsets = { 0, 1 };
  topology.Lines.Connectivity = { 0, 1, 2 };
  topology.Lines.Offsets = { 0, 3 };
  topology.Polys.Connectivity = { 0, 1, 2, 3, 4, 5, 6 };
  topology.Polys.Offsets = { 0, 4, 7 };
  topology.Strips.Connectivity = { 4, 5, 6, 7 };
  topology.Strips.Offsets = { 0, 4 };
  Sequence sequence{ "mixed-cells", Parameters(0.02, 8, 3), {}, {}, {} };
  for (int f = 0; f < 5; ++f)
  {
    std::vector<float> positions;
    for (int i = 0; i < 9; ++i)
    {
      const double jump = f == 3 ? 50.0 * (i % 2) : 0.0;
      positions.push_back(static_cast<float>(i + 0.1 * f + jump));
      positions.push_back(static_cast<float>(std::sin(i + 0.2 * f)));
      positions.push_back(static_cast<float>(0.5 * i * i));
    }
    sequence.Topologies.push_back(topology);
    sequence.Frames.push_back(positions);
  }
  return sequence;
}

/// The vertex count changes at frame 2, which makes it an intra frame.
Sequence TopologyChange()
{
  Sequence sequence{ "topology-change", Parameters(0.01, 16, 0), {}, {}, {} };
  for (int f = 0; f < 4; ++f)
  {
    const int points = f < 2 ? 6 : 3;
    aoc::Topology topology;
    topology.NumberOfPoints = static_cast<std::uint64_t>(points);
    topology.Polys.Connectivity = { 0, 1, 2 };
    topology.Polys.Offsets = { 0, 3 };
    std::vector<float> positions;
    for (int i = 0; i < 3 * points; ++i)
    {
      positions.push_back(static_cast<float>(0.3 * i + 0.01 * f));
    }
    sequence.Topologies.push_back(topology);
    sequence.Frames.push_back(positions);
  }
  return sequence;
}

/// An unstructured grid of every cell type family (polyhedra with their face streams included),
/// waving, keyframed.
Sequence UnstructuredCells()
{
  const int side = 4;
  const aoc::Topology grid = aoctest::MixedCellGrid(side);
  Sequence sequence{ "unstructured-cells", Parameters(0.01, 12, 3), {}, {} };
  for (int f = 0; f < 4; ++f)
  {
    sequence.Topologies.push_back(grid);
    sequence.Frames.push_back(aoctest::LatticeFrame(grid.NumberOfPoints, side, f));
  }
  return sequence;
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: " << argv[0] << " OUTPUT_FOLDER\n";
    return 2;
  }
  const std::string folder = argv[1];
  try
  {
    Sequence single{ "one-vertex", Parameters(0.01, 12, 0), {}, {}, {} };
    aoc::Topology point;
    point.NumberOfPoints = 1;
    for (int f = 0; f < 3; ++f)
    {
      single.Topologies.push_back(point);
      single.Frames.push_back({ 1.0f + f, 2.0f, -3.0f * f });
    }
    const std::vector<Sequence> sequences = { Sphere("sphere", Parameters(0.01, 16, 0), 4),
      Sphere("sphere-keyframes", Parameters(0.05, 8, 2), 5),
      Sphere("sphere-fine", Parameters(0.0005, 24, 0), 3),
      Sphere("sphere-still", Parameters(0.01, 16, 0), 3, 2),
      MixedCells(),
      UnstructuredCells(),
      TopologyChange(),
      single,
      Sequence{ "no-frames", Parameters(0.01, 16, 0), {}, {}, {} } };
    for (int mode = 0; mode < aoc::NumberOfCodingModes; ++mode)
    {
      for (Sequence sequence : sequences)
      {
        sequence.Parameters.Mode = static_cast<aoc::CodingMode>(mode);
        sequence.Name += "-mode" + std::to_string(mode);
        WriteSeeds(folder, sequence);
      }
    }
    // Lossless (ME 0) exists in the predictive mode only.
    Sequence lossless = Sphere("sphere-lossless", Parameters(0.0, 16, 2), 4);
    lossless.Parameters.Mode = aoc::CodingMode::Predictive;
    lossless.Name += "-mode1";
    WriteSeeds(folder, lossless);
    Sequence arrays = SphereWithArrays();
    arrays.Parameters.Mode = aoc::CodingMode::Predictive;
    arrays.Name += "-mode1";
    WriteSeeds(folder, arrays);
  }
  catch (const aoc::CodecError& error)
  {
    std::cerr << "MakeFuzzSeeds: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
