// Guards the .aoc format against silent changes. Data/ holds golden files written by an earlier
// build (golden-vMAJOR.MINOR-MODE.aoc) and, per format version, a manifest
// (golden-vMAJOR.MINOR.txt) of what they decode to: the header, then per frame its time, kind,
// sizes and a hash of the decoded points, cells and arrays. The test decodes every file a manifest
// lists and compares the report line by line, so a codec change that makes an existing file decode
// differently fails here even when every round-trip test still passes.
//
//   TestGoldenFile DATA_FOLDER               check every manifest in DATA_FOLDER
//   TestGoldenFile DATA_FOLDER --regenerate  rewrite the golden files of the current format version
//
// Regeneration (Scripts/regenerate-golden.sh) is for deliberate format changes only: it rewrites
// the current version's files, drops those of other major versions (which the reader refuses)
// and keeps those of older minor versions of the current major, which must still decode as their
// manifest says.
#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"

#include "AocTestSupport.h"
#include "FieldTestSupport.h"
#include "UnstructuredGrids.h"

#include <algorithm>
#include <cinttypes>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace
{

const char* const RegenerateCommand = "bash Scripts/regenerate-golden.sh";

std::string CurrentVersion()
{
  return std::to_string(aoc::FormatMajorVersion) + "." + std::to_string(aoc::FormatMinorVersion);
}

std::string ManifestName(const std::string& version)
{
  return "golden-v" + version + ".txt";
}

/// 64-bit FNV-1a over explicitly little-endian values, so the hash is the same on any machine.
class Fnv1a64
{
public:
  void Unsigned(std::uint64_t value, int bytes)
  {
    for (int i = 0; i < bytes; ++i)
    {
      this->State = (this->State ^ ((value >> (8 * i)) & 0xff)) * 0x100000001b3ULL;
    }
  }
  void Float(float value)
  {
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof(bits));
    this->Unsigned(bits, 4);
  }
  void Cells(const aoc::CellArray& cells)
  {
    this->Unsigned(cells.Offsets.size(), 8);
    for (std::int64_t offset : cells.Offsets)
    {
      this->Unsigned(static_cast<std::uint64_t>(offset), 8);
    }
    this->Unsigned(cells.Connectivity.size(), 8);
    for (std::int64_t id : cells.Connectivity)
    {
      this->Unsigned(static_cast<std::uint64_t>(id), 8);
    }
  }
  void Bytes(const void* data, std::size_t size)
  {
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    for (std::size_t i = 0; i < size; ++i)
    {
      this->Unsigned(bytes[i], 1);
    }
  }
  void Text(const std::string& text)
  {
    this->Unsigned(text.size(), 8);
    this->Bytes(text.data(), text.size());
  }
  /// Everything a decoder gives back of an array: its description and its values' bytes (the
  /// values are stored little-endian in the codec, as the file holds them).
  void Array(const aoc::DataArray& array)
  {
    this->Text(array.Name);
    this->Unsigned(static_cast<std::uint64_t>(array.Location), 1);
    this->Unsigned(static_cast<std::uint64_t>(array.Type), 1);
    this->Unsigned(static_cast<std::uint64_t>(array.SourceType), 4);
    this->Unsigned(array.Components, 4);
    this->Unsigned(array.Tuples, 8);
    this->Unsigned(array.Roles, 4);
    this->Unsigned(array.ComponentNames.size(), 8);
    for (const std::string& name : array.ComponentNames)
    {
      this->Text(name);
    }
    this->Unsigned(array.Values.size(), 8);
    this->Bytes(array.Values.data(), array.Values.size());
    this->Unsigned(array.Strings.size(), 8);
    for (const std::string& text : array.Strings)
    {
      this->Text(text);
    }
  }
  std::uint64_t Value() const { return this->State; }

private:
  std::uint64_t State = 0xcbf29ce484222325ULL;
};

/// The hash of one decoded frame: point count, float32 coordinates, then the four cell arrays
/// (offsets and connectivity) in the order verts, lines, polys, strips, and for an unstructured
/// grid its cells, cell types and polyhedron face streams.
std::uint64_t FrameHash(const std::vector<float>& positions, const aoc::Topology& topology)
{
  Fnv1a64 hash;
  hash.Unsigned(topology.NumberOfPoints, 8);
  for (float coordinate : positions)
  {
    hash.Float(coordinate);
  }
  for (const aoc::CellArray* cells :
    { &topology.Verts, &topology.Lines, &topology.Polys, &topology.Strips })
  {
    hash.Cells(*cells);
  }
  if (topology.Kind == aoc::MeshKind::UnstructuredGrid)
  {
    hash.Cells(topology.Cells);
    hash.Bytes(topology.CellTypes.data(), topology.CellTypes.size());
    hash.Cells(topology.PolyhedronFaces);
  }
  return hash.Value();
}

std::uint64_t ArraysHash(const aoc::AttributeSet& attributes)
{
  Fnv1a64 hash;
  for (const aoc::DataArray& array : attributes.Arrays)
  {
    hash.Array(array);
  }
  return hash.Value();
}

std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Format(const char* format, ...)
{
  char text[512];
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(text, sizeof(text), format, arguments);
  va_end(arguments);
  return text;
}

std::string FrameLine(const std::string& name,
  std::size_t frame,
  const aoc::FrameRecord& record,
  const std::vector<float>& positions,
  const aoc::Topology& topology,
  const aoc::AttributeSet& attributes)
{
  const std::size_t cells = topology.Verts.NumberOfCells() + topology.Lines.NumberOfCells() +
    topology.Polys.NumberOfCells() + topology.Strips.NumberOfCells() +
    topology.Cells.NumberOfCells();
  std::string line = Format("%s frame %zu: time %.17g, %s, %" PRIu32 " bytes, %" PRIu64
                            " points, %zu cells, fnv1a64 %016" PRIx64,
    name.c_str(),
    frame,
    record.Time,
    record.Intra ? "intra" : "predicted",
    record.Size,
    topology.NumberOfPoints,
    cells,
    FrameHash(positions, topology));
  if (!attributes.Arrays.empty())
  {
    line +=
      Format(", %zu arrays fnv1a64 %016" PRIx64, attributes.Arrays.size(), ArraysHash(attributes));
  }
  return line;
}

/// What the golden file `name` in `folder` decodes to, one line for the header and one per frame.
/// Any CodecError becomes a line of the report, so it shows up as the first difference.
std::vector<std::string> DecodeReport(const std::string& folder, const std::string& name)
{
  std::vector<std::string> report;
  try
  {
    aoc::FileReader reader;
    reader.Open(folder + "/" + name);
    const aoc::CodecParameters& parameters = reader.Parameters();
    report.push_back(Format("%s: format %u.%u, mode %d, maximum error %.17g, %d bits, "
                            "keyframe interval %d, %zu frames%s%s",
      name.c_str(),
      reader.MajorVersion(),
      reader.MinorVersion(),
      static_cast<int>(parameters.Mode),
      parameters.MaximumError,
      parameters.QuantizationBits,
      parameters.KeyframeInterval,
      reader.NumberOfFrames(),
      reader.Damage().empty() ? "" : ", ",
      reader.Damage().c_str()));
    aoc::FrameDecoder decoder(parameters);
    for (std::size_t frame = 0; frame < reader.NumberOfFrames(); ++frame)
    {
      const std::vector<std::uint8_t> packet = reader.ReadPacket(frame);
      const std::vector<float>& positions = decoder.Decode(packet.data(), packet.size());
      report.push_back(FrameLine(name,
        frame,
        reader.Frame(frame),
        positions,
        decoder.CurrentTopology(),
        decoder.Attributes()));
    }
  }
  catch (const aoc::CodecError& error)
  {
    report.push_back(name + ": " + error.what());
  }
  return report;
}

// ---- The golden sequence --------------------------------------------------------------------
// Built with + - * / only (no libm), so regenerating gives the same bytes on any machine.

constexpr int GridColumns = 12, GridRows = 8, RibbonPoints = 8, TailPoints = 5, LoosePoints = 3;

/// A grid of quads and triangles, a triangle-strip ribbon, a polyline, a 2-point line and vertex
/// cells (one of them a poly-vertex). `withExtraTriangle` adds one triangle: the topology change
/// that forces an intra frame.
aoc::Topology GoldenTopology(bool withExtraTriangle)
{
  aoc::Topology topology;
  topology.NumberOfPoints = GridColumns * GridRows + RibbonPoints + TailPoints + LoosePoints;
  auto addCell = [](aoc::CellArray& cells, std::initializer_list<aoc::CellArray::Value> ids)
  {
    cells.Connectivity.insert(cells.Connectivity.end(), ids);
    cells.Offsets.push_back(static_cast<aoc::CellArray::Value>(cells.Connectivity.size()));
  };
  for (int row = 0; row + 1 < GridRows; ++row)
  {
    for (int column = 0; column + 1 < GridColumns; ++column)
    {
      const aoc::CellArray::Value a = row * GridColumns + column, b = a + 1,
                                  c = a + GridColumns + 1, d = a + GridColumns;
      if (row == 0)
      {
        addCell(topology.Polys, { a, b, c });
        addCell(topology.Polys, { a, c, d });
      }
      else
      {
        addCell(topology.Polys, { a, b, c, d });
      }
    }
  }
  if (withExtraTriangle)
  {
    addCell(topology.Polys, { 0, GridColumns * GridRows - 1, GridColumns - 1 });
  }
  const std::int64_t ribbon = GridColumns * GridRows, tail = ribbon + RibbonPoints,
                     loose = tail + TailPoints;
  addCell(topology.Strips,
    { ribbon, ribbon + 1, ribbon + 2, ribbon + 3, ribbon + 4, ribbon + 5, ribbon + 6, ribbon + 7 });
  addCell(topology.Lines, { tail, tail + 1, tail + 2, tail + 3, tail + 4 });
  addCell(topology.Lines, { GridColumns - 1, ribbon });
  addCell(topology.Verts, { loose });
  addCell(topology.Verts, { loose + 1, loose + 2 });
  return topology;
}

constexpr int GoldenFrames = 12, LastMovingFrame = 9;

/// Frame f: everything drifts and turns (rational rotation) faster than the error bound, the grid
/// waves, the ribbon shears, the tail swings, and one loose point jumps far away at frame 5
/// (forcing corrections and escapes); the frames after LastMovingFrame repeat it (still frames).
std::vector<float> GoldenFrame(int frame, const aoc::Topology& topology)
{
  const int f = std::min(frame, LastMovingFrame);
  const double t = f / 8.0;
  const double u = 0.3 * t;
  const double cosine = (1 - u * u) / (1 + u * u), sine = 2 * u / (1 + u * u);
  std::vector<float> positions;
  auto add = [&](double x, double y, double z)
  {
    positions.push_back(static_cast<float>(cosine * x - sine * y + 1.5 * f));
    positions.push_back(static_cast<float>(sine * x + cosine * y));
    positions.push_back(static_cast<float>(z));
  };
  for (int row = 0; row < GridRows; ++row)
  {
    for (int column = 0; column < GridColumns; ++column)
    {
      const double x = column, y = row;
      add(x, y, t * x * (x - GridColumns) * (1 + 0.1 * y) / 8);
    }
  }
  for (int i = 0; i < RibbonPoints; ++i)
  {
    add(GridColumns + 1 + i / 2 + 0.5 * t * (i % 2), 1 + 2 * (i % 2) + t * i / 4, 0.25 * t * i);
  }
  for (int i = 0; i < TailPoints; ++i)
  {
    add(-1 - i * (1 - 0.2 * t * t), 2 + 0.3 * t * i * i, -0.5 * i);
  }
  add(3, -2, f == 5 ? 40.0 : 1 + t);
  add(-3, GridRows + 1, 0.5 * t);
  add(GridColumns + 3, GridRows + 2 - t, 2);
  if (positions.size() != 3 * topology.NumberOfPoints)
  {
    std::abort();
  }
  return positions;
}

/// Times are 0.25 apart except for one pause before frame 5 (an explicitly stored time value).
double GoldenTime(int f)
{
  return 0.25 * f + (f >= 5 ? 1.0 : 0.0);
}

// ---- The golden grid: an unstructured grid with arrays of every kind -------------------------

constexpr int GridCellsX = 3, GridCellsY = 2, GridCellsZ = 2, GridFrames = 7, DamageFrame = 5;

/// Hexahedra of a 4 x 3 x 3 lattice and one tetrahedron over four of its corners.
aoc::Topology GoldenGridTopology()
{
  aoc::Topology topology = aoctest::HexBlock(GridCellsX, GridCellsY, GridCellsZ);
  aoctest::AddCell(topology, 10, { 0, 1, GridCellsX + 1, (GridCellsX + 1) * (GridCellsY + 1) });
  return topology;
}

/// The lattice place of point p (x fastest), before any motion.
void RestPlace(std::uint64_t p, double& x, double& y, double& z)
{
  x = static_cast<double>(p % (GridCellsX + 1));
  y = static_cast<double>((p / (GridCellsX + 1)) % (GridCellsY + 1));
  z = static_cast<double>(p / ((GridCellsX + 1) * (GridCellsY + 1)));
}

/// Frame f: the block bends along x and shears in y, faster than the error bound.
std::vector<float> GoldenGridFrame(int f, const aoc::Topology& topology)
{
  std::vector<float> positions;
  for (std::uint64_t p = 0; p < topology.NumberOfPoints; ++p)
  {
    double x, y, z;
    RestPlace(p, x, y, z);
    positions.push_back(static_cast<float>(x + 0.01 * f * y));
    positions.push_back(static_cast<float>(y + 0.02 * f * x * x / 3));
    positions.push_back(static_cast<float>(z + 0.05 * f * x));
  }
  return positions;
}

/// What a solver writes beside the grid: a displacement (the default relative bound), a
/// temperature with NaN and infinity values (an absolute bound), a stress kept lossless, an
/// unchanging material id, a step counter and a label; from DamageFrame on a damage array too
/// (a change of arrays: an intra frame).
aoc::AttributeSet GoldenGridArrays(int f, const aoc::Topology& topology, const float* positions)
{
  using aoc::ArrayLocation;
  using aoc::ValueType;
  const std::uint64_t points = topology.NumberOfPoints;
  const std::size_t cells = topology.Cells.NumberOfCells();
  std::vector<float> displacement, damage;
  std::vector<double> temperature;
  for (std::uint64_t p = 0; p < points; ++p)
  {
    double x, y, z;
    RestPlace(p, x, y, z);
    displacement.push_back(static_cast<float>(positions[3 * p] - x));
    displacement.push_back(static_cast<float>(positions[3 * p + 1] - y));
    displacement.push_back(static_cast<float>(positions[3 * p + 2] - z));
    temperature.push_back(p == 5 ? std::numeric_limits<double>::quiet_NaN()
        : p == 7                 ? std::numeric_limits<double>::infinity()
                                 : 20 + 0.5 * f * x + y / 3);
    damage.push_back(static_cast<float>(f * x * z / 40));
  }
  std::vector<float> stress;
  std::vector<std::int32_t> material;
  for (std::size_t c = 0; c < cells; ++c)
  {
    stress.push_back(static_cast<float>(f * (c % 5 + 1)) / 7);
    material.push_back(c < cells / 2 ? 1 : 2);
  }
  aoc::AttributeSet attributes;
  attributes.Arrays.push_back(
    aoctest::MakeArray("displacement", ArrayLocation::Point, ValueType::Float32, 3, displacement));
  attributes.Arrays.back().ComponentNames = { "dx", "dy", "dz" };
  attributes.Arrays.back().Roles = aoc::ArrayRole::Vectors;
  attributes.Arrays.push_back(
    aoctest::MakeArray("temperature", ArrayLocation::Point, ValueType::Float64, 1, temperature));
  attributes.Arrays.back().Roles = aoc::ArrayRole::Scalars;
  attributes.Arrays.push_back(
    aoctest::MakeArray("stress", ArrayLocation::Cell, ValueType::Float32, 1, stress));
  attributes.Arrays.push_back(
    aoctest::MakeArray("material", ArrayLocation::Cell, ValueType::Int32, 1, material));
  attributes.Arrays.push_back(aoctest::MakeArray(
    "step", ArrayLocation::Field, ValueType::Int64, 1, std::vector<std::int64_t>{ f }));
  aoc::DataArray label;
  label.Name = "label";
  label.Location = ArrayLocation::Field;
  label.Type = ValueType::String;
  label.Tuples = 1;
  label.Strings = { f < 3 ? "loading" : "ringing" };
  attributes.Arrays.push_back(label);
  if (f >= DamageFrame)
  {
    attributes.Arrays.push_back(
      aoctest::MakeArray("damage", ArrayLocation::Point, ValueType::Float32, 1, damage));
  }
  return attributes;
}

struct GoldenVariant
{
  const char* Name;
  aoc::CodecParameters Parameters;
  bool Grid;
};

std::vector<GoldenVariant> GoldenVariants()
{
  aoc::CodecParameters predictive;
  predictive.Mode = aoc::CodingMode::Predictive;
  predictive.MaximumError = 0.01;
  predictive.KeyframeInterval = 4;
  predictive.Threads = 1;
  aoc::CodecParameters paper = predictive;
  paper.Mode = aoc::CodingMode::Paper;
  paper.MaximumError = 0.005;
  paper.QuantizationBits = 12;
  aoc::CodecParameters grid = predictive;
  grid.MaximumError = 0.001;
  grid.Fields.Overrides["temperature"] = { aoc::ArrayBound::Kind::Absolute, 0.01 };
  grid.Fields.Overrides["stress"] = { aoc::ArrayBound::Kind::Lossless, 0.0 };
  return {
    { "predictive", predictive, false }, { "paper", paper, false }, { "grid-arrays", grid, true }
  };
}

/// Encodes a golden sequence into `path`; checks on the way that the decoder reproduces the
/// encoder's reconstruction, so a manifest is never written for a broken file.
void WriteGoldenFile(const std::string& path, const GoldenVariant& variant)
{
  const aoc::CodecParameters& parameters = variant.Parameters;
  aoc::FrameEncoder encoder(parameters);
  aoc::FrameDecoder decoder(parameters);
  aoc::FileWriter writer;
  writer.Open(path, parameters);
  const int frames = variant.Grid ? GridFrames : GoldenFrames;
  for (int f = 0; f < frames; ++f)
  {
    const aoc::Topology topology = variant.Grid ? GoldenGridTopology() : GoldenTopology(f >= 6);
    const std::vector<float> positions =
      variant.Grid ? GoldenGridFrame(f, topology) : GoldenFrame(f, topology);
    const aoc::AttributeSet attributes =
      variant.Grid ? GoldenGridArrays(f, topology, positions.data()) : aoc::AttributeSet();
    const bool keyframe = f % parameters.KeyframeInterval == 0;
    aoc::FrameStatistics statistics;
    const std::vector<std::uint8_t> packet =
      encoder.Encode(positions.data(), topology, attributes, keyframe, &statistics);
    const std::vector<float>& decoded = decoder.Decode(packet.data(), packet.size());
    AOC_CHECK_MSG(decoded == encoder.Reconstruction() && decoder.CurrentTopology() == topology &&
        decoder.Attributes() == encoder.ReconstructedAttributes(),
      "frame " + std::to_string(f) + " of " + path);
    writer.WriteFrame(GoldenTime(f), packet, statistics.Intra);
  }
  writer.Commit();
}

/// The golden manifests in `folder` and the version each one is for ("2.0").
std::vector<std::pair<std::string, std::string>> Manifests(const std::string& folder)
{
  static const std::regex pattern(R"(golden-v(\d+\.\d+)\.txt)");
  std::vector<std::pair<std::string, std::string>> manifests;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
  {
    const std::string name = entry.path().filename().string();
    std::smatch match;
    if (std::regex_match(name, match, pattern))
    {
      manifests.emplace_back(name, match[1]);
    }
  }
  std::sort(manifests.begin(), manifests.end());
  return manifests;
}

/// The golden file names a manifest lists, in order (from its header lines).
std::vector<std::string> ListedFiles(const std::vector<std::string>& lines)
{
  static const std::regex header(R"((golden-v[^ :]+\.aoc): format .*)");
  std::vector<std::string> names;
  for (const std::string& line : lines)
  {
    std::smatch match;
    if (std::regex_match(line, match, header))
    {
      names.push_back(match[1]);
    }
  }
  return names;
}

std::vector<std::string> ReadLines(const std::string& path)
{
  std::vector<std::string> lines;
  std::ifstream stream(path);
  for (std::string line; std::getline(stream, line);)
  {
    if (!line.empty() && line[0] != '#')
    {
      lines.push_back(line);
    }
  }
  return lines;
}

int Regenerate(const std::string& folder)
{
  const std::string major = std::to_string(aoc::FormatMajorVersion);
  for (const auto& [manifest, version] : Manifests(folder))
  {
    if (version.substr(0, version.find('.')) == major && version != CurrentVersion())
    {
      std::cout << "kept " << manifest << " (an older minor version: must still decode alike)\n";
      continue;
    }
    for (const std::string& name : ListedFiles(ReadLines(folder + "/" + manifest)))
    {
      std::filesystem::remove(folder + "/" + name);
    }
    std::filesystem::remove(folder + "/" + manifest);
    std::cout << "removed " << manifest << " and its files\n";
  }
  const std::string manifestPath = folder + "/" + ManifestName(CurrentVersion());
  std::ofstream manifest(manifestPath);
  manifest << "# What the golden files of format " << CurrentVersion()
           << " decode to; checked by Filters/Core/Testing/TestGoldenFile.cpp.\n"
           << "# Written by " << RegenerateCommand << " (deliberate format changes only).\n";
  for (const GoldenVariant& variant : GoldenVariants())
  {
    const std::string name = "golden-v" + CurrentVersion() + "-" + variant.Name + ".aoc";
    WriteGoldenFile(folder + "/" + name, variant);
    for (const std::string& line : DecodeReport(folder, name))
    {
      manifest << line << "\n";
    }
    std::cout << "wrote " << name << " (" << std::filesystem::file_size(folder + "/" + name)
              << " bytes)\n";
  }
  std::cout << "wrote " << manifestPath << "\n";
  return aoctest::Finish("TestGoldenFile --regenerate");
}

int Check(const std::string& folder)
{
  const auto manifests = Manifests(folder);
  bool currentVersionCovered = false;
  for (const auto& [manifest, version] : manifests)
  {
    currentVersionCovered = currentVersionCovered || version == CurrentVersion();
    const std::vector<std::string> expected = ReadLines(folder + "/" + manifest);
    const std::vector<std::string> names = ListedFiles(expected);
    AOC_CHECK_MSG(!names.empty(), manifest + " lists no golden file");
    std::vector<std::string> actual;
    for (const std::string& name : names)
    {
      const std::vector<std::string> report = DecodeReport(folder, name);
      actual.insert(actual.end(), report.begin(), report.end());
    }
    std::size_t line = 0;
    while (line < expected.size() && line < actual.size() && expected[line] == actual[line])
    {
      ++line;
    }
    if (!AOC_CHECK_MSG(line == expected.size() && line == actual.size(),
          "the golden files of " + manifest + " decode differently"))
    {
      std::cerr << "  expected: " << (line < expected.size() ? expected[line] : "(end)") << "\n"
                << "  decoded:  " << (line < actual.size() ? actual[line] : "(end)") << "\n"
                << "The format changed: bump the version (Docs/FORMAT.md, "
                   "Filters/Core/AffineOctreeContainer.h) and regenerate with "
                << RegenerateCommand << "\n";
    }
    else
    {
      std::cout << manifest << ": " << names.size() << " golden files, " << line
                << " lines decode as recorded\n";
    }
  }
  AOC_CHECK_MSG(currentVersionCovered,
    "no " + ManifestName(CurrentVersion()) + " in " + folder +
      ": the format version changed; regenerate with " + RegenerateCommand);
  return aoctest::Finish("TestGoldenFile");
}

} // namespace

int main(int argc, char* argv[])
{
  const bool regenerate = argc == 3 && std::string(argv[2]) == "--regenerate";
  if (argc != 2 && !regenerate)
  {
    std::cerr << "usage: " << argv[0] << " DATA_FOLDER [--regenerate]\n";
    return 2;
  }
  try
  {
    return regenerate ? Regenerate(argv[1]) : Check(argv[1]);
  }
  catch (const std::exception& error)
  {
    std::cerr << "TestGoldenFile: " << error.what() << "\n";
    return EXIT_FAILURE;
  }
}
