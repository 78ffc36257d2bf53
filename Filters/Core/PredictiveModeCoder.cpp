#include "PredictiveModeCoder.h"

#include "BoundTest.h"
#include "BufferLending.h"
#include "FiniteCheck.h"
#include "NeighbourLists.h"
#include "PackedVertex.h"
#include "PacketLayout.h"
#include "PositionChecksum.h"
#include "Quantizer.h"
#include "RangeCoder.h"
#include "RawPositions.h"
#include "StaleResidualClasses.h"
#include "WorkerPool.h"

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>

namespace aoc
{

namespace
{

using Motion = PredictiveModeCoder::Motion;
using MotionUpdate = PredictiveModeCoder::MotionUpdate;
using SequenceState = PredictiveModeCoder::SequenceState;
using ClusterTables = PredictiveModeCoder::ClusterTables;
using Point = std::array<double, 3>;

/// Motion entries move in steps of this fraction of the error bound (measured on the shared
/// sequences: 0.1 spends too much on the motion, 0.35 too much on vertex corrections).
constexpr double MotionStepFraction = 0.2;
constexpr double LosslessMotionBoundFraction = 1e-4;
/// Encoder-side guess of what one corrected vertex costs beyond its residual, for choosing updates:
/// more than its flag, since an update that leaves a group without corrections also saves the
/// flags of the group's other vertices (10 measured best over the shared sequences).
constexpr double EstimatedCorrectionFlagBits = 10.0;
/// Residual magnitudes beyond this escape to exact floats rather than risk integer overflow.
constexpr double MaximumResidualCode = 2147483647.0;

/// The cluster count balances what the clusters' motion costs against the corrections it saves.
/// A cluster's motion costs about the same whatever its size, so K clusters cost ~ K per frame;
/// an affine map follows a smooth motion to within ~ its diameter squared, which on a surface
/// falls as 1 / K whatever the vertex count, so the corrections left cost ~ N / K. The sum is
/// least at K ~ sqrt(N): the count grows with the square root of the mesh size. Its scale is
/// the count measured best on the shared sequences (3k to 8k vertices, where it was about the
/// same for all of them) up to MeasuredPoints. Lossless frames correct every vertex anyway, and
/// keep that count (elephant_gallop lossless: 1.95 with it, 1.94 with the grown one). Fewer, larger
/// clusters pay off at larger bounds (their motion costs the same, and coarse corrections are
/// cheap): the cost balance gives K ~ ME^-1/2, the shared sequences at ME 1% and 5% ME^-0.43. Below
/// 1% the count stays at its 1% value rather than following the fit outside the range it was fitted
/// on: there nearly every vertex is corrected anyway, its correction is predicted from its
/// neighbours and its past (DeviationPredictor.h), and finer clusters would only add motion to
/// code.
std::size_t ClusterCount(std::size_t numberOfPoints, double maximumError)
{
  constexpr double FittedMinimum = 0.01;
  constexpr double MeasuredPoints = 10000.0;
  // Lossless (ME 0) corrects every vertex whatever the clusters: no corrections to save.
  const double sizeFactor = maximumError > 0.0
    ? std::sqrt(std::max(static_cast<double>(numberOfPoints), MeasuredPoints) / MeasuredPoints)
    : 1.0;
  const double wanted =
    48.0 * sizeFactor * std::pow(FittedMinimum / std::max(maximumError, FittedMinimum), 0.43);
  const auto count = static_cast<std::size_t>(std::lround(std::max(wanted, 1.0)));
  return std::min(std::max<std::size_t>(count, 1), numberOfPoints);
}

double RootCubeEdge(const float* positions, std::size_t numberOfPoints)
{
  if (numberOfPoints == 0)
  {
    return 0.0;
  }
  double lo[3], hi[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    lo[axis] = hi[axis] = positions[axis];
  }
  for (std::size_t i = 1; i < numberOfPoints; ++i)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      lo[axis] = std::min(lo[axis], static_cast<double>(positions[3 * i + axis]));
      hi[axis] = std::max(hi[axis], static_cast<double>(positions[3 * i + axis]));
    }
  }
  return std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
}

double Distance(const float* a, const float* b)
{
  return std::sqrt(SquaredDistance(a, b));
}

/// The largest per-axis step whose rounding error stays within `bound` in Euclidean distance.
double CorrectionStep(double bound)
{
  return 2.0 * bound / std::sqrt(3.0);
}

/// The formula both sides reconstruct a vertex corrected by `code` steps by (uncorrected, it is
/// the prediction rounded to float: RoundToFloats in PackedVertex.h).
void CorrectedPosition(const Point& prediction, const std::int64_t code[3], double step, float* out)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    out[axis] = static_cast<float>(prediction[axis] + step * static_cast<double>(code[axis]));
  }
}

/// The correction codes of rounded steps `scaled`, axis by axis while they are below
/// MaximumResidualCode (0 from the first that is not); whether all three are.
bool CodesOf(const PackedPoint& scaled, std::int64_t code[3])
{
  const double steps[3] = { scaled.XY[0], scaled.XY[1], scaled.Z };
  bool representable = true;
  for (int axis = 0; axis < 3; ++axis)
  {
    representable = representable && std::fabs(steps[axis]) < MaximumResidualCode;
    code[axis] = representable ? static_cast<std::int64_t>(steps[axis]) : 0;
  }
  return representable;
}

/// A cluster's motion x' = x + t + D (x - c) as the map both sides evaluate per vertex,
/// x' = b + A x with A = I + D and b = t - D c: 9 products and 9 sums a vertex, and few enough
/// constants to stay in registers.
PackedVertexMap VertexMapOf(const Motion& motion, const Point& centroid)
{
  double offset[3], linear[9];
  for (int row = 0; row < 3; ++row)
  {
    const double* d = motion.data() + 3 + 3 * row;
    offset[row] = motion[row] - d[0] * centroid[0] - d[1] * centroid[1] - d[2] * centroid[2];
    for (int column = 0; column < 3; ++column)
    {
      linear[3 * row + column] = d[column] + (row == column ? 1.0 : 0.0);
    }
  }
  return PackedVertexMap(offset, linear);
}

/// The coordinates of a packed point as a Point.
Point Unpacked(const PackedPoint& x)
{
  return { x.XY[0], x.XY[1], x.Z };
}

/// The bound the motion steps scale with: the error bound, or for lossless frames (whose bound is
/// 0) a fraction of the root cube, so that lossless frames code the clusters' motion too and
/// predict each vertex's deviation from it (Dance lossless 2.14 -> 2.35, Cow 1.82 -> 1.89; steps
/// of 1e-6 and 1e-3 of the cube did worse, 3e-5 the same).
double MotionBound(double bound, double edge)
{
  return bound > 0.0 ? bound : LosslessMotionBoundFraction * edge;
}

/// Steps of the 12 motion entries of a cluster: translation in world units, D per unit radius.
Motion MotionSteps(double bound, double clusterRadius)
{
  Motion steps;
  for (int entry = 0; entry < 12; ++entry)
  {
    steps[entry] = MotionStepFraction * bound / (entry < 3 ? 1.0 : clusterRadius);
  }
  return steps;
}

Motion ApplyMotionCodes(const Motion& previous, const std::int64_t codes[12], const Motion& steps)
{
  Motion motion;
  for (int entry = 0; entry < 12; ++entry)
  {
    motion[entry] = previous[entry] + steps[entry] * static_cast<double>(codes[entry]);
  }
  return motion;
}

/// The motion a cluster that keeps it goes on with: its last, through ApplyMotionCodes with zero
/// codes, as every other candidate update.
Motion KeptMotion(const PredictiveModeCoder::SequenceState& state,
  std::size_t cluster,
  double bound,
  double edge)
{
  const std::int64_t zeros[12] = {};
  return ApplyMotionCodes(state.ClusterMotion[cluster],
    zeros,
    MotionSteps(MotionBound(bound, edge), state.Tables->ClusterRadius[cluster]));
}

/// Whether a cluster's kept motion holds all its vertices within the bound, and if so whether
/// its previous positions hold them closer.
enum class KeptHold : std::uint8_t
{
  No,
  Alone,
  StillCloser,
};

constexpr int MotionUpdateKinds = PredictiveModeCoder::MotionUpdateKinds;
constexpr auto KeepIndex = static_cast<int>(MotionUpdate::Keep);
constexpr auto TranslationIndex = static_cast<int>(MotionUpdate::Translation);
constexpr auto FullIndex = static_cast<int>(MotionUpdate::Full);
constexpr auto StillIndex = static_cast<int>(MotionUpdate::Still);

/// Still is coded as a translation by zero steps (IsZeroTranslation).
int CodedEntries(MotionUpdate update)
{
  return update == MotionUpdate::Full ? 12 : (update == MotionUpdate::Keep ? 0 : 3);
}

/// Whether a translation update's codes are all zero: the code of still.
bool IsZeroTranslation(const std::int64_t codes[12])
{
  return codes[0] == 0 && codes[1] == 0 && codes[2] == 0;
}

std::vector<Point> ClusterCentroids(const SequenceState& state, const float* positions)
{
  std::vector<Point> centroids(state.Tables->ClusterSize.size(), Point{ 0.0, 0.0, 0.0 });
  for (std::size_t i = 0; i < state.Tables->NumberOfPoints; ++i)
  {
    Point& sum = centroids[state.Tables->ClusterOfVertex[i]];
    for (int axis = 0; axis < 3; ++axis)
    {
      sum[axis] += positions[3 * i + axis];
    }
  }
  for (std::size_t c = 0; c < centroids.size(); ++c)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      centroids[c][axis] /= static_cast<double>(state.Tables->ClusterSize[c]);
    }
  }
  return centroids;
}

/// The cluster of a vertex that no cluster has reached yet.
constexpr std::uint32_t Unreached = std::numeric_limits<std::uint32_t>::max();

/// The topology's part of BuildClusters: returns the seeds of the clusters and sets the cluster
/// of every vertex their breadth-first search reaches (Unreached elsewhere). It reads no
/// position, so the decoder runs it while the intra frame's positions decode.
std::vector<std::uint32_t> SeedClusters(std::size_t count, SequenceState& state)
{
  const std::size_t numberOfPoints = state.Tables->NeighbourOffsets.size() - 1;
  if (numberOfPoints == 0)
  {
    return {};
  }
  // Locals, not the tables' members (nor offsets[v + 1] in a loop's test): every store below is
  // to a uint32 array, which the compiler must otherwise assume may change them, and so reload
  // them per neighbour.
  const std::uint32_t* const offsets = state.Tables->NeighbourOffsets.data();
  const std::uint32_t* const neighbours = state.Tables->Neighbours.data();

  // The components, one after another in order of discovery (each in breadth-first order from
  // its first member): memberOrder[componentStart[c]] up to memberOrder[componentStart[c + 1]].
  std::vector<std::uint32_t> component(numberOfPoints, Unreached);
  std::vector<std::uint32_t> memberOrder(numberOfPoints);
  std::vector<std::size_t> componentStart{ 0 };
  std::size_t listed = 0;
  for (std::uint32_t start = 0; start < numberOfPoints; ++start)
  {
    if (component[start] != Unreached)
    {
      continue;
    }
    const auto index = static_cast<std::uint32_t>(componentStart.size() - 1);
    component[start] = index;
    memberOrder[listed++] = start;
    for (std::size_t next = componentStart.back(); next < listed; ++next)
    {
      const std::uint32_t v = memberOrder[next];
      const std::uint32_t* const end = neighbours + offsets[v + 1];
      for (const std::uint32_t* n = neighbours + offsets[v]; n != end; ++n)
      {
        if (component[*n] == Unreached)
        {
          component[*n] = index;
          memberOrder[listed++] = *n;
        }
      }
    }
    componentStart.push_back(listed);
  }
  // Each table goes as soon as it has served: a 2-thread intra decode runs this beside the
  // positions' decoding, whose grid codes (24 bytes a vertex) are alive meanwhile.
  std::vector<std::uint32_t>().swap(component);

  std::vector<std::uint32_t> seeds;
  std::vector<std::uint32_t> hops(numberOfPoints, Unreached);
  // A breadth-first search queues each vertex at most once, so one buffer of numberOfPoints
  // entries, filled by index, serves every search below.
  std::vector<std::uint32_t> queue(numberOfPoints);
  // Vertices by their distance in hops from the seeds so far, listed again (not moved) each time
  // that distance falls: an entry is current while the vertex's distance equals its list's. The
  // farthest vertices are then found in the last list rather than by a pass over the component
  // per seed, which made the seeding quadratic in the mesh size.
  std::vector<std::vector<std::uint32_t>> atHops;
  // A vertex's place in memberOrder: within a component, the order of its members.
  std::vector<std::uint32_t> placeInComponent(numberOfPoints);
  for (std::size_t k = 0; k < numberOfPoints; ++k)
  {
    placeInComponent[memberOrder[k]] = static_cast<std::uint32_t>(k);
  }
  // Level by level: a breadth-first search from one vertex lowers each vertex's distance at
  // most once, to its level, so a level's vertices are one run of the queue and join their
  // atHops list together.
  auto relaxFrom = [&](std::uint32_t seed)
  {
    std::uint32_t* const waiting = queue.data();
    std::uint32_t* const distance = hops.data();
    std::size_t queued = 0;
    waiting[queued++] = seed;
    distance[seed] = 0;
    std::size_t levelBegin = 0;
    for (std::uint32_t further = 1; levelBegin < queued; ++further)
    {
      const std::size_t levelEnd = queued;
      for (std::size_t next = levelBegin; next < levelEnd; ++next)
      {
        const std::uint32_t v = waiting[next];
        const std::uint32_t* const end = neighbours + offsets[v + 1];
        for (const std::uint32_t* n = neighbours + offsets[v]; n != end; ++n)
        {
          if (distance[*n] > further)
          {
            distance[*n] = further;
            waiting[queued++] = *n;
          }
        }
      }
      if (queued > levelEnd)
      {
        if (atHops.size() <= further)
        {
          atHops.resize(further + 1);
        }
        atHops[further].insert(atHops[further].end(), waiting + levelEnd, waiting + queued);
      }
      levelBegin = levelEnd;
    }
  };
  // The first member (in component order) of the largest distance from the seeds, or Unreached
  // when every member is a seed.
  auto farthestMember = [&]() -> std::uint32_t
  {
    while (atHops.size() > 1)
    {
      const auto farthestHops = static_cast<std::uint32_t>(atHops.size() - 1);
      std::vector<std::uint32_t>& list = atHops.back();
      list.erase(
        std::remove_if(
          list.begin(), list.end(), [&](std::uint32_t v) { return hops[v] != farthestHops; }),
        list.end());
      if (!list.empty())
      {
        return *std::min_element(list.begin(),
          list.end(),
          [&](std::uint32_t a, std::uint32_t b)
          { return placeInComponent[a] < placeInComponent[b]; });
      }
      atHops.pop_back();
    }
    return Unreached;
  };
  for (std::size_t c = 0; c + 1 < componentStart.size(); ++c)
  {
    const std::size_t size = componentStart[c + 1] - componentStart[c];
    const std::size_t share = (count * size + numberOfPoints / 2) / numberOfPoints;
    atHops.clear();
    for (std::size_t s = 0; s < share; ++s)
    {
      // The first seed of a component is its first member, which no distance has reached yet.
      const std::uint32_t farthest = s == 0 ? memberOrder[componentStart[c]] : farthestMember();
      if (farthest == Unreached)
      {
        break; // every vertex of the component is a seed already
      }
      seeds.push_back(farthest);
      relaxFrom(farthest);
    }
  }
  std::vector<std::uint32_t>().swap(memberOrder);
  std::vector<std::size_t>().swap(componentStart);
  std::vector<std::vector<std::uint32_t>>().swap(atHops);
  std::vector<std::uint32_t>().swap(hops);
  std::vector<std::uint32_t>().swap(placeInComponent);
  if (seeds.empty())
  {
    for (std::size_t s = 0; s < count; ++s)
    {
      seeds.push_back(static_cast<std::uint32_t>(s * numberOfPoints / count));
    }
  }

  state.Tables->NumberOfPoints = numberOfPoints;
  state.Tables->ClusterOfVertex.assign(numberOfPoints, Unreached);
  std::uint32_t* const clusterOf = state.Tables->ClusterOfVertex.data();
  std::size_t queued = 0;
  for (std::size_t s = 0; s < seeds.size(); ++s)
  {
    clusterOf[seeds[s]] = static_cast<std::uint32_t>(s);
    queue[queued++] = seeds[s];
  }
  for (std::size_t next = 0; next < queued; ++next)
  {
    const std::uint32_t v = queue[next];
    const std::uint32_t* const end = neighbours + offsets[v + 1];
    for (const std::uint32_t* n = neighbours + offsets[v]; n != end; ++n)
    {
      if (clusterOf[*n] == Unreached)
      {
        clusterOf[*n] = clusterOf[v];
        queue[queued++] = *n;
      }
    }
  }
  return seeds;
}

/// The positions' part of BuildClusters: the vertices no seed reached join the nearest seed, and
/// the clusters get their sizes and radii.
void FinishClusters(const float* positions,
  const std::vector<std::uint32_t>& seeds,
  SequenceState& state)
{
  const std::size_t numberOfPoints = state.Tables->NeighbourOffsets.size() - 1;
  if (numberOfPoints == 0)
  {
    return;
  }
  for (std::size_t i = 0; i < numberOfPoints; ++i)
  {
    if (state.Tables->ClusterOfVertex[i] != Unreached)
    {
      continue;
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < seeds.size(); ++s)
    {
      const double d = Distance(positions + 3 * i, positions + 3 * seeds[s]);
      if (d < nearest)
      {
        nearest = d;
        state.Tables->ClusterOfVertex[i] = static_cast<std::uint32_t>(s);
      }
    }
  }

  const std::size_t clusters = seeds.size();
  state.Tables->ClusterSize.assign(clusters, 0);
  for (std::uint32_t c : state.Tables->ClusterOfVertex)
  {
    ++state.Tables->ClusterSize[c];
  }
  const std::vector<Point> centroids = ClusterCentroids(state, positions);
  std::vector<double> squaredRadius(clusters, 0.0);
  for (std::size_t i = 0; i < numberOfPoints; ++i)
  {
    const std::uint32_t c = state.Tables->ClusterOfVertex[i];
    for (int axis = 0; axis < 3; ++axis)
    {
      const double d = positions[3 * i + axis] - centroids[c][axis];
      squaredRadius[c] += d * d;
    }
  }
  // A point-like cluster's D moves nothing; any positive radius keeps its steps finite.
  const double fallbackRadius = std::max(RootCubeEdge(positions, numberOfPoints), 1.0);
  state.Tables->ClusterRadius.resize(clusters);
  for (std::size_t c = 0; c < clusters; ++c)
  {
    const double radius =
      std::sqrt(squaredRadius[c] / static_cast<double>(state.Tables->ClusterSize[c]));
    state.Tables->ClusterRadius[c] = radius > 0.0 ? radius : fallbackRadius;
  }
}

/// Splits the mesh into about `count` clusters of nearby vertices, from the topology and the
/// intra reconstruction only, so the decoder derives the same ones. Connected components large
/// enough for a cluster of their own get seeds in proportion to their size, spread by
/// farthest-point sampling in hops, and grow by breadth-first search; vertices of smaller
/// components (and isolated points) join the spatially nearest seed.
void BuildClusters(const float* positions, std::size_t count, SequenceState& state)
{
  FinishClusters(positions, SeedClusters(count, state), state);
}

std::uint32_t FloatBits(float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

float BitsFloat(std::uint32_t bits)
{
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

void EncodeDouble(RangeEncoder& coder, double value)
{
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  coder.EncodeDirect(static_cast<std::uint32_t>(bits >> 32), 32);
  coder.EncodeDirect(static_cast<std::uint32_t>(bits), 32);
}

double DecodeDouble(RangeDecoder& coder)
{
  std::uint64_t bits = static_cast<std::uint64_t>(coder.DecodeDirect(32)) << 32;
  bits |= coder.DecodeDirect(32);
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

/// The intra grid: vertex = Origin + Step x integer code, per axis.
struct IntraGrid
{
  float Origin[3] = { 0.0f, 0.0f, 0.0f };
  double Step = 0.0;

  void Reconstruct(const std::int64_t code[3], float* out) const
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      out[axis] =
        static_cast<float>(this->Origin[axis] + this->Step * static_cast<double>(code[axis]));
    }
  }
};

std::int64_t RoundedQuotient(std::int64_t numerator, std::int64_t denominator)
{
  const std::int64_t twice = 2 * numerator + denominator;
  const std::int64_t quotient = twice / (2 * denominator);
  return (twice % (2 * denominator) < 0) ? quotient - 1 : quotient;
}

/// Adds up, per axis, the values of `vertex`'s mesh neighbours of lower index (the ones an intra
/// frame codes before it); returns how many there are.
template<typename Sum, typename Value>
int SumEarlierNeighbours(const SequenceState& state,
  const Value* values,
  std::size_t vertex,
  Sum sum[3])
{
  int count = 0;
  for (std::uint32_t k = state.Tables->NeighbourOffsets[vertex];
       k < state.Tables->NeighbourOffsets[vertex + 1];
       ++k)
  {
    const std::uint32_t n = state.Tables->Neighbours[k];
    if (n < vertex)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        sum[axis] += values[3 * n + axis];
      }
      ++count;
    }
  }
  return count;
}

/// Rounded mean of the codes of the already coded neighbours, else the previous vertex's code.
void PredictGridCode(const SequenceState& state,
  const std::vector<std::int64_t>& codes,
  std::size_t vertex,
  std::int64_t prediction[3])
{
  std::int64_t sum[3] = { 0, 0, 0 };
  const int count = SumEarlierNeighbours(state, codes.data(), vertex, sum);
  for (int axis = 0; axis < 3; ++axis)
  {
    prediction[axis] = count > 0 ? RoundedQuotient(sum[axis], count)
                                 : (vertex > 0 ? codes[3 * (vertex - 1) + axis] : 0);
  }
}

/// The lossless intra predictor: the mean of the already coded neighbours' floats, else the
/// previous vertex's.
void PredictExactPosition(const SequenceState& state,
  const float* positions,
  std::size_t vertex,
  float prediction[3])
{
  double sum[3] = { 0.0, 0.0, 0.0 };
  const int count = SumEarlierNeighbours(state, positions, vertex, sum);
  for (int axis = 0; axis < 3; ++axis)
  {
    prediction[axis] = count > 0 ? static_cast<float>(sum[axis] / count)
                                 : (vertex > 0 ? positions[3 * (vertex - 1) + axis] : 0.0f);
  }
}

/// The evidence on a lossless intra residual: the already coded neighbours' residuals.
ResidualEvidence ExactEvidence(const SequenceState& state,
  const std::vector<std::int64_t>& codes,
  std::size_t vertex,
  int axis)
{
  ResidualEvidence evidence;
  for (std::uint32_t k = state.Tables->NeighbourOffsets[vertex];
       k < state.Tables->NeighbourOffsets[vertex + 1];
       ++k)
  {
    if (state.Tables->Neighbours[k] < vertex)
    {
      evidence.Add(codes[3 * state.Tables->Neighbours[k] + axis]);
    }
  }
  return evidence;
}

struct IntraModels
{
  BitModel Lossless;
  SignedIntegerModel Residual[3];
  ResidualModels ExactResidual[3];
};

void RequireIntactStream(const RangeDecoder& decoder, const char* what)
{
  if (decoder.IsOverrun())
  {
    throw CodecError(std::string("predictive ") + what + " payload is truncated");
  }
}

} // namespace

namespace
{

/// Predicted frames split the vertices into this many index-ordered blocks, each coded as its own
/// substream with its own models, so that threads code blocks in parallel. The count depends on
/// the vertex count alone (never on the thread count), so the bytes do not either; a block costs
/// a length field and a coder flush (about 5 bytes) per frame, hence at least 1500 vertices each.
constexpr std::size_t VerticesPerBlock = 1500;
constexpr std::size_t MaximumBlocks = 4;

std::size_t BlockCount(std::size_t numberOfPoints)
{
  return std::clamp<std::size_t>(numberOfPoints / VerticesPerBlock, 1, MaximumBlocks);
}

std::size_t BlockStart(std::size_t block, std::size_t blocks, std::size_t numberOfPoints)
{
  return block * numberOfPoints / blocks;
}

/// Where each block's values start in a table of three values a vertex (CodeMagnitudeTable).
std::vector<std::size_t> BlockFirstValues(std::size_t blocks, std::size_t numberOfPoints)
{
  std::vector<std::size_t> first(blocks);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    first[b] = 3 * BlockStart(b, blocks, numberOfPoints);
  }
  return first;
}

/// What the predicted frames of a period learn as they go, as an intra frame leaves it: zero
/// motions last kept, no corrections, no deviations, fresh models.
void ResetPeriodHistory(SequenceState& state, std::size_t blocks)
{
  const std::size_t numberOfPoints = state.Tables->NumberOfPoints;
  const std::size_t clusters = state.Tables->ClusterSize.size();
  state.ClusterMotion.assign(clusters, Motion{});
  state.LastUpdate.assign(clusters, MotionUpdate::Keep);
  state.CorrectedLastFrame.assign(numberOfPoints, 0);
  state.GroupCorrectedLastFrame.assign(blocks * clusters, 0);
  state.GroupPredictorLastFrame.assign(blocks * clusters, DeviationPredictor::Motion);
  state.LastCodeMagnitudes.Reset(3 * numberOfPoints, BlockFirstValues(blocks, numberOfPoints));
  // Every deviation zero, made by the first predicted frame (RequireLastDeviations): the intra
  // frame, whose connectivity parts may still be coded beside its state, has no use for them.
  state.LastDeviation.clear();
  state.MotionContexts = PredictiveModeCoder::MotionModels{};
  state.VertexContexts.assign(blocks, PredictiveModeCoder::VertexModels{});
  state.DecodedContextsId = 0;
}

/// The last deviations of every block, all zero if no predicted frame has set them since the
/// period history was reset: made on the pool's threads (24 bytes a vertex and their page faults,
/// at the first predicted frame of a period).
void RequireLastDeviations(SequenceState& state, std::size_t blocks, WorkerPool& pool)
{
  if (!state.LastDeviation.empty())
  {
    return;
  }
  const std::size_t numberOfPoints = state.Tables->NumberOfPoints;
  state.LastDeviation.resize(blocks);
  pool.ForEach(blocks,
    [&](std::size_t b)
    {
      state.LastDeviation[b].assign(
        3 * (BlockStart(b + 1, blocks, numberOfPoints) - BlockStart(b, blocks, numberOfPoints)),
        0.0);
    });
}

/// The groups of every block (counting sort by cluster, vertex order kept), the neighbour lists
/// ordered for them, and fresh models. A block's groups list its vertices in coding order, so the
/// coding ranks of block [begin, end) are [begin, end) too: a neighbour is in the block and coded
/// before a vertex of rank r when begin <= rank < r (BlockCodedBefore).
void BuildGroups(SequenceState& state, std::size_t blocks, WorkerPool& pool)
{
  const std::size_t numberOfPoints = state.Tables->NumberOfPoints;
  const std::size_t clusters = state.Tables->ClusterSize.size();
  ClusterTables& tables = *state.Tables;
  std::vector<std::uint32_t>& offsets = tables.GroupOffsets;
  offsets.assign(blocks * clusters + 1, 0);
  // A block's groups hold its vertices alone, at its own vertex range of the members: the blocks
  // count, place and order theirs on the pool's threads, each in its own entries of the tables.
  const auto forEachVertexOf = [&](std::size_t b, auto&& visit)
  {
    const std::uint32_t* const clusterOf = tables.ClusterOfVertex.data();
    for (std::size_t i = BlockStart(b, blocks, numberOfPoints);
         i < BlockStart(b + 1, blocks, numberOfPoints);
         ++i)
    {
      visit(b * clusters + clusterOf[i], i);
    }
  };
  pool.ForEach(blocks,
    [&](std::size_t b)
    { forEachVertexOf(b, [&offsets](std::size_t group, std::size_t) { ++offsets[group + 1]; }); });
  for (std::size_t g = 0; g < blocks * clusters; ++g)
  {
    offsets[g + 1] += offsets[g];
  }
  std::vector<std::uint32_t> next(offsets.begin(), offsets.end() - 1);
  tables.GroupMembers.resize(numberOfPoints);
  std::uint32_t* const members = tables.GroupMembers.data();
  pool.ForEach(blocks,
    [&](std::size_t b)
    {
      forEachVertexOf(b,
        [&](std::size_t group, std::size_t i)
        { members[next[group]++] = static_cast<std::uint32_t>(i); });
    });
  // The groups say all that the predicted frames need of the clusters' vertices (freed before
  // the ranks are made, as one pass did: the two tables never take memory together).
  std::vector<std::uint32_t>().swap(tables.ClusterOfVertex);
  // Each vertex's place in the order the predicted frames visit their block's vertices, which
  // only the neighbour lists' order below needs (a list holds vertices of other blocks too, so
  // every rank is made before any list is ordered).
  std::vector<std::uint32_t> codingRank(numberOfPoints);
  pool.ForEach(blocks,
    [&](std::size_t b)
    {
      for (std::size_t k = BlockStart(b, blocks, numberOfPoints);
           k < BlockStart(b + 1, blocks, numberOfPoints);
           ++k)
      {
        codingRank[members[k]] = static_cast<std::uint32_t>(k);
      }
    });
  tables.NeighbourEnds.Reset(numberOfPoints);
  std::vector<std::vector<NeighbourPartEnds::WideCounts>> wide(blocks);
  pool.ForEach(blocks,
    [&](std::size_t b)
    {
      const auto begin = static_cast<std::uint32_t>(BlockStart(b, blocks, numberOfPoints));
      const auto end = static_cast<std::uint32_t>(BlockStart(b + 1, blocks, numberOfPoints));
      std::vector<std::uint32_t> scratch;
      for (std::uint32_t i = begin; i < end; ++i)
      {
        const CodingNeighbourEnds ends = OrderNeighboursForCoding(tables.NeighbourOffsets.data(),
          tables.Neighbours.data(),
          codingRank.data(),
          begin,
          end,
          i,
          scratch);
        const std::uint32_t first = tables.NeighbourOffsets[i];
        tables.NeighbourEnds.SetInRange(i, ends.Coded - first, ends.Block - first, wide[b]);
      }
    });
  for (const std::vector<NeighbourPartEnds::WideCounts>& range : wide)
  {
    tables.NeighbourEnds.AddWide(range);
  }
  ResetPeriodHistory(state, blocks);
}

/// The correction flag's neighbour context: how many of a vertex's neighbours in the same block
/// (never another block's, which another thread may be coding) this frame has coded as corrected
/// so far, capped at 2. Counted forward from each corrected vertex, which are few, rather than
/// gathered at every vertex coded, and only into the neighbours coded after it: a count is read
/// once, when its vertex is coded.
class CorrectedNeighbourCounts
{
public:
  /// Clears the counts of block [begin, end).
  CorrectedNeighbourCounts(const SequenceState& state,
    std::uint8_t* counts,
    std::size_t begin,
    std::size_t end)
    : Offsets(state.Tables->NeighbourOffsets.data())
    , Neighbours(state.Tables->Neighbours.data())
    , Ends(state.Tables->NeighbourEnds)
    , Counts(counts)
  {
    std::fill(counts + begin, counts + end, std::uint8_t{ 0 });
  }

  int Of(std::uint32_t vertex) const { return this->Counts[vertex]; }

  void AddCorrected(std::uint32_t vertex)
  {
    const std::uint32_t first = this->Offsets[vertex];
    for (std::uint32_t k = first + this->Ends.Coded(vertex); k < first + this->Ends.Block(vertex);
         ++k)
    {
      std::uint8_t& count = this->Counts[this->Neighbours[k]];
      count = static_cast<std::uint8_t>(count + (count < 2 ? 1 : 0));
    }
  }

private:
  const std::uint32_t* Offsets;
  const std::uint32_t* Neighbours;
  const NeighbourPartEnds& Ends;
  std::uint8_t* Counts;
};

/// The vertices of one group: members [First, Last) of GroupMembers.
struct GroupRange
{
  const std::uint32_t* First;
  const std::uint32_t* Last;
};

GroupRange GroupOf(const SequenceState& state, std::size_t group)
{
  const std::uint32_t* members = state.Tables->GroupMembers.data();
  return { members + state.Tables->GroupOffsets[group],
    members + state.Tables->GroupOffsets[group + 1] };
}

/// The least EstimatedIntegerBits gives: a zero's (any other value's is at least 3).
constexpr double ZeroCodeBits = 1.0;

double EstimatedIntegerBits(std::int64_t value)
{
  return value == 0 ? ZeroCodeBits : 3.0 + 2.0 * std::log2(static_cast<double>(std::llabs(value)));
}

/// EstimatedIntegerBits from a table for the small values nearly every code has: up to 4096, for
/// the pricing of tight bounds, where the updates not chosen leave errors of thousands of units
/// (with 256, log2 took 5% of horse_collapse's instructions at 1e-6).
class IntegerBitsTable
{
public:
  IntegerBitsTable()
  {
    for (std::size_t v = 0; v < Size; ++v)
    {
      this->Bits[v] = EstimatedIntegerBits(static_cast<std::int64_t>(v));
    }
  }

  /// EstimatedIntegerBits(value) (codes are far from the int64 range, so llabs is safe).
  double OfInteger(std::int64_t value) const
  {
    const auto magnitude = static_cast<std::uint64_t>(std::llabs(value));
    return magnitude < Size ? this->Bits[magnitude] : EstimatedIntegerBits(value);
  }

  /// EstimatedIntegerBits(round(magnitude)) for a non-negative magnitude.
  double OfRounded(double magnitude) const
  {
    const double rounded = magnitude + 0.5;
    // Through int: below Size it truncates alike, without size_t's conversion of values past
    // 2^63.
    return rounded < Size ? this->Bits[static_cast<int>(rounded)]
                          : 3.0 + 2.0 * std::log2(std::floor(rounded));
  }

private:
  static constexpr std::size_t Size = 4096;
  double Bits[Size];
};

/// The encoder's estimate of an escaped vertex: its three floats.
constexpr double EscapedVertexBits = 96.0;

/// A floor under the bits a predictor trial that has `bits` so far ends with once it has estimated
/// `remaining` more vertices: each costs at least three zero codes (escaped ones more), and sums
/// of such costs only grow. The floor is lowered by far more than the roundings of the sums it
/// stands for (below 2^-53 each, relatively, for fewer than 2^32 terms), so a trial it stops could
/// not have won.
double LeastTrialBits(double bits, double remaining)
{
  constexpr double leastVertexBits = 3 * ZeroCodeBits;
  static_assert(leastVertexBits <= EscapedVertexBits, "an escape costs no less");
  return (bits + leastVertexBits * remaining) * (1.0 - 1e-6);
}

/// What a predicted frame codes for one corrected vertex: integer steps from its prediction, or
/// (escaped) the bits of its exact float coordinates.
struct Correction
{
  std::int64_t Code[3];
  bool Escaped;
  /// The encoder's: the residual models' size class of each code (ResidualModels::ClassOf).
  std::uint8_t SizeClass[3] = { 0, 0, 0 };
};

/// A vertex the motion alone leaves outside the bound, the motion's prediction of it, and what its
/// deviation predictions share: the basis (its coded neighbours are CodedNeighbours of the field).
struct PendingVertex
{
  std::uint32_t Index;
  PackedPoint Prediction;
  /// The vertex's position, widened.
  PackedPoint Target;
  DeviationBasis Basis;
};

/// A corrected vertex as one deviation predictor rebuilds it: what is coded, and the position.
struct RebuiltVertex
{
  Correction Coded;
  float Position[3];
};

/// What the evidence keeps of a correction code: its magnitude (saturated, which only a corrupt
/// stream can reach: an encoder's codes are below 2^32).
std::uint32_t CodeMagnitude(std::int64_t code)
{
  const std::uint64_t magnitude =
    code < 0 ? 0 - static_cast<std::uint64_t>(code) : static_cast<std::uint64_t>(code);
  return static_cast<std::uint32_t>(
    std::min<std::uint64_t>(magnitude, std::numeric_limits<std::uint32_t>::max()));
}

/// Adds the code magnitudes of vertex `n` (in block `block`) to each axis's evidence.
void AddCodeEvidence(const CodeMagnitudeTable& codeMagnitudes,
  std::size_t block,
  std::uint32_t n,
  std::array<ResidualEvidence, 3>& evidence)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    evidence[axis].Add(codeMagnitudes.Get(block, 3 * n + axis));
  }
}

/// The evidence on the size of a vertex's correction codes, per axis: the code magnitudes along
/// that axis of its block neighbours coded before it this frame (0 where uncorrected), and its own
/// in the previous frame. `vertex` lies in block `block`.
std::array<ResidualEvidence, 3> CorrectionEvidence(const SequenceState& state,
  const CodeMagnitudeTable& codeMagnitudes,
  std::size_t block,
  std::uint32_t vertex)
{
  std::array<ResidualEvidence, 3> evidence;
  const ClusterTables& tables = *state.Tables;
  const std::uint32_t first = tables.NeighbourOffsets[vertex];
  for (std::uint32_t k = first; k < first + tables.NeighbourEnds.Coded(vertex); ++k)
  {
    AddCodeEvidence(codeMagnitudes, block, tables.Neighbours[k], evidence);
  }
  AddCodeEvidence(state.LastCodeMagnitudes, block, vertex, evidence);
  return evidence;
}

/// The deviations the predictors read in the vertex block that starts at vertex `first`: this
/// frame's (`current`, filled as the vertices are rebuilt) and the previous frame's of `block`,
/// over the neighbours within each vertex's block.
DeviationField DeviationsOf(const SequenceState& state,
  std::size_t block,
  std::size_t first,
  const double* current)
{
  return { state.Tables->NeighbourOffsets.data(),
    state.Tables->Neighbours.data(),
    &state.Tables->NeighbourEnds,
    static_cast<std::uint32_t>(first),
    current,
    state.LastDeviation[block].data() };
}

/// What a corrected vertex's code is taken against: the motion's prediction moved by the deviation
/// the group's temporal predictor expects of the vertex (the encoder's trials and the decoder
/// alike).
Point RefinedPrediction(const Point& prediction,
  DeviationPredictor predictor,
  const DeviationField& field,
  std::uint32_t vertex)
{
  const Point predicted = PredictDeviation(predictor, field, vertex);
  Point refined;
  for (int axis = 0; axis < 3; ++axis)
  {
    refined[axis] = prediction[axis] + predicted[axis];
  }
  return refined;
}

/// The deviation predictor as two binary decisions, in the context of the group's last one.
void EncodeDeviationPredictor(RangeEncoder& coder,
  BitModel (&models)[NumberOfDeviationPredictors - 1],
  DeviationPredictor predictor)
{
  const int value = static_cast<int>(predictor);
  coder.Encode(models[0], value >> 1);
  coder.Encode(models[1 + (value >> 1)], value & 1);
}

DeviationPredictor DecodeDeviationPredictor(RangeDecoder& coder,
  BitModel (&models)[NumberOfDeviationPredictors - 1])
{
  const int high = coder.Decode(models[0]);
  return static_cast<DeviationPredictor>(2 * high + coder.Decode(models[1 + high]));
}

/// Whether two positions are the same bit for bit (a lossless frame's test: -0.0 is not +0.0).
bool SameBits(const float* a, const float* b)
{
  return std::memcmp(a, b, 3 * sizeof(float)) == 0;
}

/// Lossless corrections: the prediction's float and the differences of the floats' ordered
/// integers, which rebuild the original exactly.
void LosslessCode(const Point& prediction, const float* x, std::int64_t code[3])
{
  for (int axis = 0; axis < 3; ++axis)
  {
    code[axis] = OrderedFromFloat(x[axis]) - OrderedFromFloat(static_cast<float>(prediction[axis]));
  }
}

void LosslessPosition(const Point& prediction, const std::int64_t code[3], float* out)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    out[axis] =
      FloatFromOrdered(OrderedFromFloat(static_cast<float>(prediction[axis])) + code[axis]);
  }
}

/// The size of one correction code in world units: the grid step, or for lossless codes (counts of
/// floats) the spacing of floats at the root cube's scale.
double CorrectionUnit(double step, double edge)
{
  return step > 0.0 ? step : edge * std::numeric_limits<float>::epsilon();
}

/// Per block and cluster sums of one least-squares motion fit: the upper triangle of
/// sum [r 1]^T [r 1] (r relative to the centroid) and sum [r 1]^T displacement, two sums to a
/// vector register (PackedVertex.h). Each sum adds the same products in the same order as one
/// scalar sum per entry would.
struct FitSums
{
  /// Row-major upper triangle: r0 r0, r0 r1 | r0 r2, r0 | r1 r1, r1 r2 | r1, r2 r2 | r2, 1.
  DoublePair Normal[5];
  /// sum r_k displacement (k < 3) and sum displacement (k = 3): x and y, then z.
  DoublePair MomentXY[4];
  /// The z moments, two a pair (k = 0, 1 | 2, 3).
  DoublePair MomentZ[2];

  /// Adds a vertex at p (previous frame) moving to x; r = p - centroid, extended by 1. A product
  /// with the constant 1 is the other factor exactly.
  void Add(const float* p, const PackedPoint& centroid, const float* x)
  {
    const PackedPoint previous = WidenToDoubles(PackFloats(p));
    const PackedPoint r = previous - centroid;
    const double r0 = r.XY[0], r1 = r.XY[1], r2 = r.Z;
    this->Normal[0] += r0 * r.XY;
    this->Normal[1] += r0 * DoublePair{ r2, 1.0 };
    this->Normal[2] += r1 * DoublePair{ r1, r2 };
    this->Normal[3] += DoublePair{ 1.0, r2 } * DoublePair{ r1, r2 };
    this->Normal[4] += DoublePair{ r2, 1.0 };
    const PackedPoint displacement = WidenToDoubles(PackFloats(x)) - previous;
    for (int k = 0; k < 3; ++k)
    {
      const double factor = k == 0 ? r0 : k == 1 ? r1 : r2;
      this->MomentXY[k] += factor * displacement.XY;
    }
    this->MomentXY[3] += displacement.XY;
    this->MomentZ[0] += r.XY * displacement.Z;
    this->MomentZ[1] += DoublePair{ r2, 1.0 } * displacement.Z;
  }

  /// Adds another block's sums of the same cluster.
  void Merge(const FitSums& part)
  {
    for (int k = 0; k < 5; ++k)
    {
      this->Normal[k] += part.Normal[k];
    }
    for (int k = 0; k < 4; ++k)
    {
      this->MomentXY[k] += part.MomentXY[k];
    }
    for (int k = 0; k < 2; ++k)
    {
      this->MomentZ[k] += part.MomentZ[k];
    }
  }

  double NormalEntry(int k) const { return this->Normal[k / 2][k % 2]; }
  double Moment(int row, int axis) const
  {
    return axis < 2 ? this->MomentXY[row][axis] : this->MomentZ[row / 2][row % 2];
  }
};

constexpr double Infinity = std::numeric_limits<double>::infinity();
constexpr float FloatInfinity = std::numeric_limits<float>::infinity();

/// Bounding boxes and per-cluster position sums of a reconstruction, per vertex block. A frame
/// accumulates its own while it reconstructs (each block group by group) and the next frame adds
/// the blocks in order, so the result does not depend on how threads share the blocks.
struct BlockGeometry
{
  /// blocks x 3.
  std::vector<double> Lo, Hi;
  /// blocks x clusters x 3.
  std::vector<double> PositionSums;

  void Reset(std::size_t blocks, std::size_t clusters)
  {
    this->Lo.assign(3 * blocks, Infinity);
    this->Hi.assign(3 * blocks, -Infinity);
    this->PositionSums.assign(3 * clusters * blocks, 0.0);
  }
};

/// Adds the vertices of one block to its BlockGeometry entries, group by group, keeping the box
/// and the group's sum in registers.
class BlockGeometryAccumulator
{
public:
  BlockGeometryAccumulator(BlockGeometry& geometry, std::size_t block, std::size_t clusters)
    : Clusters(clusters)
    , Lo(geometry.Lo.data() + 3 * block)
    , Hi(geometry.Hi.data() + 3 * block)
    // data() + offset, not &v[offset]: a mesh with no points has no clusters, and indexing an
    // empty vector is undefined (here and in the other per-block arrays).
    , Sums(geometry.PositionSums.data() + 3 * clusters * block)
  {
  }

  void Add(const float* vertex, Point& groupSum)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      // The box of the floats themselves: exact, and without a conversion on its dependency chain.
      this->BoxLo[axis] = std::min(this->BoxLo[axis], vertex[axis]);
      this->BoxHi[axis] = std::max(this->BoxHi[axis], vertex[axis]);
    }
    AddToSum(vertex, groupSum);
  }

  /// Add's sum alone, where the box is not wanted.
  static void AddToSum(const float* vertex, Point& groupSum)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      groupSum[axis] += vertex[axis];
    }
  }

  /// Widens the box to hold the box of `packed`, whose vertices were floats widened (so
  /// narrowing its coordinates is exact), summed group by group elsewhere.
  void IncludeBox(const PackedGeometry& packed)
  {
    const float lo[3] = { static_cast<float>(packed.Lo.XY[0]),
      static_cast<float>(packed.Lo.XY[1]),
      static_cast<float>(packed.Lo.Z) };
    const float hi[3] = { static_cast<float>(packed.Hi.XY[0]),
      static_cast<float>(packed.Hi.XY[1]),
      static_cast<float>(packed.Hi.Z) };
    for (int axis = 0; axis < 3; ++axis)
    {
      this->BoxLo[axis] = std::min(this->BoxLo[axis], lo[axis]);
      this->BoxHi[axis] = std::max(this->BoxHi[axis], hi[axis]);
    }
  }

  /// A block holds one group per cluster, so its sum is the block's sum for that cluster.
  void FinishGroup(std::uint32_t cluster, const Point& groupSum)
  {
    std::copy(groupSum.begin(), groupSum.end(), this->Sums + 3 * cluster);
  }

  void Finish()
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      this->Lo[axis] = this->BoxLo[axis];
      this->Hi[axis] = this->BoxHi[axis];
    }
  }

  /// Whether every vertex added is finite: a NaN or an infinity makes its cluster's sum non-finite
  /// (float coordinates are too small for finite ones to overflow a double sum).
  bool SumsAreFinite() const
  {
    bool finite = true;
    for (std::size_t k = 0; k < 3 * this->Clusters; ++k)
    {
      finite &= std::isfinite(this->Sums[k]);
    }
    return finite;
  }

private:
  std::size_t Clusters;
  double* Lo;
  double* Hi;
  double* Sums;
  float BoxLo[3] = { FloatInfinity, FloatInfinity, FloatInfinity };
  float BoxHi[3] = { -FloatInfinity, -FloatInfinity, -FloatInfinity };
};

/// The root cube edge and cluster centroids of the reconstruction `geometry` was accumulated
/// from: the blocks added in order.
double CombineBlockGeometry(const BlockGeometry& geometry,
  const std::vector<std::uint32_t>& clusterSize,
  std::size_t numberOfPoints,
  std::vector<Point>& centroids)
{
  const std::size_t blocks = geometry.Lo.size() / 3;
  const std::size_t clusters = clusterSize.size();
  centroids.assign(clusters, Point{ 0.0, 0.0, 0.0 });
  double lo[3] = { Infinity, Infinity, Infinity }, hi[3] = { -Infinity, -Infinity, -Infinity };
  for (std::size_t b = 0; b < blocks; ++b)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      lo[axis] = std::min(lo[axis], geometry.Lo[3 * b + axis]);
      hi[axis] = std::max(hi[axis], geometry.Hi[3 * b + axis]);
    }
    for (std::size_t c = 0; c < clusters; ++c)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        centroids[c][axis] += geometry.PositionSums[3 * (clusters * b + c) + axis];
      }
    }
  }
  for (std::size_t c = 0; c < clusters; ++c)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      centroids[c][axis] /= static_cast<double>(clusterSize[c]);
    }
  }
  return numberOfPoints == 0 ? 0.0 : std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
}

/// Ranges per thread of ForEachRange: the threads take them as they finish, so clusters of uneven
/// cost (those the kept motion holds take one pass, the others two) still share out evenly.
constexpr std::size_t RangesPerThread = 8;

/// Calls task(begin, end) on contiguous ranges covering [0, count): one on a single thread, about
/// RangesPerThread x Size() on more. For loops whose iterations are independent, so that the
/// split cannot change any result.
void ForEachRange(WorkerPool& pool,
  std::size_t count,
  const std::function<void(std::size_t, std::size_t)>& task)
{
  const auto threads = static_cast<std::size_t>(pool.Size());
  const std::size_t ranges = std::min(count, threads == 1 ? 1 : RangesPerThread * threads);
  pool.ForEach(ranges, [&](std::size_t r) { task(r * count / ranges, (r + 1) * count / ranges); });
}

/// The smallest ratio of a cluster fit's spatial Cholesky pivots (square roots of its spread along
/// each axis, roughly) that is still solved by Cholesky.
constexpr double CholeskyPivotRatio = 1e-4;

/// Least-squares motion (x' = x + t + D (x - centroid)) from a cluster's summed normal equations.
Motion SolveMotion(const FitSums& sums)
{
  Eigen::Matrix4d normal;
  double s[10];
  for (int k = 0; k < 10; ++k)
  {
    s[k] = sums.NormalEntry(k);
  }
  normal << s[0], s[1], s[2], s[3], s[1], s[4], s[5], s[6], s[2], s[5], s[7], s[8], s[3], s[6],
    s[8], s[9];
  Eigen::Matrix<double, 4, 3> moment;
  for (int row = 0; row < 4; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      moment(row, column) = sums.Moment(row, column);
    }
  }
  // A Cholesky solve where the cluster spans all three axes, which is nearly always and several
  // times cheaper; the minimum-norm solution of a complete orthogonal decomposition where it is
  // flat or thin (the spatial pivots compared with each other, so the test does not depend on
  // the units of the coordinates).
  const Eigen::LLT<Eigen::Matrix4d> cholesky(normal);
  const Eigen::Vector4d pivots = cholesky.matrixLLT().diagonal();
  const bool wellConditioned = cholesky.info() == Eigen::Success && pivots(3) > 0.0 &&
    pivots.head<3>().minCoeff() > CholeskyPivotRatio * pivots.head<3>().maxCoeff();
  const Eigen::Matrix<double, 4, 3> solution = wellConditioned
    ? Eigen::Matrix<double, 4, 3>(cholesky.solve(moment))
    : Eigen::Matrix<double, 4, 3>(normal.completeOrthogonalDecomposition().solve(moment));
  Motion full;
  for (int row = 0; row < 3; ++row)
  {
    full[row] = solution(3, row);
    for (int column = 0; column < 3; ++column)
    {
      full[3 + 3 * row + column] = solution(column, row);
    }
  }
  return full;
}

} // namespace

struct PredictiveModeCoder::PredictedWorkspace
{
  explicit PredictedWorkspace(int threads)
    : Pool(threads)
  {
  }

  WorkerPool Pool;
  /// The reconstruction being coded, per block, for the next frame's centroids and bound.
  BlockGeometry Geometry;
  std::vector<FitSums> Fits;
  /// Per cluster, whether its kept motion holds every vertex within the bound.
  std::vector<KeptHold> KeptHolds;
  /// blocks x clusters x update kinds: estimated correction bits of each candidate update.
  std::vector<double> BlockBits;
  std::vector<std::array<double, MotionUpdateKinds>> CandidateBits;
  std::vector<std::array<std::array<std::int64_t, 12>, MotionUpdateKinds>> CandidateCodes;
  std::vector<std::array<Motion, MotionUpdateKinds>> CandidateMotion;
  std::vector<Motion> ChosenMotion;
  std::vector<MotionUpdate> Updates;
  /// The new reconstruction, and the checksum of each of its blocks (the next reference's).
  std::vector<float> Current;
  std::vector<std::uint64_t> BlockChecksum;
  /// Per vertex: corrected this frame, and the neighbour context's counts.
  std::vector<std::uint8_t> Corrected, NeighbourCounts;
  std::vector<std::uint8_t> GroupCorrected;
  std::vector<DeviationPredictor> GroupPredictor;
  /// A decoder's, per vertex and axis (the deviations per vertex block): this frame's correction
  /// code magnitudes and deviations (SequenceState::LastCodeMagnitudes, LastDeviation), which
  /// become the state's only once the whole frame has decoded (a refused packet leaves the state
  /// as it was). An encoder sets its magnitudes in the state's table in place, and rebuilds each
  /// block's deviations into a buffer it borrows (BlockDeviations), which then takes the place of
  /// the block's last ones: beside the state it holds one block's deviations a thread, not a
  /// second set of all (1M-vertex torus, 4 blocks, one thread: 24 bytes a vertex less).
  CodeMagnitudeTable CodeMagnitudes;
  std::vector<std::vector<double>> Deviation;
  BufferLending<std::vector<double>> BlockDeviations;
  std::vector<std::vector<Correction>> BlockCorrections;
  /// Per block, the group being coded: its corrected vertices, and what the predictor tried and
  /// the best one so far rebuild of them.
  std::vector<std::vector<PendingVertex>> BlockPending;
  std::vector<std::vector<RebuiltVertex>> BlockTrial, BlockBestTrial;
  std::vector<std::vector<std::uint8_t>> BlockBytes;
  std::vector<std::size_t> CorrectedPerBlock;
  /// Per block, the largest squared distance of a rebuilt vertex from its position (encoder).
  std::vector<double> BlockLargestSquaredError;
  std::vector<ByteSpan> Spans;
  /// The decoder's centroids of a long-term reference, measured beside the state (which keeps
  /// the previous frame's until the frame has decoded, as a refused packet must leave it).
  std::vector<Point> ReferenceCentroids;
  /// The decoder's working copy of the blocks' contexts: a copy of the sequence state's contexts
  /// named DecodedModelsOf (0: of none) but in their stale classes.
  std::vector<VertexModels> DecodedModels;
  std::vector<StaleResidualClasses> DecodedModelsStale;
  std::uint64_t DecodedModelsOf = 0;
  std::vector<std::uint8_t> BlockWrongReference, BlockTruncated, BlockNonFinite;
  IntegerBitsTable EstimatedBits;

  /// Sizes the per-vertex and per-block buffers that the encoder and the decoder fill alike, and
  /// starts the group predictors from the last frame's.
  void PrepareFrame(const SequenceState& state,
    std::size_t numberOfPoints,
    std::size_t blocks,
    std::size_t clusters);
  /// Makes the frame just coded the sequence's last: what the next predicted frame is coded against
  /// (the side-specific contexts, and a decoder's code magnitudes and deviations, are the
  /// caller's).
  void AdoptCodedFrame(SequenceState& state, std::vector<float>& reconstruction);
};

void PredictiveModeCoder::PredictedWorkspace::PrepareFrame(const SequenceState& state,
  std::size_t numberOfPoints,
  std::size_t blocks,
  std::size_t clusters)
{
  this->Current.resize(3 * numberOfPoints);
  this->BlockChecksum.resize(blocks);
  this->Corrected.resize(numberOfPoints);
  this->NeighbourCounts.resize(numberOfPoints);
  this->GroupCorrected.resize(blocks * clusters);
  this->GroupPredictor = state.GroupPredictorLastFrame;
  this->BlockCorrections.resize(blocks);
  this->CorrectedPerBlock.assign(blocks, 0);
  this->Geometry.Reset(blocks, clusters);
}

void PredictiveModeCoder::PredictedWorkspace::AdoptCodedFrame(SequenceState& state,
  std::vector<float>& reconstruction)
{
  state.LastRootCubeEdge = CombineBlockGeometry(
    this->Geometry, state.Tables->ClusterSize, state.Tables->NumberOfPoints, state.LastCentroids);
  state.ClusterMotion.swap(this->ChosenMotion);
  state.LastUpdate.swap(this->Updates);
  state.CorrectedLastFrame.swap(this->Corrected);
  state.GroupCorrectedLastFrame.swap(this->GroupCorrected);
  state.ReferenceBlockChecksum.swap(this->BlockChecksum);
  state.GroupPredictorLastFrame.swap(this->GroupPredictor);
  reconstruction.swap(this->Current);
}

PredictiveModeCoder::PredictiveModeCoder(const CodecParameters& parameters)
  : Parameters(parameters)
{
}

PredictiveModeCoder::~PredictiveModeCoder() = default;

PredictiveModeCoder::PredictedWorkspace& PredictiveModeCoder::Work()
{
  if (!this->Workspace)
  {
    this->Workspace = std::make_unique<PredictedWorkspace>(this->Parameters.Threads);
  }
  return *this->Workspace;
}

std::unique_ptr<ModeCoder> PredictiveModeCoder::Clone() const
{
  auto copy = std::make_unique<PredictiveModeCoder>(this->Parameters);
  copy->State = this->State;
  copy->Decoded = this->Decoded;
  return copy;
}

std::size_t PredictiveModeCoder::StateBytes() const
{
  // The cluster tables are shared with the copies, and not counted.
  const SequenceState& state = this->State;
  // Deviations not made yet (since an intra frame) are counted too: the next predicted frame
  // makes them, so a copy kept as a checkpoint holds them once it is coded on from.
  std::size_t deviationBytes =
    state.LastDeviation.empty() ? 3 * state.Tables->NumberOfPoints * sizeof(double) : 0;
  for (const std::vector<double>& blockDeviations : state.LastDeviation)
  {
    deviationBytes += ElementBytes(blockDeviations);
  }
  return ElementBytes(state.ClusterMotion) + ElementBytes(state.LastUpdate) +
    ElementBytes(state.CorrectedLastFrame) + ElementBytes(state.ReferenceBlockChecksum) +
    ElementBytes(state.LastCentroids) + ElementBytes(state.GroupCorrectedLastFrame) +
    state.LastCodeMagnitudes.Bytes() + deviationBytes +
    ElementBytes(state.GroupPredictorLastFrame) + sizeof(state.MotionContexts) +
    ElementBytes(state.VertexContexts) + state.Window.StateBytes() +
    (state.WindowCentroids.empty()
        ? 0
        : state.WindowCentroids.size() * ElementBytes(state.WindowCentroids.front()));
}

namespace
{

/// A new SequenceState::DecodedContextsId: every decoder's contexts get ids of their own.
std::uint64_t NextDecodedContextsId()
{
  static std::atomic<std::uint64_t> lastId{ 0 };
  return ++lastId;
}

/// The checksum of block `block`'s positions in a frame of `numberOfPoints`.
std::uint64_t BlockChecksum(const float* positions, std::size_t block, std::size_t numberOfPoints)
{
  const std::size_t blocks = BlockCount(numberOfPoints);
  const std::size_t begin = BlockStart(block, blocks, numberOfPoints);
  const std::size_t end = BlockStart(block + 1, blocks, numberOfPoints);
  return PositionChecksum(positions + 3 * begin, 3 * (end - begin));
}

/// The cluster centroids of `positions`, measured block by block into `geometry`; with `edge`
/// their root cube edge too, and with `checksums` (one per block) each block's checksum, in the
/// same pass.
void MeasureGeometry(WorkerPool& pool,
  BlockGeometry& geometry,
  const float* positions,
  const SequenceState& state,
  std::vector<Point>& centroids,
  double* edge,
  std::uint64_t* checksums)
{
  const std::size_t numberOfPoints = state.Tables->NumberOfPoints;
  const std::size_t clusters = state.Tables->ClusterSize.size();
  const std::size_t blocks = BlockCount(numberOfPoints);
  geometry.Reset(blocks, clusters);
  pool.ForEach(blocks,
    [&](std::size_t b)
    {
      if (checksums)
      {
        checksums[b] = BlockChecksum(positions, b, numberOfPoints);
      }
      BlockGeometryAccumulator accumulator(geometry, b, clusters);
      const auto sumGroups = [&](auto&& add)
      {
        for (std::uint32_t c = 0; c < clusters; ++c)
        {
          Point sum{ 0.0, 0.0, 0.0 };
          const GroupRange group = GroupOf(state, b * clusters + c);
          for (const std::uint32_t* i = group.First; i != group.Last; ++i)
          {
            add(positions + 3 * *i, sum);
          }
          accumulator.FinishGroup(c, sum);
        }
      };
      if (edge)
      {
        sumGroups(
          [&accumulator](const float* vertex, Point& sum) { accumulator.Add(vertex, sum); });
      }
      else
      {
        sumGroups(BlockGeometryAccumulator::AddToSum);
      }
      accumulator.Finish();
    });
  const double measuredEdge =
    CombineBlockGeometry(geometry, state.Tables->ClusterSize, numberOfPoints, centroids);
  if (edge)
  {
    *edge = measuredEdge;
  }
}

/// Makes `positions` the reference of the next predicted frame: their root cube edge, cluster
/// centroids and block checksums (after an intra frame; predicted frames accumulate theirs while
/// they reconstruct).
void MeasureReference(WorkerPool& pool,
  BlockGeometry& geometry,
  const float* positions,
  SequenceState& state)
{
  state.ReferenceBlockChecksum.resize(BlockCount(state.Tables->NumberOfPoints));
  MeasureGeometry(pool,
    geometry,
    positions,
    state,
    state.LastCentroids,
    &state.LastRootCubeEdge,
    state.ReferenceBlockChecksum.data());
}

/// A predicted frame stored raw (RawPositions.h) becomes the reference as it is, and the period
/// starts learning afresh from it: whatever the frame's coding would have taught the encoder's
/// models, the decoder never saw.
void AdoptRawFrame(WorkerPool& pool,
  BlockGeometry& geometry,
  const std::vector<float>& positions,
  SequenceState& state)
{
  ResetPeriodHistory(state, BlockCount(state.Tables->NumberOfPoints));
  MeasureReference(pool, geometry, positions.data(), state);
}

/// The cluster centroids of window entry `back`: those kept beside the window
/// (SequenceState::WindowCentroids), else measured into `measured` (its centroids alone: its
/// checksums would go unread, a long-term entry being the window's own copy, its box dropped).
const std::vector<Point>& EntryCentroids(WorkerPool& pool,
  BlockGeometry& geometry,
  std::size_t back,
  const SequenceState& state,
  std::vector<Point>& measured)
{
  if (state.WindowCentroids.size() + 1 == state.Window.Entries())
  {
    return state.WindowCentroids[back - 1];
  }
  MeasureGeometry(
    pool, geometry, state.Window.Earlier(back).data(), state, measured, nullptr, nullptr);
  return measured;
}

/// Makes entry `back` of the window the frame the next predicted frame is predicted from: its
/// positions and centroids. The bound stays the previous frame's root cube, which the guarantee
/// is stated against. The rest of the state stays the previous frame's too: its motion and
/// deviations, measured against its own reference, are the temporal history (a frame of a
/// repeating period moves from a period ago as the frame before it did; measured on horse_gallop,
/// keeping them gives 0.2 to 0.4% fewer bytes at 1e-4 to ME 0 than restarting them from zero,
/// 0.1% more at 1e-3).
void AdoptLongTermReference(WorkerPool& pool,
  BlockGeometry& geometry,
  std::size_t back,
  SequenceState& state)
{
  state.LastCentroids = EntryCentroids(pool, geometry, back, state, state.LastCentroids);
}

/// Makes `previous`, the frame a predicted frame was coded against, entry 1 of the window once
/// the frame is coded, `currentBack` the entry it was coded against: its buffer is handed over,
/// not copied. `previous` is then left with the buffer of the frame the window dropped, unless a
/// copy of the coder (a checkpoint, or the state kept to restore a refused packet) still shares
/// that frame, and empty otherwise: as the next frame's buffer it spares PrepareFrame a serial
/// pass that allocates and zeroes 12 bytes a vertex (every vertex is written before it is read).
/// `previousSample` is its sample where the encoder's screen took it already (null otherwise).
void PushPrevious(ReferenceWindow& window,
  std::vector<float>& previous,
  std::size_t currentBack,
  ReferenceWindow::Sample previousSample)
{
  const std::shared_ptr<std::vector<float>> dropped = window.Push(
    window.Stores() ? std::make_shared<std::vector<float>>(std::move(previous)) : nullptr,
    currentBack,
    std::move(previousSample));
  if (dropped && dropped.use_count() == 1)
  {
    previous = std::move(*dropped);
  }
}

/// PushPrevious keeping the centroids of the frames the window stores beside them
/// (SequenceState::WindowCentroids): `previousCentroids` are those of `previous`. Where the
/// window already holds frames without theirs, none are kept.
void PushWithCentroids(SequenceState& state,
  std::vector<float>& previous,
  std::vector<Point>&& previousCentroids,
  std::size_t currentBack,
  ReferenceWindow::Sample previousSample = nullptr)
{
  std::deque<std::vector<Point>>& centroids = state.WindowCentroids;
  if (centroids.size() + 1 != state.Window.Entries())
  {
    centroids.clear();
  }
  else if (state.Window.Stores())
  {
    centroids.push_front(std::move(previousCentroids));
    if (centroids.size() > state.Window.StoredCapacity())
    {
      centroids.pop_back();
    }
  }
  PushPrevious(state.Window, previous, currentBack, std::move(previousSample));
}

/// The reference field that opens the motion stream: one adaptive bit, and for a long-term
/// reference its entry in the window less one as direct bits.
constexpr int ReferenceBackBits = 5;
static_assert(MaximumEarlierFrames <= (1u << ReferenceBackBits),
  "the reference field must name every earlier entry of the window");

void EncodeReferenceChoice(RangeEncoder& coder,
  PredictiveModeCoder::MotionModels& models,
  std::size_t back)
{
  coder.Encode(models.LongTermReference, back > 0 ? 1 : 0);
  if (back > 0)
  {
    coder.EncodeDirect(static_cast<std::uint32_t>(back - 1), ReferenceBackBits);
  }
}

std::size_t DecodeReferenceChoice(RangeDecoder& coder, PredictiveModeCoder::MotionModels& models)
{
  return coder.Decode(models.LongTermReference) == 1
    ? static_cast<std::size_t>(coder.DecodeDirect(ReferenceBackBits)) + 1
    : 0;
}

} // namespace

std::vector<std::uint8_t> PredictiveModeCoder::EncodeIntra(const float* positions,
  const Topology& topology,
  std::vector<float>& reconstruction,
  FrameStatistics& statistics)
{
  const std::size_t numberOfPoints = topology.NumberOfPoints;
  const double maximumError = this->Parameters.MaximumError;
  SequenceState state;
  BuildNeighbourLists(
    topology, this->Work().Pool, state.Tables->NeighbourOffsets, state.Tables->Neighbours);

  IntraGrid grid;
  std::vector<std::int64_t> codes(3 * numberOfPoints, 0);
  reconstruction.assign(3 * numberOfPoints, 0.0f);
  double lo[3] = { 0.0, 0.0, 0.0 };
  for (int axis = 0; axis < 3 && numberOfPoints > 0; ++axis)
  {
    lo[axis] = positions[axis];
    for (std::size_t i = 1; i < numberOfPoints; ++i)
    {
      lo[axis] = std::min(lo[axis], static_cast<double>(positions[3 * i + axis]));
    }
    grid.Origin[axis] = static_cast<float>(lo[axis]);
  }
  // The decoded box can shrink by half a step per side, so the step leaves room for that; a few
  // smaller steps are tried if float rounding still breaks the bound, then lossless floats.
  const double edge = RootCubeEdge(positions, numberOfPoints);
  const double largestStep = 2.0 * maximumError * edge / (std::sqrt(3.0) + 2.0 * maximumError);
  bool gridHolds = false;
  for (int attempt = 0; attempt < 4 && largestStep > 0.0 && !gridHolds; ++attempt)
  {
    grid.Step = largestStep * std::pow(0.99, attempt);
    gridHolds = true;
    for (std::size_t i = 0; i < 3 * numberOfPoints && gridHolds; ++i)
    {
      const double code = RoundHalfAwayFromZero((positions[i] - grid.Origin[i % 3]) / grid.Step);
      gridHolds = std::fabs(code) < MaximumResidualCode;
      codes[i] = gridHolds ? static_cast<std::int64_t>(code) : 0;
    }
    for (std::size_t i = 0; i < numberOfPoints && gridHolds; ++i)
    {
      grid.Reconstruct(&codes[3 * i], &reconstruction[3 * i]);
    }
    const BoundTest withinBound(maximumError * RootCubeEdge(reconstruction.data(), numberOfPoints));
    for (std::size_t i = 0; i < numberOfPoints && gridHolds; ++i)
    {
      gridHolds = withinBound.Holds(&reconstruction[3 * i], positions + 3 * i);
    }
  }

  RangeEncoder coder;
  IntraModels models;
  coder.Encode(models.Lossless, gridHolds ? 0 : 1);
  if (gridHolds)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      coder.EncodeDirect(FloatBits(grid.Origin[axis]), 32);
    }
    EncodeDouble(coder, grid.Step);
    for (std::size_t i = 0; i < numberOfPoints; ++i)
    {
      std::int64_t prediction[3];
      PredictGridCode(state, codes, i, prediction);
      for (int axis = 0; axis < 3; ++axis)
      {
        models.Residual[axis].Encode(coder, codes[3 * i + axis] - prediction[axis]);
      }
    }
  }
  else
  {
    reconstruction.assign(positions, positions + 3 * numberOfPoints);
    for (std::size_t i = 0; i < numberOfPoints; ++i)
    {
      float prediction[3];
      PredictExactPosition(state, positions, i, prediction);
      for (int axis = 0; axis < 3; ++axis)
      {
        codes[3 * i + axis] =
          OrderedFromFloat(positions[3 * i + axis]) - OrderedFromFloat(prediction[axis]);
        models.ExactResidual[axis].Encode(
          coder, codes[3 * i + axis], ExactEvidence(state, codes, i, axis));
      }
    }
  }

  std::vector<std::uint8_t> payload = coder.Finish();
  if (PrefersRawPositions(payload.size(), numberOfPoints))
  {
    payload = StoreRawPositions(positions, numberOfPoints);
    reconstruction.assign(positions, positions + 3 * numberOfPoints);
  }
  // Released before the cluster tables are built, which is when an intra frame peaks.
  std::vector<std::int64_t>().swap(codes);
  BuildClusters(reconstruction.data(), ClusterCount(numberOfPoints, maximumError), state);
  BuildGroups(state, BlockCount(numberOfPoints), this->Work().Pool);
  MeasureReference(this->Work().Pool, this->Work().Geometry, reconstruction.data(), state);
  state.Window.Reset(numberOfPoints, true);
  this->State = std::move(state);
  statistics.DirectVertices = numberOfPoints;
  statistics.Matrices = 0;
  statistics.OctreeNodes = this->State.Tables->ClusterSize.size();
  statistics.RootCubeEdge = this->State.LastRootCubeEdge;
  return payload;
}

void PredictiveModeCoder::DecodeIntra(ByteSpan payload,
  const Topology& topology,
  std::vector<float>& reconstruction)
{
  const std::size_t numberOfPoints = topology.NumberOfPoints;
  RangeDecoder coder(payload.Data, payload.Size);
  IntraModels models;
  // Every coordinate costs at least one coded symbol, which FrameDecoder has bounded the points by.
  const bool raw = IsRawPositions(payload, numberOfPoints);
  const bool lossless = !raw && coder.Decode(models.Lossless) == 1;
  SequenceState state;
  BuildNeighbourLists(
    topology, this->Work().Pool, state.Tables->NeighbourOffsets, state.Tables->Neighbours);
  std::vector<float> decoded(3 * numberOfPoints);
  auto decodePositions = [&]()
  {
    if (raw)
    {
      LoadRawPositions(payload, decoded);
    }
    else if (!lossless)
    {
      IntraGrid grid;
      for (int axis = 0; axis < 3; ++axis)
      {
        grid.Origin[axis] = BitsFloat(coder.DecodeDirect(32));
      }
      grid.Step = DecodeDouble(coder);
      std::vector<std::int64_t> codes(3 * numberOfPoints);
      for (std::size_t i = 0; i < numberOfPoints; ++i)
      {
        std::int64_t prediction[3];
        PredictGridCode(state, codes, i, prediction);
        for (int axis = 0; axis < 3; ++axis)
        {
          codes[3 * i + axis] = prediction[axis] + models.Residual[axis].Decode(coder);
        }
        grid.Reconstruct(&codes[3 * i], &decoded[3 * i]);
      }
    }
    else
    {
      std::vector<std::int64_t> codes(3 * numberOfPoints);
      for (std::size_t i = 0; i < numberOfPoints; ++i)
      {
        float prediction[3];
        PredictExactPosition(state, decoded.data(), i, prediction);
        for (int axis = 0; axis < 3; ++axis)
        {
          codes[3 * i + axis] =
            models.ExactResidual[axis].Decode(coder, ExactEvidence(state, codes, i, axis));
          decoded[3 * i + axis] =
            FloatFromOrdered(OrderedFromFloat(prediction[axis]) + codes[3 * i + axis]);
        }
      }
    }
    RequireIntactStream(coder, "intra");
    RequireFiniteDecoded(decoded, "predictive intra");
  };
  // The clusters' seeds and breadth-first growth need only the topology: on a second thread they
  // are found while the positions decode (whose stream is one coder, so one thread).
  std::vector<std::uint32_t> seeds;
  this->Work().Pool.ForEach(2,
    [&](std::size_t task)
    {
      if (task == 0)
      {
        decodePositions();
      }
      else
      {
        seeds = SeedClusters(ClusterCount(numberOfPoints, this->Parameters.MaximumError), state);
      }
    });
  FinishClusters(decoded.data(), seeds, state);
  BuildGroups(state, BlockCount(numberOfPoints), this->Work().Pool);
  MeasureReference(this->Work().Pool, this->Work().Geometry, decoded.data(), state);
  state.Window.Reset(numberOfPoints, false);
  reconstruction = std::move(decoded);
  this->State = std::move(state);
  this->Decoded = FrameStatistics();
  this->Decoded.DirectVertices = numberOfPoints;
}

std::vector<std::uint8_t> PredictiveModeCoder::EncodePredicted(const float* positions,
  std::vector<float>& reconstruction,
  FrameStatistics& statistics)
{
  // An earlier frame of the window is tried only when the screen finds it closer than the
  // previous one (periodic motion: horse_gallop's frames 24..47 repeat 0..23 within 1e-4 of the
  // cube, and move 0.1 to 0.6 of it from frame to frame). A stricter screen (a quarter of the
  // previous frame's squared distance) missed the frames that follow a long-term one at coarse
  // bounds, whose reconstruction errors hide the repeat from the screen.
  ReferenceWindow::Sample previousSample;
  const std::size_t candidate =
    this->State.Window.NearerEntry(positions, reconstruction.data(), &previousSample);
  // Kept beside the previous frame in the window, as a decoder keeps them: a long-term trial
  // against it then measures them no more.
  std::vector<Point> previousCentroids = this->State.LastCentroids;
  std::vector<std::uint8_t> payload;
  std::size_t chosen = 0;
  if (candidate == 0)
  {
    // Never given up, so never empty.
    payload = *this->EncodeAgainstReference(positions, reconstruction, statistics, 0, NeverGiveUp);
  }
  else
  {
    SequenceState before = this->State;
    std::vector<float> longTermReconstruction = this->State.Window.Earlier(candidate);
    FrameStatistics longTermStatistics = statistics;
    std::vector<std::uint8_t> longTerm;
    try
    {
      AdoptLongTermReference(this->Work().Pool, this->Work().Geometry, candidate, this->State);
      longTerm = *this->EncodeAgainstReference(
        positions, longTermReconstruction, longTermStatistics, candidate, NeverGiveUp);
    }
    catch (...)
    {
      this->State = std::move(before);
      throw;
    }
    SequenceState afterLongTerm = std::move(this->State);
    this->State = std::move(before);
    // Given up once the long-term coding is bound to be kept: on horse_gallop's and
    // elephant_gallop's repeated frames at 1%, before it fits a motion (a long-term coding of 5 to
    // 17 bytes against 500 to 1800).
    std::optional<std::vector<std::uint8_t>> previous = this->EncodeAgainstReference(positions,
      reconstruction,
      statistics,
      0,
      this->State.Window.PreviousBytesYielding(candidate, longTerm.size()));
    if (previous && !this->State.Window.KeepsLongTerm(candidate, longTerm.size(), previous->size()))
    {
      payload = std::move(*previous);
    }
    else
    {
      this->State = std::move(afterLongTerm);
      reconstruction.swap(longTermReconstruction);
      statistics = longTermStatistics;
      payload.swap(longTerm);
      chosen = candidate;
    }
  }
  // The last coding above was against the previous frame, which it left in the workspace.
  PushWithCentroids(this->State,
    this->Work().Current,
    std::move(previousCentroids),
    chosen,
    std::move(previousSample));
  return payload;
}

std::optional<std::vector<std::uint8_t>> PredictiveModeCoder::EncodeAgainstReference(
  const float* positions,
  std::vector<float>& reconstruction,
  FrameStatistics& statistics,
  std::size_t referenceBack,
  std::size_t giveUpBytes)
{
  if (this->Parameters.MaximumError > 0.0)
  {
    return this->EncodePredictedFrame(
      positions, reconstruction, statistics, referenceBack, false, giveUpBytes);
  }
  // A lossless frame is coded twice, with the fitted motion and with every cluster still (each
  // vertex then predicted from its own last positions and its neighbours' motion), and keeps the
  // smaller: the fitted motion pays on articulated and cloth motion (Dance 2.14 -> 2.35), still
  // clusters on the small smooth vibrations of a simulation, which the temporal predictor then
  // extrapolates (skfem_plate_impact 3.39 with the motion alone, 3.64 without).
  SequenceState before = this->State;
  std::vector<float> stillReconstruction = reconstruction;
  FrameStatistics stillStatistics = statistics;
  const std::optional<std::vector<std::uint8_t>> still = this->EncodePredictedFrame(
    positions, stillReconstruction, stillStatistics, referenceBack, true, giveUpBytes);
  SequenceState afterStill = std::move(this->State);
  this->State = std::move(before);
  // The fitted coding is given up too once it is bound to be larger than the still one.
  std::optional<std::vector<std::uint8_t>> fitted = this->EncodePredictedFrame(positions,
    reconstruction,
    statistics,
    referenceBack,
    false,
    still ? std::min(giveUpBytes, still->size() + 1) : giveUpBytes);
  if (still && (!fitted || still->size() < fitted->size()))
  {
    this->State = std::move(afterStill);
    reconstruction.swap(stillReconstruction);
    statistics = stillStatistics;
    return still;
  }
  return fitted;
}

std::optional<std::vector<std::uint8_t>> PredictiveModeCoder::EncodePredictedFrame(
  const float* positions,
  std::vector<float>& reconstruction,
  FrameStatistics& statistics,
  std::size_t referenceBack,
  bool allStill,
  std::size_t giveUpBytes)
{
  SequenceState& state = this->State;
  PredictedWorkspace& work = this->Work();
  const std::size_t numberOfPoints = state.Tables->NumberOfPoints;
  const std::size_t clusters = state.Tables->ClusterSize.size();
  const std::size_t blocks = BlockCount(numberOfPoints);
  const char* const wrongReference =
    "predictive mode: the reference is not the frame this encoder coded last";
  if (reconstruction.size() != 3 * numberOfPoints || state.VertexContexts.size() != blocks)
  {
    throw CodecError(wrongReference);
  }
  const float* previous = reconstruction.data();
  const double edge = state.LastRootCubeEdge;
  const bool lossless = this->Parameters.MaximumError == 0.0;
  const double bound = this->Parameters.MaximumError * edge;
  const double step = CorrectionStep(bound);
  const double unit = CorrectionUnit(step, edge);
  const double inverseUnit = unit > 0.0 ? 1.0 / unit : 0.0;

  const Point* centroids = state.LastCentroids.data();
  // Whether the payload is bound to reach giveUpBytes once `codedBytes` of its streams are known:
  // the streams' sizes add a byte each but the last's, and the raw fallback caps it.
  const auto boundToGiveUp = [&](std::size_t codedBytes)
  { return LeastPositionPayload(blocks - 1 + codedBytes, numberOfPoints) >= giveUpBytes; };
  // Bound to whatever is coded: given up before any fit, not before the reference is checked.
  const bool givenUpAlready = boundToGiveUp(0);
  // The reference goes where a completed coding leaves it (AdoptCodedFrame), so that the caller
  // pushes the Current buffer to the window whichever coding it keeps.
  const auto givenUp = [&]() -> std::optional<std::vector<std::uint8_t>>
  {
    reconstruction.swap(work.Current);
    return std::nullopt;
  };

  // Whether each cluster's kept motion holds all its vertices without a correction. Keep then
  // costs the fewest motion bits (no entry, where every other update codes some) and no
  // correction bits, so nothing else can win, and the cluster needs no fit; unless it has stopped,
  // and would drift on with its motion as far as the bound allows: it stands still where that
  // fits closer (KeptHold::StillCloser), and is fitted. A frame coded all still chooses no update,
  // and fits no cluster.
  const double squaredBound = bound * bound;
  work.KeptHolds.assign(clusters, KeptHold::No);
  ForEachRange(work.Pool,
    givenUpAlready || allStill ? 0 : clusters,
    [&](std::size_t firstCluster, std::size_t lastCluster)
    {
      for (std::size_t c = firstCluster; c < lastCluster; ++c)
      {
        const PackedVertexMap kept = VertexMapOf(KeptMotion(state, c, bound, edge), centroids[c]);
        bool keptHolds = true, stillHolds = true;
        double keptSquares = 0.0, stillSquares = 0.0;
        for (std::size_t b = 0; b < blocks && keptHolds; ++b)
        {
          const GroupRange group = GroupOf(state, b * clusters + c);
          for (const std::uint32_t* i = group.First; i != group.Last && keptHolds; ++i)
          {
            const float* p = previous + 3 * *i;
            const PackedPoint x = WidenToDoubles(PackFloats(positions + 3 * *i));
            const double squared = SquaredNorm(kept(p) - x);
            keptHolds = !(squared > squaredBound);
            // The sums only compare while still holds: once it does not, kept's test alone.
            if (stillHolds)
            {
              const double stillSquared = SquaredNorm(WidenToDoubles(PackFloats(p)) - x);
              stillHolds = !(stillSquared > squaredBound);
              keptSquares += squared;
              stillSquares += stillSquared;
            }
          }
        }
        if (keptHolds)
        {
          work.KeptHolds[c] =
            stillHolds && stillSquares < keptSquares ? KeptHold::StillCloser : KeptHold::Alone;
        }
      }
    });

  // Least-squares motion of each cluster from the previous reconstruction to this frame; the
  // same pass checks that the previous reconstruction is the one this coder produced.
  work.Fits.resize(blocks * clusters);
  work.BlockWrongReference.assign(blocks, 0);
  work.Pool.ForEach(blocks,
    [&](std::size_t b)
    {
      // Only the previous frame, which the caller hands in, can be the wrong one: a long-term
      // entry's checksums were just measured from the window, and EncodePredicted codes against
      // its own copy of that entry.
      work.BlockWrongReference[b] = referenceBack == 0 &&
          BlockChecksum(previous, b, numberOfPoints) != state.ReferenceBlockChecksum[b]
        ? 1
        : 0;
      for (std::uint32_t c = 0; c < (givenUpAlready || allStill ? 0 : clusters); ++c)
      {
        if (work.KeptHolds[c] == KeptHold::Alone)
        {
          continue;
        }
        FitSums sums{};
        const PackedPoint centroid = PackDoubles(centroids[c].data());
        const GroupRange group = GroupOf(state, b * clusters + c);
        for (const std::uint32_t* i = group.First; i != group.Last; ++i)
        {
          sums.Add(previous + 3 * *i, centroid, positions + 3 * *i);
        }
        work.Fits[clusters * b + c] = sums;
      }
    });
  if (std::find(work.BlockWrongReference.begin(), work.BlockWrongReference.end(), 1) !=
    work.BlockWrongReference.end())
  {
    throw CodecError(wrongReference);
  }
  if (givenUpAlready)
  {
    return givenUp();
  }
  // Until the motion is chosen nothing of the sequence state has changed: the places to give up.
  this->StopIfCancelled();

  RequireLastDeviations(state, blocks, work.Pool);
  // Candidate codes per cluster and update kind (keep, translation, full, still), and their bits.
  // With D kept, the best translation is the mean displacement (the relative positions average
  // to zero).
  work.CandidateCodes.resize(clusters);
  work.CandidateMotion.resize(clusters);
  work.CandidateBits.resize(clusters);
  ForEachRange(work.Pool,
    clusters,
    [&](std::size_t first, std::size_t last)
    {
      for (std::size_t c = first; c < last; ++c)
      {
        work.CandidateCodes[c][StillIndex].fill(0);
        work.CandidateMotion[c][StillIndex] = Motion{};
        work.CandidateBits[c][StillIndex] = 2.0 + 3.0 * work.EstimatedBits.OfInteger(0);
        if (allStill)
        {
          continue;
        }
        if (work.KeptHolds[c] == KeptHold::Alone)
        {
          // Unfitted: keep is chosen whatever the others would cost (above).
          work.CandidateCodes[c][KeepIndex].fill(0);
          work.CandidateMotion[c][KeepIndex] = KeptMotion(state, c, bound, edge);
          work.CandidateBits[c] = { 2.0, Infinity, Infinity, Infinity };
          continue;
        }
        FitSums sums = work.Fits[c];
        for (std::size_t b = 1; b < blocks; ++b)
        {
          sums.Merge(work.Fits[clusters * b + c]);
        }
        const Motion& kept = state.ClusterMotion[c];
        const Motion steps = MotionSteps(MotionBound(bound, edge), state.Tables->ClusterRadius[c]);
        Motion translated = kept;
        for (int axis = 0; axis < 3; ++axis)
        {
          translated[axis] =
            sums.Moment(3, axis) / static_cast<double>(state.Tables->ClusterSize[c]);
        }
        const Motion full = SolveMotion(sums);
        for (int update = KeepIndex; update <= FullIndex; ++update)
        {
          std::array<std::int64_t, 12>& codes = work.CandidateCodes[c][update];
          codes.fill(0);
          const Motion& target = update == FullIndex ? full : translated;
          double bits = 2.0;
          for (int entry = 0; entry < CodedEntries(static_cast<MotionUpdate>(update)); ++entry)
          {
            const double code = steps[entry] > 0.0
              ? RoundHalfAwayFromZero((target[entry] - kept[entry]) / steps[entry])
              : 0.0;
            codes[entry] =
              std::fabs(code) < MaximumResidualCode ? static_cast<std::int64_t>(code) : 0;
            bits += work.EstimatedBits.OfInteger(codes[entry]);
          }
          work.CandidateMotion[c][update] = ApplyMotionCodes(kept, codes.data(), steps);
          work.CandidateBits[c][update] = bits;
        }
        // A translation by zero steps would equal keep: its code means still instead.
        if (IsZeroTranslation(work.CandidateCodes[c][TranslationIndex].data()))
        {
          work.CandidateBits[c][TranslationIndex] = Infinity;
        }
      }
    });

  this->StopIfCancelled();

  // Estimated correction bits of every candidate, per block and cluster. Keep and translation
  // share D, so their predictions differ by a translation only; still predicts the previous
  // positions. A cluster whose kept motion holds it (KeptHolds, above) needs no estimate: keep
  // then costs the fewest motion bits and no correction bits, so nothing else can win (but still,
  // below). Clusters go to the threads (not blocks), each cluster's blocks summed in order. A
  // frame coded all still chooses no update, and prices none.
  work.BlockBits.resize(MotionUpdateKinds * blocks * clusters);
  ForEachRange(work.Pool,
    allStill ? 0 : clusters,
    [&](std::size_t firstCluster, std::size_t lastCluster)
    {
      const IntegerBitsTable& estimatedBits = work.EstimatedBits;
      for (std::size_t c = firstCluster; c < lastCluster; ++c)
      {
        if (work.KeptHolds[c] != KeptHold::No)
        {
          for (std::size_t b = 0; b < blocks; ++b)
          {
            std::fill_n(work.BlockBits.data() + MotionUpdateKinds * (clusters * b + c),
              MotionUpdateKinds,
              0.0);
          }
          // Nothing needs fewer bits than keep then, but a cluster that has stopped would drift on
          // with its motion as far as the bound allows: it stands still where that fits closer.
          if (work.KeptHolds[c] == KeptHold::StillCloser)
          {
            work.BlockBits[MotionUpdateKinds * c + KeepIndex] = Infinity;
          }
          continue;
        }
        const std::array<Motion, MotionUpdateKinds>& candidates = work.CandidateMotion[c];
        const PackedVertexMap kept = VertexMapOf(candidates[KeepIndex], centroids[c]);
        const PackedVertexMap full = VertexMapOf(candidates[FullIndex], centroids[c]);
        // The updates still worth pricing: not a translation whose motion bits are infinite
        // already, nor (bounded frames) still once a vertex is out of its bound; their totals
        // stay infinite whatever their other blocks add.
        unsigned priced = (1u << MotionUpdateKinds) - 1;
        if (work.CandidateBits[c][TranslationIndex] == Infinity)
        {
          priced &= ~(1u << TranslationIndex);
        }
        double* const clusterBits = work.BlockBits.data() + MotionUpdateKinds * c;
        const std::size_t blockStride = MotionUpdateKinds * clusters;
        // Prices the corrections of the full update (`fullUpdate`), of the others (`others`) or
        // of both in every block: each update's bits add up vertex after vertex all the same.
        const auto priceBlocks = [&](auto others, auto fullUpdate)
        {
          for (std::size_t b = 0; b < blocks; ++b)
          {
            double bits[MotionUpdateKinds] = {};
            const double* const blockLastDeviations = state.LastDeviation[b].data();
            const std::size_t blockFirst = BlockStart(b, blocks, numberOfPoints);
            // The vertex priced (its last deviation is read where lossless alone).
            const std::uint32_t* vertex = nullptr;
            // Adds what a vertex that `update` leaves `error` from its position costs.
            const auto price = [&](int update, const PackedPoint& error)
            {
              if (!(SquaredNorm(error) > squaredBound))
              {
                return;
              }
              const double e0 = error.XY[0], e1 = error.XY[1], e2 = error.Z;
              // Still drops the motion the next frame would go on from: it is for clusters at
              // rest, which the previous positions hold without a correction.
              if (update == StillIndex && !lossless)
              {
                bits[update] = Infinity;
                priced &= ~(1u << StillIndex);
                return;
              }
              const double residual = EstimatedCorrectionFlagBits +
                estimatedBits.OfRounded(std::fabs(e0) * inverseUnit) +
                estimatedBits.OfRounded(std::fabs(e1) * inverseUnit) +
                estimatedBits.OfRounded(std::fabs(e2) * inverseUnit);
              if (!lossless)
              {
                bits[update] += residual;
                return;
              }
              // Every lossless vertex is corrected, and the temporal deviation predictor may take
              // the vertex's last deviation off its residual: still competes on that too (Chicken
              // lossless 3.76 -> 3.78).
              const double* const lastDeviation = blockLastDeviations + 3 * (*vertex - blockFirst);
              const double extrapolated = EstimatedCorrectionFlagBits +
                estimatedBits.OfRounded(std::fabs(e0 + lastDeviation[0]) * inverseUnit) +
                estimatedBits.OfRounded(std::fabs(e1 + lastDeviation[1]) * inverseUnit) +
                estimatedBits.OfRounded(std::fabs(e2 + lastDeviation[2]) * inverseUnit);
              bits[update] += std::min(residual, extrapolated);
            };
            const Motion& keptMotion = candidates[KeepIndex];
            const Motion& translatedMotion = candidates[TranslationIndex];
            const PackedPoint keptTranslation = PackDoubles(keptMotion.data());
            const PackedPoint translation = PackDoubles(translatedMotion.data());
            const GroupRange group = GroupOf(state, b * clusters + c);
            for (const std::uint32_t* i = group.First; i != group.Last; ++i)
            {
              const float* p = previous + 3 * *i;
              const PackedPoint x = WidenToDoubles(PackFloats(positions + 3 * *i));
              vertex = i;
              if constexpr (fullUpdate)
              {
                price(FullIndex, full(p) - x);
              }
              if constexpr (!others)
              {
                continue;
              }
              const PackedPoint shared = kept(p);
              price(KeepIndex, shared - x);
              if (priced & (1u << TranslationIndex))
              {
                price(TranslationIndex, ((shared - keptTranslation) + translation) - x);
              }
              if (priced & (1u << StillIndex))
              {
                price(StillIndex, WidenToDoubles(PackFloats(p)) - x);
              }
            }
            double* const blockBits = clusterBits + blockStride * b;
            if constexpr (others)
            {
              std::copy(bits, bits + MotionUpdateKinds, blockBits);
            }
            else
            {
              blockBits[FullIndex] = bits[FullIndex];
            }
          }
        };
        // The other updates first: the full update's blocks only add to its motion bits, so when
        // another update's total, as the choice below sums it, is already below those, the full
        // update cannot be chosen (nor win a tie, being above) and its corrections go unpriced:
        // two thirds of the clusters priced on Chicken at 10%, half at 1%, a quarter on Dance at
        // 1%. A cluster that took the full update last frame, likely to take it again, is priced
        // in one pass instead (Dance's second pass over its vertices cost more than it saved).
        if (state.LastUpdate[c] == MotionUpdate::Full)
        {
          priceBlocks(std::true_type(), std::true_type());
          continue;
        }
        priceBlocks(std::true_type(), std::false_type());
        double fewestOthers = Infinity;
        for (int update = 0; update < MotionUpdateKinds; ++update)
        {
          if (update == FullIndex)
          {
            continue;
          }
          double total = work.CandidateBits[c][update];
          for (std::size_t b = 0; b < blocks; ++b)
          {
            total += clusterBits[blockStride * b + update];
          }
          fewestOthers = std::min(fewestOthers, total);
        }
        if (fewestOthers < work.CandidateBits[c][FullIndex])
        {
          clusterBits[FullIndex] = Infinity;
        }
        else
        {
          priceBlocks(std::false_type(), std::true_type());
        }
      }
    });
  this->StopIfCancelled();

  // The motion stream opens block 0's substream: block 0's coder goes on where it ends.
  MotionModels& motionModels = state.MotionContexts;
  RangeEncoder motionCoder;
  EncodeReferenceChoice(motionCoder, motionModels, referenceBack);
  work.ChosenMotion.resize(clusters);
  work.Updates.resize(clusters);
  std::size_t updatedClusters = 0;
  for (std::size_t c = 0; c < clusters; ++c)
  {
    int best = StillIndex;
    if (!allStill)
    {
      std::array<double, MotionUpdateKinds> bits = work.CandidateBits[c];
      for (std::size_t b = 0; b < blocks; ++b)
      {
        for (int update = 0; update < MotionUpdateKinds; ++update)
        {
          bits[update] += work.BlockBits[MotionUpdateKinds * (clusters * b + c) + update];
        }
      }
      best = static_cast<int>(std::min_element(bits.begin(), bits.end()) - bits.begin());
    }
    const auto last = static_cast<int>(state.LastUpdate[c]);
    work.Updates[c] = static_cast<MotionUpdate>(best);
    work.ChosenMotion[c] = work.CandidateMotion[c][best];
    motionCoder.Encode(motionModels.Updated[last], best == KeepIndex ? 0 : 1);
    if (best != KeepIndex)
    {
      ++updatedClusters;
      motionCoder.Encode(motionModels.FullUpdate[last], best == FullIndex ? 1 : 0);
    }
    for (int entry = 0; entry < CodedEntries(work.Updates[c]); ++entry)
    {
      motionModels.Entry[entry].Encode(motionCoder, work.CandidateCodes[c][best][entry]);
    }
  }
  // Block 0's stream goes on from the motion stream.
  const std::size_t motionBytes = motionCoder.LeastFinishedBytes();
  if (boundToGiveUp(motionBytes))
  {
    return givenUp();
  }

  work.PrepareFrame(state, numberOfPoints, blocks, clusters);
  work.BlockBytes.resize(blocks);
  work.BlockPending.resize(blocks);
  work.BlockTrial.resize(blocks);
  work.BlockBestTrial.resize(blocks);
  work.BlockLargestSquaredError.resize(blocks);
  // The blocks' streams' bytes as the blocks finish, block 0's counted from the motion stream's
  // until it does; a block that finds them bound to reach giveUpBytes is not coded, nor is the
  // frame then (at 1%, horse_gallop's and elephant_gallop's ten or so frames whose long-term
  // coding wins with 45 to 95% of the previous frame's bytes).
  std::atomic<std::size_t> codedBytes{ motionBytes };
  std::atomic<bool> blockGivenUp{ false };
  work.Pool.ForEach(blocks,
    [&](std::size_t b)
    {
      if (boundToGiveUp(codedBytes.load()))
      {
        blockGivenUp.store(true);
        return;
      }
      const std::size_t begin = BlockStart(b, blocks, numberOfPoints);
      const std::size_t end = BlockStart(b + 1, blocks, numberOfPoints);
      // First the reconstruction, then the entropy coding: apart, the arithmetic of one loop and
      // the coder's serial dependencies in the other both run at full speed.
      std::uint8_t* corrected = work.Corrected.data();
      // The last frame's table becomes this frame's in place: a vertex's own last magnitudes are
      // read (CorrectionEvidence) before its new ones are set, its neighbours' only once set (they
      // are coded before it), and no other block's.
      CodeMagnitudeTable& codeMagnitudes = state.LastCodeMagnitudes;
      std::vector<Correction>& corrections = work.BlockCorrections[b];
      corrections.clear();
      {
        float* current = work.Current.data();
        // This frame's deviations of the block (which its later vertices predict from), those of
        // vertex `first` on, replace the block's last ones once the block is rebuilt: only the
        // block's own vertices read those, and all have by then.
        const BufferLending<std::vector<double>>::Loan loan = work.BlockDeviations.Borrow();
        std::vector<double>& blockDeviations = *loan;
        blockDeviations.resize(3 * (end - begin));
        const auto first = static_cast<std::uint32_t>(begin);
        double* deviation = blockDeviations.data();
        const DeviationField field = DeviationsOf(state, b, begin, deviation);
        BlockGeometryAccumulator geometry(work.Geometry, b, clusters);
        PackedGeometry packed;
        const BoundTest withinBound(bound);
        // SquaredDistance of every rebuilt vertex from its position (the same differences and
        // squares, summed in order), the largest kept: FrameEncoder's error pass then measures
        // the frame no more.
        double largestSquaredError = 0.0;
        const IntegerBitsTable& estimatedBits = work.EstimatedBits;
        for (std::uint32_t c = 0; c < clusters; ++c)
        {
          const PackedVertexMap map = VertexMapOf(work.ChosenMotion[c], centroids[c]);
          const std::size_t g = b * clusters + c;
          const GroupRange group = GroupOf(state, g);
          // The motion's prediction of every vertex; the ones it leaves within the bound are
          // final already, the others wait for their correction.
          std::vector<PendingVertex>& pending = work.BlockPending[b];
          pending.clear();
          for (const std::uint32_t* vertex = group.First; vertex != group.Last; ++vertex)
          {
            const std::uint32_t i = *vertex;
            const PackedPoint prediction = map(previous + 3 * i);
            const PackedFloatPoint packedOut = RoundToFloats(prediction);
            const PackedPoint rounded = WidenToDoubles(packedOut);
            float out[3];
            StoreCoordinates(packedOut, out);
            const float* x = positions + 3 * i;
            const PackedPoint target = WidenToDoubles(PackFloats(x));
            // Holds(out, x) in the lanes: the same differences and squares, summed in order.
            const double squaredError = SquaredNorm(rounded - target);
            corrected[i] =
              (lossless ? SameBits(out, x) : withinBound.HoldsSquared(squaredError)) ? 0 : 1;
            if (corrected[i])
            {
              pending.push_back({ i, prediction, target, BasisOf(field, i) });
              continue;
            }
            largestSquaredError = std::max(largestSquaredError, squaredError);
            for (int axis = 0; axis < 3; ++axis)
            {
              codeMagnitudes.Set(b, 3 * i + axis, 0);
            }
            StoreCoordinates(rounded - prediction, deviation + 3 * (i - first));
            StoreCoordinates(packedOut, current + 3 * i);
          }
          // One corrected vertex as the decoder rebuilds it with `predictor`: its position,
          // correction and deviation (which later vertices of the block predict from).
          auto reconstruct = [&](const PendingVertex& vertex, DeviationPredictor predictor)
          {
            const std::uint32_t i = vertex.Index;
            const float* x = positions + 3 * i;
            RebuiltVertex rebuilt{ { { 0, 0, 0 }, false }, {} };
            Correction& correction = rebuilt.Coded;
            float* out = rebuilt.Position;
            const std::uint32_t* neighbours = CodedNeighbours(field, i);
            const PackedPoint refined = vertex.Prediction +
              PackDoubles(PredictDeviation(predictor,
                vertex.Basis,
                ReadsNeighbours(predictor)
                  ? DeviationSum(neighbours, neighbours + vertex.Basis.Count, deviation, first)
                  : Point{ 0.0, 0.0, 0.0 })
                            .data());
            PackedFloatPoint position;
            if (lossless)
            {
              const Point unpacked = Unpacked(refined);
              LosslessCode(unpacked, x, correction.Code);
              LosslessPosition(unpacked, correction.Code, out);
              position = PackFloats(out);
            }
            else
            {
              bool representable = step > 0.0;
              PackedPoint scaled{};
              if (representable)
              {
                scaled = RoundHalfAwayFromZero((vertex.Target - refined) / step);
                representable = CodesOf(scaled, correction.Code);
              }
              if (representable)
              {
                // CorrectedPosition's arithmetic (from the codes: a rounded -0.0 step is +0.0).
                const PackedPoint codes = { DoublePair{ static_cast<double>(correction.Code[0]),
                                              static_cast<double>(correction.Code[1]) },
                  static_cast<double>(correction.Code[2]) };
                position = RoundToFloats(refined + codes * step);
                representable =
                  withinBound.HoldsSquared(SquaredNorm(WidenToDoubles(position) - vertex.Target));
              }
              if (!representable)
              {
                position = PackFloats(x);
              }
              StoreCoordinates(position, out);
              correction.Escaped = !representable;
            }
            // Later vertices of this trial read it; the other predictors' trials read none, and
            // the chosen trial's deviations are stored once it is chosen.
            if (ReadsNeighbours(predictor))
            {
              StoreCoordinates(
                WidenToDoubles(position) - vertex.Prediction, deviation + 3 * (i - first));
            }
            return rebuilt;
          };
          // The deviation predictor whose corrections cost the fewest estimated bits (the first
          // of equals), each tried on the group's corrected vertices in coding order, as the
          // decoder will rebuild them (an uncorrected vertex's deviation does not depend on the
          // predictor). The best trial's vertices are kept rather than rebuilt. The group's last
          // choice goes first: it usually wins, and a trial stops once it cannot.
          std::vector<RebuiltVertex>& best = work.BlockBestTrial[b];
          std::vector<RebuiltVertex>& trial = work.BlockTrial[b];
          if (!pending.empty())
          {
            // Sized once to the largest group: a trial overwrites the vertices it rebuilds.
            for (std::vector<RebuiltVertex>* vertices : { &best, &trial })
            {
              if (vertices->size() < pending.size())
              {
                vertices->resize(pending.size());
              }
            }
            const int lastChoice = static_cast<int>(work.GroupPredictor[g]);
            int chosen = NumberOfDeviationPredictors;
            double fewestBits = Infinity;
            for (int order = 0; order < NumberOfDeviationPredictors; ++order)
            {
              const int k = order == 0 ? lastChoice : (order <= lastChoice ? order - 1 : order);
              const auto beaten = [&](double bits)
              { return bits > fewestBits || (bits == fewestBits && k > chosen); };
              double bits = 0.0;
              std::size_t v = 0;
              const std::size_t vertices = pending.size();
              while (
                v < vertices && !beaten(LeastTrialBits(bits, static_cast<double>(vertices - v))))
              {
                trial[v] = reconstruct(pending[v], static_cast<DeviationPredictor>(k));
                const Correction& correction = trial[v].Coded;
                bits += correction.Escaped ? EscapedVertexBits
                                           : estimatedBits.OfInteger(correction.Code[0]) +
                    estimatedBits.OfInteger(correction.Code[1]) +
                    estimatedBits.OfInteger(correction.Code[2]);
                ++v;
              }
              if (v == vertices && !beaten(bits))
              {
                fewestBits = bits;
                chosen = k;
                best.swap(trial);
              }
            }
            work.GroupPredictor[g] = static_cast<DeviationPredictor>(chosen);
          }
          for (std::size_t k = 0; k < pending.size(); ++k)
          {
            const std::uint32_t i = pending[k].Index;
            const RebuiltVertex& rebuilt = best[k];
            corrections.push_back(rebuilt.Coded);
            if (!rebuilt.Coded.Escaped)
            {
              // Its coded neighbours' magnitudes are final: earlier groups', this group's earlier
              // corrected vertices' (set by this loop) and the uncorrected ones' zeros.
              const auto evidence = CorrectionEvidence(state, codeMagnitudes, b, i);
              for (int axis = 0; axis < 3; ++axis)
              {
                corrections.back().SizeClass[axis] =
                  static_cast<std::uint8_t>(ResidualModels::ClassOf(evidence[axis]));
              }
            }
            for (int axis = 0; axis < 3; ++axis)
            {
              codeMagnitudes.Set(b,
                3 * i + axis,
                rebuilt.Coded.Escaped ? 0 : CodeMagnitude(rebuilt.Coded.Code[axis]));
              current[3 * i + axis] = rebuilt.Position[axis];
            }
            const PackedPoint position = WidenToDoubles(PackFloats(rebuilt.Position));
            largestSquaredError =
              std::max(largestSquaredError, SquaredNorm(position - pending[k].Target));
            StoreCoordinates(position - pending[k].Prediction, deviation + 3 * (i - first));
          }
          // Summed in group order, as the decoder sums them.
          packed.Sum = { DoublePair{ 0.0, 0.0 }, 0.0 };
          for (const std::uint32_t* vertex = group.First; vertex != group.Last; ++vertex)
          {
            packed.Add(WidenToDoubles(PackFloats(current + 3 * *vertex)));
          }
          geometry.FinishGroup(c, Unpacked(packed.Sum));
          work.GroupCorrected[g] = pending.empty() ? 0 : 1;
        }
        geometry.IncludeBox(packed);
        geometry.Finish();
        work.BlockChecksum[b] = BlockChecksum(current, b, numberOfPoints);
        work.BlockLargestSquaredError[b] = largestSquaredError;
        state.LastDeviation[b].swap(blockDeviations);
      }

      RangeEncoder coder = b == 0 ? std::move(motionCoder) : RangeEncoder();
      VertexModels& models = state.VertexContexts[b];
      CorrectedNeighbourCounts neighbours(state, work.NeighbourCounts.data(), begin, end);
      const std::uint8_t* correctedLast = state.CorrectedLastFrame.data();
      const std::uint8_t* groupCorrectedLast = state.GroupCorrectedLastFrame.data();
      const Correction* correction = corrections.data();
      for (std::size_t g = b * clusters; g < (b + 1) * clusters; ++g)
      {
        const GroupRange group = GroupOf(state, g);
        if (group.First == group.Last)
        {
          continue;
        }
        coder.Encode(models.GroupCorrected[groupCorrectedLast[g]]
                                          [static_cast<int>(work.Updates[g - b * clusters])],
          work.GroupCorrected[g]);
        if (!work.GroupCorrected[g])
        {
          continue;
        }
        EncodeDeviationPredictor(coder,
          models.Predictor[static_cast<int>(state.GroupPredictorLastFrame[g])],
          work.GroupPredictor[g]);
        for (const std::uint32_t* vertex = group.First; vertex != group.Last; ++vertex)
        {
          const std::uint32_t i = *vertex;
          coder.Encode(models.Corrected[correctedLast[i]][neighbours.Of(i)], corrected[i]);
          if (!corrected[i])
          {
            continue;
          }
          neighbours.AddCorrected(i);
          coder.Encode(models.Escape, correction->Escaped ? 1 : 0);
          if (correction->Escaped)
          {
            for (int axis = 0; axis < 3; ++axis)
            {
              coder.EncodeDirect(FloatBits(positions[3 * i + axis]), 32);
            }
          }
          else
          {
            for (int axis = 0; axis < 3; ++axis)
            {
              models.Residual[axis].EncodeInClass(
                coder, correction->Code[axis], correction->SizeClass[axis]);
            }
          }
          ++correction;
        }
      }
      work.BlockBytes[b] = coder.Finish();
      work.CorrectedPerBlock[b] = corrections.size();
      codedBytes.fetch_add(work.BlockBytes[b].size() - (b == 0 ? motionBytes : 0));
    });
  if (blockGivenUp.load())
  {
    return givenUp();
  }

  std::vector<std::uint8_t> payload;
  AppendSizedStreams(payload, work.BlockBytes);
  std::size_t correctedVertices = 0;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    correctedVertices += work.CorrectedPerBlock[b];
  }

  work.AdoptCodedFrame(state, reconstruction);
  state.CodedLargestSquaredError =
    *std::max_element(work.BlockLargestSquaredError.begin(), work.BlockLargestSquaredError.end());
  statistics.Matrices = updatedClusters;
  statistics.DirectVertices = correctedVertices;
  statistics.OctreeNodes = clusters;
  statistics.RootCubeEdge = edge;
  if (PrefersRawPositions(payload.size(), numberOfPoints))
  {
    reconstruction.assign(positions, positions + 3 * numberOfPoints);
    AdoptRawFrame(work.Pool, work.Geometry, reconstruction, state);
    state.CodedLargestSquaredError = 0.0;
    statistics.Matrices = 0;
    statistics.DirectVertices = numberOfPoints;
    return StoreRawPositions(positions, numberOfPoints);
  }
  return payload;
}

void PredictiveModeCoder::DecodePredicted(ByteSpan payload, std::vector<float>& reconstruction)
{
  SequenceState& state = this->State;
  PredictedWorkspace& work = this->Work();
  const std::size_t numberOfPoints = state.Tables->NumberOfPoints;
  const std::size_t clusters = state.Tables->ClusterSize.size();
  const std::size_t blocks = BlockCount(numberOfPoints);
  const char* const wrongReference = "predictive mode: a predicted packet must follow the frame "
                                     "this decoder decoded last (decode from the previous "
                                     "keyframe)";
  if (reconstruction.size() != 3 * numberOfPoints || state.VertexContexts.size() != blocks)
  {
    throw CodecError(wrongReference);
  }
  if (IsRawPositions(payload, numberOfPoints))
  {
    std::vector<float> decoded;
    LoadRawPositions(payload, decoded);
    RequireFiniteDecoded(decoded, "predictive raw");
    std::vector<Point> previousCentroids = std::move(state.LastCentroids);
    AdoptRawFrame(work.Pool, work.Geometry, decoded, state);
    reconstruction.swap(decoded);
    PushWithCentroids(state, decoded, std::move(previousCentroids), 0);
    this->Decoded = FrameStatistics();
    this->Decoded.DirectVertices = numberOfPoints;
    return;
  }

  std::vector<ByteSpan>& spans = work.Spans;
  spans.assign(blocks, ByteSpan{});
  ReadSizedStreams(payload, 0, spans, "predictive predicted payload");

  RangeDecoder motionCoder(spans[0].Data, spans[0].Size);
  MotionModels motionModels = state.MotionContexts;
  const std::size_t referenceBack = DecodeReferenceChoice(motionCoder, motionModels);
  const Point* centroids = state.LastCentroids.data();
  const float* previous = reconstruction.data();
  if (referenceBack > 0)
  {
    if (referenceBack >= state.Window.Entries())
    {
      throw CodecError("predictive predicted packet is predicted from the frame " +
        std::to_string(referenceBack) + " frames back, but the window holds " +
        std::to_string(state.Window.Entries()) + " frames");
    }
    for (std::size_t b = 0; b < blocks; ++b)
    {
      if (BlockChecksum(reconstruction.data(), b, numberOfPoints) !=
        state.ReferenceBlockChecksum[b])
      {
        throw CodecError(wrongReference);
      }
    }
    // The centroids are all a long-term reference changes here (AdoptLongTermReference keeps the
    // bound, and its checksums go unread: the entry is the window's own copy), so the state is
    // left as it was: no copy of it to restore if the packet is refused.
    previous = state.Window.Earlier(referenceBack).data();
    centroids =
      EntryCentroids(work.Pool, work.Geometry, referenceBack, state, work.ReferenceCentroids)
        .data();
  }
  const double bound = this->Parameters.MaximumError * state.LastRootCubeEdge;
  const double step = CorrectionStep(bound);
  work.ChosenMotion.resize(clusters);
  work.Updates.resize(clusters);
  for (std::size_t c = 0; c < clusters; ++c)
  {
    const auto last = static_cast<int>(state.LastUpdate[c]);
    MotionUpdate update = MotionUpdate::Keep;
    if (motionCoder.Decode(motionModels.Updated[last]) == 1)
    {
      update = motionCoder.Decode(motionModels.FullUpdate[last]) == 1 ? MotionUpdate::Full
                                                                      : MotionUpdate::Translation;
    }
    std::int64_t codes[12] = {};
    for (int entry = 0; entry < CodedEntries(update); ++entry)
    {
      codes[entry] = motionModels.Entry[entry].Decode(motionCoder);
    }
    if (update == MotionUpdate::Translation && IsZeroTranslation(codes))
    {
      update = MotionUpdate::Still;
    }
    work.Updates[c] = update;
    work.ChosenMotion[c] = update == MotionUpdate::Still
      ? Motion{}
      : ApplyMotionCodes(state.ClusterMotion[c],
          codes,
          MotionSteps(MotionBound(bound, state.LastRootCubeEdge), state.Tables->ClusterRadius[c]));
  }

  RequireLastDeviations(state, blocks, work.Pool);
  work.PrepareFrame(state, numberOfPoints, blocks, clusters);
  work.CodeMagnitudes.Resize(3 * numberOfPoints, BlockFirstValues(blocks, numberOfPoints));
  // Each block sizes its own deviations (at the first predicted frame, 24 bytes a vertex).
  work.Deviation.resize(blocks);
  const bool copyWholeModels =
    work.DecodedModelsOf == 0 || work.DecodedModelsOf != state.DecodedContextsId;
  work.DecodedModels.resize(blocks);
  work.DecodedModelsStale.resize(blocks);
  work.BlockWrongReference.assign(blocks, 0);
  work.BlockTruncated.assign(blocks, 0);
  work.BlockNonFinite.assign(blocks, 0);
  const bool lossless = this->Parameters.MaximumError == 0.0;
  work.Pool.ForEach(blocks,
    [&](std::size_t b)
    {
      const std::size_t begin = BlockStart(b, blocks, numberOfPoints);
      const std::size_t end = BlockStart(b + 1, blocks, numberOfPoints);
      // A long-term reference's blocks need no check: the caller's frame was checked before the
      // switch, and the entry is the window's own copy.
      if (referenceBack == 0 &&
        BlockChecksum(previous, b, numberOfPoints) != state.ReferenceBlockChecksum[b])
      {
        work.BlockWrongReference[b] = 1;
        return;
      }
      // First the entropy decoding of the flags and corrections, then the reconstruction (as in
      // the encoder, each loop then runs at its own full speed).
      RangeDecoder coder = b == 0 ? motionCoder : RangeDecoder(spans[b].Data, spans[b].Size);
      VertexModels& models = work.DecodedModels[b];
      StaleResidualClasses& stale = work.DecodedModelsStale[b];
      if (copyWholeModels)
      {
        models = state.VertexContexts[b];
        stale.Clear();
      }
      else
      {
        static_cast<VertexFlagModels&>(models) = state.VertexContexts[b];
        stale.Refresh(models.Residual, state.VertexContexts[b].Residual);
      }
      CorrectedNeighbourCounts neighbours(state, work.NeighbourCounts.data(), begin, end);
      const std::uint8_t* correctedLast = state.CorrectedLastFrame.data();
      const std::uint8_t* groupCorrectedLast = state.GroupCorrectedLastFrame.data();
      std::uint8_t* corrected = work.Corrected.data();
      std::fill(corrected + begin, corrected + end, std::uint8_t{ 0 });
      CodeMagnitudeTable& codeMagnitudes = work.CodeMagnitudes;
      codeMagnitudes.ZeroBlock(b);
      std::vector<Correction>& corrections = work.BlockCorrections[b];
      corrections.clear();
      work.Deviation[b].resize(state.LastDeviation[b].size());
      for (std::size_t g = b * clusters; g < (b + 1) * clusters; ++g)
      {
        const GroupRange group = GroupOf(state, g);
        work.GroupCorrected[g] = 0;
        if (group.First == group.Last ||
          coder.Decode(models.GroupCorrected[groupCorrectedLast[g]][static_cast<int>(
            work.Updates[g - b * clusters])]) == 0)
        {
          continue;
        }
        work.GroupCorrected[g] = 1;
        work.GroupPredictor[g] = DecodeDeviationPredictor(
          coder, models.Predictor[static_cast<int>(state.GroupPredictorLastFrame[g])]);
        for (const std::uint32_t* vertex = group.First; vertex != group.Last; ++vertex)
        {
          const std::uint32_t i = *vertex;
          corrected[i] = static_cast<std::uint8_t>(
            coder.Decode(models.Corrected[correctedLast[i]][neighbours.Of(i)]));
          if (!corrected[i])
          {
            continue;
          }
          neighbours.AddCorrected(i);
          Correction correction{ { 0, 0, 0 }, coder.Decode(models.Escape) == 1 };
          if (correction.Escaped)
          {
            for (int axis = 0; axis < 3; ++axis)
            {
              correction.Code[axis] = coder.DecodeDirect(32);
            }
          }
          else
          {
            const auto evidence = CorrectionEvidence(state, codeMagnitudes, b, i);
            for (int axis = 0; axis < 3; ++axis)
            {
              const int sizeClass = ResidualModels::ClassOf(evidence[axis]);
              stale.Mark(axis, sizeClass);
              correction.Code[axis] = models.Residual[axis].DecodeInClass(coder, sizeClass);
              codeMagnitudes.Set(b, 3 * i + axis, CodeMagnitude(correction.Code[axis]));
            }
          }
          corrections.push_back(correction);
        }
      }
      work.CorrectedPerBlock[b] = corrections.size();
      work.BlockTruncated[b] = coder.IsOverrun() ? 1 : 0;

      float* current = work.Current.data();
      const auto first = static_cast<std::uint32_t>(begin);
      double* deviation = work.Deviation[b].data();
      const DeviationField field = DeviationsOf(state, b, begin, deviation);
      BlockGeometryAccumulator geometry(work.Geometry, b, clusters);
      const Correction* correction = corrections.data();
      PackedGeometry packed;
      for (std::uint32_t c = 0; c < clusters; ++c)
      {
        const PackedVertexMap map = VertexMapOf(work.ChosenMotion[c], centroids[c]);
        packed.Sum = { DoublePair{ 0.0, 0.0 }, 0.0 };
        const std::size_t g = b * clusters + c;
        const GroupRange group = GroupOf(state, g);
        for (const std::uint32_t* vertex = group.First; vertex != group.Last; ++vertex)
        {
          const std::uint32_t i = *vertex;
          const PackedPoint prediction = map(previous + 3 * i);
          PackedFloatPoint out;
          if (!corrected[i])
          {
            out = RoundToFloats(prediction);
          }
          else
          {
            float position[3];
            if (correction->Escaped)
            {
              for (int axis = 0; axis < 3; ++axis)
              {
                position[axis] = BitsFloat(static_cast<std::uint32_t>(correction->Code[axis]));
              }
            }
            else
            {
              const Point refined =
                RefinedPrediction(Unpacked(prediction), work.GroupPredictor[g], field, i);
              if (lossless)
              {
                LosslessPosition(refined, correction->Code, position);
              }
              else
              {
                CorrectedPosition(refined, correction->Code, step, position);
              }
            }
            out = PackFloats(position);
            ++correction;
          }
          const PackedPoint widened = WidenToDoubles(out);
          StoreCoordinates(widened - prediction, deviation + 3 * (i - first));
          StoreCoordinates(out, current + 3 * i);
          packed.Add(widened);
        }
        geometry.FinishGroup(c, Unpacked(packed.Sum));
      }
      geometry.IncludeBox(packed);
      geometry.Finish();
      work.BlockChecksum[b] = BlockChecksum(current, b, numberOfPoints);
      work.BlockNonFinite[b] = geometry.SumsAreFinite() ? 0 : 1;
    });
  for (std::size_t b = 0; b < blocks; ++b)
  {
    if (work.BlockWrongReference[b])
    {
      throw CodecError(wrongReference);
    }
  }
  for (std::size_t b = 0; b < blocks; ++b)
  {
    if (work.BlockTruncated[b])
    {
      throw CodecError(
        "predictive predicted payload is truncated (vertex block " + std::to_string(b) + ")");
    }
    if (work.BlockNonFinite[b])
    {
      RequireFiniteDecoded(work.Current, "predictive predicted");
    }
  }

  state.MotionContexts = motionModels;
  state.VertexContexts.swap(work.DecodedModels);
  state.DecodedContextsId = NextDecodedContextsId();
  work.DecodedModelsOf = state.DecodedContextsId;
  std::vector<Point> previousCentroids = std::move(state.LastCentroids);
  state.LastCodeMagnitudes.swap(work.CodeMagnitudes);
  state.LastDeviation.swap(work.Deviation);
  work.AdoptCodedFrame(state, reconstruction);
  PushWithCentroids(state, work.Current, std::move(previousCentroids), referenceBack);
  this->Decoded = FrameStatistics();
  this->Decoded.Matrices = static_cast<std::size_t>(std::count_if(state.LastUpdate.begin(),
    state.LastUpdate.end(),
    [](MotionUpdate update) { return update != MotionUpdate::Keep; }));
  for (std::size_t b = 0; b < blocks; ++b)
  {
    this->Decoded.DirectVertices += work.CorrectedPerBlock[b];
  }
}

} // namespace aoc
