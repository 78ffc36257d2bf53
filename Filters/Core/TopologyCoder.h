// Lossless coding of a mesh's connectivity: the stream says which kind of mesh it holds; the four
// vtkPolyData cell kinds are coded here, an unstructured grid's cells by CellCoder.h.
#ifndef AffineOctreeTopologyCoder_h
#define AffineOctreeTopologyCoder_h

#include "AffineOctreeCodec.h"
#include "ModeCoder.h"
#include "RangeCoder.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoc
{

class WorkerPool;

/// The most points a topology may have (ids are coded as 32-bit values).
constexpr std::uint64_t MaximumPoints = 0xFFFFFFFFull;

/// The connectivity coded by whichever threads call Code(): each call codes the next stream not
/// yet taken (the header's, then the parts of a large mesh's polys: TopologyParts.h) until none is
/// left, so a thread done with other work (an intra frame's positions) can join the ones already
/// on it. The bytes do not depend on how many threads code them.
class TopologyEncoding
{
public:
  /// Throws CodecError for a mesh of more points than its ids can name. `topology` must outlive
  /// the coding.
  explicit TopologyEncoding(const Topology& topology);
  /// Codes streams until none is left (from any number of threads at once).
  void Code();
  /// The whole stream, once every Code() call has returned without throwing.
  std::vector<std::uint8_t> Finish() const;

private:
  const Topology& Mesh;
  std::size_t PolysParts = 0;
  std::vector<std::vector<std::uint8_t>> Streams;
  std::atomic<std::size_t> Next{ 0 };
};

/// TopologyEncoding on the threads of `pool`.
std::vector<std::uint8_t> EncodeTopology(const Topology& topology, WorkerPool& pool);
/// EncodeTopology() on the calling thread.
std::vector<std::uint8_t> EncodeTopology(const Topology& topology);
/// Throws CodecError on a malformed stream, or one declaring more than `maximumPoints` points
/// (what the positions after it can hold: refused before anything is allocated for them); the
/// result always passes Topology::Validate(). Parts are decoded on the threads of `pool`.
Topology DecodeTopology(ByteSpan bytes, std::uint64_t maximumPoints, WorkerPool& pool);
/// DecodeTopology() on the calling thread.
Topology DecodeTopology(ByteSpan bytes, std::uint64_t maximumPoints = MaximumPoints);

/// The point ids of `cells`, whose offsets the decoder already holds, coded as polys are (the
/// same adjacency or delta coding, by the same rule), with models of their own. With
/// `edgeTypes` (one VTK cell type a cell), a cell whose type has an edge table (CellEdges.h)
/// tells the adjacency coder those edges instead of its consecutive ids'.
void EncodeCellIds(RangeEncoder& coder,
  const CellArray& cells,
  std::uint64_t numberOfPoints,
  const std::uint8_t* edgeTypes = nullptr);
/// Fills `cells.Connectivity` as its Offsets (ending at a count of ids the stream was checked to
/// be able to hold) call for; throws CodecError on an id outside [0, numberOfPoints).
void DecodeCellIds(RangeDecoder& coder,
  CellArray& cells,
  std::uint64_t numberOfPoints,
  const std::uint8_t* edgeTypes = nullptr);

} // namespace aoc

#endif
