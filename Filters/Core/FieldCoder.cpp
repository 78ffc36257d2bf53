#include "FieldCoder.h"

#include "FloatValues.h"
#include "ModeCoder.h"
#include "Quantizer.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

namespace aoc
{

namespace
{
/// A stored bound only grows when the allowed one has grown by more than this fraction, so a
/// range that widens frame after frame does not cost a bound a frame.
constexpr double BoundGrowth = 1.0 / 32.0;
/// Quantized residuals beyond this are exceptions (they would not fit the models anyway).
constexpr double LargestStep = 2147483647.0;
/// The predictor choice estimates the bits of every this-many-th tuple only.
constexpr std::size_t ChoiceStride = 4;
constexpr std::size_t SampleBlock = 256;
/// The temporal candidates are first ranked on every this-many-th block, and only this many
/// ranked again on the choice's sample: the plate's file 0.9% smaller at REL 1e-3 and 0.01%
/// larger at 1e-5, the beam's the same, for about a third of the choice's predictions.
constexpr std::size_t ScreeningStride = 16;
constexpr std::size_t Finalists = 4;
/// The recurrences are fitted on every this-many-th tuple (spread over the whole array: the
/// weights of a vibration are global).
constexpr std::size_t FitSpacing = 4;
/// The recurrence orders the predictor choice fits (one to eight modes).
constexpr std::uint32_t FittedOrders[] = { 3, 4, 6, 8, 12, 16 };
/// Bits a fitted recurrence adds to a frame's component besides its residuals (order, weights).
constexpr double WeightBits = 32.0;
/// Integers held in doubles below this add exactly, in any order.
constexpr double ExactIntegers = 9007199254740992.0;

/// The bits the predictor choice estimates over part of its sample, and the tuples it covers.
struct SampleCost
{
  double Bits = 0.0;
  std::size_t Costed = 0;
};

/// std::ilogb of a nonzero `value`, from its exponent bits: the choice asks it once a sample and
/// candidate, where the library call costs as much as the rest of the estimate. Subnormal,
/// infinite and NaN values, whose exponent field does not hold it, go to the library.
int BinaryExponent(double value)
{
  std::uint64_t bits;
  std::memcpy(&bits, &value, 8);
  const int field = static_cast<int>((bits >> 52) & 0x7ff);
  return field == 0 || field == 0x7ff ? std::ilogb(value) : field - 1023;
}

/// What `value` becomes once stored in the array's type.
double Stored(const DataArray& array, double value)
{
  return IsFloat32(array) ? static_cast<double>(static_cast<float>(value)) : value;
}

std::int64_t OrderedAt(const DataArray& array, std::size_t index)
{
  if (IsFloat32(array))
  {
    float value;
    std::memcpy(&value, array.Values.data() + 4 * index, 4);
    return OrderedFromFloat(value);
  }
  double value;
  std::memcpy(&value, array.Values.data() + 8 * index, 8);
  return OrderedFromDouble(value);
}

std::int64_t OrderedOfPrediction(const DataArray& array, double prediction)
{
  return IsFloat32(array) ? OrderedFromFloat(static_cast<float>(prediction))
                          : OrderedFromDouble(prediction);
}

void SetOrdered(DataArray& array, std::size_t index, std::int64_t ordered)
{
  if (IsFloat32(array))
  {
    const float value = FloatFromOrdered(ordered);
    std::memcpy(array.Values.data() + 4 * index, &value, 4);
  }
  else
  {
    const double value = DoubleFromOrdered(ordered);
    std::memcpy(array.Values.data() + 8 * index, &value, 8);
  }
}

/// The residual between two ordered integers of the array's width, wrapped into that width.
std::int64_t OrderedResidual(const DataArray& array, std::int64_t value, std::int64_t prediction)
{
  const std::uint64_t difference =
    static_cast<std::uint64_t>(value) - static_cast<std::uint64_t>(prediction);
  if (IsFloat32(array))
  {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(difference));
  }
  return static_cast<std::int64_t>(difference);
}

std::int64_t AddOrdered(std::int64_t prediction, std::int64_t residual)
{
  return static_cast<std::int64_t>(
    static_cast<std::uint64_t>(prediction) + static_cast<std::uint64_t>(residual));
}

/// A residual as the evidence keeps it: saturated to 32 bits.
std::int32_t Saturated(std::int64_t residual)
{
  return static_cast<std::int32_t>(std::clamp<std::int64_t>(residual,
    std::numeric_limits<std::int32_t>::min() + 1,
    std::numeric_limits<std::int32_t>::max()));
}

/// The largest float32 not above `bound` (bounds are stored as float32, and may only shrink).
float StorableBound(double bound)
{
  if (bound >= static_cast<double>(FLT_MAX))
  {
    return FLT_MAX;
  }
  float stored = static_cast<float>(bound);
  if (static_cast<double>(stored) > bound)
  {
    stored = std::nextafter(stored, 0.0f);
  }
  return stored;
}

/// Whether the predictor choice, sampling the first of every `stride` blocks of SampleBlock
/// tuples, samples `tuple` (whole blocks, so that the samples' neighbours are mostly samples too).
bool IsSampled(std::size_t tuple, std::size_t stride)
{
  return (tuple / SampleBlock) % stride == 0;
}

/// The tuples IsSampled at `stride` and not at `excluded` (0: none excluded), as ranges.
std::vector<FieldHistory::TupleRange> SampledRanges(std::size_t tuples,
  std::size_t stride,
  std::size_t excluded = 0)
{
  std::vector<FieldHistory::TupleRange> ranges;
  for (std::size_t first = 0; first < tuples; first += SampleBlock * stride)
  {
    if (excluded == 0 || !IsSampled(first, excluded))
    {
      ranges.emplace_back(first, std::min(first + SampleBlock, tuples));
    }
  }
  return ranges;
}

/// The tuples of [0, tuples) outside the ascending, disjoint `ranges`.
std::vector<FieldHistory::TupleRange> Complement(
  const std::vector<FieldHistory::TupleRange>& ranges,
  std::size_t tuples)
{
  std::vector<FieldHistory::TupleRange> rest;
  std::size_t next = 0;
  for (const FieldHistory::TupleRange& range : ranges)
  {
    if (range.first > next)
    {
      rest.emplace_back(next, range.first);
    }
    next = range.second;
  }
  if (next < tuples)
  {
    rest.emplace_back(next, tuples);
  }
  return rest;
}

/// One pass over one component, shared by the encoder, the decoder and the predictor choice:
/// `visit` (tuple, its prediction) returns the value's reconstruction. `temporal` holds each
/// tuple's temporal prediction, and `errors` each tuple's temporal error (reconstruction less
/// `temporal`): the pass writes the visited tuples' (a correction reads its neighbours' there,
/// one load each rather than the value's and the prediction's), the choice fills the others'
/// beforehand (without a correction, they are neither read nor written, and may be empty). The
/// choice samples the tuples IsSampled at `stride`.
template<class Visit>
void PredictComponent(FieldCoder::Correction spatial,
  const MeshNeighbours& neighbours,
  const std::vector<double>& temporal,
  std::vector<double>& errors,
  const Visit& visit,
  std::size_t stride = 1)
{
  const bool parallelograms =
    spatial == FieldCoder::Correction::Parallelogram && neighbours.HasParallelograms();
  const std::size_t tuples = neighbours.Tuples();
  // Block after block of the sampled ones (IsSampled), rather than every tuple asked.
  for (std::size_t block = 0; block < tuples; block += SampleBlock * stride)
  {
    const std::size_t blockEnd = std::min(block + SampleBlock, tuples);
    for (std::size_t tuple = block; tuple < blockEnd; ++tuple)
    {
      double prediction = temporal[tuple];
      const std::uint32_t first = parallelograms ? neighbours.ParallelogramOffsets[tuple] : 0;
      const std::uint32_t last = parallelograms ? neighbours.ParallelogramOffsets[tuple + 1] : 0;
      if (last > first)
      {
        double correction = 0.0;
        for (std::uint32_t k = first; k < last; ++k)
        {
          const std::uint32_t* corners = &neighbours.Parallelograms[3 * std::size_t{ k }];
          correction += errors[corners[0]] + errors[corners[1]] - errors[corners[2]];
        }
        prediction += correction / static_cast<double>(last - first);
      }
      else if (spatial != FieldCoder::Correction::None)
      {
        const std::uint32_t begin = neighbours.Offsets[tuple], end = neighbours.Offsets[tuple + 1];
        if (end > begin)
        {
          double correction = 0.0;
          for (std::uint32_t k = begin; k < end; ++k)
          {
            correction += errors[neighbours.Ids[k]];
          }
          prediction += correction / static_cast<double>(end - begin);
        }
      }
      const double reconstruction = visit(tuple, Finite(prediction));
      if (spatial != FieldCoder::Correction::None)
      {
        errors[tuple] = reconstruction - temporal[tuple];
      }
    }
  }
}

/// A PredictComponent visit that codes the values of `component` with `code` (tuple, index of
/// the value, its prediction; returns the reconstruction), `components` a tuple.
template<class Code>
auto OfComponent(std::uint32_t component, std::uint32_t components, const Code& code)
{
  return [component, components, &code](std::size_t tuple, double prediction)
  { return code(tuple, tuple * components + component, prediction); };
}

/// Adds to `sums` (to 0.0 when `Fresh`: the first frames of a sum) the tuples [first, first +
/// count) of the `Count` frames `frames` times `weights`, frame after frame: each sum is kept in a
/// register across the frames of a pass instead of stored after each.
template<std::uint32_t Count, bool Fresh, class Value, class Image>
void AddWeightedFrames(double* sums,
  std::size_t count,
  const Value* const* frames,
  std::size_t first,
  const float* weights,
  const Image& image)
{
  double weight[Count];
  const Value* past[Count];
  for (std::uint32_t j = 0; j < Count; ++j)
  {
    weight[j] = weights[j];
    past[j] = frames[j] + first;
  }
  for (std::size_t t = 0; t < count; ++t)
  {
    double sum = Fresh ? 0.0 : sums[t];
    for (std::uint32_t j = 0; j < Count; ++j)
    {
      sum = sum + weight[j] * image(past[j][t]);
    }
    sums[t] = sum;
  }
}

/// What is known about a residual before it is coded: the evidence that picks its models, and
/// the sign its neighbours' residuals lean to.
struct ResidualContext
{
  ResidualEvidence Evidence;
  std::int64_t Lean = 0;

  /// The residual with its sign turned so that leaning with the neighbours reads as positive
  /// (an involution), so the sign models learn how often a residual follows its neighbours'.
  std::int64_t Oriented(std::int64_t residual) const
  {
    return this->Lean < 0 ? static_cast<std::int64_t>(0 - static_cast<std::uint64_t>(residual))
                          : residual;
  }
};

/// |residual| of a saturated residual (Saturated: above the int32 minimum).
std::uint32_t Magnitude(std::int32_t residual)
{
  return residual < 0 ? 0u - static_cast<std::uint32_t>(residual)
                      : static_cast<std::uint32_t>(residual);
}

/// The context of the value at `tuple` from its neighbours' residuals in this frame (`residuals`,
/// the component's, one a tuple, and their Magnitude in `magnitudes`: the sums load them rather
/// than take each absolute value) and the value's in the last (`lastResiduals`, null: none).
ResidualContext ContextOf(std::size_t tuple,
  const MeshNeighbours& neighbours,
  const std::int32_t* residuals,
  const std::uint32_t* magnitudes,
  const std::int32_t* lastResiduals)
{
  // ResidualEvidence::Add's sums, taken in locals: every value of every frame asks this.
  const std::uint32_t begin = neighbours.Offsets[tuple], end = neighbours.Offsets[tuple + 1];
  std::uint64_t magnitudeSum = 0;
  std::int64_t lean = 0;
  for (std::uint32_t k = begin; k < end; ++k)
  {
    const std::uint32_t neighbour = neighbours.Ids[k];
    magnitudeSum += magnitudes[neighbour];
    lean += residuals[neighbour];
  }
  ResidualContext context;
  context.Evidence.MagnitudeSum = magnitudeSum;
  context.Evidence.Count = end - begin;
  context.Lean = lean;
  if (lastResiduals != nullptr)
  {
    context.Evidence.Add(lastResiduals[tuple]);
  }
  return context;
}
}

void FieldCoder::CarryRangeFrom(const FieldCoder& previous)
{
  this->Minimum = previous.Minimum;
  this->Maximum = previous.Maximum;
}

void FieldCoder::Observe(const DataArray& input)
{
  this->Minimum.resize(input.Components, std::numeric_limits<double>::infinity());
  this->Maximum.resize(input.Components, -std::numeric_limits<double>::infinity());
  // Component after component, each over the tuples in order (the same comparisons as value
  // after value), its range in locals.
  WithFloatValues(input,
    [&](const auto& valueAt)
    {
      for (std::uint32_t component = 0; component < input.Components; ++component)
      {
        double minimum = this->Minimum[component], maximum = this->Maximum[component];
        for (std::size_t i = component; i < input.Tuples * input.Components; i += input.Components)
        {
          const double value = valueAt(i);
          if (std::isfinite(value))
          {
            minimum = std::min(minimum, value);
            maximum = std::max(maximum, value);
          }
        }
        this->Minimum[component] = minimum;
        this->Maximum[component] = maximum;
      }
    });
}

std::vector<double> FieldCoder::AllowedBounds(const DataArray& input, const ArrayBound& bound) const
{
  std::vector<double> allowed(input.Components, 0.0);
  for (std::uint32_t c = 0; c < input.Components; ++c)
  {
    if (bound.Type == ArrayBound::Kind::Absolute)
    {
      allowed[c] = bound.Value;
    }
    else if (bound.Type == ArrayBound::Kind::Relative && c < this->Minimum.size() &&
      this->Maximum[c] > this->Minimum[c])
    {
      allowed[c] = bound.Value * (this->Maximum[c] - this->Minimum[c]);
    }
  }
  return allowed;
}

bool FieldCoder::Holds(const DataArray& input,
  const DataArray& previous,
  const std::vector<double>& allowed)
{
  if (!previous.SameLayout(input) || previous.Tuples != input.Tuples)
  {
    return false;
  }
  const std::size_t values = input.Tuples * input.Components;
  for (std::size_t i = 0; i < values; ++i)
  {
    const double value = FloatValueAt(input, i), kept = FloatValueAt(previous, i);
    const double bound = allowed[i % input.Components];
    if (bound > 0.0 && std::isfinite(value) && std::isfinite(kept))
    {
      if (!(std::fabs(kept - value) <= bound))
      {
        return false;
      }
    }
    else if (OrderedAt(input, i) != OrderedAt(previous, i))
    {
      return false;
    }
  }
  return true;
}

std::vector<double> FieldCoder::LargestErrors(const DataArray& input,
  const DataArray& reconstruction)
{
  std::vector<double> largest(input.Components, 0.0);
  // As Observe: component after component, in locals.
  WithFloatValues(input,
    [&](const auto& inputAt)
    {
      WithFloatValues(reconstruction,
        [&](const auto& reconstructionAt)
        {
          for (std::uint32_t component = 0; component < input.Components; ++component)
          {
            double componentLargest = 0.0;
            for (std::size_t i = component; i < input.Tuples * input.Components;
                 i += input.Components)
            {
              const double error = std::fabs(reconstructionAt(i) - inputAt(i));
              if (std::isfinite(error))
              {
                componentLargest = std::max(componentLargest, error);
              }
            }
            largest[component] = componentLargest;
          }
        });
    });
  return largest;
}

void FieldCoder::BeginFrame(const DataArray& layout, std::vector<double>&& companion)
{
  const std::size_t values = layout.Tuples * layout.Components;
  this->SetCompanion(std::move(companion), values);
  if (this->Past.Values() != values)
  {
    // A field array whose tuple count changed has no earlier frame to predict from.
    this->Past.Reset(layout.Tuples, layout.Components, IsFloat32(layout));
    this->LastResidual.assign(values, 0);
    this->LastFitted.clear();
  }
  this->LastFitted.resize(layout.Components);
  this->Bound.resize(layout.Components, -1.0f);
}

void FieldCoder::SetCompanion(std::vector<double>&& companion, std::size_t values)
{
  this->Companion = companion.size() == values ? std::move(companion) : std::vector<double>();
}

void FieldCoder::EndFrame(const DataArray& reconstruction, std::vector<std::int32_t>&& residuals)
{
  // What the passes rebuilt, with non-finite values (kept bit for bit) as 0.
  WithFloatValues(reconstruction,
    [&](const auto& valueAt)
    { this->Past.PushValues([&](std::size_t i) { return Finite(valueAt(i)); }); });
  this->LastResidual = std::move(residuals);
  // Only this frame's arrays predict it.
  this->Companion = std::vector<double>();
}

void FieldCoder::Repeat()
{
  this->Past.Repeat();
  std::fill(this->LastResidual.begin(), this->LastResidual.end(), 0);
}

void FieldCoder::PredictInTime(const Prediction& prediction,
  std::uint32_t component,
  std::uint32_t components,
  const std::vector<TupleRange>& ranges,
  std::vector<double>& predictions) const
{
  // Each prediction reads the kept frames at the tuples' values of the component, the companion
  // at the tuples' values of the array.
  const auto forEach = [&](const auto& predict)
  {
    for (const TupleRange& range : ranges)
    {
      for (std::size_t tuple = range.first; tuple < range.second; ++tuple)
      {
        predict(tuple, tuple * components + component);
      }
    }
  };
  if (prediction.Temporal == History::Companion)
  {
    forEach([&](std::size_t tuple, std::size_t i) { predictions[tuple] = this->Companion[i]; });
    return;
  }
  const bool extrapolated =
    prediction.Temporal == History::Extrapolated && this->Past.Frames() >= 2;
  const bool fitted = prediction.Temporal == History::Fitted;
  const std::uint32_t order = fitted ? prediction.Order : extrapolated ? 2 : 1;
  this->Past.WithFrames(order,
    component,
    [&](const auto* frames)
    {
      if (extrapolated)
      {
        forEach([&](std::size_t tuple, std::size_t)
          { predictions[tuple] = 2.0 * frames[0][tuple] - static_cast<double>(frames[1][tuple]); });
      }
      else if (fitted)
      {
        // Frame after frame over the tuples rather than tuple after tuple over the frames, a
        // few frames a pass: each sum adds the same terms in the same order (the same bits), in
        // loops that vectorize over contiguous values.
        const auto accumulate = [&](const auto& image)
        {
          for (const TupleRange& range : ranges)
          {
            double* sums = predictions.data() + range.first;
            const std::size_t count = range.second - range.first;
            std::uint32_t k = 0;
            const auto add = [&](auto frameCount)
            {
              constexpr std::uint32_t added = decltype(frameCount)::value;
              if (k == 0)
              {
                AddWeightedFrames<added, true>(
                  sums, count, frames, range.first, prediction.Weights, image);
              }
              else
              {
                AddWeightedFrames<added, false>(
                  sums, count, frames + k, range.first, prediction.Weights + k, image);
              }
              k += added;
            };
            while (k + 4 <= order)
            {
              add(std::integral_constant<std::uint32_t, 4>());
            }
            if (k + 2 <= order)
            {
              add(std::integral_constant<std::uint32_t, 2>());
            }
            if (k < order)
            {
              add(std::integral_constant<std::uint32_t, 1>());
            }
          }
        };
        if (prediction.Squares)
        {
          accumulate([](double value) { return SignedSquare(value); });
          for (const TupleRange& range : ranges)
          {
            std::transform(predictions.data() + range.first,
              predictions.data() + range.second,
              predictions.data() + range.first,
              SignedRoot);
          }
        }
        else
        {
          accumulate([](double value) { return value; });
        }
      }
      else
      {
        forEach([&](std::size_t tuple, std::size_t) { predictions[tuple] = frames[0][tuple]; });
      }
    });
}

std::vector<FieldCoder::Prediction> FieldCoder::TemporalCandidates(
  const std::vector<double>& targets,
  std::uint32_t component,
  std::uint32_t components)
{
  std::vector<Prediction> candidates(1);
  if (this->Past.Frames() >= 2)
  {
    candidates.emplace_back().Temporal = History::Extrapolated;
  }
  std::uint32_t longest = 0;
  for (const std::uint32_t order : FittedOrders)
  {
    if (order <= this->Past.Frames())
    {
      longest = order;
    }
  }
  // Squares serve quantities that are never negative (a stress, an energy, a magnitude): a
  // component that went below zero is not tried on them.
  const bool nonNegative = component < this->Minimum.size() && this->Minimum[component] >= 0.0;
  for (const bool squares : { false, true })
  {
    if (squares && !nonNegative)
    {
      continue;
    }
    const FieldHistory::NormalEquations equations = longest > 0
      ? this->Fits.Fit(this->Past, longest, component, targets, FitSpacing, squares)
      : FieldHistory::NormalEquations();
    for (const std::uint32_t order : FittedOrders)
    {
      Prediction fitted;
      fitted.Temporal = History::Fitted;
      fitted.Order = order;
      fitted.Squares = squares;
      if (order <= longest && equations.Solve(order, fitted.Weights))
      {
        candidates.push_back(fitted);
      }
    }
  }
  const Prediction& last = this->LastFitted[component];
  if (last.Order > 0 && last.Order <= this->Past.Frames())
  {
    // The recurrence alone: the neighbours' correction is chosen afresh.
    candidates.push_back(last);
    candidates.back().Reused = true;
    candidates.back().Spatial = Correction::None;
  }
  if (!this->Companion.empty())
  {
    candidates.emplace_back().Temporal = History::Companion;
  }
  return candidates;
}

FieldCoder::Prediction FieldCoder::Choose(const DataArray& input,
  std::uint32_t component,
  double step,
  const MeshNeighbours& neighbours,
  std::vector<double>& temporal,
  std::vector<double>& scratch)
{
  // The predictors are ranked by the bits they would cost on a sample of the tuples: first every
  // temporal prediction, then the neighbours' corrections of the best one. The values are the
  // component's alone (one a tuple), and the neighbours a sample does not reach keep their
  // inputs: the estimate only has to rank the predictors.
  const std::size_t tuples = neighbours.Tuples();
  const std::uint32_t components = input.Components;
  std::vector<double> targets(tuples), inputs(tuples);
  WithFloatValues(input,
    [&](const auto& valueAt)
    {
      for (std::size_t tuple = 0; tuple < tuples; ++tuple)
      {
        targets[tuple] = valueAt(tuple * components + component);
        inputs[tuple] = Finite(targets[tuple]);
      }
    });
  // The bits a value's residual would cost, and (in `rebuilt`) the value the coder would rebuild.
  const auto estimate = [&](std::size_t tuple, double prediction, double& rebuilt)
  {
    const double value = inputs[tuple];
    if (step == 0.0)
    {
      rebuilt = value;
      const std::size_t i = tuple * components + component;
      return std::log2(1.0 +
        std::fabs(static_cast<double>(
          OrderedResidual(input, OrderedAt(input, i), OrderedOfPrediction(input, prediction)))));
    }
    // Closed loop, as the coder will quantize: the neighbours' quantization noise is what sets a
    // correction's worth at coarse bounds.
    // An Exp-Golomb code's length: the bit length twice, from the exponent (no logarithm).
    const double steps = RoundHalfToEven((value - prediction) / step);
    rebuilt = prediction + steps * step;
    return steps == 0.0 ? 0.0 : 3.0 + 2.0 * BinaryExponent(steps);
  };
  // `bits` summed over `costed` samples.
  const auto totalCost = [&](const Prediction& candidate, double bits, std::size_t costed)
  {
    const double all =
      costed > 0 ? bits * static_cast<double>(tuples) / static_cast<double>(costed) : 0.0;
    return all + (candidate.Reused ? 0.0 : WeightBits * candidate.Order);
  };

  temporal.resize(tuples);
  scratch.resize(tuples);
  // Each candidate is predicted into `scratch`, and the best so far swapped into `temporal`.
  const auto temporalBits = [&](const Prediction& candidate, const std::vector<TupleRange>& ranges)
  {
    this->PredictInTime(candidate, component, components, ranges, scratch);
    SampleCost cost;
    for (const TupleRange& range : ranges)
    {
      for (std::size_t tuple = range.first; tuple < range.second; ++tuple)
      {
        double rebuilt;
        cost.Bits += estimate(tuple, Finite(scratch[tuple]), rebuilt);
      }
      cost.Costed += range.second - range.first;
    }
    return cost;
  };
  std::vector<Prediction> candidates = this->TemporalCandidates(targets, component, components);
  const std::vector<TupleRange> sampled = SampledRanges(tuples, ChoiceStride);
  // The sample a candidate is costed on below, and what it costed before on the rest of the
  // choice's sample.
  std::vector<TupleRange> costedRanges = sampled;
  std::vector<SampleCost> screening(candidates.size());
  if (candidates.size() > Finalists)
  {
    // Screened on a sparser sample first (the same one when the array has few tuples): ties
    // keep the candidates' order, so the choice is the full ranking's whenever the winner is a
    // finalist.
    const std::vector<TupleRange> screened = SampledRanges(tuples, ScreeningStride);
    std::vector<SampleCost> costs;
    std::vector<std::pair<double, std::size_t>> ranked;
    for (std::size_t k = 0; k < candidates.size(); ++k)
    {
      costs.push_back(temporalBits(candidates[k], screened));
      ranked.emplace_back(totalCost(candidates[k], costs.back().Bits, costs.back().Costed), k);
    }
    std::sort(ranked.begin(), ranked.end());
    std::vector<Prediction> finalists;
    screening.assign(Finalists, SampleCost());
    for (std::size_t k = 0; k < Finalists; ++k)
    {
      finalists.push_back(candidates[ranked[k].second]);
      if (step > 0.0)
      {
        screening[k] = costs[ranked[k].second];
      }
    }
    candidates = std::move(finalists);
    if (step > 0.0)
    {
      // A quantized estimate is an integer (of at least 3 bits, or 0): below 2^53 its sums are
      // exact in any order, so the screened blocks' sums (among the choice's sample, the
      // strides being multiples) are the full sample's part. The lossless estimates are
      // logarithms, summed in sample order.
      costedRanges = SampledRanges(tuples, ChoiceStride, ScreeningStride);
    }
  }
  Prediction best;
  double bestCost = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < candidates.size(); ++k)
  {
    const Prediction& candidate = candidates[k];
    SampleCost cost = temporalBits(candidate, costedRanges);
    cost.Bits += screening[k].Bits;
    cost.Costed += screening[k].Costed;
    if (!(cost.Bits < ExactIntegers))
    {
      cost = temporalBits(candidate, sampled);
    }
    const double candidateCost = totalCost(candidate, cost.Bits, cost.Costed);
    if (candidateCost < bestCost)
    {
      bestCost = candidateCost;
      best = candidate;
      temporal.swap(scratch);
    }
  }
  // The corrections reach the samples' neighbours: the best prediction at every tuple, the
  // costed ones as ranked (a tuple's prediction does not depend on the ranges asked).
  const std::vector<TupleRange> rest = bestCost < std::numeric_limits<double>::infinity()
    ? Complement(costedRanges, tuples)
    : std::vector<TupleRange>{ { 0, tuples } };
  this->PredictInTime(best, component, components, rest, temporal);
  const Prediction temporalBest = best;
  // The neighbours a sample does not reach keep their inputs' errors; a correction's pass
  // rebuilds the sampled tuples only, whose errors are put back before the next. `scratch` has
  // served the temporal candidates.
  std::vector<double>& errors = scratch;
  const auto inputErrors = [&](const TupleRange& range)
  {
    for (std::size_t tuple = range.first; tuple < range.second; ++tuple)
    {
      errors[tuple] = inputs[tuple] - temporal[tuple];
    }
  };
  inputErrors({ 0, tuples });
  for (const Correction spatial : { Correction::Mean, Correction::Parallelogram })
  {
    if (spatial == Correction::Parallelogram && !neighbours.HasParallelograms())
    {
      continue;
    }
    std::for_each(sampled.begin(), sampled.end(), inputErrors);
    double bits = 0.0;
    std::size_t costed = 0;
    PredictComponent(
      spatial,
      neighbours,
      temporal,
      errors,
      [&](std::size_t tuple, double prediction)
      {
        double rebuilt;
        bits += estimate(tuple, prediction, rebuilt);
        ++costed;
        return rebuilt;
      },
      ChoiceStride);
    Prediction corrected = temporalBest;
    corrected.Spatial = spatial;
    const double correctedCost = totalCost(corrected, bits, costed);
    if (correctedCost < bestCost)
    {
      bestCost = correctedCost;
      best = corrected;
    }
  }
  return best;
}

void FieldCoder::Encode(RangeEncoder& coder,
  const DataArray& input,
  const std::vector<double>& allowed,
  const MeshNeighbours& neighbours,
  std::vector<double> companion,
  DataArray& reconstruction)
{
  this->BeginFrame(input, std::move(companion));
  const std::uint32_t components = input.Components;
  const std::size_t values = input.Tuples * components;
  reconstruction = input;
  const std::size_t tuples = neighbours.Tuples();
  // The saturated residuals, component after component (as LastResidual), and the component's
  // magnitudes (ContextOf).
  std::vector<std::int32_t> coded(values, 0);
  std::vector<std::uint32_t> magnitudes(tuples);
  // Per value of a component: the residual, or an exception (kept bit for bit).
  std::vector<std::int64_t> residuals(tuples);
  std::vector<std::uint8_t> exceptions(tuples);
  // The chosen prediction's temporal part at every tuple, as the choice computed it, and a
  // buffer the choice uses, then the pass's errors.
  std::vector<double> temporal, scratch;
  for (std::uint32_t c = 0; c < components; ++c)
  {
    const float candidate = StorableBound(allowed[c]);
    const float stored = this->Bound[c];
    const bool changed = stored < 0.0f || static_cast<double>(stored) > allowed[c] ||
      (stored == 0.0f && candidate > 0.0f) ||
      static_cast<double>(candidate) > static_cast<double>(stored) * (1.0 + BoundGrowth);
    coder.Encode(this->BoundChanged, changed ? 1 : 0);
    if (changed)
    {
      std::uint32_t bits;
      std::memcpy(&bits, &candidate, 4);
      coder.EncodeDirect(bits, 32);
      this->Bound[c] = candidate;
    }
    const double bound = this->Bound[c];
    const double step = 2.0 * bound;
    std::int32_t* column = coded.data() + c * tuples;
    const std::int32_t* lastColumn =
      this->Past.Frames() > 0 ? this->LastResidual.data() + c * tuples : nullptr;
    const Prediction predictor = this->Choose(input, c, step, neighbours, temporal, scratch);
    this->HistoryModel.Encode(coder, static_cast<std::uint32_t>(predictor.Temporal));
    if (predictor.Temporal == History::Fitted)
    {
      coder.Encode(this->ReusedModel, predictor.Reused ? 1 : 0);
      if (!predictor.Reused)
      {
        coder.Encode(this->SquaresModel, predictor.Squares ? 1 : 0);
        this->OrderModel.Encode(coder, predictor.Order - 1);
        for (std::uint32_t k = 0; k < predictor.Order; ++k)
        {
          const float weight = predictor.Weights[k];
          std::uint32_t bits;
          std::memcpy(&bits, &weight, 4);
          coder.EncodeDirect(bits, 32);
        }
      }
      this->LastFitted[c] = predictor;
    }
    coder.Encode(this->CorrectedModel, predictor.Spatial == Correction::None ? 0 : 1);
    if (predictor.Spatial != Correction::None)
    {
      coder.Encode(
        this->ParallelogramModel, predictor.Spatial == Correction::Parallelogram ? 1 : 0);
    }
    bool anyException = false;
    PredictComponent(predictor.Spatial,
      neighbours,
      temporal,
      scratch,
      OfComponent(c,
        components,
        [&](std::size_t tuple, std::size_t i, double prediction)
        {
          const double value = FloatValueAt(input, i);
          exceptions[tuple] = 0;
          if (step == 0.0)
          {
            residuals[tuple] =
              OrderedResidual(input, OrderedAt(input, i), OrderedOfPrediction(input, prediction));
            column[tuple] = Saturated(residuals[tuple]);
            return Finite(value);
          }
          const double steps = RoundHalfToEven((value - prediction) / step);
          if (std::isfinite(value) && std::fabs(steps) <= LargestStep)
          {
            // From the integer, as the decoder rebuilds it: a -0.0 from the rounding would turn a
            // -0.0 prediction into a -0.0 the decoder's +0.0 steps do not give.
            residuals[tuple] = static_cast<std::int64_t>(steps);
            const double rebuilt =
              Stored(input, prediction + static_cast<double>(residuals[tuple]) * step);
            if (std::fabs(rebuilt - value) <= bound)
            {
              column[tuple] = Saturated(residuals[tuple]);
              SetFloatValue(reconstruction, i, rebuilt);
              return rebuilt;
            }
          }
          exceptions[tuple] = 1;
          anyException = true;
          return Finite(value);
        }));
    coder.Encode(this->HasExceptions, anyException ? 1 : 0);
    std::transform(column, column + tuples, magnitudes.begin(), Magnitude);
    for (std::size_t tuple = 0; tuple < tuples; ++tuple)
    {
      const std::size_t i = tuple * components + c;
      if (anyException)
      {
        coder.Encode(this->IsException, exceptions[tuple]);
        if (exceptions[tuple])
        {
          const auto bits = static_cast<std::uint64_t>(OrderedAt(input, i));
          if (!IsFloat32(input))
          {
            coder.EncodeDirect(static_cast<std::uint32_t>(bits >> 32), 32);
          }
          coder.EncodeDirect(static_cast<std::uint32_t>(bits), 32);
          continue;
        }
      }
      const ResidualContext context =
        ContextOf(tuple, neighbours, column, magnitudes.data(), lastColumn);
      this->Models.EncodeWide(coder, context.Oriented(residuals[tuple]), context.Evidence);
    }
  }
  this->EndFrame(reconstruction, std::move(coded));
}

void FieldCoder::Decode(RangeDecoder& coder,
  const MeshNeighbours& neighbours,
  const std::function<std::vector<double>()>& companion,
  DataArray& reconstruction)
{
  this->BeginFrame(reconstruction, {});
  bool companionAsked = false;
  const std::uint32_t components = reconstruction.Components;
  const std::size_t values = reconstruction.Tuples * components;
  const std::size_t tuples = neighbours.Tuples();
  // As the encoder's.
  std::vector<std::int32_t> coded(values, 0);
  std::vector<std::uint32_t> magnitudes(tuples);
  // The component's temporal prediction at every tuple, and its errors (PredictComponent).
  std::vector<double> temporal(tuples), errors;
  for (std::uint32_t c = 0; c < components; ++c)
  {
    if (coder.Decode(this->BoundChanged) == 1)
    {
      const std::uint32_t bits = coder.DecodeDirect(32);
      float bound;
      std::memcpy(&bound, &bits, 4);
      if (!(bound >= 0.0f) || !std::isfinite(bound))
      {
        throw CodecError("array '" + reconstruction.Name + "' component " + std::to_string(c) +
          " has an invalid bound " + std::to_string(bound));
      }
      this->Bound[c] = bound;
    }
    else if (this->Bound[c] < 0.0f)
    {
      throw CodecError("array '" + reconstruction.Name + "' component " + std::to_string(c) +
        " is coded without a bound");
    }
    const double bound = this->Bound[c];
    const double step = 2.0 * bound;
    Prediction predictor;
    const std::uint32_t history = this->HistoryModel.Decode(coder);
    if (history == static_cast<std::uint32_t>(History::Companion) && !companionAsked)
    {
      this->SetCompanion(companion(), values);
      companionAsked = true;
    }
    if (history == static_cast<std::uint32_t>(History::Companion) && this->Companion.empty())
    {
      throw CodecError("array '" + reconstruction.Name + "' component " + std::to_string(c) +
        " is predicted from a companion array it has none of");
    }
    predictor.Temporal = static_cast<History>(history);
    if (predictor.Temporal == History::Fitted)
    {
      this->DecodeFitted(coder, reconstruction.Name, c, predictor);
    }
    if (coder.Decode(this->CorrectedModel) == 1)
    {
      predictor.Spatial =
        coder.Decode(this->ParallelogramModel) == 1 ? Correction::Parallelogram : Correction::Mean;
    }
    const bool anyException = coder.Decode(this->HasExceptions) == 1;
    this->PredictInTime(predictor, c, components, { { 0, tuples } }, temporal);
    if (predictor.Spatial != Correction::None)
    {
      errors.resize(tuples);
    }
    std::int32_t* column = coded.data() + c * tuples;
    const std::int32_t* lastColumn =
      this->Past.Frames() > 0 ? this->LastResidual.data() + c * tuples : nullptr;
    PredictComponent(predictor.Spatial,
      neighbours,
      temporal,
      errors,
      OfComponent(c,
        components,
        [&](std::size_t tuple, std::size_t i, double prediction)
        {
          if (anyException && coder.Decode(this->IsException) == 1)
          {
            std::uint64_t bits = 0;
            if (!IsFloat32(reconstruction))
            {
              bits = std::uint64_t{ coder.DecodeDirect(32) } << 32;
            }
            bits |= coder.DecodeDirect(32);
            SetOrdered(reconstruction, i, static_cast<std::int64_t>(bits));
            // An exception's residual is 0 (as the encoder's).
            magnitudes[tuple] = 0;
            return Finite(FloatValueAt(reconstruction, i));
          }
          const ResidualContext context =
            ContextOf(tuple, neighbours, column, magnitudes.data(), lastColumn);
          const std::int64_t residual =
            context.Oriented(this->Models.DecodeWide(coder, context.Evidence));
          column[tuple] = Saturated(residual);
          magnitudes[tuple] = Magnitude(column[tuple]);
          if (step == 0.0)
          {
            SetOrdered(reconstruction,
              i,
              AddOrdered(OrderedOfPrediction(reconstruction, prediction), residual));
            return Finite(FloatValueAt(reconstruction, i));
          }
          const double rebuilt =
            Stored(reconstruction, prediction + static_cast<double>(residual) * step);
          SetFloatValue(reconstruction, i, rebuilt);
          return Finite(rebuilt);
        }));
  }
  this->EndFrame(reconstruction, std::move(coded));
}

void FieldCoder::DecodeFitted(RangeDecoder& coder,
  const std::string& name,
  std::uint32_t component,
  Prediction& predictor)
{
  const std::string where = "array '" + name + "' component " + std::to_string(component);
  if (coder.Decode(this->ReusedModel) == 1)
  {
    if (this->LastFitted[component].Order == 0)
    {
      throw CodecError(where + " reuses fitted weights it has none of");
    }
    predictor = this->LastFitted[component];
    predictor.Reused = true;
  }
  else
  {
    predictor.Squares = coder.Decode(this->SquaresModel) == 1;
    predictor.Order = this->OrderModel.Decode(coder) + 1;
    for (std::uint32_t k = 0; k < predictor.Order; ++k)
    {
      const std::uint32_t bits = coder.DecodeDirect(32);
      std::memcpy(&predictor.Weights[k], &bits, 4);
      if (!std::isfinite(predictor.Weights[k]))
      {
        throw CodecError(where + " has a non-finite predictor weight");
      }
    }
  }
  if (predictor.Order > this->Past.Frames())
  {
    throw CodecError(where + " is predicted from " + std::to_string(predictor.Order) + " frames, " +
      std::to_string(this->Past.Frames()) + " decoded");
  }
  this->LastFitted[component] = predictor;
}

std::size_t FieldCoder::StateBytes() const
{
  return sizeof(*this) + this->Past.Bytes() + this->Fits.Bytes() + ElementBytes(this->LastFitted) +
    ElementBytes(this->Companion) + ElementBytes(this->LastResidual) + ElementBytes(this->Minimum) +
    ElementBytes(this->Maximum) + ElementBytes(this->Bound);
}

} // namespace aoc
