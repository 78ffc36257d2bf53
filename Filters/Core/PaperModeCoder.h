// The coding mode of Wang & DeSouza as published: per octree leaf, a least-squares affine whose
// 12 entries are quantized to k bits over [AffineEntryMinimum, AffineEntryMaximum]; cells of at
// most four vertices store their positions; intra frames are lossless.
#ifndef AffineOctreePaperModeCoder_h
#define AffineOctreePaperModeCoder_h

#include "ModeCoder.h"

namespace aoc
{

class PaperModeCoder : public ModeCoder
{
public:
  explicit PaperModeCoder(const CodecParameters& parameters);

  std::vector<std::uint8_t> EncodeIntra(const float* positions,
    const Topology& topology,
    std::vector<float>& reconstruction,
    FrameStatistics& statistics) override;
  void DecodeIntra(ByteSpan payload,
    const Topology& topology,
    std::vector<float>& reconstruction) override;
  std::vector<std::uint8_t> EncodePredicted(const float* positions,
    std::vector<float>& reconstruction,
    FrameStatistics& statistics) override;
  void DecodePredicted(ByteSpan payload, std::vector<float>& reconstruction) override;
  /// A paper-mode sequence carries nothing from frame to frame but the reconstruction, which
  /// FrameEncoder and FrameDecoder hold.
  std::unique_ptr<ModeCoder> Clone() const override;
  std::size_t StateBytes() const override { return 0; }

  /// Cells with at most this many vertices store them directly rather than an affine.
  static constexpr std::size_t DirectVertexLimit = 4;
  /// Direct coordinates are coded on a k-bit grid spanning this much of the root cube.
  static constexpr double DirectGridSpan = 2.0;

private:
  /// Checks the frame decoded into Decoding and swaps it into `reconstruction`.
  void Commit(std::vector<float>& reconstruction);

  CodecParameters Parameters;
  /// The frame being decoded: frames decode in place, so a corrupt one is decoded here instead.
  std::vector<float> Decoding;
};

} // namespace aoc

#endif
