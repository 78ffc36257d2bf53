#include "TopologyCoder.h"
#include "BitWidth.h"

#include "CellCoder.h"
#include "CellEdges.h"
#include "LargePageAllocator.h"
#include "TopologyParts.h"
#include "WorkerPool.h"
#include "ZeroedArray.h"

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace aoc
{

namespace
{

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
/// How many bitset words a rank query near a given index scans before it takes the tree instead.
constexpr std::uint32_t NearWords = 4;
/// The same for a select (the decoder's): its tree path is a prefix count and a full descent, so
/// scanning on pays for longer.
constexpr std::uint32_t SelectNearWords = 16;
/// Triangle gate contexts: after no gate, after gate rank 0, 1, ..., the last for all higher.
constexpr int GateContexts = 4;

enum CellKind
{
  VertsKind = 0,
  LinesKind = 1,
  PolysKind = 2,
  StripsKind = 3,
  /// The cells of an unstructured grid (CellCoder.h), coded as polys are.
  CellsKind = 4,
};

const char* const KindNames[5] = { "verts", "lines", "polys", "strips", "cells" };

/// Whether a kind's cells are closed polygons (their last id joins their first).
bool IsPolygonal(int kind)
{
  return kind == PolysKind || kind == CellsKind;
}

/// Whether a cell list codes its cell count and sizes, or takes them from offsets both sides
/// already hold.
enum class CellSizes
{
  Coded,
  Known,
};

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

void EncodeDeltaCells(RangeEncoder& coder,
  DeltaModels& models,
  const CellArray& cells,
  CellSizes sizes = CellSizes::Coded)
{
  const std::size_t numberOfCells = cells.NumberOfCells();
  if (sizes == CellSizes::Coded)
  {
    models.CellCount.Encode(coder, numberOfCells);
  }
  std::int64_t previousSize = 3;
  std::int64_t previousFirst = 0;
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    const std::int64_t begin = cells.Offsets[c];
    const std::int64_t size = cells.Offsets[c + 1] - begin;
    if (sizes == CellSizes::Coded)
    {
      models.CellSize.Encode(coder, size - previousSize);
    }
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

[[noreturn]] void ThrowPointOutOfRange(std::int64_t id,
  std::uint64_t numberOfPoints,
  int kind,
  std::uint64_t cell)
{
  throw CodecError(std::string("topology stream is corrupt: ") + KindNames[kind] + " cell " +
    std::to_string(cell) + " refers to point " + std::to_string(id) + " of " +
    std::to_string(numberOfPoints));
}

// The message is built out of line: the check, made for every decoded id, then inlines.
void RequirePoint(std::int64_t id, std::uint64_t numberOfPoints, int kind, std::uint64_t cell)
{
  if (id < 0 || static_cast<std::uint64_t>(id) >= numberOfPoints)
  {
    ThrowPointOutOfRange(id, numberOfPoints, kind, cell);
  }
}

/// With CellSizes::Known, `cells` comes with its offsets (ending within `maximumIds`) and gets
/// the ids they call for.
void DecodeDeltaCells(RangeDecoder& coder,
  DeltaModels& models,
  CellArray& cells,
  std::uint64_t numberOfPoints,
  std::uint64_t maximumIds,
  int kind,
  CellSizes sizes = CellSizes::Coded)
{
  const std::uint64_t numberOfCells = sizes == CellSizes::Coded
    ? DecodeCellCount(coder, models.CellCount, maximumIds, kind)
    : cells.NumberOfCells();
  if (sizes == CellSizes::Coded)
  {
    cells.Offsets.assign(1, 0);
  }
  cells.Connectivity.clear();
  std::int64_t previousSize = 3;
  std::int64_t previousFirst = 0;
  for (std::uint64_t c = 0; c < numberOfCells; ++c)
  {
    const std::int64_t size = sizes == CellSizes::Coded
      ? DecodeCellSize(
          coder, models.CellSize, previousSize, cells.Connectivity.size(), maximumIds, kind, c)
      : cells.Offsets[c + 1] - cells.Offsets[c];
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
    if (coder.IsOverrun())
    {
      throw CodecError(std::string("topology stream is truncated in ") + KindNames[kind] +
        " cell " + std::to_string(c));
    }
    if (sizes == CellSizes::Coded)
    {
      cells.Offsets.push_back(static_cast<CellArray::Value>(cells.Connectivity.size()));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Adjacency coding: each id is coded as one of a few candidates that the cells coded so far make
// likely (the far end of an edge the new cell is expected to share, a neighbour, a recent point),
// as a point never referred to before (by its rank among those, counted from a predicted point),
// or by its rank among the points seen before. A triangle may instead name the open edge it
// attaches to (by recency) and code only its third id; the encoder picks the cheaper coding and
// rotation, as costs its models predict.

/// Per byte, the bits set in each byte of `word` (portably: the build targets no particular
/// instruction set).
std::uint64_t ByteCounts(std::uint64_t word)
{
  word -= (word >> 1) & 0x5555555555555555ull;
  word = (word & 0x3333333333333333ull) + ((word >> 2) & 0x3333333333333333ull);
  return (word + (word >> 4)) & 0x0F0F0F0F0F0F0F0Full;
}

/// Bits set in `word`.
int PopCount(std::uint64_t word)
{
  return static_cast<int>((ByteCounts(word) * 0x0101010101010101ull) >> 56);
}

/// BitWidth of |value|.
std::int64_t BitLength(std::int64_t value)
{
  return BitWidth(
    value < 0 ? 0 - static_cast<std::uint64_t>(value) : static_cast<std::uint64_t>(value));
}

/// For byte b and rank r < PopCount(b), entry 8 b + r: the position of the set bit of b with r
/// set bits below it.
constexpr std::array<std::uint8_t, 256 * 8> MakeByteSelect()
{
  std::array<std::uint8_t, 256 * 8> table{};
  for (int byte = 0; byte < 256; ++byte)
  {
    for (int bit = 0, rank = 0; bit < 8; ++bit)
    {
      if (((byte >> bit) & 1) != 0)
      {
        table[8 * byte + rank++] = static_cast<std::uint8_t>(bit);
      }
    }
  }
  return table;
}
constexpr std::array<std::uint8_t, 256 * 8> ByteSelect = MakeByteSelect();

/// The position of the set bit of `word` with `rank` set bits below it (rank < PopCount(word)).
int SelectBit(std::uint64_t word, int rank)
{
  // Byte i of `sums`: the bits set in bytes 0..i; the bit is in the first byte whose sum exceeds
  // `rank`, which is the count of sums not above it. Counted in all bytes at once: byte i of
  // (rank | 0x80) - sums keeps its top bit exactly when sums_i <= rank (sums_i <= 64, rank < 64,
  // so no byte borrows), and the multiply adds those bits up in the top byte.
  constexpr std::uint64_t ones = 0x0101010101010101ull;
  constexpr std::uint64_t tops = 0x8080808080808080ull;
  const std::uint64_t sums = ByteCounts(word) * ones;
  const std::uint64_t notAbove = (((static_cast<std::uint64_t>(rank) * ones) | tops) - sums) & tops;
  const int byte = static_cast<int>(((notAbove >> 7) * ones) >> 56);
  // The sum of the bytes below `byte` (0 below byte 0).
  const int before = static_cast<int>(((sums << 8) >> (8 * byte)) & 0xFF);
  return 8 * byte + ByteSelect[8 * ((word >> (8 * byte)) & 0xFF) + (rank - before)];
}

/// SelectBit(word, 0), in one instruction where the compiler offers one (word != 0).
int LowestBit(std::uint64_t word)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctzll(word);
#else
  return SelectBit(word, 0);
#endif
}

/// A set of indices 0..Size()-1 (each present or not) with rank <-> index in O(log n): the
/// points not yet referred to, the open edges. A bitset, and a Fenwick tree counting the present
/// indices of its 64-bit words: a 64th of the nodes of a tree over the indices, so that lookups
/// stay in cache.
class CountingTree
{
public:
  /// `size` indices, all present or all absent.
  CountingTree(std::uint32_t size, bool present)
    : Count(present ? size : 0)
    , Length(size)
    , Words((std::size_t{ size } + 63) / 64, present ? ~std::uint64_t{ 0 } : 0)
    , Tree(this->Words.size() + 1, 0)
  {
    if (present && size % 64 != 0)
    {
      this->Words.back() = (std::uint64_t{ 1 } << (size % 64)) - 1;
    }
    for (std::size_t i = 1; i < this->Tree.size(); ++i)
    {
      this->Tree[i] += PopCount(this->Words[i - 1]);
      const std::size_t parent = i + (i & (0 - i));
      if (parent < this->Tree.size())
      {
        this->Tree[parent] += this->Tree[i];
      }
    }
    this->FitTopBit();
  }

  std::uint32_t Size() const { return this->Length; }

  /// Makes room for Append() up to `size` indices.
  void Reserve(std::uint32_t size)
  {
    this->Words.reserve((std::size_t{ size } + 63) / 64);
    this->Tree.reserve((std::size_t{ size } + 63) / 64 + 1);
  }

  /// Adds index Size(), present or not.
  void Append(bool present)
  {
    const std::uint32_t index = this->Length++;
    if (index % 64 == 0)
    {
      // Node i sums words (i - lowbit(i), i]: the new one (still empty) plus nodes i - 1, i - 2,
      // i - 4, ... (amortized O(1)).
      const auto i = static_cast<std::uint32_t>(this->Tree.size());
      std::uint32_t sum = 0;
      for (std::uint32_t j = i - 1; j > i - (i & (0u - i)); j &= j - 1)
      {
        sum += this->Tree[j];
      }
      this->Words.push_back(0);
      this->Tree.push_back(sum);
      this->FitTopBit();
    }
    if (present)
    {
      this->Words.back() |= std::uint64_t{ 1 } << (index % 64);
      // No node above the last word's covers it yet.
      ++this->Tree.back();
      ++this->Count;
    }
  }

  bool Contains(std::uint32_t index) const
  {
    return ((this->Words[index / 64] >> (index % 64)) & 1) != 0;
  }

  /// Indices that are present (or, with `present` false, absent).
  std::uint32_t Members(bool present = true) const
  {
    return present ? this->Count : this->Length - this->Count;
  }

  /// Present (or absent) indices below `index`.
  std::uint32_t Below(std::int64_t index, bool present = true) const
  {
    const auto end = static_cast<std::uint32_t>(std::clamp<std::int64_t>(index, 0, this->Length));
    const std::uint32_t word = end / 64;
    std::uint32_t count = this->PartialCount(word, end % 64);
    for (std::uint32_t i = word; i > 0; i &= i - 1)
    {
      count += this->Tree[i];
    }
    return present ? count : end - count;
  }

  /// Present (or absent) indices in [begin, end) (begin, end <= Size()).
  std::uint32_t Between(std::uint32_t begin, std::uint32_t end, bool present = true) const
  {
    if (begin >= end)
    {
      return 0;
    }
    const std::uint32_t first = begin / 64;
    const std::uint32_t last = (end - 1) / 64;
    if (last - first >= NearWords)
    {
      // Up to the end (open-edge ranks are counted from the newest edge) the total is known.
      if (end == this->Length)
      {
        return this->Members(present) - this->Below(begin, present);
      }
      const std::uint32_t count = this->PresentBetweenWords(first, end / 64) +
        this->PartialCount(end / 64, end % 64) - this->PartialCount(first, begin % 64);
      return present ? count : end - begin - count;
    }
    std::uint32_t count = 0;
    for (std::uint32_t word = first; word <= last; ++word)
    {
      std::uint64_t bits = this->WordBits(word, present);
      bits &= word == first ? ~std::uint64_t{ 0 } << (begin % 64) : ~std::uint64_t{ 0 };
      bits &= word == last ? ~std::uint64_t{ 0 } >> (63 - (end - 1) % 64) : ~std::uint64_t{ 0 };
      count += PopCount(bits);
    }
    return count;
  }

  /// The present (or absent) index at or above `begin` with `rank` such indices from `begin` up
  /// to it, -1 if none.
  std::int64_t SelectFrom(std::uint32_t begin, std::uint64_t rank, bool present = true) const
  {
    const auto words = static_cast<std::uint32_t>(this->Words.size());
    if (rank >= this->Members(present) || begin >= this->Length)
    {
      return -1;
    }
    std::uint32_t word = begin / 64;
    std::uint64_t bits = this->WordBits(word, present) & (~std::uint64_t{ 0 } << (begin % 64));
    for (std::uint32_t scanned = 0; scanned < SelectNearWords; ++scanned)
    {
      // The nearest index needs no count (most new ids are the next point not yet seen).
      if (rank == 0 && bits != 0)
      {
        return 64 * std::int64_t{ word } + LowestBit(bits);
      }
      const auto count = static_cast<std::uint32_t>(PopCount(bits));
      if (rank < count)
      {
        return 64 * std::int64_t{ word } + SelectBit(bits, static_cast<int>(rank));
      }
      rank -= count;
      if (++word == words)
      {
        return -1;
      }
      bits = this->WordBits(word, present);
    }
    const std::uint64_t total = this->Below(std::int64_t{ 64 } * word, present) + rank;
    return total < this->Members(present) ? this->Select(static_cast<std::uint32_t>(total), present)
                                          : -1;
  }

  /// The present (or absent) index below `end` with `rank` such indices between it and `end`,
  /// -1 if none.
  std::int64_t SelectBelow(std::uint32_t end, std::uint64_t rank, bool present = true) const
  {
    end = std::min(end, this->Length);
    if (rank >= this->Members(present) || end == 0)
    {
      return -1;
    }
    std::uint32_t word = (end - 1) / 64;
    std::uint64_t bits =
      this->WordBits(word, present) & (~std::uint64_t{ 0 } >> (63 - (end - 1) % 64));
    for (std::uint32_t scanned = 0; scanned < SelectNearWords; ++scanned)
    {
      if (rank == 0 && bits != 0)
      {
        return 64 * std::int64_t{ word } + BitWidth(bits) - 1;
      }
      const auto count = static_cast<std::uint32_t>(PopCount(bits));
      if (rank < count)
      {
        return 64 * std::int64_t{ word } + SelectBit(bits, static_cast<int>(count - 1 - rank));
      }
      rank -= count;
      if (word-- == 0)
      {
        return -1;
      }
      bits = this->WordBits(word, present);
    }
    const std::uint32_t below = this->Below(std::int64_t{ 64 } * (word + 1), present);
    return rank < below ? this->Select(static_cast<std::uint32_t>(below - 1 - rank), present) : -1;
  }

  /// The present (or absent) index with `rank` such indices below it (rank < Members(present)).
  std::uint32_t Select(std::uint32_t rank, bool present = true) const
  {
    const auto words = static_cast<std::uint32_t>(this->Words.size());
    std::uint32_t word = 0;
    for (std::uint32_t bit = this->TopBit; bit != 0; bit >>= 1)
    {
      const std::uint32_t next = word + bit;
      if (next <= words)
      {
        // Counting absent indices takes those past Size() in the last word for absent ones; a
        // rank below Members(false) is reached before them.
        const std::uint32_t count = present ? this->Tree[next] : 64 * bit - this->Tree[next];
        // Selects rather than branches: which way the descent turns is unpredictable.
        const bool below = count <= rank;
        word = below ? next : word;
        rank -= below ? count : 0;
      }
    }
    const std::uint64_t bits = present ? this->Words[word] : ~this->Words[word];
    return 64 * word + static_cast<std::uint32_t>(SelectBit(bits, static_cast<int>(rank)));
  }

  /// Makes a present `index` absent.
  void Remove(std::uint32_t index)
  {
    this->Words[index / 64] &= ~(std::uint64_t{ 1 } << (index % 64));
    for (std::uint32_t i = index / 64 + 1; i < this->Tree.size(); i += i & (0u - i))
    {
      this->Tree[i] -= 1;
    }
    --this->Count;
  }

  /// Undoes Remove(index).
  void Restore(std::uint32_t index)
  {
    this->Words[index / 64] |= std::uint64_t{ 1 } << (index % 64);
    for (std::uint32_t i = index / 64 + 1; i < this->Tree.size(); i += i & (0u - i))
    {
      this->Tree[i] += 1;
    }
    ++this->Count;
  }

  /// Present indices.
  std::uint32_t Count;

private:
  std::uint32_t Length;
  std::vector<std::uint64_t> Words;
  /// Node i (from 1) counts the present indices of words (i - lowbit(i), i].
  std::vector<std::uint32_t> Tree;
  /// The largest power of two not above the number of words (0 if none): where Select's descent
  /// starts.
  std::uint32_t TopBit = 0;

  /// Present indices in the first `bits` bits of word `word`.
  std::uint32_t PartialCount(std::uint32_t word, std::uint32_t bits) const
  {
    return bits == 0 ? 0
                     : static_cast<std::uint32_t>(
                         PopCount(this->Words[word] & ((std::uint64_t{ 1 } << bits) - 1)));
  }

  /// Present indices in words [first, last): the two prefix sums' walks stop where their paths
  /// meet (indices near each other share most of theirs).
  std::uint32_t PresentBetweenWords(std::uint32_t first, std::uint32_t last) const
  {
    std::uint32_t count = 0;
    while (last != first)
    {
      if (last > first)
      {
        count += this->Tree[last];
        last &= last - 1;
      }
      else
      {
        count -= this->Tree[first];
        first &= first - 1;
      }
    }
    return count;
  }

  /// The present (or absent) indices of a word, as bits.
  std::uint64_t WordBits(std::uint32_t word, bool present) const
  {
    if (present)
    {
      return this->Words[word];
    }
    const std::uint32_t valid = std::min<std::uint32_t>(this->Length - 64 * word, 64);
    return ~this->Words[word] & (~std::uint64_t{ 0 } >> (64 - valid));
  }

  void FitTopBit()
  {
    const auto words = static_cast<std::uint32_t>(this->Words.size());
    if (words > 0)
    {
      this->TopBit = std::max<std::uint32_t>(this->TopBit, 1);
      while (this->TopBit <= words / 2)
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
    return std::int64_t{ unseen.Between(static_cast<std::uint32_t>(reference + 1), id, present) } +
      1;
  }
  return -std::int64_t{ unseen.Between(id, static_cast<std::uint32_t>(reference), present) };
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
  if (offset > 0)
  {
    return unseen.SelectFrom(
      static_cast<std::uint32_t>(reference + 1), static_cast<std::uint64_t>(offset) - 1, present);
  }
  return reference <= 0
    ? -1
    : unseen.SelectBelow(
        static_cast<std::uint32_t>(reference), static_cast<std::uint64_t>(-(offset + 1)), present);
}

/// The directed edges of the cells coded so far, as most-recent-first lists per point.
class Adjacency
{
public:
  /// `numberOfIds`, the ids of all cells, bounds the edges; the per-edge tables are reserved for
  /// that many (untouched until used, so an inflated count in a corrupt stream costs only address
  /// space). Only the decoder finds edges by rank (OpenEdgeAt), so only it needs `keepsEnds`:
  /// the encoder saves 8 bytes an edge, 48 a vertex of a closed triangle mesh, at its peak.
  Adjacency(std::uint32_t numberOfPoints, std::uint32_t numberOfIds, bool keepsEnds)
    : OutHead(numberOfPoints)
    , InHead(numberOfPoints)
    , OpenEdges(numberOfPoints)
    , KeepsEnds(keepsEnds)
    , OpenTree(0, false)
  {
    this->Apexes.reserve(numberOfIds);
    if (keepsEnds)
    {
      this->Ends.reserve(numberOfIds);
    }
    this->OpenTree.Reserve(numberOfIds);
    // As many chunks as the edges can fill: within a small multiple of the per-point tables.
    const std::uint32_t chunks =
      std::min(numberOfPoints + numberOfIds / Chunk::Capacity, numberOfIds);
    this->OutChunks.reserve(chunks);
    this->InChunks.reserve(chunks);
  }

  /// Whether an edge at `point` has been traversed one way only (the point is on the border of
  /// the surface coded so far, where the next cells attach).
  bool IsOnBorder(std::uint32_t point) const { return this->OpenEdges[point] > 0; }

  /// The index of edge from -> to, or -1.
  std::int32_t FindEdge(std::uint32_t from, std::uint32_t to) const
  {
    return this->LookUpEdge(from, to);
  }

  bool HasEdge(std::uint32_t from, std::uint32_t to) const { return this->FindEdge(from, to) >= 0; }

  /// Adds edge from -> to of a cell whose id before `from` is `apex` (-1: none).
  void AddEdge(std::uint32_t from, std::uint32_t to, std::int64_t apex)
  {
    if (from == to || this->LookUpEdge(from, to) >= 0)
    {
      return;
    }
    const std::int32_t reverse = this->LookUpEdge(to, from);
    const std::int32_t change = reverse >= 0 ? -1 : 1;
    this->OpenEdges[from] += change;
    this->OpenEdges[to] += change;
    const auto index = static_cast<std::int32_t>(this->Apexes.size());
    this->Apexes.push_back(static_cast<std::int32_t>(apex));
    if (this->KeepsEnds)
    {
      this->Ends.emplace_back(from, to);
    }
    Chunk& out = this->Push(this->OutChunks, this->OutHead[from]);
    out.End[out.Fill] = to;
    out.Edge[out.Fill++] = index;
    Chunk& in = this->Push(this->InChunks, this->InHead[to]);
    in.End[in.Fill] = from;
    in.Edge[in.Fill++] = index;
    this->OpenTree.Append(reverse < 0);
    if (reverse >= 0 && this->OpenTree.Contains(static_cast<std::uint32_t>(reverse)))
    {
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
    if (e < 0 || !this->OpenTree.Contains(static_cast<std::uint32_t>(e)))
    {
      return -1;
    }
    return this->OpenTree.Between(static_cast<std::uint32_t>(e) + 1, this->OpenTree.Size());
  }

  /// The open edge of recency `rank` (< OpenEdgeCount()): its ends and apex. Needs the ends kept.
  std::array<std::int64_t, 3> OpenEdgeAt(std::uint32_t rank) const
  {
    const auto e =
      static_cast<std::size_t>(this->OpenTree.SelectBelow(this->OpenTree.Size(), rank));
    return { this->Ends[e].From, this->Ends[e].To, this->Apexes[e] };
  }

  /// The apex of edge from -> to, -1 if none or no such edge.
  std::int64_t ApexOf(std::uint32_t from, std::uint32_t to) const
  {
    const std::int32_t e = this->FindEdge(from, to);
    return e < 0 ? -1 : this->Apexes[e];
  }

  /// Whether a list may have grown past MaximumScan entries (else every walk sees a whole list).
  bool IsWide() const { return this->Wide; }

  /// Calls visit(point) for up to MaximumScan edge ends out of (outgoing) or into `point`, until
  /// it returns true; returns whether it did.
  template<typename Visit>
  bool AnyNeighbour(std::uint32_t point, bool outgoing, Visit&& visit) const
  {
    return this->AnyEdge(
      point, outgoing, [&visit](std::uint32_t end, std::int32_t) { return visit(end); });
  }

  /// AnyNeighbour() with visit(point, edge index).
  template<typename Visit>
  bool AnyEdge(std::uint32_t point, bool outgoing, Visit&& visit) const
  {
    return Walk(outgoing ? this->OutChunks : this->InChunks,
      (outgoing ? this->OutHead[point] : this->InHead[point]) - 1,
      [&visit](const Chunk& chunk, int i) { return visit(chunk.End[i], chunk.Edge[i]); });
  }

  /// Whether edge `index` is open; while the adjacency is not wide, whether its reverse is absent.
  bool IsOpen(std::int32_t index) const
  {
    return this->OpenTree.Contains(static_cast<std::uint32_t>(index));
  }

private:
  /// FindEdge, inlined where AddEdge makes its two lookups an edge (left to the compiler, they
  /// are calls or not as the rest of the file grows: some 20 M instructions decoding the 250k
  /// torus); elsewhere FindEdge is a call.
  [[gnu::always_inline]] inline std::int32_t LookUpEdge(std::uint32_t from, std::uint32_t to) const
  {
    std::int32_t found = -1;
    // Points new to a cell have no edges yet.
    if (this->InHead[to] == 0)
    {
      return found;
    }
    Walk(this->OutChunks,
      this->OutHead[from] - 1,
      [to, &found](const Chunk& chunk, int i)
      {
        found = chunk.End[i] == to ? chunk.Edge[i] : -1;
        return found >= 0;
      });
    return found;
  }

  struct EdgeEnds
  {
    // For emplace_back: a braced temporary, stored field by field and copied as wider words,
    // stalls store forwarding.
    EdgeEnds(std::uint32_t from, std::uint32_t to)
      : From(from)
      , To(to)
    {
    }
    std::uint32_t From;
    std::uint32_t To;
  };
  /// A point's edges one way, in cache-line chunks (a list walk reads a line or two, where links
  /// scattered over the edges would miss on each): the far ends and the edges' indices, oldest
  /// first, and the next older chunk (-1: none).
  struct alignas(64) Chunk
  {
    static constexpr int Capacity = 7;
    std::uint32_t End[Capacity];
    std::int32_t Next;
    std::int32_t Edge[Capacity];
    std::int32_t Fill;
  };

  /// Calls visit(chunk, i) for up to MaximumScan entries of the list from chunk `head`, newest
  /// first, until it returns true; returns whether it did.
  template<typename Visit>
  bool Walk(const LargePageVector<Chunk>& chunks, std::int32_t head, Visit&& visit) const
  {
    if (!this->Wide)
    {
      // Not wide: every list fits in MaximumScan entries, so walk it whole without counting down.
      for (std::int32_t c = head; c >= 0; c = chunks[c].Next)
      {
        const Chunk& chunk = chunks[c];
        for (int i = chunk.Fill - 1; i >= 0; --i)
        {
          if (visit(chunk, i))
          {
            return true;
          }
        }
      }
      return false;
    }
    int remaining = MaximumScan;
    for (std::int32_t c = head; c >= 0 && remaining > 0; c = chunks[c].Next)
    {
      const Chunk& chunk = chunks[c];
      const int last = std::max(chunk.Fill - remaining, 0);
      remaining -= chunk.Fill - last;
      for (int i = chunk.Fill - 1; i >= last; --i)
      {
        if (visit(chunk, i))
        {
          return true;
        }
      }
    }
    return false;
  }

  /// The chunk with room for one more entry of the list whose head entry (OutHead, InHead) is
  /// `slot`.
  Chunk& Push(LargePageVector<Chunk>& chunks, std::int32_t& slot)
  {
    const std::int32_t head = slot - 1;
    if (head < 0 || chunks[head].Fill == Chunk::Capacity)
    {
      // The new chunk may take the list past MaximumScan entries.
      int entries = Chunk::Capacity;
      for (std::int32_t c = head; c >= 0 && !this->Wide && entries <= MaximumScan;
           c = chunks[c].Next)
      {
        entries += chunks[c].Fill;
      }
      this->Wide = this->Wide || entries > MaximumScan;
      Chunk& chunk = chunks.emplace_back();
      chunk.Next = head;
      chunk.Fill = 0;
      slot = static_cast<std::int32_t>(chunks.size());
      return chunk;
    }
    return chunks[head];
  }

  /// Per point: one more than the index of the newest chunk of the edges out of it and into it (0:
  /// none, as the tables start: a part of the polys touches only its points' pages), how many of
  /// its edges are open.
  ZeroedArray<std::int32_t> OutHead, InHead, OpenEdges;
  /// The edge tables fill from the front, in huge pages where the system has them.
  LargePageVector<Chunk> OutChunks, InChunks;
  /// By edge index, in the order added: the apex (-1: none), and if kept the ends.
  LargePageVector<std::int32_t> Apexes;
  LargePageVector<EdgeEnds> Ends;
  bool KeepsEnds;
  /// Which edges are open.
  CountingTree OpenTree;
  bool Wide = false;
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

/// The decoder names a triangle's gate by its rank, so it alone looks edges up by index.
enum class CodingSide
{
  Encoder,
  Decoder
};

/// Everything both sides learn from the cells coded so far.
class AdjacencyState
{
public:
  AdjacencyState(std::uint32_t numberOfPoints, std::uint32_t numberOfIds, CodingSide side)
    : Unseen(numberOfPoints, true)
    , Seen(numberOfPoints)
    , Edges(numberOfPoints, numberOfIds, side == CodingSide::Decoder)
    , Stamps(numberOfPoints)
    , CacheSlot(numberOfPoints)
  {
    this->Candidates.reserve(MaximumCandidates);
  }

  /// Starts listing in Candidates, in order, the candidates for the id at `position` of a cell of
  /// `size` ids whose first `position` ids are `cell`: lists those at the far end of a shared
  /// edge (up to `count` of them, or up to `sought` if it is one) and returns whether there are
  /// any.
  bool ListSharedEdgeCandidates(int kind,
    const CellArray::Value* cell,
    std::int64_t position,
    std::int64_t size,
    std::int64_t sought,
    std::size_t count)
  {
    this->Candidates.clear();
    // The encoder also lists candidates to price alternatives, so the two sides count
    // generations differently: on wrap-around no stale stamp may survive.
    if (++this->Generation == 0)
    {
      this->Stamps.Clear();
      this->Generation = 1;
    }
    for (std::int64_t k = std::max<std::int64_t>(position - ExcludedPrevious, 0); k < position; ++k)
    {
      this->Stamps[cell[k]].Listed = this->Generation;
    }
    this->SharedEdgesListed = position == 0;
    if (position == 0)
    {
      return false;
    }
    this->Stamps[cell[0]].Listed = this->Generation;
    // Stamps the ends of the edges out of `point` (the open ones only, with `openOnly`).
    auto stamp = [this](std::uint32_t point, bool openOnly, std::uint32_t PointStamps::*stamp)
    {
      this->Edges.AnyEdge(point,
        true,
        [this, openOnly, stamp](std::uint32_t w, std::int32_t e)
        {
          if (!openOnly || this->Edges.IsOpen(e))
          {
            this->Stamps[w].*stamp = this->Generation;
          }
          return false;
        });
    };
    const bool wide = this->Edges.IsWide();
    if (wide)
    {
      stamp(static_cast<std::uint32_t>(cell[position - 1]), false, &PointStamps::OutOfPrevious);
    }
    if (IsClosing(kind, position, size))
    {
      stamp(static_cast<std::uint32_t>(cell[0]), !wide, &PointStamps::OutOfFirst);
    }
    this->SharedEdgesListed = !this->ListSharedEdges(kind, cell, position, size, sought, count);
    return !this->Candidates.empty();
  }

  /// Whether ListSharedEdgeCandidates() would list any candidate for the id at `position` (the
  /// context of the id's first flag), all that the coding of a new or escaped id asks: while the
  /// adjacency is not wide, from the open edges alone, without stamping a list.
  bool HasSharedEdgeCandidate(int kind,
    const CellArray::Value* cell,
    std::int64_t position,
    std::int64_t size)
  {
    if (position == 0)
    {
      return false;
    }
    if (this->Edges.IsWide())
    {
      return this->ListSharedEdgeCandidates(kind, cell, position, size, -1, 1);
    }
    // What ListSharedEdgeCandidates stamps as listed before it lists any candidate.
    auto isExcluded = [cell, position](std::uint32_t point)
    {
      for (std::int64_t k = std::max<std::int64_t>(position - ExcludedPrevious, 0); k < position;
           ++k)
      {
        if (cell[k] == point)
        {
          return true;
        }
      }
      return cell[0] == point;
    };
    // Not wide, an edge is open exactly when its reverse is absent; the candidates of both ends
    // of an open edge (a gap being filled) are among those of the open edges into the previous id.
    auto opensCandidate = [this, &isExcluded](std::uint32_t w, std::int32_t e)
    { return this->Edges.IsOpen(e) && !isExcluded(w); };
    return this->Edges.AnyEdge(
             static_cast<std::uint32_t>(cell[position - 1]), false, opensCandidate) ||
      (IsClosing(kind, position, size) &&
        this->Edges.AnyEdge(static_cast<std::uint32_t>(cell[0]), true, opensCandidate));
  }

  /// False only if no candidate list for the id at `position` > 0 (its pattern point `pattern`)
  /// can hold `point`: it is not that pattern point, nor cached, nor (while the adjacency is not
  /// wide, so that every list is walked whole) at an edge into or out of the previous id or, past
  /// position 1, the first (the lists' sources: ListSharedEdges, ListMoreCandidates).
  bool MayBeCandidate(const CellArray::Value* cell,
    std::int64_t position,
    std::int64_t pattern,
    std::uint32_t point) const
  {
    if (this->Edges.IsWide() || point == pattern || this->SlotOf(point) >= 0)
    {
      return true;
    }
    auto adjacent = [this, point](std::int64_t end)
    {
      const auto other = static_cast<std::uint32_t>(end);
      return this->Edges.HasEdge(other, point) || this->Edges.HasEdge(point, other);
    };
    return adjacent(cell[position - 1]) || (position >= 2 && adjacent(cell[0]));
  }

  /// Lists on after ListSharedEdgeCandidates() (same cell, position and size), which did not list
  /// `sought` (-1: none), until `count` (at most MaximumCandidates) candidates or `sought` are
  /// listed.
  void ListMoreCandidates(int kind,
    const CellArray::Value* cell,
    std::int64_t position,
    std::int64_t size,
    std::int64_t pattern,
    std::int64_t sought,
    std::size_t count)
  {
    if (this->Candidates.size() >= count ||
      (!this->SharedEdgesListed &&
        this->ListSharedEdges(kind, cell, position, size, sought, count)))
    {
      return;
    }
    auto add = [this, sought, count](std::uint32_t point)
    { return this->Add(point, count, sought); };
    if (position > 0)
    {
      const auto previous = static_cast<std::uint32_t>(cell[position - 1]);
      const auto first = static_cast<std::uint32_t>(cell[0]);
      if ((pattern >= 0 && static_cast<std::size_t>(pattern) < this->Seen.size() &&
            this->Seen[pattern] && add(static_cast<std::uint32_t>(pattern))) ||
        this->Edges.AnyNeighbour(previous, true, add) ||
        this->Edges.AnyNeighbour(previous, false, add) ||
        (position >= 2 &&
          (this->Edges.AnyNeighbour(first, true, add) ||
            this->Edges.AnyNeighbour(first, false, add))))
      {
        return;
      }
    }
    if (sought >= 0 && this->SlotOf(static_cast<std::uint32_t>(sought)) < 0)
    {
      return;
    }
    for (int border = 1; border >= 0; --border)
    {
      for (int slot = this->Newest; slot >= 0; slot = this->Older[slot])
      {
        const std::uint32_t point = this->CachedPoint[slot];
        if (this->Edges.IsOnBorder(point) == (border == 1) && add(point))
        {
          return;
        }
      }
    }
  }

  /// The rank of `point` among the candidates for the id that starts a cell (the recent points,
  /// those on the border first), -1 if it is not one.
  std::int64_t StartRank(std::uint32_t point) const
  {
    if (this->SlotOf(point) < 0)
    {
      return -1;
    }
    const bool onBorder = this->Edges.IsOnBorder(point);
    std::int64_t borderAbove = 0;
    std::int64_t sameAbove = 0;
    int slot = this->Newest;
    for (; this->CachedPoint[slot] != point; slot = this->Older[slot])
    {
      const bool border = this->Edges.IsOnBorder(this->CachedPoint[slot]);
      borderAbove += border ? 1 : 0;
      sameAbove += border == onBorder ? 1 : 0;
    }
    if (onBorder)
    {
      return sameAbove;
    }
    for (; slot >= 0; slot = this->Older[slot])
    {
      borderAbove += this->Edges.IsOnBorder(this->CachedPoint[slot]) ? 1 : 0;
    }
    return borderAbove + sameAbove;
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

  /// Undoes MarkSeen(point) (LastNew aside), so that another coding of a cell starts from the
  /// state before it.
  void UnmarkSeen(std::uint32_t point)
  {
    if (this->Seen[point])
    {
      this->Seen[point] = 0;
      this->Unseen.Restore(point);
    }
  }

  /// `edges` (if not null) replaces the consecutive ids by the pairs of its table, for a cell
  /// type that has one.
  void FinishCell(int kind,
    const CellArray::Value* cell,
    std::int64_t size,
    const CellEdgeTable* edges = nullptr)
  {
    if (edges && edges->Rule == EdgeRule::Table)
    {
      for (int e = 0; e < edges->Count; ++e)
      {
        this->Edges.AddEdge(static_cast<std::uint32_t>(cell[edges->Ends[2 * e]]),
          static_cast<std::uint32_t>(cell[edges->Ends[2 * e + 1]]),
          -1);
      }
    }
    else if (kind != VertsKind)
    {
      const bool isPolygon = IsPolygonal(kind) && size >= 3;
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
  ZeroedArray<std::uint8_t> Seen;
  std::vector<std::uint32_t> Candidates;
  std::int64_t LastNew = -1;
  std::int64_t PreviousFirst = 0;
  Adjacency Edges;

private:
  /// Per point, generations of candidate lists (kept together: a candidate's tests read one
  /// cache line).
  struct PointStamps
  {
    /// The list lists the point, or excludes it.
    std::uint32_t Listed = 0;
    /// ListSharedEdgeCandidates found the point at the end of an edge out of the previous id of
    /// the cell (only while the adjacency is wide), of an open edge out of the first id (of any,
    /// while wide): one walk of that id's list answers what would otherwise take a walk per
    /// neighbour tested.
    std::uint32_t OutOfPrevious = 0;
    std::uint32_t OutOfFirst = 0;
  };
  ZeroedArray<PointStamps> Stamps;
  std::uint32_t Generation = 0;
  /// Whether the list holds all its shared-edge candidates.
  bool SharedEdgesListed = true;
  /// The recent-point cache, most recently touched first: a list threaded through slots, so that
  /// touching a point (three times per triangle, mostly points deep in the cache) moves no data.
  std::uint32_t CachedPoint[CacheSize] = {};
  std::int8_t Newer[CacheSize] = {};
  std::int8_t Older[CacheSize] = {};
  int Newest = -1;
  int Oldest = -1;
  int CacheCount = 0;
  /// Per point, one more than its slot in the cache, 0 if none (most sought points are not cached:
  /// the scan is skipped).
  ZeroedArray<std::int8_t> CacheSlot;
  static_assert(CacheSize < 127, "cache slots are stored as std::int8_t");

  /// The cache slot of `point`, -1 if none.
  int SlotOf(std::uint32_t point) const { return this->CacheSlot[point] - 1; }

  /// Whether the id at `position` of a polygon of `size` ids closes it.
  static bool IsClosing(int kind, std::int64_t position, std::int64_t size)
  {
    return IsPolygonal(kind) && position == size - 1 && position >= 2;
  }

  /// Lists the shared-edge candidates (skipping those listed: listing that stopped resumes) until
  /// `count` are listed or `sought` is; returns whether it stopped so.
  bool ListSharedEdges(int kind,
    const CellArray::Value* cell,
    std::int64_t position,
    std::int64_t size,
    std::int64_t sought,
    std::size_t count)
  {
    const auto previous = static_cast<std::uint32_t>(cell[position - 1]);
    const auto first = static_cast<std::uint32_t>(cell[0]);
    const bool closing = IsClosing(kind, position, size);
    const std::uint32_t generation = this->Generation;
    // While no walk stops short of a list's end, an edge is open exactly when its reverse is
    // absent; else HasEdge(previous, w) is whether w is stamped OutOfPrevious (AnyNeighbour scans
    // as far as FindEdge), HasEdge(first, w) likewise.
    const bool wide = this->Edges.IsWide();
    auto add = [this, sought, count](std::uint32_t point)
    { return this->Add(point, count, sought); };
    // Edge e is w -> previous.
    auto opensInto = [this, generation, wide](std::uint32_t w, std::int32_t e)
    { return wide ? this->Stamps[w].OutOfPrevious != generation : this->Edges.IsOpen(e); };
    // Edge e is first -> w.
    auto opensOutOfFirst = [this, first, wide](std::uint32_t w, std::int32_t e)
    { return wide ? !this->Edges.HasEdge(w, first) : this->Edges.IsOpen(e); };
    // Whether edge first -> w is open (OutOfFirst stamps the open ones only unless wide).
    auto openOutOfFirst = [this, first, generation, wide](std::uint32_t w) {
      return this->Stamps[w].OutOfFirst == generation && (!wide || !this->Edges.HasEdge(w, first));
    };
    // A consistently oriented surface traverses a shared edge once each way, so the open edges
    // w -> previous (and first -> w, for the id that closes a polygon) name the likely next ids;
    // both at once is a gap being filled.
    return (closing &&
             this->Edges.AnyEdge(previous,
               false,
               [&](std::uint32_t w, std::int32_t e)
               { return !this->IsListed(w) && opensInto(w, e) && openOutOfFirst(w) && add(w); })) ||
      this->Edges.AnyEdge(previous,
        false,
        [&](std::uint32_t w, std::int32_t e)
        { return !this->IsListed(w) && opensInto(w, e) && add(w); }) ||
      (closing &&
        this->Edges.AnyEdge(first,
          true,
          [&](std::uint32_t w, std::int32_t e)
          { return !this->IsListed(w) && opensOutOfFirst(w, e) && add(w); }));
  }

  bool IsListed(std::uint32_t point) const
  {
    return this->Stamps[point].Listed == this->Generation;
  }

  /// Lists `point` if new to the list; returns whether listing should stop (it holds `count`
  /// candidates, or `point` is `sought`).
  bool Add(std::uint32_t point, std::size_t count, std::int64_t sought)
  {
    if (this->IsListed(point))
    {
      return false;
    }
    this->Stamps[point].Listed = this->Generation;
    this->Candidates.push_back(point);
    return this->Candidates.size() >= count || point == sought;
  }

  /// Moves `point` to the front of the recent-point cache.
  void Touch(std::uint32_t point)
  {
    int slot = this->SlotOf(point);
    if (slot == this->Newest && slot >= 0)
    {
      return;
    }
    if (slot >= 0 || this->CacheCount == CacheSize)
    {
      if (slot < 0)
      {
        slot = this->Oldest;
        this->CacheSlot[this->CachedPoint[slot]] = 0;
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
    this->CacheSlot[point] = static_cast<std::int8_t>(slot + 1);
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
  return IsPolygonal(kind) && size == 3;
}

/// cell[0] + cell[1] - apex, kept in [-1, points).
std::int64_t ParallelogramPoint(const AdjacencyState& state,
  const CellArray::Value* cell,
  std::int64_t apex)
{
  return std::clamp<std::int64_t>(
    std::int64_t{ cell[0] } + cell[1] - apex, -1, static_cast<std::int64_t>(state.Seen.size()) - 1);
}

/// For the last id of a triangle whose first two traverse an edge cell[1] -> cell[0] the other
/// way, that edge's apex; else -1.
std::int64_t ApexAt(const AdjacencyState& state,
  int kind,
  const CellArray::Value* cell,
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

/// The point a new or escaped id at `position` is counted from.
std::int64_t Reference(const AdjacencyState& state,
  const CellArray::Value* cell,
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
  const CellArray::Value* cell,
  std::int64_t position,
  std::int64_t apex)
{
  if (apex >= 0 && models.ParallelogramLead > 0)
  {
    return { ParallelogramPoint(state, cell, apex), 2 };
  }
  return { Reference(state, cell, position, true), position > 0 };
}

/// The symbols that code an id (the models' contexts aside).
struct IdCoding
{
  int Context = 0;
  bool SharedEdge = false;
  bool IsNew = false;
  bool IsCandidate = false;
  /// For a new id: the apex NewIdReference() was given, the NewOffset model it chose.
  std::int64_t Apex = -1;
  int NewModel = 0;
  /// The new id's offset, the candidate's rank or the escaped id's offset.
  std::int64_t Value = 0;
};

/// For an id after the first of its cell, the point that repeats the last step coded with
/// `models` at this position; else -1.
std::int64_t PatternPoint(const IdModels& models,
  const CellArray::Value* cell,
  std::int64_t position)
{
  return position > 0 ? cell[position - 1] + models.LastStep[PositionContext(position) - 1] : -1;
}

/// Updates what the coding learns from `id`, coded as `coding` at `position` of `cell`. Inlined:
/// it runs once an id on both sides, and as a call it was a twentieth of the decoder's work.
[[gnu::always_inline]] inline void AcceptId(IdModels& models,
  AdjacencyState& state,
  const CellArray::Value* cell,
  std::int64_t position,
  const IdCoding& coding,
  std::int64_t id)
{
  if (coding.IsNew && coding.Apex >= 0)
  {
    // The offset from the reference the coding chose is the one coded.
    const auto point = static_cast<std::uint32_t>(id);
    const bool fromParallelogram = coding.NewModel == 2;
    std::int64_t offsets[2];
    offsets[fromParallelogram] = coding.Value;
    offsets[!fromParallelogram] = RankOffset(state.Unseen,
      false,
      fromParallelogram ? Reference(state, cell, position, true)
                        : ParallelogramPoint(state, cell, coding.Apex),
      point);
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
constexpr std::array<std::uint32_t, (1u << ProbabilityBits) + 1> MakeSymbolCosts()
{
  std::array<std::uint32_t, (1u << ProbabilityBits) + 1> table{};
  for (std::uint32_t q = 1; q < table.size(); ++q)
  {
    // log2(q) = e + log2(m), m = q / 2^e in [1, 2) as a 1.30 fixed-point number, whose fraction
    // bits come one by one from squaring m.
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
}
/// A constant, not a table built on first use: the encoder prices dozens of bits a triangle, and
/// each meter held a reference to the table (set through a first-use guard) that every lookup
/// went through.
constexpr std::array<std::uint32_t, (1u << ProbabilityBits) + 1> SymbolCosts = MakeSymbolCosts();

/// Whether no cost of SymbolCosts exceeds the one before it (CostMeter::LeastIdCost's premise).
constexpr bool CostsFall()
{
  for (std::size_t q = 2; q < SymbolCosts.size(); ++q)
  {
    if (SymbolCosts[q] > SymbolCosts[q - 1])
    {
      return false;
    }
  }
  return true;
}
static_assert(CostsFall(), "symbol costs fall as the probability rises");

/// Adds up what symbols would cost with the models as they are (leaving them unchanged), to let
/// the encoder choose between equivalent codings. Mirrors the binarizations of RangeCoder.h.
struct CostMeter
{
  /// In units of 2^-CostFractionBits bits.
  std::uint64_t Cost = 0;

  std::uint64_t BitCost(const BitModel& model, int bit) const
  {
    return SymbolCosts[bit ? (1u << ProbabilityBits) - model.P0 : model.P0];
  }

  void Bit(const BitModel& model, int bit) { this->Cost += this->BitCost(model, bit); }

  /// A lower bound on what coding `cell[position]` adds (its first flag, in either context).
  std::uint64_t LeastIdCost(const IdModels& models,
    const AdjacencyState& state,
    const CellArray::Value* cell,
    std::int64_t position) const
  {
    const int isNew = state.Seen[cell[position]] ? 0 : 1;
    const BitModel* flags = models.IsNew[PositionContext(position)];
    // The cheaper context is the one that gives the bit the higher probability (the costs fall
    // as it rises): one lookup, not two.
    const BitModel likelier{ isNew ? std::min(flags[0].P0, flags[1].P0)
                                   : std::max(flags[0].P0, flags[1].P0) };
    return this->BitCost(likelier, isNew);
  }

  void Unsigned(const AdaptiveGolombModel& model, std::uint64_t value)
  {
    const std::uint64_t shifted = value + 1;
    // The Golomb length (shifted is 0 only for the largest value, whose length is 0).
    const int length = std::max(BitWidth(shifted) - 1, 0);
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

/// How `cell[position]` is coded now, given the ids before it (the id's point not marked seen).
/// Inlined: the encoder prices up to nine ids a triangle, and a call's saved registers and
/// returned struct cost about a tenth of what pricing one takes.
[[gnu::always_inline]] inline IdCoding AnalyzeId(const IdModels& models,
  AdjacencyState& state,
  int kind,
  const CellArray::Value* cell,
  std::int64_t position,
  std::int64_t size)
{
  const auto id = static_cast<std::uint32_t>(cell[position]);
  IdCoding coding;
  coding.Context = PositionContext(position);
  coding.IsNew = !state.Seen[id];
  if (position == 0 && !coding.IsNew)
  {
    // Ranked without building the list (the encoder prices each triangle's starts).
    const std::int64_t rank = state.StartRank(id);
    coding.IsCandidate = rank >= 0;
    coding.Value = coding.IsCandidate
      ? rank
      : RankOffset(state.Unseen, true, Reference(state, cell, position, false), id);
    return coding;
  }
  // Only seen points are listed, so a new id needs just the shared-edge flag; so does a seen id
  // that no list could hold (escaped), which is priced often (in starts that lose).
  const std::int64_t pattern = PatternPoint(models, cell, position);
  const bool unlisted = coding.IsNew || !state.MayBeCandidate(cell, position, pattern, id);
  coding.SharedEdge = unlisted
    ? state.HasSharedEdgeCandidate(kind, cell, position, size)
    : state.ListSharedEdgeCandidates(kind, cell, position, size, id, MaximumCandidates);
  if (!coding.IsNew && unlisted)
  {
    coding.Value = RankOffset(state.Unseen, true, Reference(state, cell, position, false), id);
    return coding;
  }
  if (coding.IsNew)
  {
    coding.Apex = ApexAt(state, kind, cell, position, size);
    const auto reference = NewIdReference(models, state, cell, position, coding.Apex);
    coding.NewModel = reference.second;
    coding.Value = RankOffset(state.Unseen, false, reference.first, id);
    return coding;
  }
  const auto& candidates = state.Candidates;
  if (candidates.empty() || candidates.back() != id)
  {
    state.ListMoreCandidates(kind, cell, position, size, pattern, id, MaximumCandidates);
  }
  coding.IsCandidate = !candidates.empty() && candidates.back() == id;
  coding.Value = coding.IsCandidate
    ? static_cast<std::int64_t>(candidates.size()) - 1
    : RankOffset(state.Unseen, true, Reference(state, cell, position, false), id);
  return coding;
}

template<typename Sink>
void EmitId(Sink& sink, IdModels& models, const IdCoding& coding)
{
  const int context = coding.Context;
  sink.Bit(models.IsNew[context][coding.SharedEdge], coding.IsNew);
  if (coding.IsNew)
  {
    sink.Signed(models.NewOffset[coding.NewModel], coding.Value);
  }
  else
  {
    sink.Bit(models.IsCandidate[context][coding.SharedEdge], coding.IsCandidate);
    if (coding.IsCandidate)
    {
      sink.Unsigned(models.Rank[context][coding.SharedEdge], coding.Value);
    }
    else
    {
      sink.Signed(models.Escape[context], coding.Value);
    }
  }
}

void EncodeId(RangeEncoder& coder,
  IdModels& models,
  AdjacencyState& state,
  int kind,
  const CellArray::Value* cell,
  std::int64_t position,
  std::int64_t size)
{
  const IdCoding coding = AnalyzeId(models, state, kind, cell, position, size);
  StreamSink sink{ coder };
  EmitId(sink, models, coding);
  AcceptId(models, state, cell, position, coding, cell[position]);
}

/// A triangle's ids from `start` on: (c[start], c[start + 1], c[start + 2]) (mod 3).
std::array<CellArray::Value, 3> Rotated(const CellArray::Value* cell, int start)
{
  // Without the divisions of (start + k) % 3: this runs seven times per triangle priced.
  const int second = start == 2 ? 0 : start + 1;
  const int third = second == 2 ? 0 : second + 1;
  return { cell[start], cell[second], cell[third] };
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
  const CellArray::Value* cell,
  std::int64_t position,
  std::int64_t size,
  std::uint64_t numberOfPoints,
  std::uint64_t c)
{
  IdCoding coding;
  coding.Context = PositionContext(position);
  const int context = coding.Context;
  // Just the flag: the candidates are listed only once one is named (most ids are new or escaped).
  coding.SharedEdge = state.HasSharedEdgeCandidate(kind, cell, position, size);
  const bool sharedEdge = coding.SharedEdge;
  coding.IsNew = coder.Decode(models.IsNew[context][sharedEdge]);
  std::int64_t id = -1;
  if (coding.IsNew)
  {
    coding.Apex = ApexAt(state, kind, cell, position, size);
    const auto reference = NewIdReference(models, state, cell, position, coding.Apex);
    coding.NewModel = reference.second;
    coding.Value = models.NewOffset[reference.second].Decode(coder);
    id = PointAtRankOffset(state.Unseen, false, reference.first, coding.Value);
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
      // Listing stops at the candidate named, wherever it comes from: the same list as the
      // encoder's, which lists on until it meets the id.
      const auto count =
        static_cast<std::size_t>(std::min<std::uint64_t>(i + 1, MaximumCandidates));
      state.ListSharedEdgeCandidates(kind, cell, position, size, -1, count);
      if (i >= candidates.size())
      {
        state.ListMoreCandidates(
          kind, cell, position, size, PatternPoint(models, cell, position), -1, count);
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
  AcceptId(models, state, cell, position, coding, id);
  return id;
}

/// How a triangle is coded: attached to an open edge (its *gate*, by recency rank) that it
/// traverses the other way as its ids `Rotation` and `Rotation + 1` (mod 3), with only the
/// remaining id coded; or (GateRank -1) as its three ids from `Rotation` on.
struct TriangleCoding
{
  std::int64_t GateRank = -1;
  int Rotation = 0;
  /// How the ids (the third alone, with a gate) were priced, with the state before the triangle.
  std::array<IdCoding, 3> Ids;
};

/// The gate model context after a triangle with gate rank `rank` (-1: none).
int NextGateContext(std::int64_t rank)
{
  return static_cast<int>(std::min<std::int64_t>(rank + 1, GateContexts - 1));
}

/// The cheapest coding of a triangle, by the costs its symbols would have with the models as
/// they are (on a tie the first of: the gates by rotation, then the starts by rotation), a gate
/// whose remaining id is not new costing `seenThirdPenalty` more. `firstStart`, the rotation
/// whose start is priced first, changes how soon the others are given up, not the choice.
TriangleCoding ChooseTriangleCoding(AdjacencyModels& models,
  AdjacencyState& state,
  int gateContext,
  const CellArray::Value* cell,
  std::uint64_t seenThirdPenalty,
  int firstStart)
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
      if (meter.Cost + meter.LeastIdCost(models.ThirdId, state, rotated.data(), 2) >= cheapestCost)
      {
        continue;
      }
      const IdCoding third = AnalyzeId(models.ThirdId, state, PolysKind, rotated.data(), 2, 3);
      EmitId(meter, models.ThirdId, third);
      meter.Cost += third.IsNew ? 0 : seenThirdPenalty;
      if (meter.Cost < cheapestCost)
      {
        // Fields assigned, not a temporary copied in. A gate codes its third id alone (the
        // gates are priced before any start, so the other two are as initialized).
        cheapest.GateRank = rank;
        cheapest.Rotation = r;
        cheapest.Ids[2] = third;
        cheapestCost = meter.Cost;
      }
    }
  }
  // Costs only grow symbol by symbol, so a coding is given up once it costs (or its next id is
  // bound to make it cost) as much as the cheapest so far (the gates, priced first, are cheap to
  // price and often cheap).
  // Filled anew by every start that is priced to the end (initialized once: it is a hot loop).
  std::array<IdCoding, 3> ids;
  // The start of rotation `firstStart` is priced first (the likeliest to be the cheapest: the
  // others are then given up sooner), then the others in order; on a tie the start of the
  // earlier rotation wins still, as if all had been priced in order.
  bool cheapestIsStart = false;
  // What every start costs first: no gate (priced once, not per start).
  CostMeter noGate;
  noGate.Unsigned(models.Gate[gateContext], 0);
  for (int step = 0; step < 3; ++step)
  {
    const int r = step == 0 ? firstStart : (step - 1 < firstStart ? step - 1 : step);
    // What a start must cost less than to be the cheapest.
    const std::uint64_t bound =
      cheapestIsStart && r < cheapest.Rotation ? cheapestCost + 1 : cheapestCost;
    CostMeter meter = noGate;
    CodeRotation(meter, models.StartRotation[models.LastRotation], r);
    const auto rotated = Rotated(cell, r);
    // The later ids are priced with the state before the first: an estimate. So each id's least
    // cost is known before any is priced, and a start is given up once what it costs so far plus
    // the least its remaining ids add reaches the cheapest.
    std::uint64_t leastRest[4] = { 0, 0, 0, 0 };
    for (int j = 2; j >= 0; --j)
    {
      leastRest[j] = leastRest[j + 1] + meter.LeastIdCost(models.Ids, state, rotated.data(), j);
    }
    int k = 0;
    for (; k < 3 && meter.Cost + leastRest[k] < bound; ++k)
    {
      ids[k] = AnalyzeId(models.Ids, state, PolysKind, rotated.data(), k, 3);
      EmitId(meter, models.Ids, ids[k]);
    }
    if (k == 3 && meter.Cost < bound)
    {
      cheapest.GateRank = -1;
      cheapest.Rotation = r;
      cheapest.Ids = ids;
      cheapestCost = meter.Cost;
      cheapestIsStart = true;
    }
  }
  return cheapest;
}

/// One history of coding choices: its stream, its models and what it learnt from its own
/// choices (the rest of AdjacencyState is the same whatever the choices).
struct CodingLane
{
  RangeEncoder& Coder;
  AdjacencyModels& Models;
  /// ChooseTriangleCoding's seenThirdPenalty.
  std::uint64_t SeenThirdPenalty = 0;
  std::int64_t PreviousSize = 3;
  int GateContext = 1;
  std::int64_t LastNew;
  /// By the rotation of the triangle before: the rotation of the last start that followed it,
  /// which ChooseTriangleCoding prices first (regular meshes repeat their sequence of rotations).
  /// It orders the pricing only: the choice is the same whatever it holds.
  int FavouredStart[3] = { 0, 1, 2 };
};

/// The coding `lane` chooses for triangle `cell` with the state as it is.
TriangleCoding ChooseInLane(CodingLane& lane, AdjacencyState& state, const CellArray::Value* cell)
{
  state.LastNew = lane.LastNew;
  return ChooseTriangleCoding(lane.Models,
    state,
    lane.GateContext,
    cell,
    lane.SeenThirdPenalty,
    lane.FavouredStart[lane.Models.LastRotation]);
}

/// Codes `cell` (of `size` ids) in `lane`, adding its ids to the points seen (FinishCell aside);
/// a triangle as `triangle`, which ChooseInLane() gave for this lane and cell.
void EncodeAdjacencyCell(CodingLane& lane,
  AdjacencyState& state,
  const CellArray::Value* cell,
  std::int64_t size,
  int kind,
  CellSizes sizes,
  const TriangleCoding* triangle)
{
  RangeEncoder& coder = lane.Coder;
  AdjacencyModels& models = lane.Models;
  state.LastNew = lane.LastNew;
  if (sizes == CellSizes::Coded)
  {
    models.CellSize.Encode(coder, size - lane.PreviousSize);
  }
  lane.PreviousSize = size;
  if (triangle)
  {
    const TriangleCoding& coding = *triangle;
    models.Gate[lane.GateContext].Encode(coder, static_cast<std::uint64_t>(coding.GateRank + 1));
    lane.GateContext = NextGateContext(coding.GateRank);
    StreamSink sink{ coder };
    const auto rotated = Rotated(cell, coding.Rotation);
    const int rotationContext = models.LastRotation;
    models.LastRotation = coding.Rotation;
    if (coding.GateRank >= 0)
    {
      CodeRotation(sink, models.Rotation[rotationContext], coding.Rotation);
      // Neither the state nor the id's models changed since the pricing.
      EmitId(sink, models.ThirdId, coding.Ids[2]);
      AcceptId(models.ThirdId, state, rotated.data(), 2, coding.Ids[2], rotated[2]);
    }
    else
    {
      CodeRotation(sink, models.StartRotation[rotationContext], coding.Rotation);
      lane.FavouredStart[rotationContext] = coding.Rotation;
      // An id is coded as priced unless accepting the ids before it changed what its coding
      // depends on: the second id's ranks are counted away from the first, which they never
      // span; the third's may span either, so it is priced anew if one of them was new.
      const bool priced[3] = { true,
        rotated[1] != rotated[0],
        rotated[2] != rotated[0] && rotated[2] != rotated[1] && state.Seen[rotated[0]] &&
          state.Seen[rotated[1]] };
      IdCoding repriced;
      for (int k = 0; k < 3; ++k)
      {
        // The pricing's coding referred to, not copied (as most are).
        const IdCoding& id = priced[k]
          ? coding.Ids[k]
          : (repriced = AnalyzeId(models.Ids, state, kind, rotated.data(), k, 3));
        EmitId(sink, models.Ids, id);
        AcceptId(models.Ids, state, rotated.data(), k, id, rotated[k]);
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
  lane.LastNew = state.LastNew;
}

/// How many of a span's first cells are coded in two lanes (a torus of rows of 2,000 quads, 4,000
/// triangles, needs 8,192 for the lanes to part: four such rows), and what the second lane's
/// gates with a remaining id not new cost more (8 bits) while it is on trial.
constexpr std::size_t TrialCells = 16384;
constexpr std::uint64_t TrialSeenThirdPenalty = std::uint64_t{ 8 } << CostFractionBits;

/// `edgeTypes` (if not null): each cell's type, whose edge table (CellEdges.h) gives the edges
/// that cell adds.
///
/// The per-triangle choice of coding is greedy, and the models learn from it: on regular meshes
/// it can settle in a costlier pattern (e.g. on rows of quads: gates whose remaining id is
/// alternately new and not, a flag the models cannot predict, about 1 bit a triangle instead of
/// 0.2), depending only on where the cell list starts. So the first cells are coded twice, as
/// is and with gates whose remaining id is not new made dearer (steering the models to the
/// other pattern), and the cheaper stream goes on, greedy again: where the first wins, the
/// bytes are those of the greedy coding alone.
void EncodeAdjacencyCells(RangeEncoder& coder,
  AdjacencyModels& models,
  AdjacencyState& state,
  const CellArray& cells,
  CellSpan span,
  int kind,
  CellSizes sizes = CellSizes::Coded,
  const std::uint8_t* edgeTypes = nullptr)
{
  CodingLane greedy{ coder, models };
  greedy.LastNew = state.LastNew;
  // The trial lane is made where its first choice parts from the greedy lane's: until then the
  // two lanes' streams and models are the same, so the greedy lane codes for both (on most meshes
  // they never part, and the trial costs one pricing of the few gates whose remaining id is seen).
  std::optional<RangeEncoder> trialCoder;
  std::optional<AdjacencyModels> trialModels;
  std::optional<CodingLane> trial;
  const std::size_t trialEnd = IsPolygonal(kind) ? std::min(span.End, span.First + TrialCells) : 0;
  // The points a cell saw first, to code it again from the state before it.
  std::vector<std::uint32_t> firstSeen;
  TriangleCoding greedyChoice, trialChoice;
  for (std::size_t c = span.First; c < span.End; ++c)
  {
    const std::int64_t begin = cells.Offsets[c];
    const std::int64_t size = cells.Offsets[c + 1] - begin;
    const CellArray::Value* cell = cells.Connectivity.data() + begin;
    const bool triangle = IsTriangle(kind, size);
    if (triangle)
    {
      greedyChoice = ChooseInLane(greedy, state, cell);
    }
    if (c < trialEnd && triangle && !trial && greedyChoice.GateRank >= 0 &&
      !greedyChoice.Ids[2].IsNew)
    {
      // Only such a gate costs the trial lane more, so only here can the lanes part.
      CodingLane candidate = greedy;
      candidate.SeenThirdPenalty = TrialSeenThirdPenalty;
      trialChoice = ChooseInLane(candidate, state, cell);
      if (trialChoice.GateRank != greedyChoice.GateRank ||
        trialChoice.Rotation != greedyChoice.Rotation)
      {
        trialCoder.emplace(coder);
        trialModels.emplace(models);
        trial.emplace(CodingLane{ *trialCoder,
          *trialModels,
          TrialSeenThirdPenalty,
          greedy.PreviousSize,
          greedy.GateContext,
          greedy.LastNew });
      }
    }
    else if (c < trialEnd && triangle && trial)
    {
      trialChoice = ChooseInLane(*trial, state, cell);
    }
    if (c < trialEnd && trial)
    {
      firstSeen.clear();
      for (std::int64_t k = 0; k < size; ++k)
      {
        if (!state.Seen[cell[k]])
        {
          firstSeen.push_back(static_cast<std::uint32_t>(cell[k]));
        }
      }
      EncodeAdjacencyCell(
        *trial, state, cell, size, kind, sizes, triangle ? &trialChoice : nullptr);
      for (const std::uint32_t point : firstSeen)
      {
        state.UnmarkSeen(point);
      }
    }
    EncodeAdjacencyCell(greedy, state, cell, size, kind, sizes, triangle ? &greedyChoice : nullptr);
    if (c + 1 == trialEnd && trial && trialCoder->ByteCount() < coder.ByteCount())
    {
      coder = std::move(*trialCoder);
      models = *trialModels;
      greedy.PreviousSize = trial->PreviousSize;
      greedy.GateContext = trial->GateContext;
      greedy.LastNew = trial->LastNew;
    }
    state.FinishCell(kind, cell, size, edgeTypes ? &EdgesOfCellType(edgeTypes[c]) : nullptr);
  }
  state.LastNew = greedy.LastNew;
}

/// Decodes the cells `span` of a kind into `cells`: with CellSizes::Coded, `cells` gets them as
/// its cells from 0 on, their sizes (within `maximumIds` ids) read from the stream; with
/// CellSizes::Known, `cells` holds all the kind's cells' offsets (as DecodeDeltaCells) and gets
/// their ids. `edgeTypes` as EncodeAdjacencyCells. Errors name cells by their index in the kind.
void DecodeAdjacencyCells(RangeDecoder& coder,
  AdjacencyModels& models,
  AdjacencyState& state,
  CellArray& cells,
  CellSpan span,
  std::uint64_t numberOfPoints,
  std::uint64_t maximumIds,
  int kind,
  CellSizes sizes = CellSizes::Coded,
  const std::uint8_t* edgeTypes = nullptr)
{
  const std::uint64_t numberOfCells = span.End - span.First;
  cells.Connectivity.clear();
  if (sizes == CellSizes::Coded)
  {
    cells.Offsets.assign(1, 0);
    // Room for as many triangles (a vertex each for verts), within the ids left.
    cells.Offsets.reserve(numberOfCells + 1);
    cells.Connectivity.reserve(std::min(numberOfCells * (kind == VertsKind ? 1 : 3), maximumIds));
  }
  else
  {
    cells.Connectivity.reserve(static_cast<std::size_t>(cells.Offsets.back()));
  }
  std::int64_t previousSize = 3;
  int gateContext = 1;
  for (std::uint64_t local = 0; local < numberOfCells; ++local)
  {
    const std::uint64_t c = span.First + local;
    const std::int64_t size = sizes == CellSizes::Coded
      ? DecodeCellSize(
          coder, models.CellSize, previousSize, cells.Connectivity.size(), maximumIds, kind, c)
      : cells.Offsets[local + 1] - cells.Offsets[local];
    // A triangle's ids are all decoded before it is stored: appended then, rather than into
    // space zeroed first.
    const bool isTriangle = IsTriangle(kind, size);
    CellArray::Value triangle[3];
    CellArray::Value* cell = triangle;
    if (!isTriangle)
    {
      const std::size_t begin = cells.Connectivity.size();
      cells.Connectivity.resize(begin + size);
      cell = cells.Connectivity.data() + begin;
    }
    std::uint64_t gate = 0;
    if (isTriangle)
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
      // Open edges join points already decoded, below NumberOfPoints.
      CellArray::Value rotated[3] = {
        static_cast<CellArray::Value>(edge[1]), static_cast<CellArray::Value>(edge[0]), -1
      };
      rotated[2] = DecodeId(coder, models.ThirdId, state, kind, rotated, 2, 3, numberOfPoints, c);
      for (int k = 0; k < 3; ++k)
      {
        cell[(r + k) % 3] = rotated[k];
      }
    }
    else if (isTriangle)
    {
      const int start = DecodeRotation(coder, models.StartRotation[models.LastRotation]);
      models.LastRotation = start;
      CellArray::Value rotated[3] = { -1, -1, -1 };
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
    state.FinishCell(kind, cell, size, edgeTypes ? &EdgesOfCellType(edgeTypes[c]) : nullptr);
    if (isTriangle)
    {
      cells.Connectivity.insert(cells.Connectivity.end(), triangle, triangle + 3);
    }
    if (sizes == CellSizes::Coded)
    {
      cells.Offsets.push_back(static_cast<CellArray::Value>(cells.Connectivity.size()));
    }
  }
}

const CellArray& CellsOf(const Topology& topology, int kind)
{
  const CellArray* const kinds[4] = {
    &topology.Verts, &topology.Lines, &topology.Polys, &topology.Strips
  };
  return *kinds[kind];
}

std::uint64_t TotalIds(const Topology& topology)
{
  std::uint64_t totalIds = 0;
  for (int kind = 0; kind < 4; ++kind)
  {
    totalIds += CellsOf(topology, kind).Connectivity.size();
  }
  return totalIds;
}

/// How many parts the polys of polygonal data `topology` are coded in (1: not split).
std::size_t PolysPartsOf(const Topology& topology)
{
  return topology.Kind == MeshKind::PolyData &&
      UsesAdjacencyCoding(topology.NumberOfPoints, TotalIds(topology))
    ? PolysPartCount(topology.Polys.NumberOfCells())
    : 1;
}

/// The four polydata cell kinds after the point count, `header` carrying on from it. With the
/// polys in `polysParts` > 1 parts, only their count is coded here (EncodePolysPart codes them),
/// and the other kinds share an adjacency state of their own.
void EncodePolyDataCells(RangeEncoder& coder,
  AdaptiveGolombModel& header,
  const Topology& topology,
  std::size_t polysParts)
{
  const std::uint64_t totalIds = TotalIds(topology);
  header.Encode(coder, totalIds);
  if (UsesAdjacencyCoding(topology.NumberOfPoints, totalIds))
  {
    const bool split = polysParts > 1;
    // Made for the first cells it codes: split, the other kinds often have none.
    std::optional<AdjacencyState> state;
    for (int kind = 0; kind < 4; ++kind)
    {
      AdjacencyModels models;
      const CellArray& cells = CellsOf(topology, kind);
      models.CellCount.Encode(coder, cells.NumberOfCells());
      if (!(split && kind == PolysKind) && cells.NumberOfCells() > 0)
      {
        if (!state)
        {
          state.emplace(static_cast<std::uint32_t>(topology.NumberOfPoints),
            static_cast<std::uint32_t>(totalIds),
            CodingSide::Encoder);
        }
        EncodeAdjacencyCells(coder, models, *state, cells, { 0, cells.NumberOfCells() }, kind);
      }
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
}

/// Part `part` of `parts` of the polys, a range-coded stream with models and state of its own.
std::vector<std::uint8_t> EncodePolysPart(const Topology& topology,
  std::size_t part,
  std::size_t parts)
{
  const CellArray& polys = topology.Polys;
  const CellSpan span = PolysPart(polys.NumberOfCells(), part, parts);
  RangeEncoder coder;
  AdjacencyState state(static_cast<std::uint32_t>(topology.NumberOfPoints),
    static_cast<std::uint32_t>(polys.Offsets[span.End] - polys.Offsets[span.First]),
    CodingSide::Encoder);
  AdjacencyModels models;
  EncodeAdjacencyCells(coder, models, state, polys, span, PolysKind);
  return coder.Finish();
}

/// Decodes part `part` of `parts` of `numberOfPolys` polys from `stream` into `cells` (as its
/// cells from 0 on), within `maximumIds` ids.
void DecodePolysPart(ByteSpan stream,
  std::uint64_t numberOfPoints,
  std::uint64_t numberOfPolys,
  std::uint64_t maximumIds,
  std::size_t part,
  std::size_t parts,
  CellArray& cells)
{
  const CellSpan span = PolysPart(numberOfPolys, part, parts);
  RangeDecoder coder(stream.Data, stream.Size);
  const std::uint64_t partIds = std::min(maximumIds, MaximumSymbols(stream.Size));
  AdjacencyState state(static_cast<std::uint32_t>(numberOfPoints),
    static_cast<std::uint32_t>(partIds),
    CodingSide::Decoder);
  AdjacencyModels models;
  DecodeAdjacencyCells(coder, models, state, cells, span, numberOfPoints, partIds, PolysKind);
}

/// Appends the polys decoded part by part to `polys` (part 0), releasing each part once moved.
void JoinPolysParts(CellArray& polys, std::vector<CellArray>& parts)
{
  std::size_t cells = polys.NumberOfCells();
  std::size_t ids = polys.Connectivity.size();
  for (const CellArray& part : parts)
  {
    cells += part.NumberOfCells();
    ids += part.Connectivity.size();
  }
  polys.Offsets.reserve(cells + 1);
  polys.Connectivity.reserve(ids);
  for (CellArray& part : parts)
  {
    const CellArray::Value base = polys.Offsets.back();
    for (std::size_t c = 1; c < part.Offsets.size(); ++c)
    {
      polys.Offsets.push_back(base + part.Offsets[c]);
    }
    polys.Connectivity.insert(
      polys.Connectivity.end(), part.Connectivity.begin(), part.Connectivity.end());
    part = CellArray();
  }
}

/// `streams`: the main stream (whose decoder `coder` has read the point count) and, if the polys
/// are split, one stream per part, decoded on the threads of `pool`.
void DecodePolyDataCells(RangeDecoder& coder,
  AdaptiveGolombModel& header,
  const std::vector<ByteSpan>& streams,
  std::size_t streamBytes,
  WorkerPool& pool,
  Topology& topology)
{
  const std::uint64_t totalIds = header.Decode(coder);
  // Every id costs at least one symbol.
  if (totalIds > MaximumSymbols(streamBytes) || coder.IsOverrun())
  {
    throw CodecError("topology stream declares " + std::to_string(totalIds) +
      " point ids, more than its size can hold");
  }
  if (totalIds > static_cast<std::uint64_t>(CellArray::MaximumValue))
  {
    throw CodecError("topology stream declares " + std::to_string(totalIds) +
      " point ids, more than the 2^31 - 1 connectivity entries a mesh may have");
  }
  CellArray* const kinds[4] = {
    &topology.Verts, &topology.Lines, &topology.Polys, &topology.Strips
  };
  const std::size_t polysParts = streams.size() - 1;
  const bool split = polysParts > 1;
  const bool adjacency = UsesAdjacencyCoding(topology.NumberOfPoints, totalIds);
  if (polysParts == 1 || (split && !adjacency))
  {
    throw CodecError("topology stream splits its polys into " + std::to_string(polysParts) +
      " parts; " + (adjacency ? "at least 2 are needed" : "only adjacency coding splits them"));
  }
  std::uint64_t decodedIds = 0;
  std::uint64_t numberOfPolys = 0;
  if (adjacency)
  {
    // Made for the first cells it decodes, as the encoder's.
    std::optional<AdjacencyState> state;
    for (int kind = 0; kind < 4; ++kind)
    {
      AdjacencyModels models;
      const std::uint64_t numberOfCells =
        DecodeCellCount(coder, models.CellCount, totalIds - decodedIds, kind);
      if (split && kind == PolysKind)
      {
        numberOfPolys = numberOfCells;
        continue;
      }
      if (numberOfCells == 0)
      {
        // The topology being filled starts with every kind empty.
        continue;
      }
      if (!state)
      {
        state.emplace(static_cast<std::uint32_t>(topology.NumberOfPoints),
          static_cast<std::uint32_t>(totalIds),
          CodingSide::Decoder);
      }
      DecodeAdjacencyCells(coder,
        models,
        *state,
        *kinds[kind],
        { 0, numberOfCells },
        topology.NumberOfPoints,
        totalIds - decodedIds,
        kind);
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
  if (split)
  {
    std::vector<CellArray> parts(polysParts - 1);
    const std::uint64_t maximumIds = totalIds - decodedIds;
    pool.ForEach(polysParts,
      [&](std::size_t part)
      {
        DecodePolysPart(streams[part + 1],
          topology.NumberOfPoints,
          numberOfPolys,
          maximumIds,
          part,
          polysParts,
          part == 0 ? topology.Polys : parts[part - 1]);
      });
    JoinPolysParts(topology.Polys, parts);
    decodedIds += topology.Polys.Connectivity.size();
  }
  if (decodedIds != totalIds)
  {
    throw CodecError("topology stream is corrupt: it declares " + std::to_string(totalIds) +
      " point ids but holds " + std::to_string(decodedIds));
  }
}

/// Stream `stream` of TopologyEncoding: 0 the header's (the kind, the points, the cells not in
/// parts), then the parts of the polys.
std::vector<std::uint8_t> EncodeTopologyStream(const Topology& topology,
  std::size_t stream,
  std::size_t polysParts)
{
  if (stream > 0)
  {
    return EncodePolysPart(topology, stream - 1, polysParts);
  }
  RangeEncoder coder;
  AdaptiveGolombModel kindModel;
  kindModel.Encode(coder, static_cast<std::uint64_t>(topology.Kind));
  AdaptiveGolombModel header;
  header.Encode(coder, topology.NumberOfPoints);
  if (topology.Kind == MeshKind::UnstructuredGrid)
  {
    EncodeUnstructuredCells(coder, topology);
  }
  else
  {
    EncodePolyDataCells(coder, header, topology, polysParts);
  }
  return coder.Finish();
}

} // namespace

void EncodeCellIds(RangeEncoder& coder,
  const CellArray& cells,
  std::uint64_t numberOfPoints,
  const std::uint8_t* edgeTypes)
{
  const std::uint64_t totalIds = cells.Connectivity.size();
  if (UsesAdjacencyCoding(numberOfPoints, totalIds))
  {
    AdjacencyState state(static_cast<std::uint32_t>(numberOfPoints),
      static_cast<std::uint32_t>(totalIds),
      CodingSide::Encoder);
    AdjacencyModels models;
    EncodeAdjacencyCells(coder,
      models,
      state,
      cells,
      { 0, cells.NumberOfCells() },
      CellsKind,
      CellSizes::Known,
      edgeTypes);
  }
  else
  {
    DeltaModels models;
    EncodeDeltaCells(coder, models, cells, CellSizes::Known);
  }
}

void DecodeCellIds(RangeDecoder& coder,
  CellArray& cells,
  std::uint64_t numberOfPoints,
  const std::uint8_t* edgeTypes)
{
  const auto totalIds = static_cast<std::uint64_t>(cells.Offsets.back());
  if (UsesAdjacencyCoding(numberOfPoints, totalIds))
  {
    AdjacencyState state(static_cast<std::uint32_t>(numberOfPoints),
      static_cast<std::uint32_t>(totalIds),
      CodingSide::Decoder);
    AdjacencyModels models;
    DecodeAdjacencyCells(coder,
      models,
      state,
      cells,
      { 0, cells.NumberOfCells() },
      numberOfPoints,
      totalIds,
      CellsKind,
      CellSizes::Known,
      edgeTypes);
  }
  else
  {
    DeltaModels models;
    DecodeDeltaCells(coder, models, cells, numberOfPoints, totalIds, CellsKind, CellSizes::Known);
  }
}

TopologyEncoding::TopologyEncoding(const Topology& topology)
  : Mesh(topology)
{
  if (topology.NumberOfPoints > MaximumPoints)
  {
    throw CodecError("meshes of more than 2^32-1 points are not supported");
  }
  if (topology.NumberOfPoints > static_cast<std::uint64_t>(CellArray::MaximumValue) + 1)
  {
    throw CodecError("meshes of more than 2^31 points are not supported (point ids are 32-bit)");
  }
  this->PolysParts = PolysPartsOf(topology);
  this->Streams.resize(this->PolysParts > 1 ? this->PolysParts + 1 : 1);
}

void TopologyEncoding::Code()
{
  for (std::size_t stream = this->Next.fetch_add(1); stream < this->Streams.size();
       stream = this->Next.fetch_add(1))
  {
    this->Streams[stream] = EncodeTopologyStream(this->Mesh, stream, this->PolysParts);
  }
}

std::vector<std::uint8_t> TopologyEncoding::Finish() const
{
  return JoinTopologyStreams(this->Streams);
}

std::vector<std::uint8_t> EncodeTopology(const Topology& topology, WorkerPool& pool)
{
  TopologyEncoding encoding(topology);
  pool.ForEach(pool.Size(), [&encoding](std::size_t) { encoding.Code(); });
  return encoding.Finish();
}

std::vector<std::uint8_t> EncodeTopology(const Topology& topology)
{
  WorkerPool callingThread(1);
  return EncodeTopology(topology, callingThread);
}

Topology DecodeTopology(ByteSpan bytes, std::uint64_t maximumPoints, WorkerPool& pool)
{
  const std::vector<ByteSpan> streams = SplitTopologyStreams(bytes);
  RangeDecoder coder(streams[0].Data, streams[0].Size);
  Topology topology;
  AdaptiveGolombModel kindModel;
  const std::uint64_t kind = kindModel.Decode(coder);
  if (kind > static_cast<std::uint64_t>(MeshKind::UnstructuredGrid))
  {
    throw CodecError("topology stream declares mesh kind " + std::to_string(kind) +
      "; known are 0 (polygonal data) and 1 (unstructured grid)");
  }
  topology.Kind = static_cast<MeshKind>(kind);
  AdaptiveGolombModel header;
  topology.NumberOfPoints = header.Decode(coder);
  if (topology.NumberOfPoints > MaximumPoints)
  {
    throw CodecError("topology stream declares " + std::to_string(topology.NumberOfPoints) +
      " points, more than the 2^32-1 supported");
  }
  if (topology.NumberOfPoints > static_cast<std::uint64_t>(CellArray::MaximumValue) + 1)
  {
    throw CodecError("topology stream declares " + std::to_string(topology.NumberOfPoints) +
      " points, more than the 2^31 a mesh may have (its point ids are 32-bit)");
  }
  if (topology.NumberOfPoints > maximumPoints)
  {
    throw CodecError("topology stream declares " + std::to_string(topology.NumberOfPoints) +
      " points, more than the " + std::to_string(maximumPoints) +
      " that the position bytes after it can hold");
  }
  if (topology.Kind == MeshKind::UnstructuredGrid)
  {
    if (streams.size() > 1)
    {
      throw CodecError("topology stream of an unstructured grid declares " +
        std::to_string(streams.size()) + " streams; its cells are coded in one");
    }
    DecodeUnstructuredCells(coder, streams[0].Size, topology);
  }
  else
  {
    DecodePolyDataCells(coder, header, streams, bytes.Size, pool, topology);
  }
  if (coder.IsOverrun())
  {
    throw CodecError("topology stream is truncated");
  }
  return topology;
}

Topology DecodeTopology(ByteSpan bytes, std::uint64_t maximumPoints)
{
  WorkerPool callingThread(1);
  return DecodeTopology(bytes, maximumPoints, callingThread);
}

} // namespace aoc
