// The encoder's deviation-predictor trials predict from a vertex's DeviationBasis (taken once for
// every trial); the decoder from the field. Both must give the same doubles bit for bit, for every
// predictor, with and without coded neighbours, with block boundaries; and the neighbour lists
// ordered for coding must hold the neighbours the rank tests pick, in their list order.
#include "AocTestSupport.h"
#include "DeviationPredictor.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace
{

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// A ring of vertices 0..n-1 with chords, each vertex's neighbours listed in a shuffled order,
/// coded in the order `rank`.
struct Neighbourhood
{
  std::vector<std::uint32_t> Offsets, Neighbours, Rank;
  std::vector<double> Current, Previous;
};

Neighbourhood MakeNeighbourhood(std::uint32_t vertices, std::mt19937_64& random)
{
  Neighbourhood mesh;
  std::uniform_real_distribution<double> deviation(-1e-3, 1e-3);
  mesh.Offsets.push_back(0);
  for (std::uint32_t v = 0; v < vertices; ++v)
  {
    std::vector<std::uint32_t> around = {
      (v + 1) % vertices, (v + vertices - 1) % vertices, (v + 7) % vertices, (v * 13 + 5) % vertices
    };
    std::shuffle(around.begin(), around.end(), random);
    for (const std::uint32_t n : around)
    {
      if (n != v)
      {
        mesh.Neighbours.push_back(n);
      }
    }
    mesh.Offsets.push_back(static_cast<std::uint32_t>(mesh.Neighbours.size()));
  }
  mesh.Rank.resize(vertices);
  for (std::uint32_t v = 0; v < vertices; ++v)
  {
    mesh.Rank[v] = v;
  }
  std::shuffle(mesh.Rank.begin(), mesh.Rank.end(), random);
  for (std::uint32_t k = 0; k < 3 * vertices; ++k)
  {
    mesh.Current.push_back(deviation(random));
    mesh.Previous.push_back(deviation(random));
  }
  return mesh;
}

void TestBasisPredictions()
{
  std::mt19937_64 random(777);
  const Neighbourhood mesh = MakeNeighbourhood(200, random);
  int mismatches = 0, withoutNeighbours = 0, withNeighbours = 0;
  int misordered = 0;
  // Block boundaries in the middle too: neighbours of other blocks never count.
  for (const std::uint32_t blockBegin : { 0u, 60u })
  {
    const std::uint32_t blockEnd = blockBegin == 0 ? 200u : 170u;
    // Each list ordered for coding, and checked against the rank tests it stands for.
    Neighbourhood ordered = mesh;
    aoc::NeighbourPartEnds ends;
    ends.Reset(200);
    std::vector<std::uint32_t> scratch;
    for (std::uint32_t v = 0; v < 200; ++v)
    {
      const std::uint32_t rank = mesh.Rank[v];
      if (rank - blockBegin >= blockEnd - blockBegin)
      {
        continue;
      }
      const aoc::CodingNeighbourEnds listEnds =
        aoc::OrderNeighboursForCoding(ordered.Offsets.data(),
          ordered.Neighbours.data(),
          mesh.Rank.data(),
          blockBegin,
          blockEnd,
          v,
          scratch);
      ends.Set(v, listEnds.Coded - mesh.Offsets[v], listEnds.Block - mesh.Offsets[v]);
      std::vector<std::uint32_t> parts[3];
      for (std::uint32_t k = mesh.Offsets[v]; k < mesh.Offsets[v + 1]; ++k)
      {
        const std::uint32_t n = mesh.Neighbours[k];
        const bool inBlock = mesh.Rank[n] - blockBegin < blockEnd - blockBegin;
        parts[!inBlock                                              ? 2
            : aoc::BlockCodedBefore(mesh.Rank[n], rank, blockBegin) ? 0
                                                                    : 1]
          .push_back(n);
      }
      std::vector<std::uint32_t> expected;
      for (const std::vector<std::uint32_t>& part : parts)
      {
        expected.insert(expected.end(), part.begin(), part.end());
      }
      const bool sameList = std::equal(expected.begin(),
        expected.end(),
        ordered.Neighbours.begin() + mesh.Offsets[v],
        ordered.Neighbours.begin() + mesh.Offsets[v + 1]);
      misordered += sameList && listEnds.Coded == mesh.Offsets[v] + parts[0].size() &&
          listEnds.Block == listEnds.Coded + parts[1].size()
        ? 0
        : 1;
    }
    const aoc::DeviationField field{ ordered.Offsets.data(),
      ordered.Neighbours.data(),
      &ends,
      0,
      mesh.Current.data(),
      mesh.Previous.data() };
    for (std::uint32_t v = 0; v < 200; ++v)
    {
      if (mesh.Rank[v] - blockBegin >= blockEnd - blockBegin)
      {
        continue;
      }
      const aoc::DeviationBasis basis = aoc::BasisOf(field, v);
      (basis.Count == 0 ? withoutNeighbours : withNeighbours) += 1;
      const std::uint32_t* coded = aoc::CodedNeighbours(field, v);
      const std::array<double, 3> currentSum =
        aoc::DeviationSum(coded, coded + basis.Count, mesh.Current.data(), 0);
      for (int p = 0; p < aoc::NumberOfDeviationPredictors; ++p)
      {
        const auto predictor = static_cast<aoc::DeviationPredictor>(p);
        const std::array<double, 3> expected = aoc::PredictDeviation(predictor, field, v);
        const std::array<double, 3> got = aoc::PredictDeviation(predictor, basis, currentSum);
        for (int axis = 0; axis < 3; ++axis)
        {
          mismatches += SameBits(got[axis], expected[axis]) ? 0 : 1;
        }
      }
    }
  }
  AOC_CHECK_MSG(misordered == 0,
    std::to_string(misordered) + " neighbour lists not in the parts of the coding order");
  AOC_CHECK_MSG(
    mismatches == 0, std::to_string(mismatches) + " basis predictions differ from the field's");
  AOC_CHECK_MSG(withoutNeighbours > 0 && withNeighbours > 0,
    "vertices without coded neighbours: " + std::to_string(withoutNeighbours) + ", with " +
      std::to_string(withNeighbours));
}

} // namespace

int main()
{
  TestBasisPredictions();
  return aoctest::Finish("TestDeviationTrials");
}
