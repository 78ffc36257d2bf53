// The edges of unstructured-grid cells, by VTK cell type: what the predictive coder takes for a
// point's mesh neighbours (NeighbourLists.cpp).
#ifndef AffineOctreeCellEdges_h
#define AffineOctreeCellEdges_h

#include "AffineOctreeCodec.h"
#include "CellTypeTable.h"

#include <cstdint>

namespace aoc
{

/// How a cell type's edges follow from its ids.
enum class EdgeRule : std::uint8_t
{
  /// None (empty cells, vertices, poly-vertices).
  None,
  /// The pairs of a fixed table of indices into the cell's ids.
  Table,
  /// Consecutive ids (poly-lines, and every type without a known table: Lagrange, Bezier, ...).
  Chain,
  /// Consecutive ids and the last to the first (polygons).
  Loop,
  /// Each id to the next two (triangle strips).
  Strip,
  /// The loops of the faces of its face stream (polyhedra).
  Faces,
};

struct CellEdgeTable
{
  EdgeRule Rule = EdgeRule::Chain;
  /// For EdgeRule::Table: Count pairs of indices, Ends[2 k] and Ends[2 k + 1].
  const std::uint8_t* Ends = nullptr;
  int Count = 0;
};

/// The edges of a cell of `type` (any value: unknown types are chains).
const CellEdgeTable& EdgesOfCellType(std::uint8_t type);

/// Calls visit(a, b) for each edge of each cell of an unstructured-grid topology (none for
/// polygonal data), as point ids; an edge two cells share is visited for each, and a cell's
/// repeated ids may give edges from a point to itself.
template<class Visit>
void ForEachCellEdge(const Topology& topology, Visit&& visit)
{
  if (topology.Kind != MeshKind::UnstructuredGrid)
  {
    return;
  }
  const CellArray& cells = topology.Cells;
  const CellArray& faces = topology.PolyhedronFaces;
  std::size_t polyhedron = 0;
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    const CellArray::Value* ids = cells.Connectivity.data() + cells.Offsets[c];
    const std::int64_t n = cells.Offsets[c + 1] - cells.Offsets[c];
    const CellEdgeTable& edges = EdgesOfCellType(topology.CellTypes[c]);
    switch (edges.Rule)
    {
      case EdgeRule::None:
        break;
      case EdgeRule::Table:
        for (int e = 0; e < edges.Count; ++e)
        {
          visit(ids[edges.Ends[2 * e]], ids[edges.Ends[2 * e + 1]]);
        }
        break;
      case EdgeRule::Chain:
      case EdgeRule::Loop:
        for (std::int64_t k = 0; k + 1 < n; ++k)
        {
          visit(ids[k], ids[k + 1]);
        }
        if (edges.Rule == EdgeRule::Loop && n > 2)
        {
          visit(ids[n - 1], ids[0]);
        }
        break;
      case EdgeRule::Strip:
        for (std::int64_t k = 0; k + 1 < n; ++k)
        {
          visit(ids[k], ids[k + 1]);
          if (k + 2 < n)
          {
            visit(ids[k], ids[k + 2]);
          }
        }
        break;
      case EdgeRule::Faces:
      {
        const CellArray::Value* stream = faces.Connectivity.data() + faces.Offsets[polyhedron++];
        const CellArray::Value* face = stream + 1;
        for (std::int64_t f = 0; f < stream[0]; ++f, face += face[0] + 1)
        {
          for (std::int64_t k = 0; k < face[0]; ++k)
          {
            visit(face[1 + k], face[1 + (k + 1) % face[0]]);
          }
        }
        break;
      }
    }
  }
}

} // namespace aoc

#endif
