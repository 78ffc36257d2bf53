// The framing both FrameEncoder and FrameDecoder agree on: a kind byte, and for intra packets the
// length-prefixed topology before the mode's payload (see Docs/FORMAT.md, "Packet payload").
#ifndef AffineOctreePacketLayout_h
#define AffineOctreePacketLayout_h

#include "AffineOctreeCodec.h"
#include "ModeCoder.h"

#include <cstdint>
#include <vector>

namespace aoc
{

enum class PacketKind : std::uint8_t
{
  Intra = 'I',
  Predicted = 'P',
};

/// The first byte of every packet, which the .aoc container does not store (its records carry the
/// intra bit instead).
inline std::uint8_t PacketKindByte(bool intra)
{
  return static_cast<std::uint8_t>(intra ? PacketKind::Intra : PacketKind::Predicted);
}

inline void AppendVarint(std::vector<std::uint8_t>& bytes, std::uint64_t value)
{
  while (value >= 0x80)
  {
    bytes.push_back(static_cast<std::uint8_t>(value | 0x80));
    value >>= 7;
  }
  bytes.push_back(static_cast<std::uint8_t>(value));
}

/// Reads a varint at `position`, advancing it; throws CodecError if it runs off the end.
inline std::uint64_t ReadVarint(ByteSpan bytes, std::size_t& position)
{
  std::uint64_t value = 0;
  for (int shift = 0; shift < 64; shift += 7)
  {
    if (position >= bytes.Size)
    {
      throw CodecError("packet ends inside a length field");
    }
    const std::uint8_t byte = bytes.Data[position++];
    value |= static_cast<std::uint64_t>(byte & 0x7F) << shift;
    if ((byte & 0x80) == 0)
    {
      return value;
    }
  }
  throw CodecError("packet has an overlong length field");
}

/// Substreams decoded side by side: the varint sizes of all but the last, then the streams back to
/// back (the last one's size is what remains).
inline void AppendSizedStreams(std::vector<std::uint8_t>& bytes,
  const std::vector<std::vector<std::uint8_t>>& streams)
{
  std::size_t total = 0;
  for (std::size_t k = 0; k < streams.size(); ++k)
  {
    total += streams[k].size();
    if (k + 1 < streams.size())
    {
      AppendVarint(bytes, streams[k].size());
    }
  }
  bytes.reserve(bytes.size() + total);
  for (const std::vector<std::uint8_t>& stream : streams)
  {
    bytes.insert(bytes.end(), stream.begin(), stream.end());
  }
}

} // namespace aoc

#endif
