// Lossless coding of an unstructured grid's cells: their types, their sizes where the type leaves
// them open, their point ids, and the face streams of polyhedra (Docs/FORMAT.md, "Unstructured
// grid cells"). The topology stream (TopologyCoder.h) calls it after the mesh kind and point count.
#ifndef AffineOctreeCellCoder_h
#define AffineOctreeCellCoder_h

#include "AffineOctreeCodec.h"
#include "RangeCoder.h"

#include <cstddef>

namespace aoc
{

/// Codes topology.Cells, CellTypes and PolyhedronFaces (a valid unstructured-grid topology).
void EncodeUnstructuredCells(RangeEncoder& coder, const Topology& topology);

/// Decodes them into `topology`, whose NumberOfPoints is set. `streamBytes` (the size of the
/// whole topology stream) bounds every count before anything is allocated for it. Throws
/// CodecError on a malformed stream; what it decodes passes Topology::Validate().
void DecodeUnstructuredCells(RangeDecoder& coder, std::size_t streamBytes, Topology& topology);

} // namespace aoc

#endif
