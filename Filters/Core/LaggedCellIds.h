// Point ids of cells numbered in a structured pattern: each cell as the cell `lag` places before
// it shifted by a constant (the hexahedra of a tensor grid with lag 1, its tetrahedra with lag 5
// or 6), coded by a flag and the change of the shift; other cells by id differences from that
// cell. An alternative to the adjacency coder (TopologyCoder.h) that CellCoder.cpp picks when it
// is shorter.
#ifndef AffineOctreeLaggedCellIds_h
#define AffineOctreeLaggedCellIds_h

#include "AffineOctreeCodec.h"
#include "RangeCoder.h"

#include <cstdint>

namespace aoc
{

/// The longest lag CellCoder tries.
constexpr int MaximumCellLag = 16;
/// Ids a lagged stream may hold per symbol its size can hold (a shifted copy costs two symbols,
/// whatever its size): a decoder refuses more, an encoder does not choose lagged coding for them.
constexpr std::uint64_t MaximumLaggedIdsPerSymbol = 16;

/// Codes the ids of `cells` (whose offsets the decoder holds) against the cells `lag` (>= 1)
/// places before them.
void EncodeLaggedCellIds(RangeEncoder& coder, const CellArray& cells, int lag);

/// Fills `cells.Connectivity` as its Offsets call for; throws CodecError on an id outside
/// [0, numberOfPoints).
void DecodeLaggedCellIds(RangeDecoder& coder,
  CellArray& cells,
  std::uint64_t numberOfPoints,
  int lag);

} // namespace aoc

#endif
