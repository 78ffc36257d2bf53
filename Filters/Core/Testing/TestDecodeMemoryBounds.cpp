// Memory amplification: crafted intra packets that declare far more points than their bytes can
// hold must be refused, with a clear error, before anything is allocated or looped over for the
// points. Each packet is padded with zeros to just what the decoders let through before the
// bound became the range coder's true minimum cost per symbol (800 symbols a byte plus 8 bytes of
// slack, against 730 the coder can reach): 1e8 and 1e9 points with no cells (375 KB and 3.75 MB
// of positions), and the same counts declared by topologies that ask for the adjacency coder's
// per-point tables (625 KB of topology, 16 bytes of positions). Every file is decoded in a child
// process, whose address space is capped (RLIMIT_AS, the baseline plus 256 MB, so that a decoder
// that does allocate fails there instead of taking the machine's memory), and the parent asserts
// the child's verdict -- a CodecError naming the declared points -- and its peak resident memory
// (wait4's ru_maxrss) below 100 MB. Under AddressSanitizer, which reserves terabytes of shadow
// address space, only the peak is checked.
#include "AffineOctreeContainer.h"
#include "AocTestSupport.h"
#include "RangeCoder.h"
#include "TopologyCoder.h"
#include "TopologyParts.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define AOC_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AOC_UNDER_ASAN 1
#endif
#endif

namespace
{

constexpr long PeakLimitKilobytes = 100 * 1024;
constexpr std::uint64_t AddressSpaceHeadroom = 256ull << 20;

/// The points the decoders accepted for `bytes` of positions before the fix (3 symbols a point).
std::uint64_t FormerPointBytes(std::uint64_t points)
{
  return (3 * points + 799) / 800 - 8;
}

std::vector<std::uint8_t> IntraPacket(const std::vector<std::uint8_t>& topology,
  std::size_t positionBytes)
{
  std::vector<std::uint8_t> packet{ 'I' };
  for (std::uint64_t size = topology.size();; size >>= 7)
  {
    packet.push_back(static_cast<std::uint8_t>((size & 0x7F) | (size >= 0x80 ? 0x80 : 0)));
    if (size < 0x80)
    {
      break;
    }
  }
  packet.insert(packet.end(), topology.begin(), topology.end());
  packet.resize(packet.size() + positionBytes, 0);
  return packet;
}

/// `points` points and no cell, followed by as many zero bytes of positions as the former check
/// accepted for them.
std::vector<std::uint8_t> PointsWithoutCells(std::uint64_t points)
{
  aoc::Topology topology;
  topology.NumberOfPoints = points;
  return IntraPacket(aoc::EncodeTopology(topology), FormerPointBytes(points));
}

/// A topology header of mesh kind `kind` declaring `points` points and just enough ids for the
/// adjacency coder (which keeps tables per point), then no cells, padded with zeros to what the
/// former id check accepted; a few bytes of positions.
std::vector<std::uint8_t> AdjacencyTables(std::uint64_t points, aoc::MeshKind kind)
{
  const std::uint64_t ids = (points - 1024 + 1) / 2;
  aoc::RangeEncoder coder;
  aoc::AdaptiveGolombModel kindModel;
  kindModel.Encode(coder, static_cast<std::uint64_t>(kind));
  aoc::AdaptiveGolombModel header;
  header.Encode(coder, points);
  if (kind == aoc::MeshKind::UnstructuredGrid)
  {
    aoc::AdaptiveGolombModel counts;
    counts.Encode(coder, 0);
    counts.Encode(coder, ids);
  }
  else
  {
    header.Encode(coder, ids);
    for (int cellKind = 0; cellKind < 4; ++cellKind)
    {
      aoc::AdaptiveGolombModel cellCount;
      cellCount.Encode(coder, 0);
    }
  }
  std::vector<std::uint8_t> topology = coder.Finish();
  topology.resize((ids + 799) / 800 - 8, 0);
  return IntraPacket(aoc::JoinTopologyStreams({ topology }), 16);
}

std::uint64_t VirtualMemorySize()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("VmSize:", 0) == 0)
    {
      return std::stoull(line.substr(7)) * 1024;
    }
  }
  return 0;
}

enum ChildVerdict
{
  RefusedClearly = 0,
  Decoded = 1,
  OtherError = 2,
  UnclearMessage = 3,
};

/// In the child: opens and decodes frame 0 as a reader does.
int DecodeInChild(const std::string& path, const std::string& points)
{
#ifndef AOC_UNDER_ASAN
  const rlimit limit{ VirtualMemorySize() + AddressSpaceHeadroom,
    VirtualMemorySize() + AddressSpaceHeadroom };
  if (::setrlimit(RLIMIT_AS, &limit) != 0)
  {
    return OtherError;
  }
#endif
  try
  {
    aoc::FileReader reader;
    reader.Open(path);
    const std::vector<std::uint8_t> packet = reader.ReadPacket(0);
    aoc::FrameDecoder decoder(reader.Parameters());
    decoder.Decode(packet.data(), packet.size());
  }
  catch (const aoc::CodecError& error)
  {
    const std::string message = error.what();
    const bool clear = message.find("declares " + points + " points") != std::string::npos &&
      message.find("can hold") != std::string::npos;
    std::printf("  %s\n", error.what());
    std::fflush(stdout);
    return clear ? RefusedClearly : UnclearMessage;
  }
  catch (const std::exception& error)
  {
    std::printf("  escaped: %s\n", error.what());
    std::fflush(stdout);
    return OtherError;
  }
  return Decoded;
}

void CheckBoundedRefusal(const aoctest::ScratchFolder& folder,
  aoc::CodingMode mode,
  const std::string& shape,
  std::uint64_t points,
  const std::vector<std::uint8_t>& packet)
{
  const std::string what = shape + ", " + std::to_string(points) + " points, " +
    aoc::CodingModeName(mode) + " mode, " + std::to_string(packet.size()) + "-byte packet";
  const std::string path = folder / "crafted.aoc";
  aoc::CodecParameters parameters;
  parameters.Mode = mode;
  {
    aoc::FileWriter writer;
    writer.Open(path, parameters);
    writer.WriteFrame(0.0, packet, true);
    writer.Commit();
  }
  std::cout << what << ":\n" << std::flush;
  const pid_t child = ::fork();
  if (child == 0)
  {
    ::_exit(DecodeInChild(path, std::to_string(points)));
  }
  int status = 0;
  rusage usage{};
  AOC_CHECK_MSG(child > 0 && ::wait4(child, &status, 0, &usage) == child, what);
  AOC_CHECK_MSG(WIFEXITED(status), what + ": the decoding process died");
  const int verdict = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  AOC_CHECK_MSG(verdict == RefusedClearly,
    what + ": verdict " + std::to_string(verdict) +
      " (1: decoded, 2: another exception, 3: a message not naming the points)");
  std::cout << "  peak resident memory " << usage.ru_maxrss / 1024 << " MB\n";
  AOC_CHECK_MSG(usage.ru_maxrss < PeakLimitKilobytes,
    what + ": peak resident memory " + std::to_string(usage.ru_maxrss / 1024) + " MB");
}

} // namespace

int main()
{
  aoctest::ScratchFolder folder("memory-bounds");
  for (std::uint64_t points : { 100000000ull, 1000000000ull })
  {
    const std::vector<std::uint8_t> withoutCells = PointsWithoutCells(points);
    const std::vector<std::uint8_t> adjacency = AdjacencyTables(points, aoc::MeshKind::PolyData);
    const std::vector<std::uint8_t> grid = AdjacencyTables(points, aoc::MeshKind::UnstructuredGrid);
    for (int mode = 0; mode < aoc::NumberOfCodingModes; ++mode)
    {
      const auto codingMode = static_cast<aoc::CodingMode>(mode);
      CheckBoundedRefusal(folder, codingMode, "points without cells", points, withoutCells);
      CheckBoundedRefusal(folder, codingMode, "adjacency-coded topology", points, adjacency);
      CheckBoundedRefusal(folder, codingMode, "unstructured-grid topology", points, grid);
    }
  }
  // The bound is the coder's: no honest stream exceeds it. A stream of nothing but the most
  // probable symbol, the cheapest there is, stays within it.
  aoc::RangeEncoder coder;
  aoc::BitModel model;
  constexpr std::uint64_t symbols = 2000000;
  for (std::uint64_t i = 0; i < symbols; ++i)
  {
    coder.Encode(model, 0);
  }
  const std::vector<std::uint8_t> cheapest = coder.Finish();
  std::cout << symbols << " cheapest symbols take " << cheapest.size() << " bytes, bound "
            << aoc::MaximumSymbols(cheapest.size()) << "\n";
  AOC_CHECK(aoc::MaximumSymbols(cheapest.size()) >= symbols);
  AOC_CHECK(aoc::MaximumSymbols(cheapest.size()) < symbols + symbols / 100);
  return aoctest::Finish("TestDecodeMemoryBounds");
}
