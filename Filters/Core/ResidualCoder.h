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

#include "RangeCoder.h"

#include <cstdint>

namespace aoc
{

/// A monotonic bijection between float32 bit patterns and the integers [-2^31, 2^31): larger
/// floats map to larger integers, -0.0 to -1 just below +0.0 at 0, so the difference of two
/// floats' images counts the representable floats between them.
std::int64_t OrderedFromFloat(float value);
/// The inverse of OrderedFromFloat; integers outside its range wrap modulo 2^32 (a corrupt stream
/// then decodes to some float rather than to undefined behaviour).
float FloatFromOrdered(std::int64_t ordered);

/// The same bijection for float64 bit patterns and the integers [-2^63, 2^63).
std::int64_t OrderedFromDouble(double value);
double DoubleFromOrdered(std::int64_t ordered);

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
  static int ClassOf(const ResidualEvidence& evidence);

private:
  static constexpr std::int64_t WideEscape = std::int64_t{ 1 } << 32;
  ResidualIntegerModel Models[Classes];
};

} // namespace aoc

#endif
