#include "TopologyCoder.h"

#include "RangeCoder.h"

#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <utility>

namespace aoc
{

namespace
{

constexpr std::uint64_t MaximumPoints = 0xFFFFFFFFull;

/// The adjacency coder keeps per-point tables, so it is used only when the points are not far
/// more numerous than the ids that refer to them (else a corrupt header could demand huge tables);
/// sparser topologies (e.g. a few cells over a point cloud) use plain id deltas.
bool UsesAdjacencyCoding(std::uint64_t numberOfPoints, std::uint64_t totalIds)
{
  constexpr std::uint64_t indexLimit = 0x7FFFFFFFull;
  return numberOfPoints <= 2 * totalIds + 1024 && numberOfPoints < indexLimit &&
    totalIds < indexLimit;
}

/// How many candidates a reference can be coded against, how many recent points the cache holds,
/// and how far an adjacency list is scanned (bounds the work per id on huge non-manifold fans).
constexpr int MaximumCandidates = 96;
constexpr int CacheSize = 64;
constexpr int MaximumScan = 64;
/// How many of the ids before it in its cell an id is assumed to differ from (bounds the work
/// per id on huge cells).
constexpr int ExcludedPrevious = 8;
/// Triangle gate contexts: after no gate, after gate rank 0, 1, ..., the last for all higher.
constexpr int GateContexts = 4;

enum CellKind
{
  VertsKind = 0,
  LinesKind = 1,
  PolysKind = 2,
  StripsKind = 3,
};

const char* const KindNames[4] = { "verts", "lines", "polys", "strips" };

// ---------------------------------------------------------------------------------------------
// Plain delta coding: each cell's first id from the previous cell's first, the others from the
// id before them.

struct DeltaModels
{
  AdaptiveGolombModel CellCount;
  SignedIntegerModel CellSize;
  SignedIntegerModel FirstId;
  SignedIntegerModel NextId;
};

void EncodeDeltaCells(RangeEncoder& coder, DeltaModels& models, const CellArray& cells)
{
  const std::size_t numberOfCells = cells.NumberOfCells();
  models.CellCount.Encode(coder, numberOfCells);
  std::int64_t previousSize = 3;
  std::int64_t previousFirst = 0;
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    const std::int64_t begin = cells.Offsets[c];
    const std::int64_t size = cells.Offsets[c + 1] - begin;
    models.CellSize.Encode(coder, size - previousSize);
    previousSize = size;
    for (std::int64_t k = 0; k < size; ++k)
    {
      const std::int64_t id = cells.Connectivity[begin + k];
      if (k == 0)
      {
        models.FirstId.Encode(coder, id - previousFirst);
        previousFirst = id;
      }
      else
      {
        models.NextId.Encode(coder, id - cells.Connectivity[begin + k - 1]);
      }
    }
  }
}

std::uint64_t DecodeCellCount(RangeDecoder& coder,
  AdaptiveGolombModel& model,
  std::uint64_t maximumIds,
  int kind)
{
  const std::uint64_t numberOfCells = model.Decode(coder);
  if (numberOfCells > maximumIds)
  {
    throw CodecError(std::string("topology declares ") + std::to_string(numberOfCells) + " " +
      KindNames[kind] + ", more than its size can hold");
  }
  return numberOfCells;
}

/// Reads a cell size and checks it against the ids left; `usedIds` counts the ids decoded so far.
std::int64_t DecodeCellSize(RangeDecoder& coder,
  SignedIntegerModel& model,
  std::int64_t& previousSize,
  std::uint64_t usedIds,
  std::uint64_t maximumIds,
  int kind,
  std::uint64_t cell)
{
  const std::int64_t size = previousSize + model.Decode(coder);
  if (size < 0 || usedIds + static_cast<std::uint64_t>(size) > maximumIds || coder.IsOverrun())
  {
    throw CodecError(std::string("topology stream is corrupt in ") + KindNames[kind] + " cell " +
      std::to_string(cell));
  }
  previousSize = size;
  return size;
}

void RequirePoint(std::int64_t id, std::uint64_t numberOfPoints, int kind, std::uint64_t cell)
{
  if (id < 0 || static_cast<std::uint64_t>(id) >= numberOfPoints)
  {
    throw CodecError(std::string("topology stream is corrupt: ") + KindNames[kind] + " cell " +
      std::to_string(cell) + " refers to point " + std::to_string(id) + " of " +
      std::to_string(numberOfPoints));
  }
}

void DecodeDeltaCells(RangeDecoder& coder,
  DeltaModels& models,
  CellArray& cells,
  std::uint64_t numberOfPoints,
  std::uint64_t maximumIds,
  int kind)
{
  const std::uint64_t numberOfCells = DecodeCellCount(coder, models.CellCount, maximumIds, kind);
  cells.Offsets.assign(1, 0);
  cells.Connectivity.clear();
  std::int64_t previousSize = 3;
  std::int64_t previousFirst = 0;
  for (std::uint64_t c = 0; c < numberOfCells; ++c)
  {
    const std::int64_t size = DecodeCellSize(
      coder, models.CellSize, previousSize, cells.Connectivity.size(), maximumIds, kind, c);
    for (std::int64_t k = 0; k < size; ++k)
    {
      std::int64_t id;
      if (k == 0)
      {
        id = previousFirst + models.FirstId.Decode(coder);
        previousFirst = id;
      }
      else
      {
        id = cells.Connectivity.back() + models.NextId.Decode(coder);
      }
      RequirePoint(id, numberOfPoints, kind, c);
      cells.Connectivity.push_back(id);
    }
    cells.Offsets.push_back(static_cast<std::int64_t>(cells.Connectivity.size()));
  }
}

// ---------------------------------------------------------------------------------------------
// Adjacency coding: each id is coded as one of a few candidates that the cells coded so far make
// likely (the far end of an edge the new cell is expected to share, a neighbour, a recent point),
// as a point never referred to before (by its rank among those, counted from a predicted point),
// or by its rank among the points seen before. A triangle may instead name the open edge it
// attaches to (by recency) and code only its third id; the encoder picks the cheaper coding and
// rotation, as costs its models predict.

/// A set of indices 0..Size()-1 (each present or not) with rank <-> index in O(log n): the
/// points not yet referred to, the open edges.
class CountingTree
{
public:
  /// `size` indices, all present or all absent.
  CountingTree(std::uint32_t size, bool present)
    : Count(present ? size : 0)
    , Tree(std::size_t{ size } + 1, 0)
  {
    for (std::uint32_t i = 1; present && i <= size; ++i)
    {
      this->Tree[i] += 1;
      const std::uint32_t parent = i + (i & (0u - i));
      if (parent <= size)
      {
        this->Tree[parent] += this->Tree[i];
      }
    }
    this->FitTopBit();
  }

  std::uint32_t Size() const { return static_cast<std::uint32_t>(this->Tree.size() - 1); }

  /// Makes room for Append() up to `size` indices.
  void Reserve(std::uint32_t size) { this->Tree.reserve(std::size_t{ size } + 1); }

  /// Adds index Size(), present or not.
  void Append(bool present)
  {
    const auto i = static_cast<std::uint32_t>(this->Tree.size());
    // Node i sums the indices (i - lowbit(i), i]: the new one plus nodes i - 1, i - 2, i - 4, ...
    // (amortized O(1)).
    std::uint32_t sum = present ? 1 : 0;
    for (std::uint32_t j = i - 1; j > i - (i & (0u - i)); j &= j - 1)
    {
      sum += this->Tree[j];
    }
    this->Tree.push_back(sum);
    this->Count += present ? 1 : 0;
    this->FitTopBit();
  }

  /// Indices that are present (or, with `present` false, absent).
  std::uint32_t Members(bool present = true) const
  {
    return present ? this->Count : this->Size() - this->Count;
  }

  /// Present (or absent) indices below `index`.
  std::uint32_t Below(std::int64_t index, bool present = true) const
  {
    const auto end = static_cast<std::uint32_t>(std::clamp<std::int64_t>(index, 0, this->Size()));
    std::uint32_t count = 0;
    for (std::uint32_t i = end; i > 0; i &= i - 1)
    {
      count += this->Tree[i];
    }
    return present ? count : end - count;
  }

  /// The present (or absent) index with `rank` such indices below it (rank < Members(present)).
  std::uint32_t Select(std::uint32_t rank, bool present = true) const
  {
    const std::uint32_t size = this->Size();
    std::uint32_t position = 0;
    for (std::uint32_t bit = this->TopBit; bit != 0; bit >>= 1)
    {
      const std::uint32_t next = position + bit;
      if (next <= size)
      {
        const std::uint32_t count = present ? this->Tree[next] : bit - this->Tree[next];
        // Selects rather than branches: which way the descent turns is unpredictable.
        const bool below = count <= rank;
        position = below ? next : position;
        rank -= below ? count : 0;
      }
    }
    return position;
  }

  /// Makes a present `index` absent.
  void Remove(std::uint32_t index)
  {
    for (std::uint32_t i = index + 1; i < this->Tree.size(); i += i & (0u - i))
    {
      this->Tree[i] -= 1;
    }
    --this->Count;
  }

  /// Present indices.
  std::uint32_t Count;

private:
  std::vector<std::uint32_t> Tree;
  /// The largest power of two not above Size() (0 if empty): where Select's descent starts.
  std::uint32_t TopBit = 0;

  void FitTopBit()
  {
    const std::uint32_t size = this->Size();
    if (size > 0)
    {
      this->TopBit = std::max<std::uint32_t>(this->TopBit, 1);
      while (this->TopBit <= size / 2)
      {
        this->TopBit <<= 1;
      }
    }
  }
};

/// Signed rank of `id` among the points that are (`seen`) or are not seen, counted away from
/// `reference` (a point, or -1): +1 is the first such point above it, -1 the first below; 0 is
/// `reference` itself.
std::int64_t RankOffset(const CountingTree& unseen,
  bool seen,
  std::int64_t reference,
  std::uint32_t id)
{
  const bool present = !seen;
  if (id > reference)
  {
    return static_cast<std::int64_t>(unseen.Below(id, present)) -
      unseen.Below(reference + 1, present) + 1;
  }
  return static_cast<std::int64_t>(unseen.Below(id, present)) - unseen.Below(reference, present);
}

/// The inverse of RankOffset; -1 if no such point has that offset.
std::int64_t PointAtRankOffset(const CountingTree& unseen,
  bool seen,
  std::int64_t reference,
  std::int64_t offset)
{
  if (offset == 0)
  {
    return reference;
  }
  const bool present = !seen;
  const std::int64_t rank = offset > 0 ? unseen.Below(reference + 1, present) + offset - 1
                                       : unseen.Below(reference, present) + offset;
  if (rank < 0 || rank >= unseen.Members(present))
  {
    return -1;
  }
  return unseen.Select(static_cast<std::uint32_t>(rank), present);
}

/// The directed edges of the cells coded so far, as most-recent-first lists per point.
class Adjacency
{
public:
  /// `numberOfIds`, the ids of all cells, bounds the edges; the per-edge tables are reserved for
  /// that many (untouched until used, so an inflated count in a corrupt stream costs only address
  /// space).
  Adjacency(std::uint32_t numberOfPoints, std::uint32_t numberOfIds)
    : OutHead(numberOfPoints, -1)
    , InHead(numberOfPoints, -1)
    , OpenEdges(numberOfPoints, 0)
    , OpenTree(0, false)
  {
    this->OutLinks.reserve(numberOfIds);
    this->InLinks.reserve(numberOfIds);
    this->Apexes.reserve(numberOfIds);
    this->IsOpen.reserve(numberOfIds);
    this->OpenTree.Reserve(numberOfIds);
  }

  /// Whether an edge at `point` has been traversed one way only (the point is on the border of
  /// the surface coded so far, where the next cells attach).
  bool IsOnBorder(std::uint32_t point) const { return this->OpenEdges[point] > 0; }

  /// The index of edge from -> to, or -1.
  std::int32_t FindEdge(std::uint32_t from, std::uint32_t to) const
  {
    int scanned = 0;
    for (std::int32_t e = this->OutHead[from]; e >= 0 && scanned < MaximumScan;
         e = this->OutLinks[e].Next, ++scanned)
    {
      if (this->OutLinks[e].End == to)
      {
        return e;
      }
    }
    return -1;
  }

  bool HasEdge(std::uint32_t from, std::uint32_t to) const { return this->FindEdge(from, to) >= 0; }

  /// Adds edge from -> to of a cell whose id before `from` is `apex` (-1: none).
  void AddEdge(std::uint32_t from, std::uint32_t to, std::int64_t apex)
  {
    if (from == to || this->HasEdge(from, to))
    {
      return;
    }
    const std::int32_t reverse = this->FindEdge(to, from);
    const std::int32_t change = reverse >= 0 ? -1 : 1;
    this->OpenEdges[from] += change;
    this->OpenEdges[to] += change;
    const auto index = static_cast<std::int32_t>(this->OutLinks.size());
    this->OutLinks.emplace_back(to, this->OutHead[from]);
    this->InLinks.emplace_back(from, this->InHead[to]);
    this->Apexes.push_back(static_cast<std::int32_t>(apex));
    this->IsOpen.push_back(reverse < 0);
    this->OutHead[from] = index;
    this->InHead[to] = index;
    this->OpenTree.Append(reverse < 0);
    if (reverse >= 0 && this->IsOpen[reverse])
    {
      this->IsOpen[reverse] = 0;
      this->OpenTree.Remove(static_cast<std::uint32_t>(reverse));
    }
  }

  /// Edges that are still *open* (added while their reverse was absent, their reverse not added
  /// since): where the next cells attach.
  std::uint32_t OpenEdgeCount() const { return this->OpenTree.Count; }

  /// The recency rank of open edge from -> to (0: the most recently added open edge), or -1 if it
  /// is not an open edge.
  std::int64_t OpenEdgeRank(std::uint32_t from, std::uint32_t to) const
  {
    const std::int32_t e = this->FindEdge(from, to);
    if (e < 0 || !this->IsOpen[e])
    {
      return -1;
    }
    return std::int64_t{ this->OpenTree.Count } - 1 - this->OpenTree.Below(e);
  }

  /// The open edge of recency `rank` (< OpenEdgeCount()): its ends and apex.
  std::array<std::int64_t, 3> OpenEdgeAt(std::uint32_t rank) const
  {
    const std::uint32_t e = this->OpenTree.Select(this->OpenTree.Count - 1 - rank);
    return { this->InLinks[e].End, this->OutLinks[e].End, this->Apexes[e] };
  }

  /// The apex of edge from -> to, -1 if none or no such edge.
  std::int64_t ApexOf(std::uint32_t from, std::uint32_t to) const
  {
    const std::int32_t e = this->FindEdge(from, to);
    return e < 0 ? -1 : this->Apexes[e];
  }

  /// Calls visit(point) for up to MaximumScan edge ends out of (outgoing) or into `point`, until
  /// it returns true; returns whether it did.
  template<typename Visit>
  bool AnyNeighbour(std::uint32_t point, bool outgoing, Visit&& visit) const
  {
    const std::vector<Link>& links = outgoing ? this->OutLinks : this->InLinks;
    int scanned = 0;
    for (std::int32_t e = outgoing ? this->OutHead[point] : this->InHead[point];
         e >= 0 && scanned < MaximumScan;
         e = links[e].Next, ++scanned)
    {
      if (visit(links[e].End))
      {
        return true;
      }
    }
    return false;
  }

private:
  /// An edge as one of its ends lists it: the other end, and the next edge (older, -1: none)
  /// that end lists the same way.
  struct Link
  {
    // For emplace_back: a braced temporary, stored as two 4-byte fields and copied as one 8-byte
    // word, stalls store forwarding.
    Link(std::uint32_t end, std::int32_t next)
      : End(end)
      , Next(next)
    {
    }
    std::uint32_t End;
    std::int32_t Next;
  };
  std::vector<std::int32_t> OutHead, InHead, OpenEdges;
  /// Per edge (by index, in the order added; kept apart so that list walks read only links):
  /// how its start and its end list it, its apex (-1: none), whether it is open.
  std::vector<Link> OutLinks, InLinks;
  std::vector<std::int32_t> Apexes;
  std::vector<std::uint8_t> IsOpen;
  /// Which edges are open.
  CountingTree OpenTree;
};

/// Models of ids coded one by one.
struct IdModels
{
  /// Context: position in the cell (first, second, later) x whether a shared-edge candidate exists.
  BitModel IsNew[3][2];
  BitModel IsCandidate[3][2];
  AdaptiveGolombModel Rank[3][2];
  /// New ids: at position 0, after the previous id, from the parallelogram point.
  SignedIntegerModel NewOffset[3];
  /// Whether new ids have lately been closer (in unseen ranks, by bit length) to the
  /// parallelogram point than to the id before them; > 0 selects the parallelogram point.
  std::int64_t ParallelogramLead = 0;
  std::int64_t LastNewOffset[2] = {};
  SignedIntegerModel Escape[3];
  /// For the second and for later ids of a cell, the last such id coded with these models as a
  /// difference from the id before it: cells often repeat their predecessor's id pattern (e.g.
  /// rows of quads).
  std::int64_t LastStep[2] = {};
};

struct AdjacencyModels
{
  AdaptiveGolombModel CellCount;
  SignedIntegerModel CellSize;
  IdModels Ids;
  /// Triangles: the open edge one attaches to (context: the previous triangle's gate), where
  /// that edge sits in the triangle, and the remaining id.
  AdaptiveGolombModel Gate[GateContexts];
  BitModel Rotation[3][2];
  IdModels ThirdId;
  /// Triangles without a gate: which id is coded first, then the ids from there on.
  BitModel StartRotation[3][2];
  /// The rotation of the previous triangle, the rotation models' context.
  int LastRotation = 0;
};

/// How much of a candidate list to build.
struct ListingGoal
{
  /// Just enough to tell whether a shared-edge candidate leads it.
  bool SharedEdgeOnly = false;
  /// Up to this point (then last in the list, or not listed).
  std::int64_t Sought = -1;
  /// Up to this many candidates (lists never exceed MaximumCandidates).
  std::size_t Count = MaximumCandidates;
};

/// Everything both sides learn from the cells coded so far.
class AdjacencyState
{
public:
  AdjacencyState(std::uint32_t numberOfPoints, std::uint32_t numberOfIds)
    : Unseen(numberOfPoints, true)
    , Seen(numberOfPoints, 0)
    , Edges(numberOfPoints, numberOfIds)
    , Stamp(numberOfPoints, 0)
    , OutOfPrevious(numberOfPoints, 0)
    , OutOfFirst(numberOfPoints, 0)
    , CacheSlot(numberOfPoints, -1)
  {
    this->Candidates.reserve(MaximumCandidates);
  }

  /// Lists in Candidates, in order, the candidates for the id at `position` of a cell of `size`
  /// ids whose first `position` ids are `cell`, and returns whether a shared-edge candidate leads
  /// the list. Only as much of the list is built as `goal` needs.
  bool ListCandidates(int kind,
    const std::int64_t* cell,
    std::int64_t position,
    std::int64_t size,
    std::int64_t pattern,
    const ListingGoal& goal)
  {
    this->Candidates.clear();
    // The encoder also lists candidates to price alternatives, so the two sides count
    // generations differently: on wrap-around no stale stamp may survive.
    if (++this->Generation == 0)
    {
      for (std::vector<std::uint32_t>* stamps :
        { &this->Stamp, &this->OutOfPrevious, &this->OutOfFirst })
      {
        std::fill(stamps->begin(), stamps->end(), 0);
      }
      this->Generation = 1;
    }
    for (std::int64_t k = std::max<std::int64_t>(position - ExcludedPrevious, 0); k < position; ++k)
    {
      this->Stamp[cell[k]] = this->Generation;
    }
    if (position > 0)
    {
      this->Stamp[cell[0]] = this->Generation;
    }
    auto isListed = [this](std::uint32_t point) { return this->Stamp[point] == this->Generation; };
    // Lists `point` if new to the list; true when listing should stop.
    auto add = [this, &isListed, &goal](std::uint32_t point)
    {
      if (isListed(point))
      {
        return false;
      }
      this->Stamp[point] = this->Generation;
      this->Candidates.push_back(point);
      return this->Candidates.size() == MaximumCandidates ||
        this->Candidates.size() >= goal.Count || point == goal.Sought;
    };
    bool sharedEdge = false;
    if (position > 0)
    {
      const auto previous = static_cast<std::uint32_t>(cell[position - 1]);
      const auto first = static_cast<std::uint32_t>(cell[0]);
      const bool closing = kind == PolysKind && position == size - 1 && position >= 2;
      // A consistently oriented surface traverses a shared edge once each way, so the open
      // edges w -> previous (and first -> w, for the id that closes a polygon) name the likely
      // next ids; both at once is a gap being filled. Listing that stops in this step has just
      // listed a point, so the flag is set. HasEdge(previous, w) is whether w is stamped in
      // OutOfPrevious (AnyNeighbour scans as far as FindEdge), HasEdge(first, w) likewise.
      const std::uint32_t generation = this->Generation;
      auto stampOutOf = [this, generation](std::uint32_t point, std::vector<std::uint32_t>& stamps)
      {
        this->Edges.AnyNeighbour(point,
          true,
          [generation, &stamps](std::uint32_t w)
          {
            stamps[w] = generation;
            return false;
          });
      };
      stampOutOf(previous, this->OutOfPrevious);
      if (closing)
      {
        stampOutOf(first, this->OutOfFirst);
      }
      auto opensInto = [this, generation](std::uint32_t w)
      { return this->OutOfPrevious[w] != generation; };
      auto opensOutOfFirst = [this, first](std::uint32_t w)
      { return !this->Edges.HasEdge(w, first); };
      if (closing &&
        this->Edges.AnyNeighbour(previous,
          false,
          [&](std::uint32_t w)
          {
            return !isListed(w) && opensInto(w) && this->OutOfFirst[w] == generation &&
              opensOutOfFirst(w) && add(w);
          }))
      {
        return true;
      }
      if (this->Edges.AnyNeighbour(previous,
            false,
            [&](std::uint32_t w) { return !isListed(w) && opensInto(w) && add(w); }))
      {
        return true;
      }
      if (closing &&
        this->Edges.AnyNeighbour(first,
          true,
          [&](std::uint32_t w) { return !isListed(w) && opensOutOfFirst(w) && add(w); }))
      {
        return true;
      }
      sharedEdge = !this->Candidates.empty();
      if (goal.SharedEdgeOnly ||
        (pattern >= 0 && static_cast<std::size_t>(pattern) < this->Seen.size() &&
          this->Seen[pattern] && add(static_cast<std::uint32_t>(pattern))) ||
        this->Edges.AnyNeighbour(previous, true, add) ||
        this->Edges.AnyNeighbour(previous, false, add) ||
        (position >= 2 &&
          (this->Edges.AnyNeighbour(first, true, add) ||
            this->Edges.AnyNeighbour(first, false, add))))
      {
        return sharedEdge;
      }
    }
    if (goal.SharedEdgeOnly || (goal.Sought >= 0 && this->CacheSlot[goal.Sought] < 0))
    {
      return sharedEdge;
    }
    for (int border = 1; border >= 0; --border)
    {
      for (int slot = this->Newest; slot >= 0; slot = this->Older[slot])
      {
        const std::uint32_t point = this->CachedPoint[slot];
        if (this->Edges.IsOnBorder(point) == (border == 1) && add(point))
        {
          return sharedEdge;
        }
      }
    }
    return sharedEdge;
  }

  void MarkSeen(std::uint32_t point)
  {
    if (!this->Seen[point])
    {
      this->Seen[point] = 1;
      this->Unseen.Remove(point);
      this->LastNew = point;
    }
  }

  void FinishCell(int kind, const std::int64_t* cell, std::int64_t size)
  {
    if (kind != VertsKind)
    {
      const bool isPolygon = kind == PolysKind && size >= 3;
      for (std::int64_t k = 0; k + 1 < size; ++k)
      {
        this->Edges.AddEdge(static_cast<std::uint32_t>(cell[k]),
          static_cast<std::uint32_t>(cell[k + 1]),
          isPolygon ? cell[k > 0 ? k - 1 : size - 1] : -1);
      }
      if (isPolygon)
      {
        this->Edges.AddEdge(static_cast<std::uint32_t>(cell[size - 1]),
          static_cast<std::uint32_t>(cell[0]),
          cell[size - 2]);
      }
    }
    for (std::int64_t k = std::min<std::int64_t>(size, CacheSize) - 1; k >= 0; --k)
    {
      this->Touch(static_cast<std::uint32_t>(cell[k]));
    }
    if (size > 0)
    {
      this->PreviousFirst = cell[0];
    }
  }

  CountingTree Unseen;
  std::vector<std::uint8_t> Seen;
  std::vector<std::uint32_t> Candidates;
  std::int64_t LastNew = -1;
  std::int64_t PreviousFirst = 0;
  Adjacency Edges;

private:
  std::vector<std::uint32_t> Stamp;
  std::uint32_t Generation = 0;
  /// Per point, the generation in which ListCandidates found it at the end of an edge out of the
  /// previous id (or the first id) of the cell: one walk of that point's list answers what would
  /// otherwise take a walk per neighbour tested.
  std::vector<std::uint32_t> OutOfPrevious, OutOfFirst;
  /// The recent-point cache, most recently touched first: a list threaded through slots, so that
  /// touching a point (three times per triangle, mostly points deep in the cache) moves no data.
  std::uint32_t CachedPoint[CacheSize] = {};
  std::int8_t Newer[CacheSize] = {};
  std::int8_t Older[CacheSize] = {};
  int Newest = -1;
  int Oldest = -1;
  int CacheCount = 0;
  /// Per point, its slot in the cache, -1 if none (most sought points are not cached: the scan
  /// is skipped).
  std::vector<std::int8_t> CacheSlot;
  static_assert(CacheSize <= 127, "cache slots are stored as std::int8_t");

  /// Moves `point` to the front of the recent-point cache.
  void Touch(std::uint32_t point)
  {
    int slot = this->CacheSlot[point];
    if (slot == this->Newest && slot >= 0)
    {
      return;
    }
    if (slot >= 0 || this->CacheCount == CacheSize)
    {
      if (slot < 0)
      {
        slot = this->Oldest;
        this->CacheSlot[this->CachedPoint[slot]] = -1;
      }
      // Unlink the slot; it is not the newest, so it has a newer neighbour.
      const int newer = this->Newer[slot];
      const int older = this->Older[slot];
      this->Older[newer] = static_cast<std::int8_t>(older);
      if (older >= 0)
      {
        this->Newer[older] = static_cast<std::int8_t>(newer);
      }
      else
      {
        this->Oldest = newer;
      }
    }
    else
    {
      slot = this->CacheCount++;
      if (this->Oldest < 0)
      {
        this->Oldest = slot;
      }
    }
    this->CachedPoint[slot] = point;
    this->CacheSlot[point] = static_cast<std::int8_t>(slot);
    this->Newer[slot] = -1;
    this->Older[slot] = static_cast<std::int8_t>(this->Newest);
    if (this->Newest >= 0)
    {
      this->Newer[this->Newest] = static_cast<std::int8_t>(slot);
    }
    this->Newest = slot;
  }
};

int PositionContext(std::int64_t position)
{
  return static_cast<int>(std::min<std::int64_t>(position, 2));
}

bool IsTriangle(int kind, std::int64_t size)
{
  return kind == PolysKind && size == 3;
}

/// cell[0] + cell[1] - apex, kept in [-1, points).
std::int64_t ParallelogramPoint(const AdjacencyState& state,
  const std::int64_t* cell,
  std::int64_t apex)
{
  return std::clamp<std::int64_t>(
    cell[0] + cell[1] - apex, -1, static_cast<std::int64_t>(state.Seen.size()) - 1);
}

/// For the last id of a triangle whose first two traverse an edge cell[1] -> cell[0] the other
/// way, that edge's apex; else -1.
std::int64_t ApexAt(const AdjacencyState& state,
  int kind,
  const std::int64_t* cell,
  std::int64_t position,
  std::int64_t size)
{
  if (!IsTriangle(kind, size) || position != 2)
  {
    return -1;
  }
  return state.Edges.ApexOf(
    static_cast<std::uint32_t>(cell[1]), static_cast<std::uint32_t>(cell[0]));
}

std::int64_t BitLength(std::int64_t value)
{
  std::int64_t length = 0;
  for (std::uint64_t magnitude = value < 0 ? -value : value; magnitude != 0; magnitude >>= 1)
  {
    ++length;
  }
  return length;
}

/// The point a new or escaped id at `position` is counted from.
std::int64_t Reference(const AdjacencyState& state,
  const std::int64_t* cell,
  std::int64_t position,
  bool isNew)
{
  if (position > 0)
  {
    return cell[position - 1];
  }
  return isNew ? state.LastNew : state.PreviousFirst;
}

/// Where a new id is counted from and with which NewOffset model. `apex` (-1: none) is the
/// apex of the open edge cell[1] -> cell[0] the triangle attaches to: id patterns of regular
/// meshes repeat across an edge, so cell[0] + cell[1] - apex predicts the id opposite it.
std::pair<std::int64_t, int> NewIdReference(const IdModels& models,
  const AdjacencyState& state,
  int kind,
  const std::int64_t* cell,
  std::int64_t position,
  std::int64_t size)
{
  const std::int64_t apex = ApexAt(state, kind, cell, position, size);
  if (apex >= 0 && models.ParallelogramLead > 0)
  {
    return { ParallelogramPoint(state, cell, apex), 2 };
  }
  return { Reference(state, cell, position, true), position > 0 };
}

/// For an id after the first of its cell, the point that repeats the last step coded with
/// `models` at this position; else -1.
std::int64_t PatternPoint(const IdModels& models, const std::int64_t* cell, std::int64_t position)
{
  return position > 0 ? cell[position - 1] + models.LastStep[PositionContext(position) - 1] : -1;
}

/// Updates what the coding learns from `id`, coded at `position` of `cell`.
void AcceptId(IdModels& models,
  AdjacencyState& state,
  int kind,
  const std::int64_t* cell,
  std::int64_t position,
  std::int64_t size,
  std::int64_t id)
{
  // Only new ids need the apex (a list walk).
  const std::int64_t apex = state.Seen[id] ? -1 : ApexAt(state, kind, cell, position, size);
  if (apex >= 0)
  {
    const auto point = static_cast<std::uint32_t>(id);
    const std::int64_t offsets[2] = {
      RankOffset(state.Unseen, false, Reference(state, cell, position, true), point),
      RankOffset(state.Unseen, false, ParallelogramPoint(state, cell, apex), point),
    };
    // An adaptive model codes a repeated offset almost for free, so a reference is judged by how
    // far each offset is from its last one; a decaying sum, so the choice follows the mesh part
    // being coded.
    const std::int64_t gain = BitLength(offsets[0] - models.LastNewOffset[0]) -
      BitLength(offsets[1] - models.LastNewOffset[1]);
    models.ParallelogramLead += 16 * gain - models.ParallelogramLead / 16;
    models.LastNewOffset[0] = offsets[0];
    models.LastNewOffset[1] = offsets[1];
  }
  if (position > 0)
  {
    models.LastStep[PositionContext(position) - 1] = id - cell[position - 1];
  }
  state.MarkSeen(static_cast<std::uint32_t>(id));
}

/// Writes symbols to the stream, adapting the models.
struct StreamSink
{
  RangeEncoder& Coder;

  void Bit(BitModel& model, int bit) { this->Coder.Encode(model, bit); }
  void Unsigned(AdaptiveGolombModel& model, std::uint64_t value)
  {
    model.Encode(this->Coder, value);
  }
  void Signed(SignedIntegerModel& model, std::int64_t value) { model.Encode(this->Coder, value); }
};

/// Fractional bits of CostMeter.
constexpr int CostFractionBits = 16;

/// -log2(p / 2^ProbabilityBits) in units of 2^-CostFractionBits bits, indexed by p in
/// [1, 2^ProbabilityBits]. Integer arithmetic only, so that encoders on every platform make the
/// same choices.
const std::array<std::uint32_t, (1u << ProbabilityBits) + 1>& SymbolCosts()
{
  static const std::array<std::uint32_t, (1u << ProbabilityBits) + 1> costs = []
  {
    std::array<std::uint32_t, (1u << ProbabilityBits) + 1> table{};
    for (std::uint32_t q = 1; q < table.size(); ++q)
    {
      // log2(q) = e + log2(m), m = q / 2^e in [1, 2) as a 1.30 fixed-point number, whose
      // fraction bits come one by one from squaring m.
      std::uint32_t e = 0;
      while ((q >> (e + 1)) != 0)
      {
        ++e;
      }
      std::uint64_t m = (std::uint64_t{ q } << 30) >> e;
      std::uint32_t log2q = e << CostFractionBits;
      for (int bit = CostFractionBits - 1; bit >= 0; --bit)
      {
        m = (m * m) >> 30;
        if (m >= (std::uint64_t{ 2 } << 30))
        {
          m >>= 1;
          log2q |= 1u << bit;
        }
      }
      table[q] = (std::uint32_t{ ProbabilityBits } << CostFractionBits) - log2q;
    }
    return table;
  }();
  return costs;
}

/// Adds up what symbols would cost with the models as they are (leaving them unchanged), to let
/// the encoder choose between equivalent codings. Mirrors the binarizations of RangeCoder.h.
struct CostMeter
{
  /// In units of 2^-CostFractionBits bits.
  std::uint64_t Cost = 0;
  const std::array<std::uint32_t, (1u << ProbabilityBits) + 1>& Costs = SymbolCosts();

  void Bit(const BitModel& model, int bit)
  {
    this->Cost += this->Costs[bit ? (1u << ProbabilityBits) - model.P0 : model.P0];
  }

  void Unsigned(const AdaptiveGolombModel& model, std::uint64_t value)
  {
    const std::uint64_t shifted = value + 1;
    int length = 0;
    while ((shifted >> (length + 1)) != 0)
    {
      ++length;
    }
    for (int i = 0; i < length; ++i)
    {
      this->Bit(model.Length[i], 1);
    }
    if (length < AdaptiveGolombModel::MaximumLength - 1)
    {
      this->Bit(model.Length[length], 0);
    }
    constexpr int mantissaBits = AdaptiveGolombModel::ModeledMantissaBits;
    const int modelled = std::min(length, mantissaBits);
    std::uint32_t context = 1;
    for (int i = 0; i < modelled; ++i)
    {
      const int bit = static_cast<int>((shifted >> (length - 1 - i)) & 1u);
      this->Bit(model.Mantissa[length][context & ((1u << mantissaBits) - 1)], bit);
      context = (context << 1) | static_cast<std::uint32_t>(bit);
    }
    this->Cost += static_cast<std::uint64_t>(length - modelled) << CostFractionBits;
  }

  void Signed(const SignedIntegerModel& model, std::int64_t value)
  {
    this->Bit(model.Zero, value != 0);
    if (value != 0)
    {
      this->Bit(model.Sign, value < 0);
      this->Unsigned(
        model.Magnitude, static_cast<std::uint64_t>(value < 0 ? -(value + 1) : value - 1));
    }
  }
};

/// Codes `cell[position]` given the ids before it (the id's point is not marked seen).
template<typename Sink>
void CodeId(Sink& sink,
  IdModels& models,
  AdjacencyState& state,
  int kind,
  const std::int64_t* cell,
  std::int64_t position,
  std::int64_t size)
{
  const auto id = static_cast<std::uint32_t>(cell[position]);
  const int context = PositionContext(position);
  const bool isNew = !state.Seen[id];
  // Only seen points are listed, so a new id needs just the shared-edge flag.
  ListingGoal goal;
  goal.SharedEdgeOnly = isNew;
  goal.Sought = id;
  const bool sharedEdge =
    state.ListCandidates(kind, cell, position, size, PatternPoint(models, cell, position), goal);
  sink.Bit(models.IsNew[context][sharedEdge], isNew);
  if (isNew)
  {
    const auto reference = NewIdReference(models, state, kind, cell, position, size);
    sink.Signed(
      models.NewOffset[reference.second], RankOffset(state.Unseen, false, reference.first, id));
  }
  else
  {
    const auto& candidates = state.Candidates;
    const bool isCandidate = !candidates.empty() && candidates.back() == id;
    sink.Bit(models.IsCandidate[context][sharedEdge], isCandidate);
    if (isCandidate)
    {
      sink.Unsigned(models.Rank[context][sharedEdge], candidates.size() - 1);
    }
    else
    {
      sink.Signed(models.Escape[context],
        RankOffset(state.Unseen, true, Reference(state, cell, position, false), id));
    }
  }
}

void EncodeId(RangeEncoder& coder,
  IdModels& models,
  AdjacencyState& state,
  int kind,
  const std::int64_t* cell,
  std::int64_t position,
  std::int64_t size)
{
  StreamSink sink{ coder };
  CodeId(sink, models, state, kind, cell, position, size);
  AcceptId(models, state, kind, cell, position, size, cell[position]);
}

/// A triangle's ids from `start` on: (c[start], c[start + 1], c[start + 2]) (mod 3).
std::array<std::int64_t, 3> Rotated(const std::int64_t* cell, int start)
{
  return { cell[start], cell[(start + 1) % 3], cell[(start + 2) % 3] };
}

template<typename Sink>
void CodeRotation(Sink& sink, BitModel* models, int rotation)
{
  sink.Bit(models[0], rotation != 0);
  if (rotation != 0)
  {
    sink.Bit(models[1], rotation == 2);
  }
}

int DecodeRotation(RangeDecoder& coder, BitModel* models)
{
  return coder.Decode(models[0]) ? 1 + coder.Decode(models[1]) : 0;
}

/// The inverse of EncodeId: decodes and returns `cell[position]` given the ids before it.
std::int64_t DecodeId(RangeDecoder& coder,
  IdModels& models,
  AdjacencyState& state,
  int kind,
  const std::int64_t* cell,
  std::int64_t position,
  std::int64_t size,
  std::uint64_t numberOfPoints,
  std::uint64_t c)
{
  const int context = PositionContext(position);
  const std::int64_t pattern = PatternPoint(models, cell, position);
  ListingGoal goal;
  goal.SharedEdgeOnly = true;
  goal.Count = 1;
  const bool sharedEdge = state.ListCandidates(kind, cell, position, size, pattern, goal);
  std::int64_t id = -1;
  if (coder.Decode(models.IsNew[context][sharedEdge]))
  {
    const auto reference = NewIdReference(models, state, kind, cell, position, size);
    id = PointAtRankOffset(
      state.Unseen, false, reference.first, models.NewOffset[reference.second].Decode(coder));
    if (id >= 0 && static_cast<std::uint64_t>(id) < numberOfPoints && state.Seen[id])
    {
      throw CodecError(std::string("topology stream is corrupt: ") + KindNames[kind] + " cell " +
        std::to_string(c) + " names point " + std::to_string(id) +
        " as new, but a cell before it refers to it");
    }
  }
  else
  {
    if (coder.Decode(models.IsCandidate[context][sharedEdge]))
    {
      const std::uint64_t i = models.Rank[context][sharedEdge].Decode(coder);
      const auto& candidates = state.Candidates;
      // Listing for the flag stopped early; list on up to candidate i.
      if (i >= candidates.size())
      {
        goal.SharedEdgeOnly = false;
        goal.Count = static_cast<std::size_t>(std::min<std::uint64_t>(i + 1, MaximumCandidates));
        state.ListCandidates(kind, cell, position, size, pattern, goal);
      }
      if (i >= candidates.size())
      {
        throw CodecError(std::string("topology stream is corrupt: ") + KindNames[kind] + " cell " +
          std::to_string(c) + " names candidate " + std::to_string(i) + " of " +
          std::to_string(candidates.size()));
      }
      id = candidates[i];
    }
    else
    {
      id = PointAtRankOffset(state.Unseen,
        true,
        Reference(state, cell, position, false),
        models.Escape[context].Decode(coder));
    }
    if (id >= 0 && static_cast<std::uint64_t>(id) < numberOfPoints && !state.Seen[id])
    {
      throw CodecError(std::string("topology stream is corrupt: ") + KindNames[kind] + " cell " +
        std::to_string(c) + " repeats point " + std::to_string(id) +
        ", which no cell before it refers to");
    }
  }
  RequirePoint(id, numberOfPoints, kind, c);
  AcceptId(models, state, kind, cell, position, size, id);
  return id;
}

/// How a triangle is coded: attached to an open edge (its *gate*, by recency rank) that it
/// traverses the other way as its ids `Rotation` and `Rotation + 1` (mod 3), with only the
/// remaining id coded; or (GateRank -1) as its three ids from `Rotation` on.
struct TriangleCoding
{
  std::int64_t GateRank = -1;
  int Rotation = 0;
};

/// The gate model context after a triangle with gate rank `rank` (-1: none).
int NextGateContext(std::int64_t rank)
{
  return static_cast<int>(std::min<std::int64_t>(rank + 1, GateContexts - 1));
}

/// The cheapest coding of a triangle, by the costs its symbols would have with the models as
/// they are (on a tie the first of: the gates by rotation, then the starts by rotation).
TriangleCoding ChooseTriangleCoding(AdjacencyModels& models,
  AdjacencyState& state,
  int gateContext,
  const std::int64_t* cell)
{
  TriangleCoding cheapest;
  std::uint64_t cheapestCost = std::numeric_limits<std::uint64_t>::max();
  for (int r = 0; r < 3; ++r)
  {
    const std::int64_t rank = state.Edges.OpenEdgeRank(
      static_cast<std::uint32_t>(cell[(r + 1) % 3]), static_cast<std::uint32_t>(cell[r]));
    if (rank >= 0)
    {
      CostMeter meter;
      meter.Unsigned(models.Gate[gateContext], static_cast<std::uint64_t>(rank) + 1);
      CodeRotation(meter, models.Rotation[models.LastRotation], r);
      const auto rotated = Rotated(cell, r);
      CodeId(meter, models.ThirdId, state, PolysKind, rotated.data(), 2, 3);
      if (meter.Cost < cheapestCost)
      {
        cheapest = { rank, r };
        cheapestCost = meter.Cost;
      }
    }
  }
  // Costs only grow symbol by symbol, so a start is given up once it costs as much as the
  // cheapest coding so far (the gates, priced first, are cheap to price and often cheap).
  for (int r = 0; r < 3; ++r)
  {
    CostMeter meter;
    meter.Unsigned(models.Gate[gateContext], 0);
    CodeRotation(meter, models.StartRotation[models.LastRotation], r);
    const auto rotated = Rotated(cell, r);
    for (int k = 0; k < 3 && meter.Cost < cheapestCost; ++k)
    {
      CodeId(meter, models.Ids, state, PolysKind, rotated.data(), k, 3);
    }
    if (meter.Cost < cheapestCost)
    {
      cheapest = { -1, r };
      cheapestCost = meter.Cost;
    }
  }
  return cheapest;
}

void EncodeAdjacencyCells(RangeEncoder& coder,
  AdjacencyModels& models,
  AdjacencyState& state,
  const CellArray& cells,
  int kind)
{
  const std::size_t numberOfCells = cells.NumberOfCells();
  models.CellCount.Encode(coder, numberOfCells);
  std::int64_t previousSize = 3;
  int gateContext = 1;
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    const std::int64_t begin = cells.Offsets[c];
    const std::int64_t size = cells.Offsets[c + 1] - begin;
    const std::int64_t* cell = cells.Connectivity.data() + begin;
    models.CellSize.Encode(coder, size - previousSize);
    previousSize = size;
    if (IsTriangle(kind, size))
    {
      const TriangleCoding coding = ChooseTriangleCoding(models, state, gateContext, cell);
      models.Gate[gateContext].Encode(coder, static_cast<std::uint64_t>(coding.GateRank + 1));
      gateContext = NextGateContext(coding.GateRank);
      StreamSink sink{ coder };
      const auto rotated = Rotated(cell, coding.Rotation);
      const int rotationContext = models.LastRotation;
      models.LastRotation = coding.Rotation;
      if (coding.GateRank >= 0)
      {
        CodeRotation(sink, models.Rotation[rotationContext], coding.Rotation);
        EncodeId(coder, models.ThirdId, state, kind, rotated.data(), 2, 3);
      }
      else
      {
        CodeRotation(sink, models.StartRotation[rotationContext], coding.Rotation);
        for (int k = 0; k < 3; ++k)
        {
          EncodeId(coder, models.Ids, state, kind, rotated.data(), k, 3);
        }
      }
    }
    else
    {
      for (std::int64_t k = 0; k < size; ++k)
      {
        EncodeId(coder, models.Ids, state, kind, cell, k, size);
      }
    }
    state.FinishCell(kind, cell, size);
  }
}

void DecodeAdjacencyCells(RangeDecoder& coder,
  AdjacencyModels& models,
  AdjacencyState& state,
  CellArray& cells,
  std::uint64_t numberOfPoints,
  std::uint64_t totalIds,
  int kind)
{
  const std::uint64_t numberOfCells = DecodeCellCount(coder, models.CellCount, totalIds, kind);
  cells.Offsets.assign(1, 0);
  cells.Connectivity.clear();
  std::int64_t previousSize = 3;
  int gateContext = 1;
  for (std::uint64_t c = 0; c < numberOfCells; ++c)
  {
    const std::int64_t size = DecodeCellSize(
      coder, models.CellSize, previousSize, cells.Connectivity.size(), totalIds, kind, c);
    const std::size_t begin = cells.Connectivity.size();
    cells.Connectivity.resize(begin + size);
    std::int64_t* cell = cells.Connectivity.data() + begin;
    std::uint64_t gate = 0;
    if (IsTriangle(kind, size))
    {
      gate = models.Gate[gateContext].Decode(coder);
      if (gate > state.Edges.OpenEdgeCount())
      {
        throw CodecError(std::string("topology stream is corrupt: ") + KindNames[kind] + " cell " +
          std::to_string(c) + " attaches to open edge " + std::to_string(gate - 1) + " of " +
          std::to_string(state.Edges.OpenEdgeCount()));
      }
      gateContext = NextGateContext(static_cast<std::int64_t>(gate) - 1);
    }
    if (gate > 0)
    {
      const auto edge = state.Edges.OpenEdgeAt(static_cast<std::uint32_t>(gate - 1));
      const int r = DecodeRotation(coder, models.Rotation[models.LastRotation]);
      models.LastRotation = r;
      std::int64_t rotated[3] = { edge[1], edge[0], -1 };
      rotated[2] = DecodeId(coder, models.ThirdId, state, kind, rotated, 2, 3, numberOfPoints, c);
      for (int k = 0; k < 3; ++k)
      {
        cell[(r + k) % 3] = rotated[k];
      }
    }
    else if (IsTriangle(kind, size))
    {
      const int start = DecodeRotation(coder, models.StartRotation[models.LastRotation]);
      models.LastRotation = start;
      std::int64_t rotated[3] = { -1, -1, -1 };
      for (int k = 0; k < 3; ++k)
      {
        rotated[k] = DecodeId(coder, models.Ids, state, kind, rotated, k, 3, numberOfPoints, c);
      }
      for (int k = 0; k < 3; ++k)
      {
        cell[(start + k) % 3] = rotated[k];
      }
    }
    else
    {
      for (std::int64_t k = 0; k < size; ++k)
      {
        cell[k] = DecodeId(coder, models.Ids, state, kind, cell, k, size, numberOfPoints, c);
      }
    }
    if (coder.IsOverrun())
    {
      throw CodecError(std::string("topology stream is truncated in ") + KindNames[kind] +
        " cell " + std::to_string(c));
    }
    state.FinishCell(kind, cell, size);
    cells.Offsets.push_back(static_cast<std::int64_t>(cells.Connectivity.size()));
  }
}

const CellArray& CellsOf(const Topology& topology, int kind)
{
  const CellArray* const kinds[4] = {
    &topology.Verts, &topology.Lines, &topology.Polys, &topology.Strips
  };
  return *kinds[kind];
}

} // namespace

std::vector<std::uint8_t> EncodeTopology(const Topology& topology)
{
  if (topology.NumberOfPoints > MaximumPoints)
  {
    throw CodecError("meshes of more than 2^32-1 points are not supported");
  }
  std::uint64_t totalIds = 0;
  for (int kind = 0; kind < 4; ++kind)
  {
    totalIds += CellsOf(topology, kind).Connectivity.size();
  }
  RangeEncoder coder;
  AdaptiveGolombModel header;
  header.Encode(coder, topology.NumberOfPoints);
  header.Encode(coder, totalIds);
  if (UsesAdjacencyCoding(topology.NumberOfPoints, totalIds))
  {
    AdjacencyState state(
      static_cast<std::uint32_t>(topology.NumberOfPoints), static_cast<std::uint32_t>(totalIds));
    for (int kind = 0; kind < 4; ++kind)
    {
      AdjacencyModels models;
      EncodeAdjacencyCells(coder, models, state, CellsOf(topology, kind), kind);
    }
  }
  else
  {
    for (int kind = 0; kind < 4; ++kind)
    {
      DeltaModels models;
      EncodeDeltaCells(coder, models, CellsOf(topology, kind));
    }
  }
  return coder.Finish();
}

Topology DecodeTopology(ByteSpan bytes)
{
  RangeDecoder coder(bytes.Data, bytes.Size);
  Topology topology;
  AdaptiveGolombModel header;
  topology.NumberOfPoints = header.Decode(coder);
  if (topology.NumberOfPoints > MaximumPoints)
  {
    throw CodecError("topology stream declares " + std::to_string(topology.NumberOfPoints) +
      " points, more than the 2^32-1 supported");
  }
  const std::uint64_t totalIds = header.Decode(coder);
  // Every id costs at least one symbol.
  if (totalIds > MaximumSymbolsPerByte * (bytes.Size + 8) || coder.IsOverrun())
  {
    throw CodecError("topology stream declares " + std::to_string(totalIds) +
      " point ids, more than its size can hold");
  }
  CellArray* const kinds[4] = {
    &topology.Verts, &topology.Lines, &topology.Polys, &topology.Strips
  };
  std::uint64_t decodedIds = 0;
  if (UsesAdjacencyCoding(topology.NumberOfPoints, totalIds))
  {
    AdjacencyState state(
      static_cast<std::uint32_t>(topology.NumberOfPoints), static_cast<std::uint32_t>(totalIds));
    for (int kind = 0; kind < 4; ++kind)
    {
      AdjacencyModels models;
      DecodeAdjacencyCells(
        coder, models, state, *kinds[kind], topology.NumberOfPoints, totalIds - decodedIds, kind);
      decodedIds += kinds[kind]->Connectivity.size();
    }
  }
  else
  {
    for (int kind = 0; kind < 4; ++kind)
    {
      DeltaModels models;
      DecodeDeltaCells(
        coder, models, *kinds[kind], topology.NumberOfPoints, totalIds - decodedIds, kind);
      decodedIds += kinds[kind]->Connectivity.size();
    }
  }
  if (decodedIds != totalIds)
  {
    throw CodecError("topology stream is corrupt: it declares " + std::to_string(totalIds) +
      " point ids but holds " + std::to_string(decodedIds));
  }
  if (coder.IsOverrun())
  {
    throw CodecError("topology stream is truncated");
  }
  return topology;
}

} // namespace aoc
