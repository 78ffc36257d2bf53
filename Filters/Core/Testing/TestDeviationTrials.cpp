// The encoder's deviation-predictor trials predict from a vertex's DeviationBasis (its coded
// neighbours listed once for every trial); the decoder from the field. Both must give the same
// doubles bit for bit, for every predictor, with and without coded neighbours, with block
// boundaries.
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
  // Block boundaries in the middle too: neighbours of earlier blocks never count.
  for (const std::uint32_t blockBegin : { 0u, 60u })
  {
    const aoc::DeviationField field{ mesh.Offsets.data(),
      mesh.Neighbours.data(),
      blockBegin,
      mesh.Rank.data(),
      mesh.Current.data(),
      mesh.Previous.data() };
    for (std::uint32_t v = 0; v < 200; ++v)
    {
      if (mesh.Rank[v] < blockBegin)
      {
        continue;
      }
      std::vector<std::uint32_t> coded = { 999 };
      const aoc::DeviationBasis basis = aoc::BasisOf(field, v, coded);
      AOC_CHECK(coded.size() == 1 + basis.Count && coded[0] == 999);
      (basis.Count == 0 ? withoutNeighbours : withNeighbours) += 1;
      const std::array<double, 3> currentSum =
        aoc::DeviationSum(coded.data() + 1, coded.data() + coded.size(), mesh.Current.data());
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
