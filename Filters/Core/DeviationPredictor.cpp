#include "DeviationPredictor.h"

namespace aoc
{

namespace
{
/// A basis whose TimeOffset is still to be taken from the neighbours' previous deviations.
DeviationBasis BasisWithoutNeighbours(const DeviationField& field, std::uint32_t vertex)
{
  const double* own = field.Previous + 3 * vertex;
  return { 0, { own[0], own[1], own[2] }, { 0.0, 0.0, 0.0 } };
}

void AddNeighbour(const double* deviations, std::uint32_t n, std::array<double, 3>& sum)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    sum[axis] += deviations[3 * n + axis];
  }
}

void SetTimeOffset(DeviationBasis& basis, const std::array<double, 3>& previousSum)
{
  if (basis.Count != 0)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      basis.TimeOffset[axis] = basis.Own[axis] - previousSum[axis] / static_cast<int>(basis.Count);
    }
  }
}
}

std::array<double, 3> DeviationSum(const std::uint32_t* first,
  const std::uint32_t* last,
  const double* deviations)
{
  std::array<double, 3> sum{ 0.0, 0.0, 0.0 };
  for (const std::uint32_t* n = first; n != last; ++n)
  {
    AddNeighbour(deviations, *n, sum);
  }
  return sum;
}

DeviationBasis BasisOf(const DeviationField& field,
  std::uint32_t vertex,
  std::vector<std::uint32_t>& codedNeighbours)
{
  DeviationBasis basis = BasisWithoutNeighbours(field, vertex);
  std::array<double, 3> previousSum{ 0.0, 0.0, 0.0 };
  ForEachCodedNeighbour(field,
    vertex,
    [&](std::uint32_t n)
    {
      AddNeighbour(field.Previous, n, previousSum);
      codedNeighbours.push_back(n);
      ++basis.Count;
    });
  SetTimeOffset(basis, previousSum);
  return basis;
}

std::array<double, 3> PredictDeviation(DeviationPredictor predictor,
  const DeviationBasis& basis,
  const std::array<double, 3>& currentSum)
{
  std::array<double, 3> predicted{ 0.0, 0.0, 0.0 };
  if (predictor == DeviationPredictor::Motion)
  {
    return predicted;
  }
  const bool spaceTime = predictor == DeviationPredictor::SpaceTime;
  if (predictor == DeviationPredictor::Temporal || (spaceTime && basis.Count == 0))
  {
    // Nothing reconstructed around it yet: space-time falls back on time, space on nothing.
    return basis.Own;
  }
  if (basis.Count == 0)
  {
    return predicted;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    predicted[axis] = currentSum[axis] / static_cast<int>(basis.Count);
    if (spaceTime)
    {
      predicted[axis] += basis.TimeOffset[axis];
    }
  }
  return predicted;
}

std::array<double, 3> PredictDeviation(DeviationPredictor predictor,
  const DeviationField& field,
  std::uint32_t vertex)
{
  DeviationBasis basis = BasisWithoutNeighbours(field, vertex);
  std::array<double, 3> currentSum{ 0.0, 0.0, 0.0 };
  if (ReadsNeighbours(predictor))
  {
    // One walk for both sums (the decoder predicts each vertex once).
    std::array<double, 3> previousSum{ 0.0, 0.0, 0.0 };
    ForEachCodedNeighbour(field,
      vertex,
      [&](std::uint32_t n)
      {
        AddNeighbour(field.Current, n, currentSum);
        AddNeighbour(field.Previous, n, previousSum);
        ++basis.Count;
      });
    SetTimeOffset(basis, previousSum);
  }
  return PredictDeviation(predictor, basis, currentSum);
}

} // namespace aoc
