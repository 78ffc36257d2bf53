// The framing both FrameEncoder and FrameDecoder agree on: a kind byte, and for intra packets the
// length-prefixed topology before the mode's payload (see Docs/FORMAT.md, "Packet payload").
#ifndef AffineOctreePacketLayout_h
#define AffineOctreePacketLayout_h

#include "AffineOctreeCodec.h"
#include "ModeCoder.h"

#include <cstdint>
#include <string>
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

/// The inverse of AppendSizedStreams: fills `streams`, sized by the caller to the stream count (at
/// least 1), with the substreams from `position` to the end of `bytes`. Throws CodecError naming
/// `what`, and for a size that runs past the end the stream and its offsets.
inline void ReadSizedStreams(ByteSpan bytes,
  std::size_t position,
  std::vector<ByteSpan>& streams,
  const std::string& what)
{
  const std::size_t last = streams.size() - 1;
  for (std::size_t k = 0; k < last; ++k)
  {
    try
    {
      streams[k].Size = static_cast<std::size_t>(ReadVarint(bytes, position));
    }
    catch (const CodecError& error)
    {
      throw CodecError(what + " framing: " + error.what());
    }
  }
  for (std::size_t k = 0; k < last; ++k)
  {
    if (streams[k].Size > bytes.Size - position)
    {
      throw CodecError(what + " is truncated: stream " + std::to_string(k) + " declares " +
        std::to_string(streams[k].Size) + " bytes at byte " + std::to_string(position) +
        " but only " + std::to_string(bytes.Size - position) + " follow");
    }
    streams[k].Data = bytes.Data + position;
    position += streams[k].Size;
  }
  streams[last] = { bytes.Data + position, bytes.Size - position };
}

} // namespace aoc

#endif
