// Uniform scalar quantizers: k-bit codes over a fixed range, and an unbounded integer lattice.
#ifndef AffineOctreeQuantizer_h
#define AffineOctreeQuantizer_h

#include <cmath>
#include <cstdint>

namespace aoc
{

/// std::round (halves away from zero, the sign of zero kept) without its library call: the
/// predictive coder rounds every coordinate it codes. The same result for every double.
inline double RoundHalfAwayFromZero(double value)
{
  // 2^52: from there on every double is an integer (and NaN fails the test: it stays NaN).
  if (!(std::fabs(value) < 4503599627370496.0))
  {
    return value;
  }
  double whole = static_cast<double>(static_cast<std::int64_t>(value));
  const double fraction = value - whole; // exact: whole is value with its fraction bits cleared
  if (fraction >= 0.5)
  {
    whole += 1.0;
  }
  else if (fraction <= -0.5)
  {
    whole -= 1.0;
  }
  return std::copysign(whole, value);
}

/// std::nearbyint in the default rounding mode (halves to even, the sign of zero kept) without
/// its library call: the field coder rounds every value it codes, and every sample its predictor
/// choice costs. The same result for every double.
inline double RoundHalfToEven(double value)
{
  // Below 2^52, adding 2^52 leaves no fraction bits, so the addition rounds to an integer (in
  // the default mode, halves to even) and the subtraction is exact. From there on every double is
  // an integer (and NaN fails the test: it stays NaN).
  constexpr double twoTo52 = 4503599627370496.0;
  const double magnitude = std::fabs(value);
  if (!(magnitude < twoTo52))
  {
    return value;
  }
  return std::copysign((magnitude + twoTo52) - twoTo52, value);
}

/// k-bit codes over [Minimum, Maximum]; values outside are clamped to the nearest end.
class RangeQuantizer
{
public:
  RangeQuantizer(double minimum, double maximum, int bits)
    : Minimum(minimum)
    , Levels((std::uint32_t{ 1 } << bits) - 1)
    , Step((maximum - minimum) / static_cast<double>(Levels))
  {
  }

  std::uint32_t Quantize(double value) const
  {
    const double code = std::round((value - this->Minimum) / this->Step);
    if (!(code > 0.0))
    {
      return 0;
    }
    return code >= this->Levels ? this->Levels : static_cast<std::uint32_t>(code);
  }

  double Dequantize(std::uint32_t code) const { return this->Minimum + this->Step * code; }
  std::uint32_t MaximumCode() const { return this->Levels; }

private:
  double Minimum;
  std::uint32_t Levels;
  double Step;
};

/// Integer multiples of Step, unbounded; Quantize reports values whose code would overflow.
class LatticeQuantizer
{
public:
  explicit LatticeQuantizer(double step)
    : Step(step)
  {
  }

  bool Quantize(double value, std::int64_t& code) const
  {
    const double scaled = std::round(value / this->Step);
    if (!(std::fabs(scaled) < 2147483647.0))
    {
      return false;
    }
    code = static_cast<std::int64_t>(scaled);
    return true;
  }

  double Dequantize(std::int64_t code) const { return this->Step * static_cast<double>(code); }

private:
  double Step;
};

} // namespace aoc

#endif
