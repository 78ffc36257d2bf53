// aoctree: encode animated meshes to .aoc files, decode them back, and describe them.
#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"
#include "ArrayReport.h"
#include "FileInfo.h"
#include "JsonWriter.h"
#include "MeshSequence.h"
#include "PartsCommand.h"
#include "PieceIndex.h"
#include "ProgressMeter.h"
#include "SequenceFile.h"

#include <sys/resource.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using aoc::JsonWriter;

namespace
{
const char* const Usage =
  "usage:\n"
  "  aoctree encode INPUT OUTPUT.aoc [--max-error ME | --lossless] [--bits K]\n"
  "                 [--keyframe-interval N] [--frames N] [--mode predictive|paper]\n"
  "                 [--threads N] [--force] [--stats-json FILE] [--repeat R] [--quiet]\n"
  "                 [--field-error REL] [--array-error NAME=ABS]... [--lossless-array NAME]...\n"
  "                 [--drop-array NAME]...\n"
  "      --max-error ME: fraction of the root cube, 1e-6 to 1; 0 (or --lossless) keeps every\n"
  "             float bit for bit (predictive mode)\n"
  "      INPUT: .npz (positions [F,V,3], faces [T,3] or an unstructured grid's offsets,\n"
  "             connectivity and types; point_NAME / cell_NAME / field_NAME arrays [F,N] or\n"
  "             [F,N,C]), .pvd of .vtp/.vtu, a series pattern (mesh_%04d.vtu), a folder or a\n"
  "             quoted glob of numbered .vtp/.vtu/.vtk/.obj/.ply files; .npz arrays of any\n"
  "             dtype and byte order, C or Fortran order, stored or compressed, ZIP64\n"
  "      A multi-part .pvd (several DataSets a time step, with part=) gives a piece index\n"
  "             OUTPUT.aoc and one .aoc per part in the folder of the same name beside it\n"
  "      Every point, cell and field array is encoded: integer, bit and string arrays\n"
  "             exactly, float arrays within a bound per value:\n"
  "      --field-error REL: default bound of float arrays, a fraction of each component's\n"
  "             range over the frames coded so far (default 1e-3)\n"
  "      --array-error NAME=ABS: array NAME within ABS (its own units) instead\n"
  "      --lossless-array NAME: array NAME bit for bit\n"
  "      --drop-array NAME: leave array NAME out (with a warning); an array of a type the\n"
  "             codec cannot take is an error naming it unless it is dropped\n"
  "      --mode predictive (default): position-space quantization tied to ME, predicted\n"
  "             per-cluster affine motion, lossy intra frames (within ME of their own cube);\n"
  "             paper: Wang & DeSouza as published (--bits applies), lossless intra frames\n"
  "  aoctree decode INPUT.aoc OUTPUT.(pvd|npz) [--threads N] [--force] [--stats-json FILE]\n"
  "                 [--repeat R] [--compress] [--quiet]\n"
  "      .pvd: a folder of .vtp (.vtu for unstructured grids) files beside it (raw appended\n"
  "             binary), written in parallel; .npz: the input layout, every array included\n"
  "      --compress: deflated .npz members (numpy.savez_compressed); default stored (savez)\n"
  "      of a piece index: a multi-part .pvd, piece K's frames as part K in OUTPUT/OUTPUT_K/\n"
  "             (--stats-json FILE: FILE_partK per piece)\n"
  "  aoctree info INPUT.aoc [--quiet]   (of a piece index: its pieces)\n"
  "      a JSON report: parameters, sizes, the bytes of the points, the connectivity and each\n"
  "             array, and per array its bound, bytes and ratio\n"
  "  --threads N: threads per frame, 0 = all hardware threads (default), 1 = single thread;\n"
  "             the output is the same whatever N\n"
  "  --quiet: no progress line (it is shown only when stderr is a terminal)\n"
  "  Outputs get the permissions of an ordinary file write under the umask. They are written\n"
  "  to OUTPUT.part-PID.HOST-XXXXXX temporaries, removed on failure, SIGINT, SIGTERM and SIGHUP;\n"
  "  the next run to the same OUTPUT removes those of processes of this machine that are gone.\n";

/// Bad command lines: reported with the usage text and exit status 2.
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct Options
{
  std::vector<std::string> Positional;
  aoc::CodecParameters Parameters;
  std::size_t Frames = 0; // 0 = all
  bool Force = false;
  bool Quiet = false;
  bool Compress = false;
  std::string StatsJson;
  int Repeat = 1;
  aoctree::SourceOptions Source;
};

double ParseNumber(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
  {
    throw UsageError(option + ": '" + text + "' is not a number");
  }
  return value;
}

long ParseInteger(const std::string& option, const std::string& text, long minimum, long maximum)
{
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0')
  {
    throw UsageError(option + ": '" + text + "' is not an integer");
  }
  if (value < minimum || value > maximum)
  {
    throw UsageError(option + ": " + text + " is out of range [" + std::to_string(minimum) + ", " +
      std::to_string(maximum) + "]");
  }
  return value;
}

aoc::CodingMode ParseMode(const std::string& text)
{
  for (int mode = 0; mode < aoc::NumberOfCodingModes; ++mode)
  {
    if (text == aoc::CodingModeName(static_cast<aoc::CodingMode>(mode)))
    {
      return static_cast<aoc::CodingMode>(mode);
    }
  }
  throw UsageError("--mode: '" + text + "' is not a coding mode (paper or predictive)");
}

/// --field-error, --array-error, --lossless-array and --drop-array. An array may be named by one
/// of the last three only, so that no option silently overrides another.
void ParseArrayOption(const std::string& option, const std::string& value, Options& options)
{
  aoc::FieldSettings& fields = options.Parameters.Fields;
  if (option == "--field-error")
  {
    fields.FieldError = ParseNumber(option, value);
    if (fields.FieldError <= 0.0 || fields.FieldError >= 1.0)
    {
      throw UsageError(option + ": " + value +
        " is out of range (0, 1) (a fraction of each component's range: 1e-3 is 0.1%)");
    }
    return;
  }
  std::string name = value;
  aoc::ArrayBound bound;
  if (option == "--array-error")
  {
    const std::size_t equals = value.rfind('=');
    if (equals == std::string::npos || equals == 0)
    {
      throw UsageError(option + ": '" + value + "' is not NAME=ABS");
    }
    name = value.substr(0, equals);
    bound.Type = aoc::ArrayBound::Kind::Absolute;
    bound.Value = ParseNumber(option, value.substr(equals + 1));
    if (bound.Value <= 0.0)
    {
      throw UsageError(option + ": the bound of '" + name +
        "' must be positive (use --lossless-array " + name + " for exact values)");
    }
  }
  else if (option == "--lossless-array")
  {
    bound.Type = aoc::ArrayBound::Kind::Lossless;
    bound.Value = 0.0;
  }
  if (name.empty())
  {
    throw UsageError(option + " needs an array name");
  }
  if (fields.Overrides.count(name) || options.Source.DroppedArrays.count(name))
  {
    throw UsageError(option + ": array '" + name +
      "' is named twice by --array-error, --lossless-array or --drop-array");
  }
  if (option == "--drop-array")
  {
    options.Source.DroppedArrays.insert(name);
    return;
  }
  fields.Overrides[name] = bound;
}

/// `allowed` lists the options the subcommand takes; anything else is a usage error.
Options ParseOptions(int argc, char** argv, const std::vector<std::string>& allowed)
{
  Options options;
  for (int i = 2; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument.size() < 2 || argument.compare(0, 2, "--") != 0)
    {
      options.Positional.push_back(argument);
      continue;
    }
    if (std::find(allowed.begin(), allowed.end(), argument) == allowed.end())
    {
      throw UsageError("unknown option " + argument + " for '" + argv[1] + "'");
    }
    if (argument == "--force" || argument == "--quiet" || argument == "--compress")
    {
      (argument == "--force" ? options.Force
                             : (argument == "--quiet" ? options.Quiet : options.Compress)) = true;
      continue;
    }
    if (argument == "--lossless")
    {
      options.Parameters.MaximumError = aoc::CodecParameters::Lossless;
      continue;
    }
    if (i + 1 >= argc)
    {
      throw UsageError(argument + " needs a value");
    }
    const std::string value = argv[++i];
    if (argument == "--max-error")
    {
      const double me = ParseNumber(argument, value);
      if (me != aoc::CodecParameters::Lossless &&
        (me < aoc::CodecParameters::MinimumMaximumError ||
          me > aoc::CodecParameters::MaximumMaximumError))
      {
        throw UsageError(argument + ": " + value + " is out of range [" +
          std::to_string(aoc::CodecParameters::MinimumMaximumError) + ", " +
          std::to_string(aoc::CodecParameters::MaximumMaximumError) +
          "] (a fraction of the root cube: 0.01 is 1%), or 0 for lossless");
      }
      options.Parameters.MaximumError = me;
    }
    else if (argument == "--bits")
    {
      options.Parameters.QuantizationBits = static_cast<int>(ParseInteger(argument,
        value,
        aoc::CodecParameters::MinimumQuantizationBits,
        aoc::CodecParameters::MaximumQuantizationBits));
    }
    else if (argument == "--keyframe-interval")
    {
      options.Parameters.KeyframeInterval =
        static_cast<int>(ParseInteger(argument, value, 0, 1 << 30));
    }
    else if (argument == "--mode")
    {
      options.Parameters.Mode = ParseMode(value);
    }
    else if (argument == "--threads")
    {
      options.Parameters.Threads = static_cast<int>(ParseInteger(argument, value, 0, 4096));
    }
    else if (argument == "--frames")
    {
      options.Frames = static_cast<std::size_t>(ParseInteger(argument, value, 1, 1L << 40));
    }
    else if (argument == "--stats-json")
    {
      options.StatsJson = value;
    }
    else if (argument == "--repeat")
    {
      options.Repeat = static_cast<int>(ParseInteger(argument, value, 1, 1000));
    }
    else
    {
      ParseArrayOption(argument, value, options);
    }
  }
  try
  {
    options.Parameters.Fields.Validate();
    options.Parameters.Validate();
  }
  catch (const aoc::CodecError& error)
  {
    throw UsageError(error.what());
  }
  return options;
}

void RequireExtension(const std::string& path,
  const std::vector<std::string>& extensions,
  const char* role)
{
  const std::string extension = aoctree::ExtensionOf(path);
  if (std::find(extensions.begin(), extensions.end(), extension) == extensions.end())
  {
    std::string list;
    for (const std::string& allowed : extensions)
    {
      list += (list.empty() ? "" : " or ") + allowed;
    }
    throw UsageError(std::string(role) + " '" + path + "' must end in " + list);
  }
}

void RefuseExistingOutput(const std::string& output, bool force)
{
  for (const std::string& path : aoctree::OutputPaths(output))
  {
    std::error_code error;
    if (!force && fs::exists(path, error))
    {
      throw std::runtime_error(path + " already exists; pass --force to overwrite it");
    }
  }
}

long PeakResidentKiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss; // KiB on Linux
}

void WriteTimings(JsonWriter& json,
  const char* name,
  const std::vector<double>& seconds,
  double vertexFrames)
{
  json.Key(std::string(name) + "_seconds").Value(seconds);
  const double median = aoc::Median(seconds);
  json.Key(std::string(name) + "_seconds_median").Value(median);
  json.Key(std::string(name) + "_million_vertex_frames_per_second")
    .Value(median > 0 ? vertexFrames / median / 1e6 : 0.0);
  json.Key("peak_rss_kib").Value(static_cast<double>(PeakResidentKiB()));
}

/// The requested count (0 = all) and the count it stands for on this machine.
void WriteThreads(JsonWriter& json, int threads)
{
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  json.Key("threads_requested").Value(threads);
  json.Key("threads").Value(threads > 0 ? threads : static_cast<int>(hardware));
}

void SaveJson(const std::string& path, const JsonWriter& json)
{
  std::ofstream file(path);
  file << json.Text() << '\n';
  if (!file.flush())
  {
    throw std::runtime_error(path + ": cannot write the statistics file");
  }
}

/// "1 frame x 3030 vertices", "15 frames x 2904-3030 vertices (the count changes)".
std::string FramesAndVertices(std::size_t frames, std::uint64_t fewest, std::uint64_t most)
{
  std::string text =
    std::to_string(frames) + (frames == 1 ? " frame x " : " frames x ") + std::to_string(fewest);
  if (most != fewest)
  {
    text += "-" + std::to_string(most) + " vertices (the count changes)";
  }
  else
  {
    text += most == 1 ? " vertex" : " vertices";
  }
  return text;
}

/// An override or drop for an array the input does not have is most likely a misspelt name.
void WarnUnmatchedOverrides(const aoc::FieldSettings& fields, const aoc::AttributeSet& arrays)
{
  for (const auto& entry : fields.Overrides)
  {
    if (std::none_of(arrays.Arrays.begin(),
          arrays.Arrays.end(),
          [&](const aoc::DataArray& array) { return array.Name == entry.first; }))
    {
      aoctree::Warn("no array named '" + entry.first + "' in the first frame (" +
        (entry.second.Type == aoc::ArrayBound::Kind::Lossless ? "--lossless-array"
                                                              : "--array-error") +
        " has no effect there)");
    }
  }
}

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

int EncodeSequence(const Options& options,
  const std::string& input,
  const std::function<std::unique_ptr<aoctree::FrameSource>()>& open,
  const std::string& output);

int Encode(int argc, char** argv)
{
  const Options options = ParseOptions(argc,
    argv,
    { "--max-error",
      "--lossless",
      "--bits",
      "--keyframe-interval",
      "--frames",
      "--mode",
      "--threads",
      "--force",
      "--stats-json",
      "--repeat",
      "--quiet",
      "--field-error",
      "--array-error",
      "--lossless-array",
      "--drop-array" });
  if (options.Positional.size() != 2)
  {
    throw UsageError("encode takes INPUT and OUTPUT.aoc");
  }
  const std::string& input = options.Positional[0];
  const std::string& output = options.Positional[1];
  RequireExtension(output, { ".aoc" }, "OUTPUT");
  RefuseExistingOutput(output, options.Force);
  const std::vector<std::string> parts = aoctree::PvdParts(input);
  if (parts.size() > 1)
  {
    aoctree::EncodeParts(input,
      parts,
      output,
      [&](const std::string& part, const std::string& pieceFile)
      {
        Options partOptions = options;
        if (!options.StatsJson.empty())
        {
          partOptions.StatsJson = aoctree::PartStatsPath(options.StatsJson, part);
        }
        EncodeSequence(
          partOptions,
          input,
          [&] { return aoctree::OpenPvdPart(input, part, options.Source); },
          pieceFile);
      });
    return 0;
  }
  return EncodeSequence(
    options, input, [&] { return aoctree::OpenFrameSource(input, options.Source); }, output);
}

/// Encodes the frames `open` gives (each call starts them again) into `output`, then prints the
/// summary and writes --stats-json.
int EncodeSequence(const Options& options,
  const std::string& input,
  const std::function<std::unique_ptr<aoctree::FrameSource>()>& open,
  const std::string& output)
{
  const aoc::CodecParameters& parameters = options.Parameters;

  struct FrameRow
  {
    aoc::FrameStatistics Statistics;
    std::uint64_t Vertices = 0;
  };
  std::vector<FrameRow> rows;
  std::vector<double> seconds;
  std::size_t cells = 0, topologyBytes = 0, positionBytes = 0;
  aoc::ArrayReport arrays;
  for (int repeat = 0; repeat < options.Repeat; ++repeat)
  {
    const bool first = repeat == 0;
    std::unique_ptr<aoctree::FrameSource> source = open();
    const std::size_t frames = options.Frames ? std::min(options.Frames, source->NumberOfFrames())
                                              : source->NumberOfFrames();
    aoc::FrameEncoder encoder(parameters);
    encoder.SetKeepsVertexErrors(false);
    aoc::FileWriter writer;
    if (first)
    {
      writer.Open(output, parameters);
    }
    aoctree::MeshFrame frame;
    double codecSeconds = 0.0;
    aoctree::ProgressMeter progress("encoding", frames, options.Quiet);
    for (std::size_t f = 0; f < frames; ++f)
    {
      source->ReadFrame(frame);
      if (frame.Positions.empty())
      {
        throw std::runtime_error(source->FrameName(f) + ": empty mesh (no points)");
      }
      // The encoder shares the source's mesh while it lasts: then the pointers alone tell.
      if (first && encoder.HasReference() && frame.Topology.get() != &encoder.CurrentTopology() &&
        *frame.Topology != encoder.CurrentTopology())
      {
        const std::uint64_t before = encoder.CurrentTopology().NumberOfPoints;
        aoctree::Warn(source->FrameName(f) + ": " +
          (before != frame.Topology->NumberOfPoints ? "vertex count changes from " +
                std::to_string(before) + " to " + std::to_string(frame.Topology->NumberOfPoints)
                                                    : std::string("connectivity changes")) +
          "; coded as an intra frame");
      }
      else if (first && encoder.HasReference())
      {
        const std::string change =
          aoc::DescribeLayoutChange(encoder.ReconstructedAttributes(), frame.Attributes);
        if (!change.empty())
        {
          aoctree::Warn(source->FrameName(f) + ": " + change + "; coded as an intra frame");
        }
      }
      const bool intra = aoc::IsScheduledKeyframe(parameters, f);
      aoc::FrameStatistics statistics;
      std::vector<std::uint8_t> packet;
      const Clock::time_point start = Clock::now();
      try
      {
        packet = encoder.Encode(
          frame.Positions.data(), frame.Topology, frame.Attributes, intra, &statistics);
      }
      catch (const aoc::CodecError& error)
      {
        throw std::runtime_error(input + ": " + source->FrameName(f) + ": " + error.what());
      }
      codecSeconds += SecondsSince(start);
      if (first)
      {
        writer.WriteFrame(frame.Time, packet, statistics.Intra);
        rows.push_back({ statistics, frame.Topology->NumberOfPoints });
        cells = std::max(cells, aoc::CellCount(*frame.Topology));
        topologyBytes += statistics.TopologyBytes;
        positionBytes += statistics.PositionBytes;
        arrays.AddFrame(frame.Attributes, statistics.Arrays);
        if (f == 0)
        {
          WarnUnmatchedOverrides(parameters.Fields, frame.Attributes);
        }
      }
      progress.FrameDone(frame.Topology->NumberOfPoints);
    }
    if (first)
    {
      writer.Commit();
    }
    seconds.push_back(codecSeconds);
  }

  const std::uint64_t bytes = fs::file_size(output);
  double vertexFrames = 0.0, maxError = 0.0;
  std::size_t matrices = 0, direct = 0;
  std::vector<std::size_t> keyframes;
  std::uint64_t fewestVertices = rows.front().Vertices, mostVertices = fewestVertices;
  for (std::size_t f = 0; f < rows.size(); ++f)
  {
    vertexFrames += static_cast<double>(rows[f].Vertices);
    fewestVertices = std::min(fewestVertices, rows[f].Vertices);
    mostVertices = std::max(mostVertices, rows[f].Vertices);
    maxError = std::max(maxError, rows[f].Statistics.MaxError);
    matrices += rows[f].Statistics.Matrices;
    direct += rows[f].Statistics.DirectVertices;
    if (rows[f].Statistics.Intra)
    {
      keyframes.push_back(f);
    }
  }
  const double rawBytes = vertexFrames * 12.0;
  const double bitsPerVertexFrame = 8.0 * static_cast<double>(bytes) / vertexFrames;
  const double ratio = rawBytes / static_cast<double>(bytes);
  std::printf("encoded %s: %llu bytes, ratio %.2f vs raw float32, "
              "%.3f bits/vertex/frame, max error %.6f of the root cube (ME %g), %zu matrices, "
              "%zu direct vertices, %zu keyframes\n",
    FramesAndVertices(rows.size(), fewestVertices, mostVertices).c_str(),
    static_cast<unsigned long long>(bytes),
    ratio,
    bitsPerVertexFrame,
    maxError,
    parameters.MaximumError,
    matrices,
    direct,
    keyframes.size());
  if (arrays.RawBytes() > 0)
  {
    std::printf("  points %zu bytes (ratio %.2f), connectivity %zu bytes, arrays %zu bytes "
                "(ratio %.2f vs their raw values); whole file ratio %.2f (aoctree info lists "
                "every array)\n",
      positionBytes,
      positionBytes ? rawBytes / static_cast<double>(positionBytes) : 0.0,
      topologyBytes,
      arrays.CodedBytes(),
      arrays.CodedBytes() ? arrays.RawBytes() / static_cast<double>(arrays.CodedBytes()) : 0.0,
      (rawBytes + arrays.RawBytes()) / static_cast<double>(bytes));
  }

  if (!options.StatsJson.empty())
  {
    JsonWriter json;
    json.BeginObject();
    json.Key("command").Value("encode");
    json.Key("input").Value(input);
    json.Key("output").Value(output);
    json.Key("frames").Value(rows.size());
    json.Key("vertices").Value(static_cast<std::size_t>(rows.front().Vertices));
    json.Key("cells").Value(cells);
    json.Key("bytes").Value(static_cast<std::size_t>(bytes));
    json.Key("raw_float32_bytes").Value(rawBytes);
    json.Key("ratio").Value(ratio);
    json.Key("whole_file_ratio").Value((rawBytes + arrays.RawBytes()) / static_cast<double>(bytes));
    json.Key("points_ratio")
      .Value(positionBytes ? rawBytes / static_cast<double>(positionBytes) : 0.0);
    json.Key("part_bytes").BeginObject();
    json.Key("topology").Value(topologyBytes);
    json.Key("points").Value(positionBytes);
    json.Key("arrays").Value(arrays.CodedBytes());
    json.EndObject();
    json.Key("field_error").Value(parameters.Fields.FieldError);
    json.Key("arrays");
    arrays.Write(json);
    json.Key("bits_per_vertex_per_frame").Value(bitsPerVertexFrame);
    json.Key("max_error").Value(maxError);
    json.Key("maximum_error_bound").Value(parameters.MaximumError);
    json.Key("quantization_bits").Value(parameters.QuantizationBits);
    json.Key("keyframe_interval").Value(parameters.KeyframeInterval);
    json.Key("coding_mode").Value(aoc::CodingModeName(parameters.Mode));
    WriteThreads(json, parameters.Threads);
    json.Key("matrices").Value(matrices);
    json.Key("direct_vertices").Value(direct);
    json.Key("keyframes").Value(keyframes);
    json.Key("repeats").Value(options.Repeat);
    WriteTimings(json, "encode", seconds, vertexFrames);
    json.Key("per_frame").BeginObject();
    auto column = [&](const char* name, const std::function<double(const FrameRow&)>& get)
    {
      std::vector<double> values;
      for (const FrameRow& row : rows)
      {
        values.push_back(get(row));
      }
      json.Key(name).Value(values);
    };
    column("packet_bytes", [](const FrameRow& r) { return double(r.Statistics.Bytes); });
    column("matrices", [](const FrameRow& r) { return double(r.Statistics.Matrices); });
    column(
      "direct_vertices", [](const FrameRow& r) { return double(r.Statistics.DirectVertices); });
    column("octree_nodes", [](const FrameRow& r) { return double(r.Statistics.OctreeNodes); });
    column("max_error", [](const FrameRow& r) { return r.Statistics.MaxError; });
    column("root_cube_edge", [](const FrameRow& r) { return r.Statistics.RootCubeEdge; });
    json.EndObject();
    json.EndObject();
    SaveJson(options.StatsJson, json);
  }
  return 0;
}

int DecodeSequence(const Options& options, const std::string& input, const std::string& output);

int Decode(int argc, char** argv)
{
  const Options options = ParseOptions(
    argc, argv, { "--threads", "--force", "--stats-json", "--repeat", "--compress", "--quiet" });
  if (options.Positional.size() != 2)
  {
    throw UsageError("decode takes INPUT.aoc and OUTPUT");
  }
  const std::string& input = options.Positional[0];
  const std::string& output = options.Positional[1];
  RequireExtension(input, { ".aoc" }, "INPUT");
  RequireExtension(output, { ".pvd", ".npz" }, "OUTPUT");
  if (options.Compress && aoctree::ExtensionOf(output) != ".npz")
  {
    throw UsageError("--compress applies to .npz output only");
  }
  RefuseExistingOutput(output, options.Force);
  if (aoc::IsPieceIndexFile(input))
  {
    if (aoctree::ExtensionOf(output) != ".pvd")
    {
      throw std::runtime_error(
        input + " is a piece index: it decodes to a multi-part .pvd (OUTPUT.pvd), not to .npz");
    }
    aoctree::DecodePieces(input,
      output,
      [&](std::size_t piece, const std::string& pieceFile, const std::string& pieceOutput)
      {
        Options pieceOptions = options;
        if (!options.StatsJson.empty())
        {
          pieceOptions.StatsJson = aoctree::PartStatsPath(options.StatsJson, std::to_string(piece));
        }
        DecodeSequence(pieceOptions, pieceFile, pieceOutput);
      });
    return 0;
  }
  return DecodeSequence(options, input, output);
}

/// Decodes the .aoc `input` into `output`, then prints the summary and writes --stats-json.
int DecodeSequence(const Options& options, const std::string& input, const std::string& output)
{
  aoctree::SinkOptions sinkOptions;
  sinkOptions.Threads = options.Parameters.Threads;
  sinkOptions.Compress = options.Compress;

  aoc::FileReader reader;
  aoc::OpenIntactFile(reader, input);
  const std::vector<double> times = reader.TimeValues();
  std::vector<double> seconds;
  double vertexFrames = 0.0;
  std::uint64_t vertices = 0, fewestVertices = 0, mostVertices = 0;
  for (int repeat = 0; repeat < options.Repeat; ++repeat)
  {
    std::unique_ptr<aoctree::FrameSink> sink;
    if (repeat == 0)
    {
      sink = aoctree::CreateFrameSink(output, reader.NumberOfFrames(), sinkOptions);
    }
    aoctree::ProgressMeter progress("decoding", reader.NumberOfFrames(), options.Quiet);
    seconds.push_back(aoc::DecodeFile(reader,
      input,
      options.Parameters.Threads,
      [&](std::size_t f, const aoc::FrameDecoder& decoder)
      {
        if (sink)
        {
          sink->WriteFrame(
            times[f], decoder.Reconstruction(), decoder.SharedTopology(), decoder.Attributes());
          const std::uint64_t points = decoder.CurrentTopology().NumberOfPoints;
          vertexFrames += static_cast<double>(points);
          vertices = f == 0 ? points : vertices;
          fewestVertices = f == 0 ? points : std::min(fewestVertices, points);
          mostVertices = std::max(mostVertices, points);
        }
        progress.FrameDone(decoder.CurrentTopology().NumberOfPoints);
      }));
    if (sink)
    {
      sink->Commit();
    }
  }
  std::printf("decoded %s from %s (%llu bytes) to %s\n",
    FramesAndVertices(reader.NumberOfFrames(), fewestVertices, mostVertices).c_str(),
    input.c_str(),
    static_cast<unsigned long long>(reader.FileSize()),
    output.c_str());

  if (!options.StatsJson.empty())
  {
    JsonWriter json;
    json.BeginObject();
    json.Key("command").Value("decode");
    json.Key("input").Value(input);
    json.Key("output").Value(output);
    json.Key("frames").Value(reader.NumberOfFrames());
    json.Key("vertices").Value(static_cast<std::size_t>(vertices));
    json.Key("bytes").Value(static_cast<std::size_t>(reader.FileSize()));
    json.Key("coding_mode").Value(aoc::CodingModeName(reader.Parameters().Mode));
    WriteThreads(json, options.Parameters.Threads);
    json.Key("repeats").Value(options.Repeat);
    WriteTimings(json, "decode", seconds, vertexFrames);
    json.EndObject();
    SaveJson(options.StatsJson, json);
  }
  return 0;
}

int Info(int argc, char** argv)
{
  const Options options = ParseOptions(argc, argv, { "--quiet" });
  if (options.Positional.size() != 1)
  {
    throw UsageError("info takes INPUT.aoc");
  }
  const std::string& input = options.Positional[0];
  RequireExtension(input, { ".aoc" }, "INPUT");
  if (aoc::IsPieceIndexFile(input))
  {
    std::printf("%s\n", aoctree::DescribePieceIndex(input).c_str());
    return 0;
  }
  std::unique_ptr<aoctree::ProgressMeter> progress;
  const std::string report = aoc::DescribeFile(input,
    options.Parameters.Threads,
    [&](std::size_t, std::size_t frames, const aoc::FrameDecoder& decoder)
    {
      if (!progress)
      {
        progress = std::make_unique<aoctree::ProgressMeter>("reading", frames, options.Quiet);
      }
      progress->FrameDone(decoder.CurrentTopology().NumberOfPoints);
    });
  progress.reset(); // erases the progress line before the report
  std::printf("%s\n", report.c_str());
  return 0;
}

/// One line, whatever the message: multi-line reasons from libraries are joined.
std::string OneLine(std::string text)
{
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}
} // namespace

int main(int argc, char** argv)
{
  const std::map<std::string, int (*)(int, char**)> commands{
    { "encode", Encode }, { "decode", Decode }, { "info", Info }
  };
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
  {
    std::fputs(Usage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const auto command = commands.find(argv[1]);
  if (command == commands.end())
  {
    std::fprintf(stderr, "aoctree: unknown command '%s'\n%s", argv[1], Usage);
    return 2;
  }
  // `aoctree encode --help` is how a user asks about one command's options.
  for (int i = 2; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h")
    {
      std::fputs(Usage, stdout);
      return 0;
    }
  }
#ifdef __GLIBC__
  // The codec's threads allocate their large buffers a few times a sequence and then reuse them.
  // In glibc's default one arena per thread, what a worker frees (its share of the intra frame's
  // connectivity tables) stays resident in its arena while the main thread allocates the
  // predicted frames' buffers afresh in its own: one arena serves both, and keeps the 2-thread
  // peak at the 1-thread one (1M-vertex torus, decode: 289 -> 265 MB).
  mallopt(M_ARENA_MAX, 1);
#endif
  try
  {
    return command->second(argc, argv);
  }
  catch (const UsageError& error)
  {
    std::fprintf(stderr, "aoctree %s: %s\n", argv[1], OneLine(error.what()).c_str());
    return 2;
  }
  catch (const std::exception& error)
  {
    std::fprintf(stderr, "aoctree %s: error: %s\n", argv[1], OneLine(error.what()).c_str());
    return 1;
  }
}
