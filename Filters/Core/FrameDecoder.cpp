#include "AffineOctreeCodec.h"

#include "AttributeCoder.h"
#include "ModeCoder.h"
#include "PacketLayout.h"
#include "RangeCoder.h"
#include "TopologyCoder.h"
#include "WorkerPool.h"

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
  AttributeCoder Attributes;
  bool HasReference = false;
  FrameStatistics Statistics;
  /// The connectivity's threads.
  std::unique_ptr<WorkerPool> TopologyPool;
};

FrameDecoder::FrameDecoder(const CodecParameters& parameters)
  : State(new Internals)
{
  this->State->Parameters = parameters;
  this->State->Coder = ModeCoder::Create(parameters);
  this->State->TopologyPool = std::make_unique<WorkerPool>(parameters.Threads);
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
    to.TopologyPool = std::make_unique<WorkerPool>(from.Parameters.Threads);
    to.CurrentTopology = from.CurrentTopology;
    to.Reconstruction = from.Reconstruction;
    to.Attributes = from.Attributes;
    to.HasReference = from.HasReference;
    to.Statistics = from.Statistics;
  }
  return *this;
}

std::size_t FrameDecoder::StateBytes() const
{
  return sizeof(Internals) + ElementBytes(this->State->Reconstruction) +
    this->State->Coder->StateBytes() + this->State->Attributes.StateBytes();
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

namespace
{
/// The length-prefixed part at `position`, which it moves past.
ByteSpan ReadSized(ByteSpan packet, std::size_t& position, const char* what)
{
  const std::uint64_t size = ReadVarint(packet, position);
  if (size > packet.Size - position)
  {
    throw CodecError(std::string("packet declares ") + std::to_string(size) + " " + what +
      " bytes at byte " + std::to_string(position) + " but only " +
      std::to_string(packet.Size - position) + " follow");
  }
  const ByteSpan part{ packet.Data + position, static_cast<std::size_t>(size) };
  position += part.Size;
  return part;
}
}

const std::vector<float>& FrameDecoder::Decode(const std::uint8_t* packet, std::size_t size)
{
  Internals& state = *this->State;
  const bool intra = IsIntraPacket(packet, size);
  if (!intra && !state.HasReference)
  {
    throw CodecError("predicted packet with no previous frame to predict from");
  }
  // A mode leaves the reconstruction as it was when it refuses a packet, and the topology and
  // the arrays are only replaced once the whole packet has decoded, so a corrupt packet leaves the
  // decoder on its last good frame. The arrays decode first, into a copy.
  const ByteSpan bytes{ packet, size };
  std::size_t position = 1;
  std::size_t topologyBytes = 0, positionBytes = 0;
  Topology topology;
  AttributeCoder attributes;
  ByteSpan positions;
  if (intra)
  {
    const ByteSpan topologyStream = ReadSized(bytes, position, "topology");
    topologyBytes = position - 1;
    positions = ReadSized(bytes, position, "position");
    positionBytes = position - 1 - topologyBytes;
    // Both modes code every point as at least three symbols (one per coordinate), so the
    // positions bound the points before the topology decoder and the mode allocate and loop for
    // them.
    topology =
      DecodeTopology(topologyStream, MaximumSymbols(positions.Size) / 3, *state.TopologyPool);
    attributes.DecodeIntra({ packet + position, size - position }, topology);
    state.Coder->DecodeIntra(positions, topology, state.Reconstruction);
  }
  else if (!state.Attributes.HasArrays())
  {
    positions = { packet + 1, size - 1 };
    positionBytes = positions.Size;
  }
  else if (size > 1)
  {
    positions = ReadSized(bytes, position, "position");
    positionBytes = position - 1;
    attributes = state.Attributes;
    attributes.DecodePredicted({ packet + position, size - position });
  }
  else
  {
    attributes = state.Attributes;
    attributes.Repeat();
  }
  if (!intra && positions.Size > 0)
  {
    state.Coder->DecodePredicted(positions, state.Reconstruction);
  }
  if (intra)
  {
    state.CurrentTopology = std::make_shared<const Topology>(std::move(topology));
  }
  if (intra || state.Attributes.HasArrays())
  {
    state.Attributes = std::move(attributes);
  }
  state.HasReference = true;
  // Still positions (no position payload) keep the reconstruction and code nothing.
  state.Statistics = intra || positions.Size > 0 ? state.Coder->DecodedCounts() : FrameStatistics();
  state.Statistics.Intra = intra;
  state.Statistics.Bytes = size;
  state.Statistics.TopologyBytes = topologyBytes;
  state.Statistics.PositionBytes = positionBytes;
  state.Statistics.Arrays.clear();
  const std::vector<std::vector<double>> bounds = state.Attributes.DecodedBounds();
  for (std::size_t i = 0; i < state.Attributes.DecodedBytes().size(); ++i)
  {
    ArrayStatistics array;
    array.Bytes = state.Attributes.DecodedBytes()[i];
    array.AbsoluteBound = i < bounds.size() ? bounds[i] : std::vector<double>();
    state.Statistics.Arrays.push_back(array);
  }
  return state.Reconstruction;
}

const FrameStatistics& FrameDecoder::LastStatistics() const
{
  return this->State->Statistics;
}

const AttributeSet& FrameDecoder::Attributes() const
{
  return this->State->Attributes.Reconstruction();
}

const std::vector<float>& FrameDecoder::Reconstruction() const
{
  return this->State->Reconstruction;
}

const Topology& FrameDecoder::CurrentTopology() const
{
  return *this->State->CurrentTopology;
}

std::shared_ptr<const Topology> FrameDecoder::SharedTopology() const
{
  return this->State->CurrentTopology;
}

bool FrameDecoder::HasReference() const
{
  return this->State->HasReference;
}

void FrameDecoder::Reset()
{
  this->State->HasReference = false;
  this->State->Reconstruction.clear();
  this->State->Attributes = AttributeCoder();
  this->State->CurrentTopology = std::make_shared<const Topology>();
  this->State->Statistics = FrameStatistics();
  this->State->Coder = ModeCoder::Create(this->State->Parameters);
}

} // namespace aoc
