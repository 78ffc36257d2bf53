// Which already-decoded tuples an array value is predicted from: for point arrays, the point's
// mesh neighbours with lower ids (decoders rebuild points in id order, so these are known); for
// cell and field arrays, the tuple before it.
#ifndef AffineOctreeMeshNeighbours_h
#define AffineOctreeMeshNeighbours_h

#include "AffineOctreeCodec.h"

#include <cstdint>
#include <vector>

namespace aoc
{

/// Compressed rows: the lower-id neighbours of point i are Ids[Offsets[i]] .. Ids[Offsets[i+1]-1].
struct MeshNeighbours
{
  std::vector<std::uint32_t> Offsets{ 0 };
  std::vector<std::uint32_t> Ids;

  /// Points sharing an edge of a line, polygon or strip, or a cell of an unstructured grid (every
  /// pair of a cell of up to 8 points, the ring of a larger one).
  static MeshNeighbours OfPoints(const Topology& topology);
  /// The chain i-1 -> i of `tuples` tuples.
  static MeshNeighbours Chain(std::uint64_t tuples);

  std::size_t Tuples() const { return this->Offsets.size() - 1; }
  std::size_t Bytes() const;
};

/// The number of cells a cell array of `topology` has a tuple for.
std::uint64_t NumberOfCells(const Topology& topology);

} // namespace aoc

#endif
