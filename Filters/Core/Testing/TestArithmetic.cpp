// The coders' shortcuts for library arithmetic must give the library's results exactly: the bytes
// of every file depend on them. RoundHalfAwayFromZero against std::round and RoundHalfToEven
// against std::nearbyint (bit for bit, the sign of zero and NaN included) and BitWidth against a
// bit-by-bit count. PositionChecksum, which stands for a copy of the predictive coder's reference
// frame, must see every single change and every exchange within a lane. The predicted frames'
// packed vertex arithmetic (PackedVertex.h) must give the scalar formulas' doubles and floats bit
// for bit (its two-lane RoundHalfAwayFromZero std::round's in each lane), and the box std::min's
// and std::max's.
#include "AocTestSupport.h"

#include "BitWidth.h"
#include "PackedVertex.h"
#include "PositionChecksum.h"
#include "Quantizer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{

bool SameDouble(double a, double b)
{
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

/// Both rounding shortcuts against their library functions: RoundHalfAwayFromZero against
/// std::round, RoundHalfToEven against std::nearbyint (in the default rounding mode).
int RoundingMismatches(double value)
{
  int mismatches = 0;
  const auto check = [&](double expected, double got, const char* name)
  {
    if (!SameDouble(expected, got))
    {
      AOC_CHECK_MSG(SameDouble(expected, got), name + ("(" + std::to_string(value) + ")"));
      ++mismatches;
    }
  };
  check(std::round(value), aoc::RoundHalfAwayFromZero(value), "round");
  check(std::nearbyint(value), aoc::RoundHalfToEven(value), "nearbyint");
  // The two-lane version (PackedVertex.h) in every lane, beside a small value and beside one past
  // its 32-bit shortcut.
  for (const double other : { 0.25, 3e9 })
  {
    for (int lane = 0; lane < 3; ++lane)
    {
      double x[3] = { other, other, other };
      x[lane] = value;
      const aoc::PackedPoint rounded = aoc::RoundHalfAwayFromZero(aoc::PackDoubles(x));
      const double got[3] = { rounded.XY[0], rounded.XY[1], rounded.Z };
      check(std::round(value), got[lane], "packed round");
      check(std::round(other), got[(lane + 1) % 3], "packed round beside");
    }
  }
  return mismatches;
}

void TestRoundingEdgeCases()
{
  const double maximum = std::numeric_limits<double>::max();
  const double values[] = { 0.0,
    -0.0,
    0.5,
    -0.5,
    1.5,
    -1.5,
    2.5,
    -2.5,
    0.49999999999999994,
    -0.49999999999999994,
    2147483647.5,
    -2147483647.5,
    2147483647.4999998,
    2147483648.0,
    -2147483648.0,
    2147483648.5,
    -2147483648.5,
    3.5,
    -3.5,
    2251799813685248.5,
    -2251799813685248.5,
    2251799813685249.5,
    0.2,
    -0.2,
    4503599627370495.5,
    -4503599627370495.5,
    4503599627370496.0,
    9007199254740993.0,
    1e300,
    -1e300,
    maximum,
    -maximum,
    std::numeric_limits<double>::denorm_min(),
    -std::numeric_limits<double>::denorm_min(),
    std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::quiet_NaN() };
  for (const double value : values)
  {
    RoundingMismatches(value);
  }
}

void TestRoundingRandom()
{
  std::mt19937_64 random(20261217);
  int mismatches = 0;
  for (int i = 0; i < 1000000 && mismatches < 10; ++i)
  {
    const std::uint64_t bits = random();
    double anyDouble;
    std::memcpy(&anyDouble, &bits, sizeof anyDouble);
    mismatches += RoundingMismatches(anyDouble);
    // Values of the size the coders round (a few steps to 2^31), and the halves between them.
    const double scaled =
      std::ldexp(static_cast<double>(static_cast<std::int64_t>(random()) >> 20), -(i % 60));
    const double half = std::floor(scaled) + 0.5;
    for (const double value : { scaled, -scaled, half, -half, std::nextafter(half, 0.0) })
    {
      mismatches += RoundingMismatches(value);
    }
  }
  AOC_CHECK(mismatches == 0);
}

void TestBitWidth()
{
  AOC_CHECK(aoc::BitWidth(0) == 0);
  AOC_CHECK(aoc::BitWidth(1) == 1);
  AOC_CHECK(aoc::BitWidth(~std::uint64_t{ 0 }) == 64);
  for (int bit = 0; bit < 64; ++bit)
  {
    const std::uint64_t power = std::uint64_t{ 1 } << bit;
    AOC_CHECK(aoc::BitWidth(power) == bit + 1);
    AOC_CHECK(aoc::BitWidth(power | (power - 1)) == bit + 1);
    if (bit > 0)
    {
      AOC_CHECK(aoc::BitWidth(power - 1) == bit);
    }
  }
}

void TestPositionChecksum()
{
  // 39 floats: whole lanes of 4 and a tail of 3.
  std::mt19937 random(7);
  std::uniform_real_distribution<float> coordinate(-2.0f, 2.0f);
  std::vector<float> frame(39);
  for (float& value : frame)
  {
    value = coordinate(random);
  }
  const std::uint64_t original = aoc::PositionChecksum(frame.data(), frame.size());
  int unseen = 0;
  for (std::size_t k = 0; k < frame.size(); ++k)
  {
    for (int bit = 0; bit < 32; ++bit)
    {
      std::vector<float> changed = frame;
      std::uint32_t bits;
      std::memcpy(&bits, &changed[k], sizeof bits);
      bits ^= 1u << bit;
      std::memcpy(&changed[k], &bits, sizeof bits);
      unseen += aoc::PositionChecksum(changed.data(), changed.size()) == original ? 1 : 0;
    }
    for (std::size_t j = k + 4; j < frame.size(); j += 4)
    {
      std::vector<float> exchanged = frame;
      std::swap(exchanged[k], exchanged[j]);
      unseen += aoc::PositionChecksum(exchanged.data(), exchanged.size()) == original ? 1 : 0;
    }
  }
  AOC_CHECK_MSG(unseen == 0, std::to_string(unseen) + " changes left the checksum as it was");
  // -0.0 is not +0.0, and every float counts, the tail's too.
  const float zeros[5] = { 0.0f, 0.0f, 0.0f, 0.0f, 0.0f };
  const float negativeLast[5] = { 0.0f, 0.0f, 0.0f, 0.0f, -0.0f };
  AOC_CHECK(aoc::PositionChecksum(zeros, 5) != aoc::PositionChecksum(negativeLast, 5));
  AOC_CHECK(aoc::PositionChecksum(zeros, 5) == 0);
}

} // namespace

/// The packed map, rounding and deviation against the scalar formulas (a cluster's map row by
/// row and its rounding: offset + a0 x0 + a1 x1 + a2 x2 in double, then static_cast<float>),
/// on random maps and vertices whose products round differently in each order of summation.
void TestPackedVertexArithmetic()
{
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> entry(-3.0, 3.0);
  std::uniform_real_distribution<float> coordinate(-1e3f, 1e3f);
  int mismatches = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    double offset[3], linear[9];
    for (double& value : offset)
    {
      value = entry(random) * 100.0;
    }
    for (double& value : linear)
    {
      value = entry(random);
    }
    const float x[3] = { coordinate(random), coordinate(random), coordinate(random) };
    const aoc::PackedVertexMap map(offset, linear);
    const aoc::PackedPoint mapped = map(x);
    const aoc::PackedFloatPoint rounded = aoc::RoundToFloats(mapped);
    double deviation[3];
    float position[3];
    aoc::StoreCoordinates(aoc::WidenToDoubles(rounded) - mapped, deviation);
    aoc::StoreCoordinates(rounded, position);
    const double packed[3] = { mapped.XY[0], mapped.XY[1], mapped.Z };
    for (int row = 0; row < 3; ++row)
    {
      const double* a = linear + 3 * row;
      const double expected = offset[row] + a[0] * x[0] + a[1] * x[1] + a[2] * x[2];
      const float expectedPosition = static_cast<float>(expected);
      const double expectedDeviation = expectedPosition - expected;
      mismatches += SameDouble(packed[row], expected) ? 0 : 1;
      mismatches += std::memcmp(&position[row], &expectedPosition, sizeof(float)) == 0 ? 0 : 1;
      mismatches += SameDouble(deviation[row], expectedDeviation) ? 0 : 1;
    }
  }
  AOC_CHECK(mismatches == 0);

  // The box keeps std::min's and std::max's answers: the first of two equal values (so -0 and
  // +0 stay in the order met), and never a NaN.
  constexpr double Infinity = std::numeric_limits<double>::infinity();
  aoc::PackedGeometry geometry;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double vertices[4][3] = {
    { 0.0, -0.0, 1.0 }, { -0.0, 0.0, nan }, { 2.0, -5.0, -1.0 }, { nan, 7.0, 0.5 }
  };
  double lo[3] = { Infinity, Infinity, Infinity }, hi[3] = { -Infinity, -Infinity, -Infinity };
  double sum[3] = { 0.0, 0.0, 0.0 };
  for (const auto& vertex : vertices)
  {
    geometry.Add({ aoc::DoublePair{ vertex[0], vertex[1] }, vertex[2] });
    for (int axis = 0; axis < 3; ++axis)
    {
      lo[axis] = std::min(lo[axis], vertex[axis]);
      hi[axis] = std::max(hi[axis], vertex[axis]);
      sum[axis] += vertex[axis];
    }
  }
  const double packedLo[3] = { geometry.Lo.XY[0], geometry.Lo.XY[1], geometry.Lo.Z };
  const double packedHi[3] = { geometry.Hi.XY[0], geometry.Hi.XY[1], geometry.Hi.Z };
  const double packedSum[3] = { geometry.Sum.XY[0], geometry.Sum.XY[1], geometry.Sum.Z };
  for (int axis = 0; axis < 3; ++axis)
  {
    AOC_CHECK_MSG(SameDouble(packedLo[axis], lo[axis]), "box low, axis " + std::to_string(axis));
    AOC_CHECK_MSG(SameDouble(packedHi[axis], hi[axis]), "box high, axis " + std::to_string(axis));
    AOC_CHECK_MSG(SameDouble(packedSum[axis], sum[axis]), "sum, axis " + std::to_string(axis));
  }
}

int main()
{
  TestRoundingEdgeCases();
  TestRoundingRandom();
  TestBitWidth();
  TestPositionChecksum();
  TestPackedVertexArithmetic();
  return aoctest::Finish("TestArithmetic");
}
