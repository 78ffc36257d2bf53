#include "DeviationPredictor.h"

#include <algorithm>

namespace aoc
{

namespace
{
/// A basis whose TimeOffset is still to be taken from the neighbours' previous deviations.
DeviationBasis BasisWithoutNeighbours(const DeviationField& field, std::uint32_t vertex)
{
  const double* own = field.Previous + 3 * std::size_t{ vertex - field.First };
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

CodingNeighbourEnds OrderNeighboursForCoding(const std::uint32_t* offsets,
  std::uint32_t* neighbours,
  const std::uint32_t* codingRank,
  std::uint32_t blockBegin,
  std::uint32_t blockEnd,
  std::uint32_t vertex,
  std::vector<std::uint32_t>& scratch)
{
  std::uint32_t* const first = neighbours + offsets[vertex];
  std::uint32_t* const last = neighbours + offsets[vertex + 1];
  const std::uint32_t rank = codingRank[vertex];
  const auto partOf = [&](std::uint32_t n)
  {
    if (BlockCodedBefore(codingRank[n], rank, blockBegin))
    {
      return 0;
    }
    // Unsigned, as in BlockCodedBefore: ranks before the block wrap past its size.
    return codingRank[n] - blockBegin < blockEnd - blockBegin ? 1 : 2;
  };
  // A counting sort by part: one pass counts, the other places.
  std::uint32_t counts[3] = { 0, 0, 0 };
  for (const std::uint32_t* n = first; n != last; ++n)
  {
    ++counts[partOf(*n)];
  }
  std::uint32_t next[3] = { 0, counts[0], counts[0] + counts[1] };
  scratch.resize(static_cast<std::size_t>(last - first));
  for (const std::uint32_t* n = first; n != last; ++n)
  {
    scratch[next[partOf(*n)]++] = *n;
  }
  std::copy(scratch.begin(), scratch.end(), first);
  return { offsets[vertex] + counts[0], offsets[vertex] + counts[0] + counts[1] };
}

DeviationBasis BasisOf(const DeviationField& field, std::uint32_t vertex)
{
  DeviationBasis basis = BasisWithoutNeighbours(field, vertex);
  std::array<double, 3> previousSum{ 0.0, 0.0, 0.0 };
  ForEachCodedNeighbour(field,
    vertex,
    [&](std::uint32_t n)
    {
      AddDeviation(field.Previous, n - field.First, previousSum);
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
        AddDeviation(field.Current, n - field.First, currentSum);
        AddDeviation(field.Previous, n - field.First, previousSum);
        ++basis.Count;
      });
    SetTimeOffset(basis, previousSum);
  }
  return PredictDeviation(predictor, basis, currentSum);
}

} // namespace aoc
