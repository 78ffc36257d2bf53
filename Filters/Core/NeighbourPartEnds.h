// Where the first two parts of each vertex's neighbour list end, once OrderNeighboursForCoding
// has ordered it: the neighbours of its block coded before it, then the rest of its block's. Held
// as counts from the start of the list, one byte each: nearly every vertex has fewer than 255
// neighbours, and the few that have more (a fan's centre) keep their counts in a sorted list
// beside them. 2 bytes a vertex instead of two 4-byte ends (8), on either side of the predicted
// frames.
#ifndef AffineOctreeNeighbourPartEnds_h
#define AffineOctreeNeighbourPartEnds_h

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoc
{

class NeighbourPartEnds
{
public:
  /// The narrow count that says "look in the wide list".
  static constexpr std::uint8_t Escape = 0xFF;

  /// Room for `numberOfPoints` vertices, every count zero.
  void Reset(std::size_t numberOfPoints)
  {
    this->CodedCount.assign(numberOfPoints, 0);
    this->BlockCount.assign(numberOfPoints, 0);
    this->Wide.clear();
  }

  /// The counts of a vertex with more than 254 neighbours in its block.
  struct WideCounts
  {
    std::uint32_t Vertex;
    std::uint32_t Coded;
    std::uint32_t Block;
  };

  /// Vertex `vertex` has `coded` neighbours coded before it, and `block` (>= `coded`) in its
  /// block. Set at most once a vertex, in ascending vertex order (the wide list stays sorted).
  void Set(std::uint32_t vertex, std::uint32_t coded, std::uint32_t block)
  {
    this->SetInRange(vertex, coded, block, this->Wide);
  }

  /// Set for threads that each set a range of vertices of their own: the wide counts go to the
  /// range's `wide` (in ascending vertex order), which AddWide adds range by range, in order.
  void SetInRange(std::uint32_t vertex,
    std::uint32_t coded,
    std::uint32_t block,
    std::vector<WideCounts>& wide)
  {
    if (block < Escape)
    {
      this->CodedCount[vertex] = static_cast<std::uint8_t>(coded);
      this->BlockCount[vertex] = static_cast<std::uint8_t>(block);
      return;
    }
    this->CodedCount[vertex] = Escape;
    this->BlockCount[vertex] = Escape;
    wide.push_back({ vertex, coded, block });
  }

  /// The wide counts of a range set by SetInRange, after those of every range before it.
  void AddWide(const std::vector<WideCounts>& wide)
  {
    this->Wide.insert(this->Wide.end(), wide.begin(), wide.end());
  }

  /// How many of the vertex's neighbours its block coded before it.
  std::uint32_t Coded(std::uint32_t vertex) const
  {
    const std::uint8_t narrow = this->CodedCount[vertex];
    return narrow != Escape ? narrow : this->WideOf(vertex).Coded;
  }

  /// How many of the vertex's neighbours are in its block.
  std::uint32_t Block(std::uint32_t vertex) const
  {
    const std::uint8_t narrow = this->BlockCount[vertex];
    return narrow != Escape ? narrow : this->WideOf(vertex).Block;
  }

private:
  const WideCounts& WideOf(std::uint32_t vertex) const
  {
    return *std::lower_bound(this->Wide.begin(),
      this->Wide.end(),
      vertex,
      [](const WideCounts& counts, std::uint32_t v) { return counts.Vertex < v; });
  }

  std::vector<std::uint8_t> CodedCount, BlockCount;
  std::vector<WideCounts> Wide;
};

} // namespace aoc

#endif
