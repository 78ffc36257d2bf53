// The interface every coding mode implements: how one frame's positions become payload bytes.
// FrameEncoder/FrameDecoder own the packet framing and the topology; a mode owns the positions.
#ifndef AffineOctreeModeCoder_h
#define AffineOctreeModeCoder_h

#include "AffineOctreeCodec.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace aoc
{

/// A view of bytes that decoders read; never read outside [Data, Data + Size).
struct ByteSpan
{
  const std::uint8_t* Data = nullptr;
  std::size_t Size = 0;
};

/// Throws CodecCancelled if `check` is set and asks to stop.
void StopIfCancelled(const CancelCheck& check);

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
  /// decodes to a non-finite coordinate, and leave `reconstruction` and their
  /// state as they were when they throw, so the next packet decodes as if the refused one had not
  /// been offered.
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
  /// The root cube edge of the reconstruction the next predicted frame is coded against, where
  /// the coder keeps it (FrameEncoder's still check then measures it no more); nothing otherwise.
  virtual std::optional<double> ReferenceRootCubeEdge() const { return std::nullopt; }
  /// The largest squared distance of a vertex of the frame EncodePredicted coded last from its
  /// position (SquaredDistance of the reconstruction and the input), where the coder measured it
  /// (FrameEncoder's error pass then measures it no more); nothing otherwise.
  virtual std::optional<double> CodedLargestSquaredError() const { return std::nullopt; }
  /// What the last successful decode found in its payload: Matrices and DirectVertices, counted
  /// as the encoder counts them for FrameStatistics.
  const FrameStatistics& DecodedCounts() const { return this->Decoded; }

  /// A coder that carries on from this one's sequence state (the same next packets and
  /// reconstructions), without its scratch buffers, threads or cancel check.
  virtual std::unique_ptr<ModeCoder> Clone() const = 0;
  /// Bytes of the sequence state a Clone() holds.
  virtual std::size_t StateBytes() const = 0;

  /// Encoders poll `check` where giving up leaves their sequence state untouched.
  void SetCancelCheck(CancelCheck check) { this->Cancel = std::move(check); }

  static std::unique_ptr<ModeCoder> Create(const CodecParameters& parameters);

protected:
  void StopIfCancelled() const { aoc::StopIfCancelled(this->Cancel); }

  FrameStatistics Decoded;

private:
  CancelCheck Cancel;
};

/// The bytes a vector's elements occupy, for StateBytes().
template<class Vector>
std::size_t ElementBytes(const Vector& vector)
{
  return vector.size() * sizeof(typename Vector::value_type);
}

} // namespace aoc

#endif
