#include "TopologyParts.h"

#include "PacketLayout.h"

#include <algorithm>
#include <string>

namespace aoc
{

std::size_t PolysPartCount(std::uint64_t numberOfPolys)
{
  const std::uint64_t pairs = numberOfPolys / (2 * PolysPerPart);
  return pairs == 0 ? 1 : static_cast<std::size_t>(std::min(2 * pairs, MaximumPolysParts));
}

CellSpan PolysPart(std::uint64_t numberOfPolys, std::size_t part, std::size_t parts)
{
  // numberOfPolys is below 2^31 (adjacency coding), parts at most 64: no overflow.
  return { numberOfPolys * part / parts, numberOfPolys * (part + 1) / parts };
}

std::vector<std::uint8_t> JoinTopologyStreams(const std::vector<std::vector<std::uint8_t>>& streams)
{
  std::vector<std::uint8_t> bytes;
  AppendVarint(bytes, streams.size());
  AppendSizedStreams(bytes, streams);
  return bytes;
}

std::vector<ByteSpan> SplitTopologyStreams(ByteSpan bytes)
{
  std::size_t position = 0;
  std::uint64_t count = 0;
  try
  {
    count = ReadVarint(bytes, position);
  }
  catch (const CodecError& error)
  {
    throw CodecError(std::string("topology stream framing: ") + error.what());
  }
  if (count == 0 || count > MaximumTopologyParts + 1)
  {
    throw CodecError("topology stream declares " + std::to_string(count) + " streams; 1 to " +
      std::to_string(MaximumTopologyParts + 1) + " are allowed");
  }
  std::vector<ByteSpan> streams(static_cast<std::size_t>(count));
  ReadSizedStreams(bytes, position, streams, "topology stream");
  return streams;
}

} // namespace aoc
