// The split of a large mesh's polys into parts coded independently (each with its own models and
// adjacency state, so that threads code them side by side), and how the parts' streams are framed
// in the topology stream (Docs/FORMAT.md, "Topology stream"). The split depends on the mesh only,
// so the bytes are the same whatever the thread count.
#ifndef AffineOctreeTopologyParts_h
#define AffineOctreeTopologyParts_h

#include "ModeCoder.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoc
{

/// Cells [First, End) of one kind.
struct CellSpan
{
  std::uint64_t First;
  std::uint64_t End;
};

/// The most parts a decoder accepts (the reference encoder makes at most MaximumPolysParts).
constexpr std::uint64_t MaximumTopologyParts = 64;
/// The polys per part the encoder aims at, and the most parts it makes: meshes of fewer than
/// 2 x 65,536 polys (below about 65,000 vertices for a closed triangle mesh) keep one part, so
/// lose nothing to the split.
constexpr std::uint64_t PolysPerPart = 65536;
constexpr std::uint64_t MaximumPolysParts = 8;

/// How many parts the encoder splits `numberOfPolys` polys into: an even number (two threads
/// share them evenly) of about PolysPerPart polys each, at most MaximumPolysParts; 1 below
/// 2 x PolysPerPart.
std::size_t PolysPartCount(std::uint64_t numberOfPolys);

/// The polys of part `part` of `parts`: [floor(part N / parts), floor((part + 1) N / parts)).
CellSpan PolysPart(std::uint64_t numberOfPolys, std::size_t part, std::size_t parts);

/// The topology stream of `streams` (the main stream, then one per part of the polys, if split):
/// a varint stream count; if more than one, the varint sizes of all but the last; the streams.
std::vector<std::uint8_t> JoinTopologyStreams(
  const std::vector<std::vector<std::uint8_t>>& streams);

/// The streams of a topology stream that JoinTopologyStreams made; throws CodecError if the count
/// is 0 or above MaximumTopologyParts + 1, or the sizes run past the end.
std::vector<ByteSpan> SplitTopologyStreams(ByteSpan bytes);

} // namespace aoc

#endif
