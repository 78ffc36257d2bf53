// Lossless coding of a mesh's connectivity (all four vtkPolyData cell kinds).
#ifndef AffineOctreeTopologyCoder_h
#define AffineOctreeTopologyCoder_h

#include "AffineOctreeCodec.h"
#include "ModeCoder.h"

#include <cstdint>
#include <vector>

namespace aoc
{

/// The most points a topology may have (ids are coded as 32-bit values).
constexpr std::uint64_t MaximumPoints = 0xFFFFFFFFull;

std::vector<std::uint8_t> EncodeTopology(const Topology& topology);
/// Throws CodecError on a malformed stream, or one declaring more than `maximumPoints` points
/// (what the positions after it can hold: refused before anything is allocated for them); the
/// result always passes Topology::Validate().
Topology DecodeTopology(ByteSpan bytes, std::uint64_t maximumPoints = MaximumPoints);

} // namespace aoc

#endif
