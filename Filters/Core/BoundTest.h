// Whether a reconstructed vertex is within a bound of its position, in Euclidean distance, with
// the square root taken only where the answer depends on its rounding: the predicted frames'
// reconstruction and the whole-frame stillness check ask it of every vertex of every frame.
#ifndef AffineOctreeBoundTest_h
#define AffineOctreeBoundTest_h

#include <cmath>
#include <limits>

namespace aoc
{

/// The squared distance between two float points, summed in double axis by axis.
inline double SquaredDistance(const float* a, const float* b)
{
  double squared = 0.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double d = static_cast<double>(a[axis]) - static_cast<double>(b[axis]);
    squared += d * d;
  }
  return squared;
}

/// Tells whether the distance of two points (the square root of their SquaredDistance) is within
/// `bound`, with the square root only where the squared distance is within a rounding margin of
/// bound^2: the square root is correctly rounded (monotonic), so far
/// from the margin the comparison of squares gives the same answer.
class BoundTest
{
public:
  explicit BoundTest(double bound)
    : Bound(bound)
    , SurelyWithin(bound * bound * (1.0 - 1e-9))
    , SurelyBeyond(bound * bound * (1.0 + 1e-9))
  {
    // Squares that underflow or overflow lose the margin: compare square roots throughout.
    if (!(this->SurelyWithin >= std::numeric_limits<double>::min()) ||
      !std::isfinite(this->SurelyBeyond))
    {
      this->SurelyWithin = -1.0;
      this->SurelyBeyond = std::numeric_limits<double>::infinity();
    }
  }

  bool Holds(const float* a, const float* b) const
  {
    return this->HoldsSquared(SquaredDistance(a, b));
  }

  /// Whether a distance whose square is `squared` is within the bound.
  bool HoldsSquared(double squared) const
  {
    if (squared <= this->SurelyWithin)
    {
      return true;
    }
    return squared <= this->SurelyBeyond && std::sqrt(squared) <= this->Bound;
  }

private:
  double Bound;
  double SurelyWithin;
  double SurelyBeyond;
};

} // namespace aoc

#endif
