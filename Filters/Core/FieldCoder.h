// One floating-point array (float32 or float64, any number of components) over the frames of an
// intra period. Each component of each frame is predicted from the array's earlier
// reconstructions (previous frame, or linear extrapolation from the two before) corrected by the
// same prediction's error at the value's already-decoded neighbours (space-time prediction, as in
// Dynapack), the predictor chosen per component and frame by the bits it would cost. The residual
// is quantized under the component's absolute bound B (steps of 2B, so every value is within B),
// or, with B = 0 (lossless), taken on the floats' ordered integer representation; both go to the
// evidence-chosen models of ResidualCoder.h. Values the quantizer cannot hold within B (NaN, Inf,
// overflow) are exceptions stored bit for bit.
#ifndef AffineOctreeFieldCoder_h
#define AffineOctreeFieldCoder_h

#include "AffineOctreeCodec.h"
#include "MeshNeighbours.h"
#include "RangeCoder.h"
#include "ResidualCoder.h"

#include <cstdint>
#include <vector>

namespace aoc
{

class FieldCoder
{
public:
  /// The range (encoder) and bounds carried over from `previous` (the same array's coder before an
  /// intra frame), so a relative bound keeps measuring the range from frame 0.
  void CarryRangeFrom(const FieldCoder& previous);
  /// Encoder: widens each component's range with the frame's finite values.
  void Observe(const DataArray& input);
  /// Encoder: the absolute bound each component may be coded under in this frame (after Observe).
  std::vector<double> AllowedBounds(const DataArray& input, const ArrayBound& bound) const;
  /// Encoder: whether `previous` (the last reconstruction) holds every value of `input` within
  /// `allowed` (non-finite values bit for bit), so the frame can repeat it.
  static bool Holds(const DataArray& input,
    const DataArray& previous,
    const std::vector<double>& allowed);

  /// The largest |reconstruction - input| of each component (non-finite values are exact).
  static std::vector<double> LargestErrors(const DataArray& input, const DataArray& reconstruction);

  /// Codes `input` under `allowed`; `reconstruction` (of the same layout) receives what the
  /// decoder rebuilds. Returns the bound each component was coded under (at most `allowed`).
  void Encode(RangeEncoder& coder,
    const DataArray& input,
    const std::vector<double>& allowed,
    const MeshNeighbours& neighbours,
    DataArray& reconstruction);
  /// Decodes into `reconstruction`, whose layout and tuple count are set; throws CodecError on an
  /// invalid bound.
  void Decode(RangeDecoder& coder, const MeshNeighbours& neighbours, DataArray& reconstruction);
  /// The frame repeated the previous reconstruction.
  void Repeat();

  /// The bounds of the last coded frame, per component.
  std::vector<double> Bounds() const { return { this->Bound.begin(), this->Bound.end() }; }
  std::size_t StateBytes() const;

private:
  enum Predictor : std::uint32_t
  {
    Previous = 0,
    Extrapolated = 1,
    PreviousAndNeighbours = 2,
    ExtrapolatedAndNeighbours = 3,
  };
  static constexpr int PredictorBits = 2;

  /// Reconstructions of the two frames before, as doubles with non-finite values as 0 (so they
  /// can always serve a prediction), value after value in the array's order.
  std::vector<double> Last, BeforeLast;
  int Frames = 0;
  /// |residual| of each value in the last frame, the evidence of the same value in the next.
  std::vector<std::uint32_t> LastMagnitude;
  std::vector<double> Minimum, Maximum;
  /// Per component, the bound stored in the stream (negative: none yet).
  std::vector<float> Bound;
  ResidualModels Models;
  BitModel BoundChanged;
  BitModel HasExceptions;
  BitModel IsException;
  BitTreeModel PredictorModel{ PredictorBits };

  void BeginFrame(const DataArray& layout);
  void EndFrame(std::vector<double>&& current, std::vector<std::uint32_t>&& magnitudes);
  double Temporal(Predictor predictor, std::size_t value) const;
  Predictor Choose(const DataArray& input,
    std::uint32_t component,
    double step,
    const MeshNeighbours& neighbours) const;
};

} // namespace aoc

#endif
