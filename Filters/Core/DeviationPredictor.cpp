#include "DeviationPredictor.h"

namespace aoc
{

std::array<double, 3> PredictDeviation(DeviationPredictor predictor,
  const DeviationField& field,
  std::uint32_t vertex)
{
  std::array<double, 3> predicted{ 0.0, 0.0, 0.0 };
  const double* own = field.Previous + 3 * vertex;
  if (predictor == DeviationPredictor::Motion)
  {
    return predicted;
  }
  if (predictor == DeviationPredictor::Temporal)
  {
    return { own[0], own[1], own[2] };
  }
  double now[3] = { 0.0, 0.0, 0.0 };
  double before[3] = { 0.0, 0.0, 0.0 };
  int count = 0;
  const std::uint32_t rank = field.CodingRank[vertex];
  for (std::uint32_t k = field.Offsets[vertex]; k < field.Offsets[vertex + 1]; ++k)
  {
    const std::uint32_t n = field.Neighbours[k];
    if (BlockCodedBefore(field.CodingRank[n], rank, field.BlockBegin))
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        now[axis] += field.Current[3 * n + axis];
        before[axis] += field.Previous[3 * n + axis];
      }
      ++count;
    }
  }
  const bool spaceTime = predictor == DeviationPredictor::SpaceTime;
  if (count == 0)
  {
    // Nothing reconstructed around it yet: space-time falls back on time, space on nothing.
    return spaceTime ? std::array<double, 3>{ own[0], own[1], own[2] } : predicted;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    predicted[axis] = now[axis] / count;
    if (spaceTime)
    {
      predicted[axis] += own[axis] - before[axis] / count;
    }
  }
  return predicted;
}

} // namespace aoc
