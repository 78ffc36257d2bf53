#include "NeighbourLists.h"

#include "CellEdges.h"
#include "WorkerPool.h"

#include <algorithm>
#include <limits>
#include <memory>

namespace aoc
{

namespace
{

/// Calls visit(a, b) for the edges of part `part` of `parts` of the topology: a share of the
/// polys (nearly all the edges of a surface), and with part 0 every other kind's.
template<class Visit>
void ForEachEdgeOfPart(const Topology& topology, std::size_t part, std::size_t parts, Visit&& visit)
{
  auto forEachCell = [](
                       const CellArray& cells, std::size_t first, std::size_t end, auto&& visitCell)
  {
    for (std::size_t c = first; c < end; ++c)
    {
      visitCell(cells.Connectivity.data() + cells.Offsets[c],
        static_cast<std::size_t>(cells.Offsets[c + 1] - cells.Offsets[c]));
    }
  };
  const std::size_t polys = topology.Polys.NumberOfCells();
  forEachCell(topology.Polys,
    part * polys / parts,
    (part + 1) * polys / parts,
    [&](const CellArray::Value* ids, std::size_t n)
    {
      // Triangles, nearly every polygon of a surface mesh, without the loop's index arithmetic.
      if (n == 3)
      {
        visit(ids[0], ids[1]);
        visit(ids[1], ids[2]);
        visit(ids[2], ids[0]);
        return;
      }
      for (std::size_t k = 0; n > 1 && k < n; ++k)
      {
        visit(ids[k], ids[k + 1 < n ? k + 1 : 0]);
      }
    });
  if (part != 0)
  {
    return;
  }
  forEachCell(topology.Lines,
    0,
    topology.Lines.NumberOfCells(),
    [&](const CellArray::Value* ids, std::size_t n)
    {
      for (std::size_t k = 0; k + 1 < n; ++k)
      {
        visit(ids[k], ids[k + 1]);
      }
    });
  forEachCell(topology.Strips,
    0,
    topology.Strips.NumberOfCells(),
    [&](const CellArray::Value* ids, std::size_t n)
    {
      for (std::size_t k = 0; k + 1 < n; ++k)
      {
        visit(ids[k], ids[k + 1]);
        if (k + 2 < n)
        {
          visit(ids[k], ids[k + 2]);
        }
      }
    });
  ForEachCellEdge(topology, visit);
}

/// Sorts `list[0] .. list[size - 1]`: a point's list is short (six neighbours inside a triangle
/// mesh), so by insertion.
void SortShortList(std::uint32_t* list, std::uint32_t size)
{
  // From the first entry, not the second: an empty list may sit at the end of the buffer, or the
  // buffer be empty (null), and stepping past it is undefined.
  for (std::uint32_t* item = list; item < list + size; ++item)
  {
    const std::uint32_t value = *item;
    std::uint32_t* slot = item;
    for (; slot > list && slot[-1] > value; --slot)
    {
      *slot = slot[-1];
    }
    *slot = value;
  }
}

} // namespace

void BuildNeighbourLists(const Topology& topology,
  WorkerPool& pool,
  std::vector<std::uint32_t>& offsets,
  std::vector<std::uint32_t>& neighbours)
{
  const std::size_t numberOfPoints = topology.NumberOfPoints;
  const std::size_t parts =
    numberOfPoints < SplitPassVertices ? 1 : static_cast<std::size_t>(pool.Size());
  // Built as buckets (one counting pass, one filling pass, each part of the edges on a thread of
  // its own with its own counts), whose short lists are then sorted in place: a global sort of
  // the edge list costs several times more on large meshes.
  std::vector<std::vector<std::uint32_t>> cursors(parts);
  pool.ForEach(parts,
    [&](std::size_t part)
    {
      cursors[part].assign(numberOfPoints, 0);
      // Raw pointers: a vector's own pointer would be reloaded after every store.
      std::uint32_t* const counts = cursors[part].data();
      ForEachEdgeOfPart(topology,
        part,
        parts,
        [counts](std::int64_t a, std::int64_t b)
        {
          if (a != b)
          {
            ++counts[a];
            ++counts[b];
          }
        });
    });
  // Bucket i holds every neighbour of i, duplicates included, at [start[i], start[i + 1]), part
  // 0's first; each part's counts become where it fills next.
  std::vector<std::uint32_t> start(numberOfPoints + 1, 0);
  for (std::size_t i = 0; i < numberOfPoints; ++i)
  {
    std::uint32_t next = start[i];
    for (std::vector<std::uint32_t>& counts : cursors)
    {
      const std::uint32_t count = counts[i];
      counts[i] = next;
      next += count;
    }
    start[i + 1] = next;
  }
  // Not zeroed first: the filling pass writes every entry, on all the threads (a vector's zeroing
  // was a serial pass over twelve bytes a vertex, and its page faults).
  const std::unique_ptr<std::uint32_t[]> buckets(new std::uint32_t[start[numberOfPoints]]);
  pool.ForEach(parts,
    [&](std::size_t part)
    {
      std::uint32_t* const fill = cursors[part].data();
      std::uint32_t* const bucket = buckets.get();
      ForEachEdgeOfPart(topology,
        part,
        parts,
        [bucket, fill](std::int64_t a, std::int64_t b)
        {
          if (a != b)
          {
            bucket[fill[a]++] = static_cast<std::uint32_t>(b);
            bucket[fill[b]++] = static_cast<std::uint32_t>(a);
          }
        });
    });
  // Each range of points deduplicates its lists (every interior edge of a surface comes twice)
  // by marking what it has kept, sorts them and compacts them to the front of its own buckets,
  // so that the ranges work side by side; the ranges then close up in order.
  offsets.assign(numberOfPoints + 1, 0);
  std::vector<std::uint32_t> rangeEnds(parts);
  pool.ForEach(parts,
    [&](std::size_t range)
    {
      // The range's own marks (a neighbour may be in any range): its part's spent cursors.
      std::vector<std::uint32_t>& keptBy = cursors[range];
      std::fill(keptBy.begin(), keptBy.end(), std::numeric_limits<std::uint32_t>::max());
      const std::size_t first = range * numberOfPoints / parts;
      const std::size_t end = (range + 1) * numberOfPoints / parts;
      std::uint32_t kept = start[first];
      for (std::size_t i = first; i < end; ++i)
      {
        // Read once: the stores below could alias them for all the compiler knows.
        const auto point = static_cast<std::uint32_t>(i);
        const std::uint32_t bucketEnd = start[i + 1];
        std::uint32_t* list = buckets.get() + kept;
        std::uint32_t size = 0;
        for (std::uint32_t k = start[i]; k < bucketEnd; ++k)
        {
          const std::uint32_t value = buckets[k];
          if (keptBy[value] != point)
          {
            keptBy[value] = point;
            list[size++] = value;
          }
        }
        SortShortList(list, size);
        kept += size;
        offsets[i + 1] = kept;
      }
      rangeEnds[range] = kept;
    });
  cursors = {};
  // The buckets held every edge twice: the lists, copied out of them once, keep half of it (24
  // bytes a vertex of a closed triangle mesh) for the whole sequence.
  std::uint32_t kept = 0;
  for (std::size_t range = 0; range < parts; ++range)
  {
    kept += rangeEnds[range] - start[range * numberOfPoints / parts];
  }
  neighbours.clear();
  neighbours.shrink_to_fit();
  neighbours.reserve(kept);
  for (std::size_t range = 0; range < parts; ++range)
  {
    const std::size_t first = range * numberOfPoints / parts;
    const std::size_t end = (range + 1) * numberOfPoints / parts;
    const auto closed = static_cast<std::uint32_t>(neighbours.size());
    const std::uint32_t gap = start[first] - closed;
    neighbours.insert(
      neighbours.end(), buckets.get() + start[first], buckets.get() + rangeEnds[range]);
    for (std::size_t i = first; i < end; ++i)
    {
      offsets[i + 1] -= gap;
    }
  }
}

} // namespace aoc
