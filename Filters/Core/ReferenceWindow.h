// The long-term references of the predictive mode: the reconstructions of the latest frames of
// an intra period, which a predicted frame may name instead of the previous frame as the frame it
// is predicted from. Periodic motion (a gait, a rotating part) comes back to where it was a period
// ago, far from where it was a frame ago.
//
// Both sides keep the same window: the intra frame empties it, and every frame whose packet
// carries positions (intra, predicted, raw) adds its reconstruction as entry 0, the previous
// frame; entry k is the k-th such frame before it. It keeps at most
// min(MaximumReferenceFrames, ReferenceWindowBytes / (12 V)) frames (at least the previous one),
// so a decoder never holds more than ReferenceWindowBytes of them whatever the mesh or the length
// of the period (Docs/FORMAT.md, "Predictive mode, predicted frame"). References never reach
// before the intra frame, so a seek still decodes from the keyframe.
#ifndef AffineOctreeReferenceWindow_h
#define AffineOctreeReferenceWindow_h

#include <cstddef>
#include <deque>
#include <memory>
#include <vector>

namespace aoc
{

/// The window's limits, fixed by the format: the frame count fits the 5-bit reference field.
constexpr std::size_t MaximumReferenceFrames = 32;
constexpr std::size_t ReferenceWindowBytes = std::size_t{ 64 } << 20;

class ReferenceWindow
{
public:
  /// Empties the window for a period of `numberOfPoints` vertices.
  void Reset(std::size_t numberOfPoints);

  /// Makes `reconstruction` entry 0, dropping the oldest entry past the capacity.
  void Add(const std::vector<float>& reconstruction);

  std::size_t Size() const { return this->Frames.size(); }
  std::size_t Capacity() const { return this->FrameCapacity; }
  /// Entry `back` (0: the previous frame); `back` < Size().
  const std::vector<float>& Frame(std::size_t back) const { return *this->Frames[back]; }
  /// The bytes of the frames held (copies of the window share them, but each counts them).
  std::size_t StateBytes() const;

  /// The cheap screen of the encoder: the earlier entry (back >= 1) nearest to `positions` on a
  /// sample of about SampledVertices vertices, if its summed squared distance there is below
  /// `fraction` of the previous frame's; 0 (the previous frame) otherwise.
  std::size_t ClearlyCloserEntry(const float* positions, double fraction) const;

  static constexpr std::size_t SampledVertices = 1024;

private:
  /// Sum of squared distances of `positions` to entry `back` over the sampled vertices.
  double SampledSquaredDistance(const float* positions, std::size_t back) const;

  /// Shared by the coder's copies (checkpoints): a frame, once added, never changes.
  std::deque<std::shared_ptr<const std::vector<float>>> Frames;
  std::size_t NumberOfPoints = 0;
  std::size_t FrameCapacity = 1;
};

} // namespace aoc

#endif
