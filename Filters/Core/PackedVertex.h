// A vertex's x and y in the two lanes of a vector register (GCC and Clang vector extensions: one
// SSE2 register on x86-64) and its z beside them, for the per-vertex arithmetic of a predicted
// frame's reconstruction. Each lane does to its coordinate what the scalar formulas do (a
// cluster's map b + A x row by row, offset + a0 x0 + a1 x1 + a2 x2, its rounding to float), the
// same products, sums and roundings in the same order, so the values are the same bit for bit; the
// scalar code spent about 90 instructions a vertex there, most of them moving single coordinates.
// Both the encoder and the decoder price and rebuild a predicted frame's vertices with it.
#ifndef AffineOctreePackedVertex_h
#define AffineOctreePackedVertex_h

#include "Quantizer.h"

#include <cstdint>
#include <limits>

namespace aoc
{

using DoublePair = double __attribute__((vector_size(16)));
using FloatPair = float __attribute__((vector_size(8)));

/// A position or a deviation, in double.
struct PackedPoint
{
  DoublePair XY;
  double Z;
};

/// A position in float.
struct PackedFloatPoint
{
  FloatPair XY;
  float Z;
};

inline PackedFloatPoint PackFloats(const float* x)
{
  return { FloatPair{ x[0], x[1] }, x[2] };
}

inline PackedPoint PackDoubles(const double* x)
{
  return { DoublePair{ x[0], x[1] }, x[2] };
}

/// Each coordinate rounded to float, as static_cast<float>.
inline PackedFloatPoint RoundToFloats(const PackedPoint& x)
{
  return { __builtin_convertvector(x.XY, FloatPair), static_cast<float>(x.Z) };
}

inline PackedPoint WidenToDoubles(const PackedFloatPoint& x)
{
  return { __builtin_convertvector(x.XY, DoublePair), static_cast<double>(x.Z) };
}

inline PackedPoint operator-(const PackedPoint& a, const PackedPoint& b)
{
  return { a.XY - b.XY, a.Z - b.Z };
}

inline PackedPoint operator+(const PackedPoint& a, const PackedPoint& b)
{
  return { a.XY + b.XY, a.Z + b.Z };
}

inline PackedPoint operator*(const PackedPoint& a, double factor)
{
  return { a.XY * factor, a.Z * factor };
}

inline PackedPoint operator/(const PackedPoint& a, double divisor)
{
  return { a.XY / divisor, a.Z / divisor };
}

/// RoundHalfAwayFromZero of each coordinate. Lanes below 2^31 in magnitude (every code a tight
/// bound gives) are truncated by one 32-bit conversion and rounded as the scalar function does
/// (the fraction is exact, the sign of zero copied); the rest go through the scalar function.
inline PackedPoint RoundHalfAwayFromZero(const PackedPoint& x)
{
  using IntegerPair = std::int32_t __attribute__((vector_size(8)));
  using MaskPair = std::int64_t __attribute__((vector_size(16)));
  constexpr double truncatable = 2147483648.0;
  const double z = RoundHalfAwayFromZero(x.Z);
  if (!(std::fabs(x.XY[0]) < truncatable && std::fabs(x.XY[1]) < truncatable))
  {
    return { DoublePair{ RoundHalfAwayFromZero(x.XY[0]), RoundHalfAwayFromZero(x.XY[1]) }, z };
  }
  DoublePair whole =
    __builtin_convertvector(__builtin_convertvector(x.XY, IntegerPair), DoublePair);
  const DoublePair fraction = x.XY - whole;
  const DoublePair one = { 1.0, 1.0 };
  const DoublePair zero = { 0.0, 0.0 };
  whole += fraction >= 0.5 ? one : zero;
  whole -= fraction <= -0.5 ? one : zero;
  const MaskPair sign = { std::numeric_limits<std::int64_t>::min(),
    std::numeric_limits<std::int64_t>::min() };
  // Casts between vector types of one size reinterpret the bits.
  const MaskPair bits = ((MaskPair)whole & ~sign) | ((MaskPair)x.XY & sign);
  return { (DoublePair)bits, z };
}

/// x0^2 + x1^2 + x2^2, summed in that order.
inline double SquaredNorm(const PackedPoint& x)
{
  const DoublePair squares = x.XY * x.XY;
  return squares[0] + squares[1] + x.Z * x.Z;
}

template<typename Packed, typename Value>
void StoreCoordinates(const Packed& x, Value* out)
{
  out[0] = x.XY[0];
  out[1] = x.XY[1];
  out[2] = x.Z;
}

/// x' = b + A x (A row-major), as b + A[., 0] x0 + A[., 1] x1 + A[., 2] x2 for every coordinate.
class PackedVertexMap
{
public:
  PackedVertexMap(const double offset[3], const double linear[9])
    : OffsetXY{ offset[0], offset[1] }
    , OffsetZ(offset[2])
  {
    for (int column = 0; column < 3; ++column)
    {
      this->ColumnXY[column] = DoublePair{ linear[column], linear[3 + column] };
      this->RowZ[column] = linear[6 + column];
    }
  }

  PackedPoint operator()(const float* x) const
  {
    const double x0 = x[0], x1 = x[1], x2 = x[2];
    return { this->OffsetXY + this->ColumnXY[0] * x0 + this->ColumnXY[1] * x1 +
        this->ColumnXY[2] * x2,
      this->OffsetZ + this->RowZ[0] * x0 + this->RowZ[1] * x1 + this->RowZ[2] * x2 };
  }

private:
  DoublePair OffsetXY;
  DoublePair ColumnXY[3];
  double OffsetZ;
  double RowZ[3];
};

/// The box (coordinate-wise minimum and maximum, as std::min and std::max: a NaN never enters)
/// and the sum of the vertices added, all in double: the box of floats widened is the widened
/// box of the floats.
struct PackedGeometry
{
  /// Empty: any vertex added becomes both corners.
  PackedPoint Lo = { DoublePair{ Infinity, Infinity }, Infinity };
  PackedPoint Hi = { DoublePair{ -Infinity, -Infinity }, -Infinity };
  PackedPoint Sum = { DoublePair{ 0.0, 0.0 }, 0.0 };

  static constexpr double Infinity = std::numeric_limits<double>::infinity();

  void Add(const PackedPoint& vertex)
  {
    this->Lo.XY = vertex.XY < this->Lo.XY ? vertex.XY : this->Lo.XY;
    this->Lo.Z = vertex.Z < this->Lo.Z ? vertex.Z : this->Lo.Z;
    this->Hi.XY = this->Hi.XY < vertex.XY ? vertex.XY : this->Hi.XY;
    this->Hi.Z = this->Hi.Z < vertex.Z ? vertex.Z : this->Hi.Z;
    this->Sum.XY += vertex.XY;
    this->Sum.Z += vertex.Z;
  }
};

} // namespace aoc

#endif
