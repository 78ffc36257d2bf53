#include "ResidualCoder.h"

#include "BitWidth.h"

#include <algorithm>
#include <cstring>

namespace aoc
{

namespace
{
/// The ordered integer of a float whose bit pattern is the unsigned integer type Bits.
template<class Bits, class Float>
std::int64_t OrderedFrom(Float value)
{
  static_assert(sizeof(Bits) == sizeof(Float), "a float and its bits");
  constexpr int signBit = 8 * sizeof(Bits) - 1;
  Bits bits;
  std::memcpy(&bits, &value, sizeof bits);
  const auto magnitude = static_cast<std::int64_t>(bits & ~(Bits{ 1 } << signBit));
  return (bits >> signBit) != 0 ? -1 - magnitude : magnitude;
}
}

std::int64_t OrderedFromFloat(float value)
{
  return OrderedFrom<std::uint32_t>(value);
}

float FloatFromOrdered(std::int64_t ordered)
{
  const std::int64_t wrapped =
    ((ordered + (std::int64_t{ 1 } << 31)) & 0xFFFFFFFF) - (std::int64_t{ 1 } << 31);
  const std::uint32_t bits = wrapped < 0 ? (0x80000000u | static_cast<std::uint32_t>(-1 - wrapped))
                                         : static_cast<std::uint32_t>(wrapped);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::int64_t OrderedFromDouble(double value)
{
  return OrderedFrom<std::uint64_t>(value);
}

double DoubleFromOrdered(std::int64_t ordered)
{
  const std::uint64_t bits = ordered < 0
    ? (0x8000000000000000ull | static_cast<std::uint64_t>(-1 - ordered))
    : static_cast<std::uint64_t>(ordered);
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

int ResidualModels::ClassOf(const ResidualEvidence& evidence)
{
  if (evidence.Count == 0)
  {
    return Classes - 1;
  }
  // Four times the mean, so that means of a quarter and a half get classes of their own; its
  // half octave found by comparing 4 S against n shifted, not by dividing (the coder asks this of
  // every residual, and a division costs more than the rest of the class together). The
  // numerator wraps modulo 2^64 as it always has, so every class stays the one it was.
  const std::uint64_t numerator = 4 * evidence.MagnitudeSum;
  const std::uint64_t count = evidence.Count;
  if (numerator < count)
  {
    return 0;
  }
  // floor(4 S / n) >= 2^k exactly when 4 S >= n << k; the widths give k or k + 1.
  int octave = BitWidth(numerator) - BitWidth(count);
  if ((count << octave) > numerator)
  {
    --octave;
  }
  const int half = octave > 0 && numerator - (count << octave) >= (count << (octave - 1)) ? 1 : 0;
  return std::min(1 + 2 * octave + half, Classes - 2);
}

} // namespace aoc
