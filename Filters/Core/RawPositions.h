// The predictive mode's raw fallback: a frame whose coded positions would take at least as many
// bytes as its float32 coordinates stores the coordinates themselves (a random point cloud,
// noise, data no predictor follows). The fallback is told apart by its size alone, exactly 12
// bytes a vertex, which a coded payload never has (the encoder stores the raw floats whenever the
// coded payload reaches that size), so it costs nothing where it is not used.
#ifndef AffineOctreeRawPositions_h
#define AffineOctreeRawPositions_h

#include "ModeCoder.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoc
{

/// The size of the raw fallback of `numberOfPoints` vertices (x, y, z float32 each).
constexpr std::size_t RawPositionBytes(std::size_t numberOfPoints)
{
  return 3 * sizeof(float) * numberOfPoints;
}

/// Whether a coded position payload of `codedBytes` is to be replaced by the raw fallback. A mesh
/// without points has no fallback (its payload would be empty, which reads as a still frame).
inline bool PrefersRawPositions(std::size_t codedBytes, std::size_t numberOfPoints)
{
  return numberOfPoints > 0 && codedBytes >= RawPositionBytes(numberOfPoints);
}

/// The least size of a position payload whose coding takes at least `codedBytes`: the raw fallback
/// replaces a larger one.
inline std::size_t LeastPositionPayload(std::size_t codedBytes, std::size_t numberOfPoints)
{
  return PrefersRawPositions(codedBytes, numberOfPoints) ? RawPositionBytes(numberOfPoints)
                                                         : codedBytes;
}

/// Whether a position payload is the raw fallback.
inline bool IsRawPositions(ByteSpan payload, std::size_t numberOfPoints)
{
  return numberOfPoints > 0 && payload.Size == RawPositionBytes(numberOfPoints);
}

/// The coordinates as little-endian float32, vertex after vertex, x, y, z.
std::vector<std::uint8_t> StoreRawPositions(const float* positions, std::size_t numberOfPoints);

/// The coordinates of a raw fallback payload (IsRawPositions holds); `positions` gets 3 floats a
/// vertex.
void LoadRawPositions(ByteSpan payload, std::vector<float>& positions);

} // namespace aoc

#endif
