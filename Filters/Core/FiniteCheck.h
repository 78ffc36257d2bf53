// Finiteness checks of coordinate arrays. Every frame is checked once on encode (the input) and on
// decode (the output), so the test is written without a branch per value, which compilers turn
// into vector code several times faster than a loop over std::isfinite.
#ifndef AffineOctreeFiniteCheck_h
#define AffineOctreeFiniteCheck_h

#include "AffineOctreeCodec.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace aoc
{

/// Whether none of `count` floats is an infinity or a NaN (all exponent bits set).
inline bool AllFinite(const float* values, std::size_t count)
{
  std::uint32_t nonFinite = 0;
  for (std::size_t i = 0; i < count; ++i)
  {
    std::uint32_t bits;
    std::memcpy(&bits, values + i, sizeof bits);
    nonFinite |= static_cast<std::uint32_t>((bits & 0x7F800000u) == 0x7F800000u);
  }
  return nonFinite == 0;
}

/// The index of the first non-finite value of an array AllFinite refused (count if none).
inline std::size_t FirstNonFinite(const float* values, std::size_t count)
{
  std::size_t i = 0;
  while (i < count && AllFinite(values + i, 1))
  {
    ++i;
  }
  return i;
}

/// Throws CodecError naming the first vertex of a decoded frame with a non-finite coordinate;
/// `what` names the payload ("paper", "predictive intra", ...).
inline void RequireFiniteDecoded(const std::vector<float>& positions, const std::string& what)
{
  if (!AllFinite(positions.data(), positions.size()))
  {
    throw CodecError(what + " payload decodes vertex " +
      std::to_string(FirstNonFinite(positions.data(), positions.size()) / 3) +
      " to a non-finite coordinate (corrupt data)");
  }
}

} // namespace aoc

#endif
