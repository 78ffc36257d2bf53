// The long-term references of the predictive mode: the reconstructions of the frames of an intra
// period before the previous one, which a predicted frame may name instead of the previous frame
// as the frame it is predicted from. Periodic motion (a gait, a rotating part) comes back to where
// it was a period ago, far from where it was a frame ago.
//
// Both sides keep the same window. Entry 0 is the previous frame (the coder's own reference, not
// stored here); entry k is the k-th frame with positions before it, back to the period's intra
// frame at most: the intra frame empties the window, and every predicted frame whose packet
// carries positions (raw ones included) pushes the frame before it into the window as entry 1.
// It stores at most min(MaximumEarlierFrames, ReferenceWindowBytes / (12 V)) frames, so a decoder
// never holds more than ReferenceWindowBytes of them whatever the mesh or the length of the period
// (Docs/FORMAT.md, "Predictive mode, predicted frame"), and none for the largest meshes. References
// never reach before the intra frame, so a seek still decodes from the keyframe.
#ifndef AffineOctreeReferenceWindow_h
#define AffineOctreeReferenceWindow_h

#include <cstddef>
#include <deque>
#include <memory>
#include <vector>

namespace aoc
{

/// The window's limits, fixed by the format; entries 1 .. 31 fit the 5-bit reference field.
constexpr std::size_t MaximumEarlierFrames = 31;
constexpr std::size_t ReferenceWindowBytes = std::size_t{ 32 } << 20;

class ReferenceWindow
{
public:
  /// A frame's sample (NearerEntry), as a screening window keeps it beside the frame.
  using Sample = std::shared_ptr<const double[]>;

  /// Empties the window for a period of `numberOfPoints` vertices; `screens` (the encoder's
  /// window) keeps each stored frame's sample for NearerEntry, which a decoder never calls.
  void Reset(std::size_t numberOfPoints, bool screens);

  /// Whether the window stores any frame: when not, Push needs no copy of the previous frame.
  bool Stores() const { return this->FrameCapacity > 0; }
  /// Makes `frame` (the previous frame, once the current one has decoded) entry 1, dropping the
  /// oldest past the capacity, which it returns (null if none); `currentBack` is the entry the
  /// current frame was predicted from. A screening window takes `frameSample` as the frame's
  /// sample where NearerEntry took it already, and samples the frame itself otherwise.
  std::shared_ptr<std::vector<float>> Push(std::shared_ptr<std::vector<float>> frame,
    std::size_t currentBack,
    Sample frameSample = nullptr);

  /// Entries the window names: the previous frame and the stored ones.
  std::size_t Entries() const { return this->Frames.size() + 1; }
  std::size_t StoredCapacity() const { return this->FrameCapacity; }
  /// Entry `back`, 1 <= `back` < Entries().
  const std::vector<float>& Earlier(std::size_t back) const { return *this->Frames[back - 1]; }
  /// The bytes of the frames stored and of their samples (copies of the window share them, but
  /// each counts them).
  std::size_t StateBytes() const;

  /// The entry the last frame pushed's successor was predicted from (0 after Reset): naming the
  /// same entry again follows the same earlier frames one frame on.
  std::size_t LastReference() const { return this->LastBack; }

  /// The cheap screen of the encoder (a window Reset to screen): the stored entry nearest to
  /// `positions` on a sample of about SampledVertices vertices, if it is nearer there than
  /// `previous` (entry 0); 0 otherwise. With `previousSample`, hands back the sample of `previous`
  /// for Push (null when the window stores no frame).
  std::size_t NearerEntry(const float* positions,
    const float* previous,
    Sample* previousSample = nullptr) const;

  /// Whether the encoder keeps a frame's coding against entry `back` (`longTermBytes`) rather
  /// than against the previous frame (`previousBytes`): the smaller, but a change from the entry
  /// the frame before was predicted from must save more than ReferenceChangeMargin bytes. The
  /// frames after a change are predicted with motion and deviations learnt against another
  /// reference, which costs them more than a saving of a few bytes (Chicken at 15%: two frames
  /// that changed to save 3 and 1 bytes cost the frames after them 240).
  bool KeepsLongTerm(std::size_t back, std::size_t longTermBytes, std::size_t previousBytes) const;
  /// The fewest `previousBytes` from which KeepsLongTerm holds: a coding against the previous
  /// frame that is bound to reach them can be given up.
  std::size_t PreviousBytesYielding(std::size_t back, std::size_t longTermBytes) const;

  static constexpr std::size_t ReferenceChangeMargin = 8;
  static constexpr std::size_t SampledVertices = 1024;

private:
  /// The sample's coordinates of `frame`, as the doubles the distances are summed in: each stored
  /// frame's are taken once as it is pushed, not again for every frame it is compared with.
  std::unique_ptr<double[]> SampleOf(const float* frame) const;

  /// The summed squared distances between `positions`' sample and each of ScreenLanes frames'
  /// samples, into `distances`; each sum a lane of its own, so that the
  /// lanes' additions do not wait for each other as one sum's do. Each is the whole sum, or, where
  /// the sums stop once none is below `limit`, a partial sum not below `limit`: the terms are
  /// non-negative, so a sum only grows from there, and an entry that far cannot be the nearest.
  /// The same terms in the same order as summed from the frames themselves, so the same sums, the
  /// same ties and the same choice.
  void SampledSquaredDistances(const double* positions,
    const double* const* frames,
    double limit,
    double* distances) const;
  /// The entries NearerEntry measures together.
  static constexpr std::size_t ScreenLanes = 4;

  /// Shared by the coder's copies (checkpoints): a frame, once pushed, never changes (only a
  /// dropped one that no copy shares may be reused, by whoever Push returns it to).
  std::deque<std::shared_ptr<std::vector<float>>> Frames;
  /// Beside each frame of Frames, its sample when the window screens.
  std::deque<Sample> Samples;
  bool Screens = false;
  std::size_t NumberOfPoints = 0;
  /// The sample: every SampleStride-th vertex, SampleValues coordinates.
  std::size_t SampleStride = 1;
  std::size_t SampleValues = 0;
  std::size_t FrameCapacity = 0;
  std::size_t LastBack = 0;
};

} // namespace aoc

#endif
