// The fitted recurrences of FieldCoder (FieldHistory.h) on fields that vibrate: a synthetic sum
// of damped modes on a sphere and the von Mises-like norm of two of them, and the beam simulation
// of Data/beam_strike.npz (tetrahedra; displacement, velocity, point and cell von Mises). In both
// coding modes: every value within its bound in every frame and component, the decoder equal to
// the encoder, and the arrays' bytes below what the order-3 fit they replaced reached, so a loss
// of the longer recurrences, of the reused weights, of the squares, of the point array's
// prediction from its cell array or of the cell array's translates (MeshNeighbours::OfCells)
// shows.
#include "AocCodecTestSupport.h"
#include "AocTestSupport.h"
#include "FieldCoder.h"
#include "FieldTestSupport.h"
#include "NpzArchive.h"
#include "SimulationGrid.h"
#include "SyntheticSequences.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using aoc::ArrayLocation;
using aoc::ValueType;

struct FieldSequence
{
  aoc::Topology Mesh;
  std::vector<std::vector<float>> Positions;
  std::vector<aoc::AttributeSet> Fields;
};

/// Codes the sequence; checks the guarantee and the decoder frame by frame. Returns the bytes
/// of the arrays from frame `from` on; `perArray` (if given) gets each array's.
std::size_t CodeFields(const FieldSequence& sequence,
  aoc::CodingMode mode,
  double relative,
  std::size_t from,
  const std::string& label,
  std::vector<std::size_t>* perArray = nullptr)
{
  aoc::CodecParameters parameters = aoctest::CodecSettings(mode, 0.01);
  parameters.Fields.FieldError = relative;
  aoc::FrameEncoder encoder(parameters);
  aoc::FrameDecoder decoder(parameters);
  aoctest::FieldGuarantee guarantee(parameters.Fields);
  std::size_t bytes = 0;
  for (std::size_t f = 0; f < sequence.Positions.size(); ++f)
  {
    aoc::FrameStatistics statistics;
    const std::vector<std::uint8_t> packet = encoder.Encode(
      sequence.Positions[f].data(), sequence.Mesh, sequence.Fields[f], false, &statistics);
    decoder.Decode(packet.data(), packet.size());
    const std::string where = label + " frame " + std::to_string(f);
    AOC_CHECK_MSG(decoder.Attributes() == encoder.ReconstructedAttributes(),
      where + ": the decoder differs from the encoder");
    const std::string broken =
      guarantee.Check(sequence.Fields[f], decoder.Attributes(), static_cast<int>(f));
    AOC_CHECK_MSG(broken.empty(), label + " " + broken);
    if (perArray)
    {
      perArray->resize(statistics.Arrays.size());
    }
    for (std::size_t a = 0; a < statistics.Arrays.size(); ++a)
    {
      const std::size_t arrayBytes = f >= from ? statistics.Arrays[a].Bytes : 0;
      bytes += arrayBytes;
      if (perArray)
      {
        (*perArray)[a] += arrayBytes;
      }
    }
  }
  std::cout << label << ": " << bytes << " bytes of arrays from frame " << from
            << ", worst error/bound " << guarantee.WorstRatio() << "\n";
  return bytes;
}

/// Four damped modes of the sphere (a displacement), and the norm of the first two modes' pair
/// of shapes (a von Mises-like stress, a quadratic form of the modes under its root).
FieldSequence VibratingSphere(int frames)
{
  const aoctest::SphereMesh sphere(16, 24);
  const std::size_t points = sphere.Mesh.NumberOfPoints;
  FieldSequence sequence;
  sequence.Mesh = sphere.Mesh;
  const double frequency[4] = { 0.31, 0.53, 0.97, 1.41 }, damping[4] = { 0.02, 0.03, 0.01, 0.04 };
  for (int f = 0; f < frames; ++f)
  {
    sequence.Positions.push_back(sphere.Frame(0));
    double amplitude[4];
    for (int m = 0; m < 4; ++m)
    {
      amplitude[m] = std::exp(-damping[m] * f) * std::cos(frequency[m] * f + m);
    }
    std::vector<float> displacement(points), stress(points);
    for (std::size_t i = 0; i < points; ++i)
    {
      const double x = sphere.Rest[3 * i], y = sphere.Rest[3 * i + 1], z = sphere.Rest[3 * i + 2];
      const double shapes[4] = { x, y * z, std::sin(3.0 * x + y), z * z - 0.3 };
      double sum = 0.0;
      for (int m = 0; m < 4; ++m)
      {
        sum += shapes[m] * amplitude[m];
      }
      displacement[i] = static_cast<float>(sum);
      const double normal = x * amplitude[0] + y * amplitude[1];
      const double shear = (z + 0.5) * amplitude[0] - x * y * amplitude[1];
      stress[i] = static_cast<float>(1e6 * std::sqrt(normal * normal + shear * shear));
    }
    aoc::AttributeSet set;
    set.Arrays.push_back(aoctest::MakeArray(
      "displacement", ArrayLocation::Point, ValueType::Float32, 1, displacement));
    set.Arrays.push_back(
      aoctest::MakeArray("stress", ArrayLocation::Point, ValueType::Float32, 1, stress));
    sequence.Fields.push_back(std::move(set));
  }
  return sequence;
}

FieldSequence ReadBeam(const std::filesystem::path& path)
{
  aoctest::SimulationGrid grid = aoctest::ReadSimulationGrid(path);
  FieldSequence sequence;
  sequence.Mesh = grid.Grid;
  sequence.Positions = std::move(grid.Frames);
  sequence.Fields.resize(sequence.Positions.size());
  aoctree::NpzReader archive(path.string());
  for (const std::string key :
    { "point_displacement", "point_velocity", "point_von_mises", "cell_von_mises" })
  {
    aoctree::NpyHeader header;
    const std::vector<double> values = archive.ReadFloatArray(key, &header);
    const std::size_t tuples = header.Shape[1];
    const auto components =
      static_cast<std::uint32_t>(header.Shape.size() == 3 ? header.Shape[2] : 1);
    const std::size_t frameValues = tuples * components;
    for (std::size_t f = 0; f < sequence.Fields.size(); ++f)
    {
      const std::vector<float> frame(values.begin() + static_cast<long>(f * frameValues),
        values.begin() + static_cast<long>((f + 1) * frameValues));
      const bool point = key.rfind("point_", 0) == 0;
      sequence.Fields[f].Arrays.push_back(aoctest::MakeArray(key.substr(point ? 6 : 5),
        point ? ArrayLocation::Point : ArrayLocation::Cell,
        ValueType::Float32,
        components,
        frame));
    }
  }
  return sequence;
}

void TestVibrationsFollowTheirRecurrences()
{
  // 40 frames; past the warm-up (16 frames, the longest recurrence) each frame is nearly free.
  const FieldSequence sphere = VibratingSphere(40);
  for (const aoc::CodingMode mode : { aoc::CodingMode::Predictive, aoc::CodingMode::Paper })
  {
    const std::string label = std::string("sphere, ") + aoc::CodingModeName(mode) + ", rel 1e-4";
    // The order-3 fit took 8872 bytes here, the recurrences 1485.
    AOC_CHECK_MSG(CodeFields(sphere, mode, 1e-4, 20, label) < 3500, label);
  }
}

void TestBeamFields(const std::filesystem::path& data)
{
  const FieldSequence beam = ReadBeam(data / "beam_strike.npz");
  // The order-3 fit took 64804 bytes at 1e-3 and 193488 at 1e-5; the recurrences 45089 and
  // 130678; with the point von Mises predicted from the mean of its cells' (the solver averages
  // the element stresses to the points) 39349 and 112848.
  const std::pair<double, std::size_t> limits[] = { { 1e-3, 42000 }, { 1e-5, 120000 } };
  for (const aoc::CodingMode mode : { aoc::CodingMode::Predictive, aoc::CodingMode::Paper })
  {
    for (const auto& [relative, limit] : limits)
    {
      const std::string label =
        std::string("beam, ") + aoc::CodingModeName(mode) + ", rel " + std::to_string(relative);
      std::vector<std::size_t> arrays;
      AOC_CHECK_MSG(CodeFields(beam, mode, relative, 0, label, &arrays) < limit, label);
      // The point von Mises (array 2) from its cells: 218 and 221 bytes (5958 and 18051 from
      // its own history).
      AOC_CHECK_MSG(arrays.size() == 4 && arrays[2] < 1000,
        label + ": point von Mises takes " + std::to_string(arrays.size() == 4 ? arrays[2] : 0));
      // The cell von Mises (array 3) from its cells' nearest translates and a parallelogram of
      // them (10.0): 15628 and 47969 bytes (22205 and 61970 from the cell before).
      const std::size_t cellLimit = relative > 1e-4 ? 17500 : 52000;
      AOC_CHECK_MSG(arrays.size() == 4 && arrays[3] < cellLimit,
        label + ": cell von Mises takes " + std::to_string(arrays.size() == 4 ? arrays[3] : 0));
    }
  }
}

/// The history of a float32 array keeps its LongestOrder frames as floats: a float32
/// reconstruction is exact in them, so the bytes are the same as with doubles.
void TestFloat32HistoryMemory()
{
  const std::size_t tuples = 1000;
  const std::uint32_t components = 3;
  const aoc::MeshNeighbours neighbours = aoc::MeshNeighbours::Chain(tuples);
  aoc::FieldCoder coder;
  aoc::DataArray reconstruction;
  for (int f = 0; f < 20; ++f)
  {
    std::vector<float> values(tuples * components);
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      values[i] = static_cast<float>(std::sin(0.01 * static_cast<double>(i) + 0.3 * f));
    }
    const aoc::DataArray input = aoctest::MakeArray(
      "displacement", ArrayLocation::Point, ValueType::Float32, components, values);
    aoc::RangeEncoder stream;
    coder.Encode(stream, input, { 1e-4, 1e-4, 1e-4 }, neighbours, {}, reconstruction);
  }
  const double perValue =
    static_cast<double>(coder.StateBytes()) / static_cast<double>(tuples * components);
  std::cout << "float32 field coder state: " << perValue << " bytes a value\n";
  // The frames as doubles took 148.4 bytes a value (16 frames and the zeros before the first at
  // 8 bytes, the last residuals, the models); as floats 80.6.
  AOC_CHECK_MSG(perValue < 100.0,
    "the float32 field history takes " + std::to_string(perValue) + " bytes a value");
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestFieldRecurrences DATA_FOLDER\n";
    return 2;
  }
  TestFloat32HistoryMemory();
  TestVibrationsFollowTheirRecurrences();
  TestBeamFields(argv[1]);
  return aoctest::Finish("TestFieldRecurrences");
}
