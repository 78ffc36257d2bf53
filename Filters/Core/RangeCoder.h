// Adaptive binary range coder (carry-propagating, 32-bit range, 12-bit probabilities) and the
// integer binarizations built on it. Header-only so the per-bit calls inline into the hot loops.
#ifndef AffineOctreeRangeCoder_h
#define AffineOctreeRangeCoder_h

#include "BitWidth.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoc
{

/// Probability that the next bit is 0, in 1/4096 units; adapts towards each coded bit.
struct BitModel
{
  std::uint16_t P0 = 2048;
};

constexpr int ProbabilityBits = 12;
constexpr int AdaptationShift = 5;

inline std::uint32_t ProbabilityOfZero(const BitModel& model)
{
  return model.P0;
}

inline void LearnZero(BitModel& model)
{
  model.P0 += ((1u << ProbabilityBits) - model.P0) >> AdaptationShift;
}

inline void LearnOne(BitModel& model)
{
  model.P0 -= model.P0 >> AdaptationShift;
}

/// A bit's probability as the mean of two estimates, one that follows the last few dozen bits
/// (rate 1/16) and one that averages over about a hundred (rate 1/64): the mean tracks a drifting
/// statistic as the fast one does and a steady one nearly as closely as the slow one does. Both
/// estimates of P(0), in 1/65536, share one word (fast in the high half), so that a model costs
/// what two BitModels do and learns with two shifts. Each half steps towards Top or Bottom by
/// its rate of the distance, rounded up so that a run of equal bits reaches BitModel's
/// saturation as a BitModel does, and stays between them: no half carries into the other, and
/// the mean, coded at 12 bits, keeps within 31 .. 4065 (which MaximumSymbols relies on).
struct DualRateBitModel
{
  static constexpr int FastShift = 4;
  static constexpr int SlowShift = 6;
  static constexpr std::uint32_t Top = 65055u * 0x10001u;
  static constexpr std::uint32_t Bottom = 496u * 0x10001u;

  std::uint32_t Estimates = 0x8000u * 0x10001u;

  /// Each half's step over `distance`: its rate of the half's distance, rounded up.
  static std::uint32_t Step(std::uint32_t distance)
  {
    constexpr std::uint32_t roundUp = (((1u << FastShift) - 1) << 16) | ((1u << SlowShift) - 1);
    const std::uint32_t rounded = distance + roundUp;
    return ((rounded >> FastShift) & ((0xFFFFu >> FastShift) << 16)) |
      ((rounded & 0xFFFFu) >> SlowShift);
  }
};

inline std::uint32_t ProbabilityOfZero(const DualRateBitModel& model)
{
  return ((model.Estimates >> 16) + (model.Estimates & 0xFFFFu)) >> (17 - ProbabilityBits);
}

inline void LearnZero(DualRateBitModel& model)
{
  model.Estimates += DualRateBitModel::Step(DualRateBitModel::Top - model.Estimates);
}

inline void LearnOne(DualRateBitModel& model)
{
  model.Estimates -= DualRateBitModel::Step(model.Estimates - DualRateBitModel::Bottom);
}

constexpr std::uint32_t TopValue = 1u << 24;
/// The most zero bytes a decoder of a well-formed stream reads past its end.
constexpr std::size_t MaximumOverrun = 4;

/// How much a stream of `size` bytes can hold, so that decoders refuse a declared count before
/// allocating or looping for it. A decoder starts with a range below 2^32, keeps it at least 2^24,
/// and multiplies it by 256 for each byte it reads past the 4 that fill its code register; one
/// that ends within MaximumOverrun bytes of the end has read at most `size` such bytes, so its
/// symbols narrowed the range by at most 2^(8 size + 8) in all. A modelled bit narrows it by at
/// least 4065/4096 + 31/2^24 (probabilities saturate at 4065/4096, and the bound's rounding adds
/// less than 31 to a range of at least 2^24): 0.010958 bit, 730.08 symbols a byte.
constexpr std::uint64_t MaximumSymbols(std::uint64_t size)
{
  return 731 * (size + 1);
}

class RangeEncoder
{
public:
  /// A bit on an adaptive model (BitModel or DualRateBitModel).
  template<class Model>
  void Encode(Model& model, int bit)
  {
    const std::uint32_t bound = (this->Range >> ProbabilityBits) * ProbabilityOfZero(model);
    if (bit == 0)
    {
      this->Range = bound;
      LearnZero(model);
    }
    else
    {
      this->Low += bound;
      this->Range -= bound;
      LearnOne(model);
    }
    this->Normalize();
  }

  /// Equiprobable bits, most significant first.
  void EncodeDirect(std::uint32_t value, int bits)
  {
    for (int i = bits - 1; i >= 0; --i)
    {
      this->Range >>= 1;
      if ((value >> i) & 1u)
      {
        this->Low += this->Range;
      }
      this->Normalize();
    }
  }

  /// The bytes emitted so far (a few more are pending).
  std::size_t ByteCount() const { return this->Bytes.size(); }

  /// The fewest bytes Finish() can return, whatever is coded before it: bytes are only appended,
  /// and it drops the first and at most MaximumOverrun trailing ones.
  std::size_t LeastFinishedBytes() const
  {
    return this->Bytes.size() > 1 + MaximumOverrun ? this->Bytes.size() - 1 - MaximumOverrun : 0;
  }

  /// Flushes and returns the coded bytes. The first byte this coder emits is always 0 and is
  /// dropped; the decoder reads zeros past the end, so up to MaximumOverrun trailing zeros are
  /// dropped too (a bounded count, so a decoder reading further than that knows it is lost).
  std::vector<std::uint8_t> Finish()
  {
    // Any value in [Low, Low + Range) identifies the stream; the one with the most trailing zero
    // bits lets the trimming below drop the most bytes.
    for (int bits = 32; bits > 0; --bits)
    {
      const std::uint64_t mask = (std::uint64_t{ 1 } << bits) - 1;
      const std::uint64_t candidate = (this->Low + mask) & ~mask;
      if (candidate < this->Low + this->Range)
      {
        this->Low = candidate;
        break;
      }
    }
    for (int i = 0; i < 5; ++i)
    {
      this->ShiftLow();
    }
    std::vector<std::uint8_t> bytes(this->Bytes.begin() + 1, this->Bytes.end());
    for (std::size_t trimmed = 0; trimmed < MaximumOverrun && !bytes.empty() && bytes.back() == 0;
         ++trimmed)
    {
      bytes.pop_back();
    }
    return bytes;
  }

private:
  std::uint64_t Low = 0;
  std::uint32_t Range = 0xFFFFFFFFu;
  std::uint8_t Cache = 0;
  std::uint64_t CacheSize = 1;
  std::vector<std::uint8_t> Bytes;

  void Normalize()
  {
    while (this->Range < TopValue)
    {
      this->Range <<= 8;
      this->ShiftLow();
    }
  }

  void ShiftLow()
  {
    if (static_cast<std::uint32_t>(this->Low) < 0xFF000000u || (this->Low >> 32) != 0)
    {
      const auto carry = static_cast<std::uint8_t>(this->Low >> 32);
      std::uint8_t pending = this->Cache;
      do
      {
        this->Bytes.push_back(static_cast<std::uint8_t>(pending + carry));
        pending = 0xFF;
      } while (--this->CacheSize != 0);
      this->Cache = static_cast<std::uint8_t>(this->Low >> 24);
    }
    ++this->CacheSize;
    this->Low = (this->Low & 0x00FFFFFFu) << 8;
  }
};

class RangeDecoder
{
public:
  RangeDecoder(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , End(data + size)
  {
    for (int i = 0; i < 4; ++i)
    {
      this->Code = (this->Code << 8) | this->NextByte();
    }
  }

  template<class Model>
  int Decode(Model& model)
  {
    const std::uint32_t bound = (this->Range >> ProbabilityBits) * ProbabilityOfZero(model);
    int bit;
    if (this->Code < bound)
    {
      this->Range = bound;
      LearnZero(model);
      bit = 0;
    }
    else
    {
      this->Code -= bound;
      this->Range -= bound;
      LearnOne(model);
      bit = 1;
    }
    this->Normalize();
    return bit;
  }

  std::uint32_t DecodeDirect(int bits)
  {
    std::uint32_t value = 0;
    for (int i = 0; i < bits; ++i)
    {
      this->Range >>= 1;
      std::uint32_t bit = 0;
      if (this->Code >= this->Range)
      {
        this->Code -= this->Range;
        bit = 1;
      }
      value = (value << 1) | bit;
      this->Normalize();
    }
    return value;
  }

  /// Bytes consumed beyond the end of the input (a well-formed stream stays within MaximumOverrun).
  std::size_t Overrun() const { return this->PastEnd; }
  bool IsOverrun() const { return this->PastEnd > MaximumOverrun; }

private:
  const std::uint8_t* Data;
  const std::uint8_t* End;
  std::uint32_t Code = 0;
  std::uint32_t Range = 0xFFFFFFFFu;
  std::size_t PastEnd = 0;

  std::uint32_t NextByte()
  {
    if (this->Data < this->End)
    {
      return *this->Data++;
    }
    ++this->PastEnd;
    return 0;
  }

  void Normalize()
  {
    while (this->Range < TopValue)
    {
      this->Range <<= 8;
      this->Code = (this->Code << 8) | this->NextByte();
    }
  }
};

/// An adaptive model for unsigned values of a fixed bit width, coded MSB first down a binary tree
/// (each prefix has its own probability), so any value distribution is learned exactly.
class BitTreeModel
{
public:
  explicit BitTreeModel(int bits = 0)
    : Bits(bits)
    , Nodes(std::size_t{ 1 } << bits)
  {
  }

  void Encode(RangeEncoder& coder, std::uint32_t value)
  {
    std::uint32_t node = 1;
    for (int i = this->Bits - 1; i >= 0; --i)
    {
      const int bit = (value >> i) & 1u;
      coder.Encode(this->Nodes[node], bit);
      node = (node << 1) | static_cast<std::uint32_t>(bit);
    }
  }

  std::uint32_t Decode(RangeDecoder& coder)
  {
    std::uint32_t node = 1;
    for (int i = 0; i < this->Bits; ++i)
    {
      node = (node << 1) | static_cast<std::uint32_t>(coder.Decode(this->Nodes[node]));
    }
    return node - (std::uint32_t{ 1 } << this->Bits);
  }

private:
  int Bits;
  std::vector<BitModel> Nodes;
};

/// Adaptive Exp-Golomb binarization of unsigned integers: the bit length is coded in unary with
/// one model per position, the bits below the leading one with models for the top few and direct
/// bits for the rest. Suits residuals whose magnitude spans many orders. `LengthBit` is the model
/// of the length bits (the mantissa's are BitModels).
template<class LengthBit>
struct AdaptiveGolombModelOf
{
  static constexpr int MaximumLength = 33;
  static constexpr int ModeledMantissaBits = 2;
  LengthBit Length[MaximumLength];
  BitModel Mantissa[MaximumLength][1u << ModeledMantissaBits];

  void Encode(RangeEncoder& coder, std::uint64_t value)
  {
    const std::uint64_t shifted = value + 1;
    const int length = std::max(BitWidth(shifted) - 1, 0);
    for (int i = 0; i < length; ++i)
    {
      coder.Encode(this->Length[i], 1);
    }
    if (length < MaximumLength - 1)
    {
      coder.Encode(this->Length[length], 0);
    }
    const int modelled = std::min(length, ModeledMantissaBits);
    std::uint32_t context = 1;
    for (int i = length - 1; i >= length - modelled; --i)
    {
      const int bit = static_cast<int>((shifted >> i) & 1u);
      coder.Encode(this->Mantissa[length][context], bit);
      context = (context << 1) | static_cast<std::uint32_t>(bit);
    }
    const int direct = length - modelled;
    coder.EncodeDirect(
      static_cast<std::uint32_t>(shifted & ((std::uint64_t{ 1 } << direct) - 1)), direct);
  }

  std::uint64_t Decode(RangeDecoder& coder)
  {
    int length = 0;
    while (length < MaximumLength - 1 && coder.Decode(this->Length[length]) == 1)
    {
      ++length;
    }
    const int modelled = std::min(length, ModeledMantissaBits);
    // The modelled bits' context is the leading one and the bits after it: the value so far.
    std::uint32_t context = 1;
    for (int i = 0; i < modelled; ++i)
    {
      context =
        (context << 1) | static_cast<std::uint32_t>(coder.Decode(this->Mantissa[length][context]));
    }
    const int direct = length - modelled;
    const std::uint64_t shifted = (std::uint64_t{ context } << direct) | coder.DecodeDirect(direct);
    return shifted - 1;
  }
};

using AdaptiveGolombModel = AdaptiveGolombModelOf<BitModel>;

/// Signed integers as a zero flag, a sign and an adaptive Exp-Golomb magnitude. `FlagBit` is the
/// model of the zero flag, the sign and the magnitude's length bits.
template<class FlagBit>
struct SignedIntegerModelOf
{
  FlagBit Zero;
  FlagBit Sign;
  AdaptiveGolombModelOf<FlagBit> Magnitude;

  void Encode(RangeEncoder& coder, std::int64_t value)
  {
    coder.Encode(this->Zero, value == 0 ? 0 : 1);
    if (value == 0)
    {
      return;
    }
    coder.Encode(this->Sign, value < 0 ? 1 : 0);
    const std::uint64_t magnitude =
      value < 0 ? static_cast<std::uint64_t>(-(value + 1)) : static_cast<std::uint64_t>(value - 1);
    this->Magnitude.Encode(coder, magnitude);
  }

  std::int64_t Decode(RangeDecoder& coder)
  {
    if (coder.Decode(this->Zero) == 0)
    {
      return 0;
    }
    const bool negative = coder.Decode(this->Sign) == 1;
    const std::uint64_t magnitude = this->Magnitude.Decode(coder);
    return negative ? -static_cast<std::int64_t>(magnitude) - 1
                    : static_cast<std::int64_t>(magnitude) + 1;
  }
};

using SignedIntegerModel = SignedIntegerModelOf<BitModel>;
/// The residual streams' integers (ResidualModels), whose sparse size classes a single-rate
/// model learns too slowly and whose busy ones it follows too nervously.
using ResidualIntegerModel = SignedIntegerModelOf<DualRateBitModel>;

} // namespace aoc

#endif
