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
      AddDeviation(field.Previous, n, previousSum);
      codedNeighbours.push_back(n);
      ++basis.Count;
    });
  SetTimeOffset(basis, previousSum);
  return basis;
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
        AddDeviation(field.Current, n, currentSum);
        AddDeviation(field.Previous, n, previousSum);
        ++basis.Count;
      });
    SetTimeOffset(basis, previousSum);
  }
  return PredictDeviation(predictor, basis, currentSum);
}

} // namespace aoc
