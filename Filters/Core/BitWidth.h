// The bit width of an unsigned integer, in one instruction where the compiler offers one: the
// entropy coders ask it of every residual and context they code.
#ifndef AffineOctreeBitWidth_h
#define AffineOctreeBitWidth_h

#include <cstdint>

namespace aoc
{

/// The bits of `magnitude` up to its highest set one (0 for 0).
inline int BitWidth(std::uint64_t magnitude)
{
#if defined(__GNUC__) || defined(__clang__)
  return magnitude == 0 ? 0 : 64 - __builtin_clzll(magnitude);
#else
  int width = 0;
  for (; magnitude != 0; magnitude >>= 1)
  {
    ++width;
  }
  return width;
#endif
}

} // namespace aoc

#endif
