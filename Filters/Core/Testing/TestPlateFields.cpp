// The fields of a real finite-element simulation (skfem_plate_impact: a plate struck at a corner,
// vibrating) through the codec at relative bounds 1e-2 to 1e-5 and lossless (and at 1e-3 in the
// paper mode): every value within its bound in every frame and component (lossless: bit for
// bit), the decoder equal to the encoder. Prints the bytes of each field, the figures compared with
// SZ3 in the benchmark notes. Skips, saying why, when the shared data are absent.
#include "AocTestSupport.h"
#include "FieldTestSupport.h"
#include "NpzArchive.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

/// $AOC_SHARED_DATA, else the folder ctest passes (the shared data beside the repository).
std::filesystem::path SharedDataFolder(const char* given)
{
  if (const char* configured = std::getenv("AOC_SHARED_DATA"))
  {
    return configured;
  }
  return given;
}

struct Plate
{
  aoc::Topology Mesh;
  std::vector<std::vector<float>> Positions;
  std::vector<aoc::AttributeSet> Fields;
};

/// The first `frameLimit` frames of the plate.
Plate ReadPlate(const std::filesystem::path& path, std::size_t frameLimit)
{
  aoctree::NpzReader archive(path.string());
  Plate plate;
  const std::vector<std::int64_t> faces = archive.ReadIntegerArray("faces");
  plate.Mesh.Polys = aoc::UniformCells(aoc::NarrowCellValues(faces, "faces"), 3);
  const aoctree::NpyHeader header = archive.OpenArray("positions");
  const std::size_t frames = std::min<std::size_t>(header.Shape[0], frameLimit),
                    points = header.Shape[1];
  plate.Mesh.NumberOfPoints = points;
  plate.Positions.assign(frames, std::vector<float>(3 * points));
  for (std::vector<float>& frame : plate.Positions)
  {
    archive.Read(frame.data(), frame.size() * sizeof(float));
  }
  plate.Fields.resize(frames);
  for (const std::string name : { "displacement", "displacement_magnitude", "von_mises" })
  {
    const aoctree::NpyHeader field = archive.OpenArray("point_" + name);
    const std::uint32_t components = field.Shape.size() == 3 ? field.Shape[2] : 1;
    for (aoc::AttributeSet& set : plate.Fields)
    {
      std::vector<float> values(points * components);
      archive.Read(values.data(), values.size() * sizeof(float));
      set.Arrays.push_back(aoctest::MakeArray(
        name, aoc::ArrayLocation::Point, aoc::ValueType::Float32, components, values));
    }
  }
  return plate;
}

void CodePlate(const Plate& plate,
  const aoc::FieldSettings& fields,
  const std::string& label,
  aoc::CodingMode mode = aoc::CodingMode::Predictive)
{
  aoc::CodecParameters parameters;
  parameters.Mode = mode;
  parameters.Fields = fields;
  aoc::FrameEncoder encoder(parameters);
  aoc::FrameDecoder decoder(parameters);
  aoctest::FieldGuarantee guarantee(fields);
  std::vector<std::size_t> bytes(plate.Fields[0].Arrays.size(), 0);
  std::size_t positionBytes = 0, total = 0;
  double encodeSeconds = 0.0, decodeSeconds = 0.0;
  for (std::size_t f = 0; f < plate.Positions.size(); ++f)
  {
    aoc::FrameStatistics statistics;
    const auto start = std::chrono::steady_clock::now();
    const std::vector<std::uint8_t> packet =
      encoder.Encode(plate.Positions[f].data(), plate.Mesh, plate.Fields[f], false, &statistics);
    const auto encoded = std::chrono::steady_clock::now();
    decoder.Decode(packet.data(), packet.size());
    const auto decoded = std::chrono::steady_clock::now();
    encodeSeconds += std::chrono::duration<double>(encoded - start).count();
    decodeSeconds += std::chrono::duration<double>(decoded - encoded).count();
    AOC_CHECK_MSG(decoder.Attributes() == encoder.ReconstructedAttributes(),
      label + " frame " + std::to_string(f) + ": the decoder differs from the encoder");
    const std::string broken =
      guarantee.Check(plate.Fields[f], decoder.Attributes(), static_cast<int>(f));
    AOC_CHECK_MSG(broken.empty(), label + " " + broken);
    for (std::size_t a = 0; a < bytes.size(); ++a)
    {
      bytes[a] += statistics.Arrays[a].Bytes;
    }
    positionBytes += statistics.PositionBytes;
    total += packet.size();
  }
  std::size_t fieldBytes = 0;
  std::cout << std::setw(10) << label;
  for (std::size_t a = 0; a < bytes.size(); ++a)
  {
    std::cout << "  " << plate.Fields[0].Arrays[a].Name << " " << bytes[a];
    fieldBytes += bytes[a];
  }
  std::cout << "  fields " << fieldBytes << "  positions " << positionBytes << "  packets " << total
            << "  worst error/bound " << std::setprecision(4) << guarantee.WorstRatio()
            << "  field+position encode " << encodeSeconds << " s, decode " << decodeSeconds
            << " s\n";
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestPlateFields SHARED_DATA_FOLDER [--sweep]\n";
    return 2;
  }
  const std::filesystem::path path =
    SharedDataFolder(argv[1]) / "skfem_plate_impact" / "skfem_plate_impact.npz";
  if (!std::filesystem::exists(path))
  {
    std::cout << "skipping the plate's fields: " << path << " is absent\n";
    return 0;
  }
  // The full sequence and bounds on request (the benchmark figures); the test itself codes the
  // first 60 frames (the strike and the first swings) at two bounds and lossless.
  const bool sweep = argc > 2 && std::string(argv[2]) == "--sweep";
  const Plate plate = ReadPlate(path, sweep ? SIZE_MAX : 60);
  const std::vector<double> bounds =
    sweep ? std::vector<double>{ 1e-2, 1e-3, 1e-4, 1e-5 } : std::vector<double>{ 1e-3, 1e-5 };
  for (const double bound : bounds)
  {
    aoc::FieldSettings fields;
    fields.FieldError = bound;
    std::ostringstream label;
    label << "rel " << bound;
    CodePlate(plate, fields, label.str());
  }
  // The arrays' coding does not depend on the points' mode; the paper mode's frames carry them too.
  aoc::FieldSettings paper;
  paper.FieldError = 1e-3;
  CodePlate(plate, paper, "paper 0.001", aoc::CodingMode::Paper);
  aoc::FieldSettings lossless;
  for (const std::string name : { "displacement", "displacement_magnitude", "von_mises" })
  {
    lossless.Overrides[name] = { aoc::ArrayBound::Kind::Lossless, 0.0 };
  }
  CodePlate(plate, lossless, "lossless");
  return aoctest::Finish("TestPlateFields");
}
