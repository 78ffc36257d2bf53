// Whole-frame stillness: whether a frame can repeat the previous reconstruction instead of being
// coded. Both modes send such a frame as a predicted packet without payload (Docs/FORMAT.md,
// "Predicted packet"), which the decoder answers by keeping its reconstruction as it is.
#ifndef AffineOctreeStillFrame_h
#define AffineOctreeStillFrame_h

#include <vector>

namespace aoc
{

struct StillFrameCheck
{
  /// The edge of the previous reconstruction's root cube (its bounding box's longest side): a
  /// predicted frame's bound is ME x this edge.
  double RootCubeEdge = 0.0;
  /// Whether every vertex of the previous reconstruction is within that bound of the frame.
  bool PreviousHolds = false;
};

/// Measures `previous` (the last reconstruction, whose root cube edge is `rootCubeEdge`) against
/// `positions`, a frame of as many points.
/// A frame equal to the input `previous` was coded from is not always held: the root cube of
/// `previous` may be smaller than the one that input was held to.
StillFrameCheck CheckStillFrame(const float* positions,
  const std::vector<float>& previous,
  double rootCubeEdge,
  double maximumError);

} // namespace aoc

#endif
