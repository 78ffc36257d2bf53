// Which already-decoded tuples an array value is predicted from: for point arrays, the point's
// mesh neighbours with lower ids (decoders rebuild points in id order, so these are known); for
// cell arrays, the lower-id cells of the same shape shifted; for field arrays, the tuple before.
#ifndef AffineOctreeMeshNeighbours_h
#define AffineOctreeMeshNeighbours_h

#include "AffineOctreeCodec.h"

#include <cstdint>
#include <initializer_list>
#include <vector>

namespace aoc
{

struct PointCells;

/// Compressed rows: the lower-id neighbours of point i are Ids[Offsets[i]] .. Ids[Offsets[i+1]-1].
struct MeshNeighbours
{
  std::vector<std::uint32_t> Offsets{ 0 };
  std::vector<std::uint32_t> Ids;
  /// The parallelograms of point i, as rows the same way: triples (a, b, c) of lower ids where
  /// triangles (i, a, b) and (a, b, c) share the edge a-b, so i ~ a + b - c on a smooth surface
  /// (Touma & Gotsman's parallelogram rule). Empty rows (all of them off triangle surfaces).
  std::vector<std::uint32_t> ParallelogramOffsets{ 0 };
  std::vector<std::uint32_t> Parallelograms;

  /// Points sharing an edge of a line, polygon or strip, or a cell of an unstructured grid (every
  /// pair of a cell of up to 8 points, the ring of a larger one).
  static MeshNeighbours OfPoints(const Topology& topology);
  /// The cells of a cell array, in the order of cell arrays: each cell's lower-id translates (the
  /// cells among the 32 highest-id ones below it holding each of its points whose point list is
  /// its own less a constant; the 3 of the smallest shifts, for cells of up to 8 points) and one
  /// parallelogram, two translates a < b and the first of a's neighbours that is the cell
  /// shifted by both, of the smallest shifts; the Chain when fewer than half the cells have a
  /// translate (CellNeighbours.cpp). `holders`: the cells of each point (PointCells::Of).
  static MeshNeighbours OfCells(const Topology& topology, const PointCells& holders);
  /// The chain i-1 -> i of `tuples` tuples.
  static MeshNeighbours Chain(std::uint64_t tuples);

  std::size_t Tuples() const { return this->Offsets.size() - 1; }
  bool HasParallelograms() const { return !this->Parallelograms.empty(); }
  std::size_t Bytes() const;
};

/// The number of cells a cell array of `topology` has a tuple for.
std::uint64_t NumberOfCells(const Topology& topology);

/// Calls visit(cells) for each cell array of `topology` in the order of its cell data: the grid's
/// cells, or a polygonal mesh's verts, lines, polys and strips.
template<class Visit>
void ForEachCellArray(const Topology& topology, const Visit& visit)
{
  if (topology.Kind == MeshKind::UnstructuredGrid)
  {
    visit(topology.Cells);
    return;
  }
  for (const CellArray* cells :
    { &topology.Verts, &topology.Lines, &topology.Polys, &topology.Strips })
  {
    visit(*cells);
  }
}

} // namespace aoc

#endif
