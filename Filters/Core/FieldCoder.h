// One floating-point array (float32 or float64, any number of components) over the frames of an
// intra period. Each component of each frame is predicted from the array's earlier
// reconstructions (previous frame, linear extrapolation from the two before, or a linear
// recurrence over up to sixteen fitted to the frame: FieldHistory.h), or from the frame's arrays
// coded before it (ArrayCompanion.h), corrected by the
// same prediction's error at the value's already-decoded neighbours (space-time prediction, as in
// Dynapack), the predictor chosen per component and frame by the bits it would cost. The residual
// is quantized under the component's absolute bound B (steps of 2B, so every value is within B),
// or, with B = 0 (lossless), taken on the floats' ordered integer representation; both go to the
// evidence-chosen models of ResidualCoder.h. Values the quantizer cannot hold within B (NaN, Inf,
// overflow) are exceptions stored bit for bit.
#ifndef AffineOctreeFieldCoder_h
#define AffineOctreeFieldCoder_h

#include "AffineOctreeCodec.h"
#include "FieldHistory.h"
#include "MeshNeighbours.h"
#include "RangeCoder.h"
#include "RecurrenceFits.h"
#include "ResidualCoder.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace aoc
{

class FieldCoder
{
public:
  /// How the temporal prediction's errors at the value's decoded neighbours correct it.
  enum class Correction : std::uint8_t
  {
    None = 0,
    /// By their mean.
    Mean = 1,
    /// By the parallelogram rule over the point's triangles (MeshNeighbours), their mean where
    /// a point has none.
    Parallelogram = 2,
  };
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
  ///
  /// `companion` (may be empty) predicts every value of the array from this frame's arrays coded
  /// before it (ArrayCompanion.h), one value a value.
  void Encode(RangeEncoder& coder,
    const DataArray& input,
    const std::vector<double>& allowed,
    const MeshNeighbours& neighbours,
    std::vector<double> companion,
    DataArray& reconstruction);
  /// Decodes into `reconstruction`, whose layout and tuple count are set; throws CodecError on an
  /// invalid bound. `companion` gives the companion prediction (may be empty), asked once, and
  /// only if a component is predicted from it (most frames of most arrays are not).
  void Decode(RangeDecoder& coder,
    const MeshNeighbours& neighbours,
    const std::function<std::vector<double>()>& companion,
    DataArray& reconstruction);
  /// The frame repeated the previous reconstruction.
  void Repeat();

  /// The bounds of the last coded frame, per component.
  std::vector<double> Bounds() const { return { this->Bound.begin(), this->Bound.end() }; }
  std::size_t StateBytes() const;

private:
  /// What the temporal prediction extrapolates from the last frames' reconstructions.
  enum class History : std::uint32_t
  {
    Previous = 0,
    Extrapolated = 1,
    /// Weights of the last frames (an order-1 to order-16 linear recurrence) fitted to the frame
    /// by least squares, which follows vibrations: a single mode is exactly x_f = w x_f-1 - x_f-2.
    /// The weights are sent, or reused from the component's last fitted frame (a linear system's
    /// recurrence does not change over time).
    Fitted = 2,
    /// Instead of a history, the companion prediction from this frame's arrays coded before
    /// (the mean of the point's cells in the cell array of the same quantity, or the norm of the
    /// tuple in the vector array of a magnitude).
    Companion = 3,
  };
  static constexpr int HistoryBits = 2;
  /// The recurrence's order less one.
  static constexpr int OrderBits = 4;
  struct Prediction
  {
    History Temporal = History::Previous;
    Correction Spatial = Correction::None;
    std::uint32_t Order = 0;
    /// The weights are the component's last fitted ones, not sent again.
    bool Reused = false;
    /// The recurrence is over the values' SignedSquare images (FieldHistory.h).
    bool Squares = false;
    float Weights[FieldHistory::LongestOrder] = {};
  };

  /// Reconstructions of the frames before, as doubles with non-finite values as 0 (so they can
  /// always serve a prediction), value after value in the array's order.
  FieldHistory Past;
  /// The encoder's recurrence fits, each carried to the next frame.
  RecurrenceFits Fits;
  /// Per component, the last fitted prediction coded (Order 0: none yet).
  std::vector<Prediction> LastFitted;
  /// Each value's residual in the last frame (saturated), evidence for the same value's next:
  /// component after component (each a tuple after tuple, as the neighbours' are read).
  std::vector<std::int32_t> LastResidual;
  std::vector<double> Minimum, Maximum;
  /// Per component, the bound stored in the stream (negative: none yet).
  std::vector<float> Bound;
  ResidualModels Models;
  BitModel BoundChanged;
  BitModel HasExceptions;
  BitModel IsException;
  BitTreeModel HistoryModel{ HistoryBits };
  BitTreeModel OrderModel{ OrderBits };
  BitModel ReusedModel;
  BitModel SquaresModel;
  BitModel CorrectedModel;
  BitModel ParallelogramModel;

  /// This frame's companion prediction, one value a value (empty without a companion).
  std::vector<double> Companion;

  void BeginFrame(const DataArray& layout, std::vector<double>&& companion);
  /// Keeps `companion` as this frame's companion prediction if it has a value a value of the
  /// array (`values`), else none.
  void SetCompanion(std::vector<double>&& companion, std::size_t values);
  /// Keeps the frame's reconstruction and residuals for the next.
  void EndFrame(const DataArray& reconstruction, std::vector<std::int32_t>&& residuals);
  using TupleRange = FieldHistory::TupleRange;
  /// The temporal part of `prediction` for the tuples in `ranges` of `component`.
  void PredictInTime(const Prediction& prediction,
    std::uint32_t component,
    std::uint32_t components,
    const std::vector<TupleRange>& ranges,
    std::vector<double>& predictions) const;
  /// The temporal predictions worth trying on `component`, whose values are `targets` (one a
  /// tuple).
  std::vector<Prediction> TemporalCandidates(const std::vector<double>& targets,
    std::uint32_t component,
    std::uint32_t components);
  /// The recurrence of a Fitted prediction: reused or read, checked against the frames decoded.
  void DecodeFitted(RangeDecoder& coder,
    const std::string& name,
    std::uint32_t component,
    Prediction& predictor);
  /// The prediction of `component` costing the fewest bits on a sample of the tuples;
  /// `temporal` receives its temporal part at every tuple (`scratch`: a buffer it reuses).
  Prediction Choose(const DataArray& input,
    std::uint32_t component,
    double step,
    const MeshNeighbours& neighbours,
    std::vector<double>& temporal,
    std::vector<double>& scratch);
};

} // namespace aoc

#endif
