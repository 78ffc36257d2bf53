#include "StillFrame.h"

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
  const double bound = maximumError * check.RootCubeEdge;
  for (std::size_t i = 0; i < numberOfPoints; ++i)
  {
    double squared = 0.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double d = static_cast<double>(previous[3 * i + axis]) - positions[3 * i + axis];
      squared += d * d;
    }
    if (!(std::sqrt(squared) <= bound))
    {
      return check;
    }
  }
  check.PreviousHolds = true;
  return check;
}

} // namespace aoc
