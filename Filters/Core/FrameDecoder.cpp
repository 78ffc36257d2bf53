#include "AffineOctreeCodec.h"

#include "ModeCoder.h"
#include "PacketLayout.h"
#include "RangeCoder.h"
#include "TopologyCoder.h"

#include <string>

namespace aoc
{

struct FrameDecoder::Internals
{
  CodecParameters Parameters;
  std::unique_ptr<ModeCoder> Coder;
  /// Shared by copies: it only changes at intra frames, and is the largest part of the state.
  std::shared_ptr<const Topology> CurrentTopology = std::make_shared<const Topology>();
  std::vector<float> Reconstruction;
  bool HasReference = false;
  FrameStatistics Statistics;
};

FrameDecoder::FrameDecoder(const CodecParameters& parameters)
  : State(new Internals)
{
  this->State->Parameters = parameters;
  this->State->Coder = ModeCoder::Create(parameters);
}

FrameDecoder::~FrameDecoder() = default;
FrameDecoder::FrameDecoder(FrameDecoder&&) noexcept = default;
FrameDecoder& FrameDecoder::operator=(FrameDecoder&&) noexcept = default;

FrameDecoder::FrameDecoder(const FrameDecoder& other)
  : State(new Internals)
{
  *this = other;
}

FrameDecoder& FrameDecoder::operator=(const FrameDecoder& other)
{
  if (this != &other)
  {
    const Internals& from = *other.State;
    Internals& to = *this->State;
    to.Parameters = from.Parameters;
    to.Coder = from.Coder->Clone();
    to.CurrentTopology = from.CurrentTopology;
    to.Reconstruction = from.Reconstruction;
    to.HasReference = from.HasReference;
    to.Statistics = from.Statistics;
  }
  return *this;
}

std::size_t FrameDecoder::StateBytes() const
{
  return sizeof(Internals) + ElementBytes(this->State->Reconstruction) +
    this->State->Coder->StateBytes();
}

bool FrameDecoder::IsIntraPacket(const std::uint8_t* packet, std::size_t size)
{
  if (size == 0)
  {
    throw CodecError("empty packet");
  }
  if (packet[0] == PacketKindByte(true))
  {
    return true;
  }
  if (packet[0] == PacketKindByte(false))
  {
    return false;
  }
  throw CodecError("unknown packet kind byte " + std::to_string(packet[0]));
}

const std::vector<float>& FrameDecoder::Decode(const std::uint8_t* packet, std::size_t size)
{
  Internals& state = *this->State;
  const bool intra = IsIntraPacket(packet, size);
  // A mode leaves the reconstruction as it was when it refuses a packet, and the topology is only
  // replaced once the whole packet has decoded, so a corrupt packet leaves the decoder on its last
  // good frame.
  Topology topology;
  if (intra)
  {
    const ByteSpan bytes{ packet, size };
    std::size_t position = 1;
    const std::uint64_t topologySize = ReadVarint(bytes, position);
    if (topologySize > size - position)
    {
      throw CodecError("intra packet declares " + std::to_string(topologySize) +
        " topology bytes but only " + std::to_string(size - position) + " follow");
    }
    // Both modes code every point as at least three symbols (one per coordinate), so the
    // positions that follow the topology bound the points before the topology decoder and the
    // mode allocate and loop for them.
    const ByteSpan payload{ packet + position + topologySize,
      static_cast<std::size_t>(size - position - topologySize) };
    topology = DecodeTopology({ packet + position, static_cast<std::size_t>(topologySize) },
      MaximumSymbols(payload.Size) / 3);
    state.Coder->DecodeIntra(payload, topology, state.Reconstruction);
  }
  else
  {
    if (!state.HasReference)
    {
      throw CodecError("predicted packet with no previous frame to predict from");
    }
    if (size > 1)
    {
      state.Coder->DecodePredicted({ packet + 1, size - 1 }, state.Reconstruction);
    }
  }
  if (intra)
  {
    state.CurrentTopology = std::make_shared<const Topology>(std::move(topology));
  }
  state.HasReference = true;
  // A still frame (a predicted packet without payload) keeps the reconstruction and codes nothing.
  state.Statistics = intra || size > 1 ? state.Coder->DecodedCounts() : FrameStatistics();
  state.Statistics.Intra = intra;
  state.Statistics.Bytes = size;
  return state.Reconstruction;
}

const FrameStatistics& FrameDecoder::LastStatistics() const
{
  return this->State->Statistics;
}

const std::vector<float>& FrameDecoder::Reconstruction() const
{
  return this->State->Reconstruction;
}

const Topology& FrameDecoder::CurrentTopology() const
{
  return *this->State->CurrentTopology;
}

bool FrameDecoder::HasReference() const
{
  return this->State->HasReference;
}

void FrameDecoder::Reset()
{
  this->State->HasReference = false;
  this->State->Reconstruction.clear();
  this->State->CurrentTopology = std::make_shared<const Topology>();
  this->State->Statistics = FrameStatistics();
  this->State->Coder = ModeCoder::Create(this->State->Parameters);
}

} // namespace aoc
