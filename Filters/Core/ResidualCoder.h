// Integer residuals of a prediction, entropy coded with adaptive contexts. The caller tells the
// coder what it already knows about a residual's likely size (the magnitudes of residuals coded
// just before it nearby, in space and in time), and the coder keeps separate statistics per size
// class, so a vertex in a calm region and one in a turbulent region are coded with models learnt
// on their own kind. Each residual is binarized as a zero flag, a sign and an exponent/mantissa
// magnitude (adaptive Exp-Golomb), which handles the few-step residuals of a lossy bound and the
// thousands-of-ulps residuals of a lossless one alike.
//
// Positions use it today (the predictive mode's corrections, tight bounds and lossless); float
// fields are meant to use it the same way. Lossless residuals are differences of the floats'
// ordered integer representation (Lindstrom & Isenburg's fpzip idea): any float, denormals, -0.0,
// infinities included, is rebuilt bit for bit.
#ifndef AffineOctreeResidualCoder_h
#define AffineOctreeResidualCoder_h

#include "BitWidth.h"
#include "RangeCoder.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace aoc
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

// Inline, as the rest of the coder: a lossless frame converts every coordinate both ways, and
// the calls cost more than the conversions.

/// A monotonic bijection between float32 bit patterns and the integers [-2^31, 2^31): larger
/// floats map to larger integers, -0.0 to -1 just below +0.0 at 0, so the difference of two
/// floats' images counts the representable floats between them.
inline std::int64_t OrderedFromFloat(float value)
{
  return OrderedFrom<std::uint32_t>(value);
}

/// The inverse of OrderedFromFloat; integers outside its range wrap modulo 2^32 (a corrupt stream
/// then decodes to some float rather than to undefined behaviour).
inline float FloatFromOrdered(std::int64_t ordered)
{
  const std::int64_t wrapped =
    ((ordered + (std::int64_t{ 1 } << 31)) & 0xFFFFFFFF) - (std::int64_t{ 1 } << 31);
  const std::uint32_t bits = wrapped < 0 ? (0x80000000u | static_cast<std::uint32_t>(-1 - wrapped))
                                         : static_cast<std::uint32_t>(wrapped);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

/// The same bijection for float64 bit patterns and the integers [-2^63, 2^63).
inline std::int64_t OrderedFromDouble(double value)
{
  return OrderedFrom<std::uint64_t>(value);
}

inline double DoubleFromOrdered(std::int64_t ordered)
{
  const std::uint64_t bits = ordered < 0
    ? (0x8000000000000000ull | static_cast<std::uint64_t>(-1 - ordered))
    : static_cast<std::uint64_t>(ordered);
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

/// What both sides know about a residual before it is coded: the sum of the magnitudes of the
/// related residuals already coded, and how many there were.
struct ResidualEvidence
{
  std::uint64_t MagnitudeSum = 0;
  std::uint32_t Count = 0;

  void Add(std::int64_t residual)
  {
    this->MagnitudeSum += static_cast<std::uint64_t>(residual < 0 ? -residual : residual);
    ++this->Count;
  }
};

/// Adaptive models of one residual stream, one set per size class of the evidence.
class ResidualModels
{
public:
  /// Half-octave classes of the evidence's mean magnitude, from 0 up to beyond 2^32 (lossless
  /// residuals), plus one for "no evidence".
  static constexpr int Classes = 72;

  void Encode(RangeEncoder& coder, std::int64_t residual, const ResidualEvidence& evidence)
  {
    this->EncodeInClass(coder, residual, ClassOf(evidence));
  }

  /// Encode and Decode with the evidence's class (ClassOf) taken beforehand, by a caller that
  /// knows it already or keeps it (a decoder copying its models class by class:
  /// StaleResidualClasses.h).
  void EncodeInClass(RangeEncoder& coder, std::int64_t residual, int sizeClass)
  {
    this->Models[sizeClass].Encode(coder, residual);
  }

  std::int64_t Decode(RangeDecoder& coder, const ResidualEvidence& evidence)
  {
    return this->DecodeInClass(coder, ClassOf(evidence));
  }

  std::int64_t DecodeInClass(RangeDecoder& coder, int sizeClass)
  {
    return this->Models[sizeClass].Decode(coder);
  }

  /// Makes the models of one size class those of `source`.
  void CopyClass(const ResidualModels& source, int sizeClass)
  {
    this->Models[sizeClass] = source.Models[sizeClass];
  }

  /// Any 64-bit residual: those beyond the models' 33-bit reach (lossless float64 and 64-bit
  /// integer residuals) are an escape symbol followed by their 64 bits.
  void EncodeWide(RangeEncoder& coder, std::int64_t residual, const ResidualEvidence& evidence)
  {
    if (residual >= -WideEscape && residual < WideEscape)
    {
      this->Encode(coder, residual, evidence);
      return;
    }
    this->Encode(coder, WideEscape, evidence);
    const auto bits = static_cast<std::uint64_t>(residual);
    coder.EncodeDirect(static_cast<std::uint32_t>(bits >> 32), 32);
    coder.EncodeDirect(static_cast<std::uint32_t>(bits), 32);
  }

  std::int64_t DecodeWide(RangeDecoder& coder, const ResidualEvidence& evidence)
  {
    const std::int64_t residual = this->Decode(coder, evidence);
    if (residual != WideEscape)
    {
      return residual;
    }
    const std::uint64_t high = coder.DecodeDirect(32);
    return static_cast<std::int64_t>((high << 32) | coder.DecodeDirect(32));
  }

  /// The class of the evidence: integer arithmetic only, so every machine picks the same.
  static int ClassOf(const ResidualEvidence& evidence)
  {
    if (evidence.Count == 0)
    {
      return Classes - 1;
    }
    // Four times the mean, so that means of a quarter and a half get classes of their own; its
    // half octave found by comparing 4 S against n shifted, not by dividing (the coder asks this
    // of every residual, and a division costs more than the rest of the class together). The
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

private:
  static constexpr std::int64_t WideEscape = std::int64_t{ 1 } << 32;
  ResidualIntegerModel Models[Classes];
};

} // namespace aoc

#endif
