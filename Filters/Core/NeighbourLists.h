// The mesh neighbours of every point as the predictive mode's clusters and intra predictions use
// them: sorted, duplicate-free lists of the points sharing an edge with it.
#ifndef AffineOctreeNeighbourLists_h
#define AffineOctreeNeighbourLists_h

#include "AffineOctreeCodec.h"

#include <cstdint>
#include <vector>

namespace aoc
{

class WorkerPool;

/// Sets `neighbours[offsets[i]] .. neighbours[offsets[i + 1] - 1]` to the points, in increasing
/// order and each once, that share an edge of a line, polygon, strip or unstructured-grid cell
/// with point i (not i itself). Large meshes are split over the threads of `pool`; the lists are
/// the same whatever their number.
void BuildNeighbourLists(const Topology& topology,
  WorkerPool& pool,
  std::vector<std::uint32_t>& offsets,
  std::vector<std::uint32_t>& neighbours);

} // namespace aoc

#endif
