// Integer, bit and string arrays over the frames of an intra period, lossless. Integers (bits as
// 0/1 bytes) are predicted per component and frame by whichever costs fewest bits: nothing, the
// tuple before, the same value in the previous frame, or the previous frame's value moved by the
// change of the tuple before (a renumbering or a shifted counter costs almost nothing); the
// residual, wrapped to the type's width, goes to the evidence-chosen models of ResidualCoder.h.
// Strings are coded as "same as in the previous frame" or as their bytes.
#ifndef AffineOctreeExactArrayCoder_h
#define AffineOctreeExactArrayCoder_h

#include "AffineOctreeCodec.h"
#include "RangeCoder.h"
#include "ResidualCoder.h"

#include <cstdint>
#include <vector>

namespace aoc
{

class ExactArrayCoder
{
public:
  /// Codes `input`, which decodes exactly as it is.
  void Encode(RangeEncoder& coder, const DataArray& input);
  /// Decodes into `reconstruction`, whose layout and tuple count are set (and whose Values, or
  /// Strings, are sized for them).
  void Decode(RangeDecoder& coder, DataArray& reconstruction, std::uint64_t maximumSymbols);
  std::size_t StateBytes() const;

private:
  enum Predictor : std::uint32_t
  {
    None = 0,
    TupleBefore = 1,
    LastFrame = 2,
    LastFrameMoved = 3,
  };
  static constexpr int PredictorBits = 2;

  /// The last frame's values as 64-bit integers (sign- or zero-extended), or its strings.
  std::vector<std::int64_t> Last;
  std::vector<std::string> LastStrings;
  bool HasLast = false;
  ResidualModels Models;
  BitTreeModel PredictorModel{ PredictorBits };
  BitModel SameString;
  AdaptiveGolombModel StringLength;
  BitTreeModel StringByte{ 8 };

  std::int64_t Predict(Predictor predictor,
    const std::vector<std::int64_t>& current,
    std::size_t index,
    std::uint32_t components) const;
  void EncodeStrings(RangeEncoder& coder, const DataArray& input);
  void DecodeStrings(RangeDecoder& coder, DataArray& reconstruction, std::uint64_t maximumSymbols);
};

} // namespace aoc

#endif
