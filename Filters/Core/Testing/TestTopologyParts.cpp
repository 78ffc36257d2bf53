// The split of a large mesh's polys into independently coded parts: the part count the format
// documents, bytes that do not depend on the thread count, exact round trips, and clean refusal of
// malformed framing.
#include "AffineOctreeCodec.h"
#include "AocTestSupport.h"
#include "PacketLayout.h"
#include "TopologyCoder.h"
#include "TopologyParts.h"
#include "TorusMesh.h"
#include "WorkerPool.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace
{

/// The topology coded on `threads` threads (the bytes must not depend on them).
std::vector<std::uint8_t> Encode(const aoc::Topology& topology, int threads)
{
  aoc::WorkerPool pool(threads);
  return aoc::EncodeTopology(topology, pool);
}

aoc::Topology Decode(aoc::ByteSpan bytes, int threads)
{
  aoc::WorkerPool pool(threads);
  return aoc::DecodeTopology(bytes, aoc::MaximumPoints, pool);
}

using aoctest::TorusTopology;

/// The stream count a topology stream starts with.
std::uint64_t StreamCount(const std::vector<std::uint8_t>& bytes)
{
  std::size_t position = 0;
  return aoc::ReadVarint({ bytes.data(), bytes.size() }, position);
}

void TestPartCount()
{
  AOC_CHECK(aoc::PolysPartCount(0) == 1);
  AOC_CHECK(aoc::PolysPartCount(131071) == 1);
  AOC_CHECK(aoc::PolysPartCount(131072) == 2);
  AOC_CHECK(aoc::PolysPartCount(262143) == 2);
  AOC_CHECK(aoc::PolysPartCount(262144) == 4);
  AOC_CHECK(aoc::PolysPartCount(400000) == 6);
  AOC_CHECK(aoc::PolysPartCount(2000000) == 8);
  AOC_CHECK(aoc::PolysPartCount(1ull << 30) == 8);
  // The parts cover the cells in order, without gaps.
  const aoc::CellSpan first = aoc::PolysPart(200000, 0, 3);
  const aoc::CellSpan second = aoc::PolysPart(200000, 1, 3);
  const aoc::CellSpan last = aoc::PolysPart(200000, 2, 3);
  AOC_CHECK(first.First == 0 && first.End == 66666);
  AOC_CHECK(second.First == 66666 && second.End == 133333);
  AOC_CHECK(last.First == 133333 && last.End == 200000);
}

void TestSmallMeshKeepsOneStream()
{
  // 130,572 triangles (just below 2 x 65,536): one part, so the 7.0 stream after a stream count
  // of 1.
  const aoc::Topology topology = TorusTopology(351, 186);
  AOC_CHECK(topology.Polys.NumberOfCells() == 130572);
  const std::vector<std::uint8_t> bytes = Encode(topology, 2);
  AOC_CHECK(StreamCount(bytes) == 1);
  AOC_CHECK(Decode({ bytes.data(), bytes.size() }, 2) == topology);
}

void TestSplitMesh()
{
  // 300,000 triangles: 4 parts.
  const aoc::Topology topology = TorusTopology(500, 300);
  const std::vector<std::uint8_t> one = Encode(topology, 1);
  const std::vector<std::uint8_t> two = Encode(topology, 2);
  const std::vector<std::uint8_t> all = Encode(topology, 0);
  AOC_CHECK(one == two);
  AOC_CHECK(one == all);
  AOC_CHECK_MSG(StreamCount(one) == 5, "the main stream and 4 parts");
  const aoc::ByteSpan span{ one.data(), one.size() };
  const std::vector<aoc::ByteSpan> streams = aoc::SplitTopologyStreams(span);
  AOC_CHECK(streams.size() == 5);
  std::size_t total = 0;
  for (const aoc::ByteSpan& stream : streams)
  {
    total += stream.Size;
    AOC_CHECK(stream.Size > 0);
  }
  AOC_CHECK(streams.back().Data + streams.back().Size == one.data() + one.size());
  AOC_CHECK(total < one.size());
  for (const int threads : { 1, 2 })
  {
    AOC_CHECK_MSG(Decode(span, threads) == topology, "threads " + std::to_string(threads));
  }

  // Other kinds beside split polys stay in the main stream.
  aoc::Topology mixed = topology;
  mixed.Verts.Connectivity = { 5, 7 };
  mixed.Verts.Offsets = { 0, 1, 2 };
  mixed.Lines.Connectivity = { 1, 2, 3, 4 };
  mixed.Lines.Offsets = { 0, 4 };
  const std::vector<std::uint8_t> mixedBytes = Encode(mixed, 2);
  AOC_CHECK(StreamCount(mixedBytes) == 5);
  AOC_CHECK(Decode({ mixedBytes.data(), mixedBytes.size() }, 2) == mixed);
}

/// `bytes` with its framing replaced: `count` streams of which the first `sizes` are given.
std::vector<std::uint8_t> Reframed(const std::vector<aoc::ByteSpan>& streams,
  std::uint64_t count,
  const std::vector<std::uint64_t>& sizes)
{
  std::vector<std::uint8_t> bytes;
  aoc::AppendVarint(bytes, count);
  for (const std::uint64_t size : sizes)
  {
    aoc::AppendVarint(bytes, size);
  }
  for (const aoc::ByteSpan& stream : streams)
  {
    bytes.insert(bytes.end(), stream.Data, stream.Data + stream.Size);
  }
  return bytes;
}

void TestMalformedFraming()
{
  const aoc::Topology topology = TorusTopology(500, 300);
  const std::vector<std::uint8_t> bytes = Encode(topology, 2);
  const std::vector<aoc::ByteSpan> streams =
    aoc::SplitTopologyStreams({ bytes.data(), bytes.size() });
  auto decode = [](const std::vector<std::uint8_t>& stream) {
    return Decode({ stream.data(), stream.size() }, 2);
  };
  AOC_CHECK_THROWS(decode(Reframed(streams, 0, {})), "topology stream declares 0 streams");
  AOC_CHECK_THROWS(decode(Reframed(streams, 66, {})), "declares 66 streams; 1 to 65");
  AOC_CHECK_THROWS(decode(Reframed(streams, 2, { bytes.size() })),
    "topology stream is truncated: stream 0 declares",
    "follow");
  // The main stream and a single part: a split needs at least two.
  const std::vector<std::uint8_t> onePart =
    Reframed({ streams[0], streams[1] }, 2, { streams[0].Size });
  AOC_CHECK_THROWS(decode(onePart), "splits its polys into 1 parts; at least 2 are needed");
  // The parts are independent: with the first two exchanged (equal cell counts), each decodes
  // to the other's cells.
  const std::vector<std::uint8_t> swapped =
    Reframed({ streams[0], streams[2], streams[1], streams[3], streams[4] },
      5,
      { streams[0].Size, streams[2].Size, streams[1].Size, streams[3].Size });
  const aoc::Topology exchanged = decode(swapped);
  const auto& ids = topology.Polys.Connectivity;
  const auto& exchangedIds = exchanged.Polys.Connectivity;
  const std::ptrdiff_t partIds = 3 * 75000;
  AOC_CHECK(exchangedIds.size() == ids.size());
  AOC_CHECK(std::equal(ids.begin(), ids.begin() + partIds, exchangedIds.begin() + partIds));
  AOC_CHECK(std::equal(ids.begin() + partIds, ids.begin() + 2 * partIds, exchangedIds.begin()));
  AOC_CHECK(std::equal(ids.begin() + 2 * partIds, ids.end(), exchangedIds.begin() + 2 * partIds));
  // A part cut short.
  std::vector<std::uint8_t> truncated = bytes;
  truncated.resize(bytes.size() - streams[4].Size / 2);
  AOC_CHECK_THROWS(decode(truncated), "topology");
}

/// The one reader of the sized substream framing (the topology parts and the predicted payload's
/// blocks): exact spans, and a refusal naming the stream and its offsets, also when the declared
/// sizes add up past 2^64 (their sum wraps to 0: a check of the total would pass them).
void TestSizedStreamsReader()
{
  const std::vector<std::vector<std::uint8_t>> streams = { { 1, 2 }, {}, { 3, 4, 5 } };
  std::vector<std::uint8_t> bytes = { 9 };
  aoc::AppendSizedStreams(bytes, streams);
  std::vector<aoc::ByteSpan> read(3);
  aoc::ReadSizedStreams({ bytes.data(), bytes.size() }, 1, read, "test stream");
  for (std::size_t k = 0; k < streams.size(); ++k)
  {
    AOC_CHECK(read[k].Size == streams[k].size());
    AOC_CHECK(std::equal(streams[k].begin(), streams[k].end(), read[k].Data));
  }

  std::vector<std::uint8_t> wrapping;
  aoc::AppendVarint(wrapping, std::uint64_t{ 1 } << 63);
  aoc::AppendVarint(wrapping, std::uint64_t{ 1 } << 63);
  wrapping.push_back(7);
  AOC_CHECK_THROWS(
    aoc::ReadSizedStreams({ wrapping.data(), wrapping.size() }, 0, read, "test stream"),
    "test stream is truncated: stream 0 declares 9223372036854775808 bytes at byte 20 but only 1 "
    "follow");
  const std::uint8_t cut[] = { 0x80 };
  AOC_CHECK_THROWS(aoc::ReadSizedStreams({ cut, sizeof cut }, 0, read, "test stream"),
    "test stream framing: packet ends inside a length field");
}

} // namespace

int main()
{
  TestPartCount();
  TestSmallMeshKeepsOneStream();
  TestSplitMesh();
  TestMalformedFraming();
  TestSizedStreamsReader();
  return aoctest::Finish("TestTopologyParts");
}
