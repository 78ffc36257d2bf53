// What the mesh and time tell about a vertex's deviation from its cluster's affine motion before
// its correction is coded. At tight bounds nearly every vertex needs a correction, and the
// corrections are the local deformation the per-cluster motion does not follow: smooth over the
// surface (neighbours deviate alike) and in time (a vertex keeps deviating the way it did). The
// predictors, chosen per group of vertices by the encoder:
// - Motion: no deviation (the correction is coded from the motion's prediction, as at coarse
// bounds);
// - Spatial: the mean deviation of the mesh neighbours already reconstructed in this frame;
// - Temporal: the vertex's own deviation in the previous frame;
// - SpaceTime: the neighbours' mean deviation now plus how this vertex's deviation differed from
//   theirs in the previous frame (Ibarria & Rossignac's space-time idea, on deviations).
#ifndef AffineOctreeDeviationPredictor_h
#define AffineOctreeDeviationPredictor_h

#include "NeighbourPartEnds.h"
#include "PackedVertex.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoc
{

enum class DeviationPredictor : std::uint8_t
{
  Motion = 0,
  Spatial = 1,
  Temporal = 2,
  SpaceTime = 3,
};
constexpr int NumberOfDeviationPredictors = 4;

/// Whether a vertex of coding rank `rank` is in the vertex block whose ranks start at
/// `blockBegin` and is coded before the vertex of rank `current` (of that block): a block's
/// vertices have the ranks [blockBegin, blockEnd), so one unsigned comparison tells both (ranks
/// of earlier blocks wrap past every rank difference within the block).
inline bool BlockCodedBefore(std::uint32_t rank, std::uint32_t current, std::uint32_t blockBegin)
{
  return rank - blockBegin < current - blockBegin;
}

/// Where the deviations of one vertex block live: 3 doubles per vertex, this frame's (valid for
/// the vertices of the block coded before the current one) and the previous frame's;
/// Neighbours[Offsets[v], Offsets[v] + Ends->Coded(v)) are v's mesh neighbours in its vertex block
/// coded before it, in mesh list order (the lists ordered by OrderNeighboursForCoding).
struct DeviationField
{
  const std::uint32_t* Offsets;
  const std::uint32_t* Neighbours;
  const NeighbourPartEnds* Ends;
  /// Current and Previous hold the deviations of the vertices from First on (those of one vertex
  /// block, the first of which is First: a vertex reads no other block's).
  std::uint32_t First;
  const double* Current;
  const double* Previous;
};

/// Where OrderNeighboursForCoding's parts of one vertex's list end.
struct CodingNeighbourEnds
{
  std::uint32_t Coded;
  std::uint32_t Block;
};

/// Orders the list Neighbours[Offsets[vertex], Offsets[vertex + 1]) of a vertex whose block's
/// ranks are [blockBegin, blockEnd) in three parts: its block's neighbours coded before it, then
/// its block's coded after it, then the other blocks' (BlockCodedBefore), each part in list order
/// (a stable partition: sums over a part add in the mesh's order). Ranks are fixed for a period,
/// so the predicted frames then find a vertex's coded neighbours without testing a rank.
CodingNeighbourEnds OrderNeighboursForCoding(const std::uint32_t* offsets,
  std::uint32_t* neighbours,
  const std::uint32_t* codingRank,
  std::uint32_t blockBegin,
  std::uint32_t blockEnd,
  std::uint32_t vertex,
  std::vector<std::uint32_t>& scratch);

/// Calls visit(n) for each neighbour n of `vertex` the predictors average over: those of its
/// block coded before it, in neighbour-list order.
template<class Visit>
void ForEachCodedNeighbour(const DeviationField& field, std::uint32_t vertex, Visit&& visit)
{
  const std::uint32_t first = field.Offsets[vertex];
  for (std::uint32_t k = first; k < first + field.Ends->Coded(vertex); ++k)
  {
    visit(field.Neighbours[k]);
  }
}

/// The first of the neighbours ForEachCodedNeighbour visits (Ends->Coded of them).
inline const std::uint32_t* CodedNeighbours(const DeviationField& field, std::uint32_t vertex)
{
  return field.Neighbours + field.Offsets[vertex];
}

/// What every predictor's deviation of one vertex rests on apart from this frame's deviations of
/// its coded neighbours: how many there are, the vertex's own previous deviation, and (with
/// neighbours) space-time's correction of their mean, own - their previous mean.
struct DeviationBasis
{
  std::uint32_t Count;
  std::array<double, 3> Own;
  std::array<double, 3> TimeOffset;
};

/// The basis of `vertex` from the previous frame's deviations of its coded neighbours.
DeviationBasis BasisOf(const DeviationField& field, std::uint32_t vertex);

/// Adds deviation `n` of `deviations` (3 doubles each) to `sum`.
inline void AddDeviation(const double* deviations, std::uint32_t n, std::array<double, 3>& sum)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    sum[axis] += deviations[3 * std::size_t{ n } + axis];
  }
}

/// Sums, per axis, `deviations` (those of the vertices from `firstVertex` on) of the vertices
/// [first, last) in that order.
inline std::array<double, 3> DeviationSum(const std::uint32_t* first,
  const std::uint32_t* last,
  const double* deviations,
  std::uint32_t firstVertex)
{
  // x and y in the lanes of one register: the same sums, two at a time.
  PackedPoint sum = { DoublePair{ 0.0, 0.0 }, 0.0 };
  for (const std::uint32_t* n = first; n != last; ++n)
  {
    sum = sum + PackDoubles(deviations + 3 * std::size_t{ *n - firstVertex });
  }
  return { sum.XY[0], sum.XY[1], sum.Z };
}

/// The predicted deviation of a vertex with `basis` whose coded neighbours' deviations this frame
/// sum to `currentSum` (read only by Spatial and SpaceTime).
inline std::array<double, 3> PredictDeviation(DeviationPredictor predictor,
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

/// Whether `predictor` reads the current frame's deviations of the neighbours.
inline bool ReadsNeighbours(DeviationPredictor predictor)
{
  return predictor == DeviationPredictor::Spatial || predictor == DeviationPredictor::SpaceTime;
}

/// The predicted deviation of `vertex`; the same arithmetic on both sides (the encoder tries every
/// predictor on a vertex, so it takes the basis once and the pieces above for each).
std::array<double, 3> PredictDeviation(DeviationPredictor predictor,
  const DeviationField& field,
  std::uint32_t vertex);

} // namespace aoc

#endif
