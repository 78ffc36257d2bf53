#include "StillFrame.h"

#include "BoundTest.h"

#include <cmath>

namespace aoc
{

StillFrameCheck CheckStillFrame(const float* positions,
  const std::vector<float>& previous,
  double rootCubeEdge,
  double maximumError)
{
  StillFrameCheck check;
  const std::size_t numberOfPoints = previous.size() / 3;
  check.RootCubeEdge = rootCubeEdge;
  const BoundTest withinBound(maximumError * check.RootCubeEdge);
  for (std::size_t i = 0; i < numberOfPoints; ++i)
  {
    if (!withinBound.HoldsSquared(SquaredDistance(previous.data() + 3 * i, positions + 3 * i)))
    {
      return check;
    }
  }
  check.PreviousHolds = true;
  return check;
}

} // namespace aoc
