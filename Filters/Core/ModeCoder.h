// The interface every coding mode implements: how one frame's positions become payload bytes.
// FrameEncoder/FrameDecoder own the packet framing and the topology; a mode owns the positions.
#ifndef AffineOctreeModeCoder_h
#define AffineOctreeModeCoder_h

#include "AffineOctreeCodec.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace aoc
{

/// A view of bytes that decoders read; never read outside [Data, Data + Size).
struct ByteSpan
{
  const std::uint8_t* Data = nullptr;
  std::size_t Size = 0;
};

class ModeCoder
{
public:
  virtual ~ModeCoder() = default;

  /// Codes an intra frame (no reference). `reconstruction` receives exactly what the decoder will
  /// rebuild; statistics get Matrices/DirectVertices/MaxError/RootCubeEdge filled in.
  virtual std::vector<std::uint8_t> EncodeIntra(const float* positions,
    const Topology& topology,
    std::vector<float>& reconstruction,
    FrameStatistics& statistics) = 0;
  /// Decoders (intra and predicted) throw CodecError on a payload they cannot decode whole or that
  /// decodes to a non-finite coordinate, and leave `reconstruction` as it was when they throw.
  virtual void DecodeIntra(ByteSpan payload,
    const Topology& topology,
    std::vector<float>& reconstruction) = 0;

  /// Codes a frame against `reconstruction` (the previous frame's), replacing it with this one's.
  /// FrameEncoder never calls it for a still frame (StillFrame.h), which FrameDecoder keeps
  /// without calling DecodePredicted: a mode's state carries over such frames unchanged.
  virtual std::vector<std::uint8_t> EncodePredicted(const float* positions,
    std::vector<float>& reconstruction,
    FrameStatistics& statistics) = 0;
  virtual void DecodePredicted(ByteSpan payload, std::vector<float>& reconstruction) = 0;
  /// What the last successful decode found in its payload: Matrices and DirectVertices, counted
  /// as the encoder counts them for FrameStatistics.
  const FrameStatistics& DecodedCounts() const { return this->Decoded; }

  static std::unique_ptr<ModeCoder> Create(const CodecParameters& parameters);

protected:
  FrameStatistics Decoded;
};

} // namespace aoc

#endif
