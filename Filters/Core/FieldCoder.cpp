#include "FieldCoder.h"

#include "ModeCoder.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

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

bool IsFloat32(const DataArray& array)
{
  return array.Type == ValueType::Float32;
}

double ValueAt(const DataArray& array, std::size_t index)
{
  if (IsFloat32(array))
  {
    float value;
    std::memcpy(&value, array.Values.data() + 4 * index, 4);
    return value;
  }
  double value;
  std::memcpy(&value, array.Values.data() + 8 * index, 8);
  return value;
}

/// What `value` becomes once stored in the array's type.
double Stored(const DataArray& array, double value)
{
  return IsFloat32(array) ? static_cast<double>(static_cast<float>(value)) : value;
}

void SetValue(DataArray& array, std::size_t index, double value)
{
  if (IsFloat32(array))
  {
    const auto single = static_cast<float>(value);
    std::memcpy(array.Values.data() + 4 * index, &single, 4);
  }
  else
  {
    std::memcpy(array.Values.data() + 8 * index, &value, 8);
  }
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

double Finite(double value)
{
  return std::isfinite(value) ? value : 0.0;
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

/// One pass over one component, shared by the encoder, the decoder and the predictor choice:
/// `visit` (index of the value, its prediction) returns the value's reconstruction. The choice
/// samples every `stride`-th tuple.
template<class Temporal, class Visit>
void PredictComponent(std::uint32_t component,
  std::uint32_t components,
  bool spatial,
  const MeshNeighbours& neighbours,
  std::vector<double>& current,
  const Temporal& temporal,
  const Visit& visit,
  std::size_t stride = 1)
{
  const std::size_t tuples = neighbours.Tuples();
  for (std::size_t tuple = 0; tuple < tuples; tuple += stride)
  {
    const std::size_t index = tuple * components + component;
    double prediction = temporal(index);
    if (spatial)
    {
      const std::uint32_t begin = neighbours.Offsets[tuple], end = neighbours.Offsets[tuple + 1];
      if (end > begin)
      {
        double correction = 0.0;
        for (std::uint32_t k = begin; k < end; ++k)
        {
          const std::size_t neighbour = std::size_t{ neighbours.Ids[k] } * components + component;
          correction += current[neighbour] - temporal(neighbour);
        }
        prediction += correction / static_cast<double>(end - begin);
      }
    }
    current[index] = visit(index, Finite(prediction));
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

ResidualContext ContextOf(std::size_t tuple,
  std::size_t index,
  std::uint32_t component,
  std::uint32_t components,
  const MeshNeighbours& neighbours,
  const std::vector<std::int32_t>& residuals,
  const std::vector<std::int32_t>& lastResiduals,
  bool hasLast)
{
  ResidualContext context;
  for (std::uint32_t k = neighbours.Offsets[tuple]; k < neighbours.Offsets[tuple + 1]; ++k)
  {
    const std::int32_t residual =
      residuals[std::size_t{ neighbours.Ids[k] } * components + component];
    context.Evidence.Add(residual);
    context.Lean += residual;
  }
  if (hasLast)
  {
    context.Evidence.Add(lastResiduals[index]);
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
  const std::size_t values = input.Tuples * input.Components;
  for (std::size_t i = 0; i < values; ++i)
  {
    const double value = ValueAt(input, i);
    if (std::isfinite(value))
    {
      const std::size_t component = i % input.Components;
      this->Minimum[component] = std::min(this->Minimum[component], value);
      this->Maximum[component] = std::max(this->Maximum[component], value);
    }
  }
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
    const double value = ValueAt(input, i), kept = ValueAt(previous, i);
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
  const std::size_t values = input.Tuples * input.Components;
  for (std::size_t i = 0; i < values; ++i)
  {
    const double error = std::fabs(ValueAt(reconstruction, i) - ValueAt(input, i));
    if (std::isfinite(error))
    {
      double& component = largest[i % input.Components];
      component = std::max(component, error);
    }
  }
  return largest;
}

void FieldCoder::BeginFrame(const DataArray& layout, const DataArray* companion)
{
  this->CompanionNorms.clear();
  if (companion && layout.Components == 1 && companion->Tuples == layout.Tuples)
  {
    this->CompanionNorms.resize(companion->Tuples);
    for (std::size_t tuple = 0; tuple < companion->Tuples; ++tuple)
    {
      double squares = 0.0;
      for (std::uint32_t c = 0; c < companion->Components; ++c)
      {
        const double value = Finite(ValueAt(*companion, tuple * companion->Components + c));
        squares += value * value;
      }
      this->CompanionNorms[tuple] = std::sqrt(squares);
    }
  }
  const std::size_t values = layout.Tuples * layout.Components;
  if (this->Last.size() != values)
  {
    // A field array whose tuple count changed has no earlier frame to predict from.
    this->Frames = 0;
    this->Last.assign(values, 0.0);
    this->BeforeLast.clear();
    this->ThirdLast.clear();
    this->LastResidual.assign(values, 0);
  }
  this->Bound.resize(layout.Components, -1.0f);
}

void FieldCoder::EndFrame(std::vector<double>&& current, std::vector<std::int32_t>&& residuals)
{
  this->ThirdLast = std::move(this->BeforeLast);
  this->BeforeLast = std::move(this->Last);
  this->Last = std::move(current);
  this->LastResidual = std::move(residuals);
  ++this->Frames;
}

void FieldCoder::Repeat()
{
  this->ThirdLast = this->BeforeLast;
  this->BeforeLast = this->Last;
  std::fill(this->LastResidual.begin(), this->LastResidual.end(), 0);
  ++this->Frames;
}

double FieldCoder::Temporal(const Prediction& prediction, std::size_t value) const
{
  if (prediction.Temporal == History::Norm)
  {
    return this->CompanionNorms[value];
  }
  if (this->Frames == 0)
  {
    return 0.0;
  }
  if (prediction.Temporal == History::Extrapolated && this->Frames >= 2)
  {
    return 2.0 * this->Last[value] - this->BeforeLast[value];
  }
  if (prediction.Temporal == History::Fitted && this->Frames >= 3)
  {
    return static_cast<double>(prediction.Weights[0]) * this->Last[value] +
      static_cast<double>(prediction.Weights[1]) * this->BeforeLast[value] +
      static_cast<double>(prediction.Weights[2]) * this->ThirdLast[value];
  }
  return this->Last[value];
}

FieldCoder::Prediction FieldCoder::Fit(const DataArray& input, std::uint32_t component) const
{
  // Normal equations of x ~ w0 L + w1 L' + w2 L'', solved by Gaussian elimination with partial
  // pivoting; a small ridge keeps a history without variety (a field at rest) solvable.
  double normal[3][4] = {};
  const std::vector<double>* history[3] = { &this->Last, &this->BeforeLast, &this->ThirdLast };
  for (std::size_t i = component; i < this->Last.size(); i += input.Components)
  {
    const double value = ValueAt(input, i);
    if (!std::isfinite(value))
    {
      continue;
    }
    const double row[4] = { (*history[0])[i], (*history[1])[i], (*history[2])[i], value };
    for (int r = 0; r < 3; ++r)
    {
      for (int k = 0; k < 4; ++k)
      {
        normal[r][k] += row[r] * row[k];
      }
    }
  }
  const double ridge = 1e-9 * (normal[0][0] + normal[1][1] + normal[2][2]) + 1e-300;
  for (int r = 0; r < 3; ++r)
  {
    normal[r][r] += ridge;
  }
  for (int column = 0; column < 3; ++column)
  {
    int pivot = column;
    for (int r = column + 1; r < 3; ++r)
    {
      if (std::fabs(normal[r][column]) > std::fabs(normal[pivot][column]))
      {
        pivot = r;
      }
    }
    std::swap(normal[column], normal[pivot]);
    for (int r = 0; r < 3; ++r)
    {
      if (r != column)
      {
        const double factor = normal[r][column] / normal[column][column];
        for (int k = column; k < 4; ++k)
        {
          normal[r][k] -= factor * normal[column][k];
        }
      }
    }
  }
  Prediction fitted;
  fitted.Temporal = History::Fitted;
  for (int r = 0; r < 3; ++r)
  {
    const double weight = normal[r][3] / normal[r][r];
    if (!std::isfinite(weight) || std::fabs(weight) > 1e6)
    {
      return Prediction();
    }
    fitted.Weights[r] = static_cast<float>(weight);
  }
  return fitted;
}

FieldCoder::Prediction FieldCoder::Choose(const DataArray& input,
  std::uint32_t component,
  double step,
  const MeshNeighbours& neighbours) const
{
  // Open loop (the inputs stand in for the neighbours' reconstructions): the estimate only has
  // to rank the predictors.
  std::vector<double> current(this->Last.size());
  for (std::size_t i = component; i < current.size(); i += input.Components)
  {
    current[i] = Finite(ValueAt(input, i));
  }
  std::vector<Prediction> candidates;
  Prediction previous, extrapolated;
  extrapolated.Temporal = History::Extrapolated;
  candidates.push_back(previous);
  if (this->Frames >= 2)
  {
    candidates.push_back(extrapolated);
  }
  if (this->Frames >= 3)
  {
    candidates.push_back(this->Fit(input, component));
  }
  if (!this->CompanionNorms.empty())
  {
    Prediction norm;
    norm.Temporal = History::Norm;
    candidates.push_back(norm);
  }
  const std::size_t temporalOnly = candidates.size();
  for (std::size_t k = 0; k < temporalOnly; ++k)
  {
    candidates.push_back(candidates[k]);
    candidates.back().Neighbours = true;
  }
  Prediction best;
  double bestCost = std::numeric_limits<double>::infinity();
  for (const Prediction& candidate : candidates)
  {
    double cost = 0.0;
    PredictComponent(
      component,
      input.Components,
      candidate.Neighbours,
      neighbours,
      current,
      [&](std::size_t i) { return this->Temporal(candidate, i); },
      [&](std::size_t i, double prediction)
      {
        const double residual = step > 0.0
          ? std::fabs(current[i] - prediction) / step
          : std::fabs(static_cast<double>(
              OrderedResidual(input, OrderedAt(input, i), OrderedOfPrediction(input, prediction))));
        cost += std::log2(1.0 + residual);
        return current[i];
      },
      ChoiceStride);
    if (cost < bestCost)
    {
      bestCost = cost;
      best = candidate;
    }
  }
  return best;
}

void FieldCoder::Encode(RangeEncoder& coder,
  const DataArray& input,
  const std::vector<double>& allowed,
  const MeshNeighbours& neighbours,
  const DataArray* companion,
  DataArray& reconstruction)
{
  this->BeginFrame(input, companion);
  const std::uint32_t components = input.Components;
  const std::size_t values = input.Tuples * components;
  reconstruction = input;
  std::vector<double> current(values, 0.0);
  std::vector<std::int32_t> coded(values, 0);
  // Per value of a component: the residual, or an exception (kept bit for bit).
  std::vector<std::int64_t> residuals(neighbours.Tuples());
  std::vector<std::uint8_t> exceptions(neighbours.Tuples());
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
    const Prediction predictor = this->Choose(input, c, step, neighbours);
    this->HistoryModel.Encode(coder, static_cast<std::uint32_t>(predictor.Temporal));
    if (predictor.Temporal == History::Fitted)
    {
      for (const float weight : predictor.Weights)
      {
        std::uint32_t bits;
        std::memcpy(&bits, &weight, 4);
        coder.EncodeDirect(bits, 32);
      }
    }
    coder.Encode(this->NeighboursModel, predictor.Neighbours ? 1 : 0);
    bool anyException = false;
    PredictComponent(
      c,
      components,
      predictor.Neighbours,
      neighbours,
      current,
      [&](std::size_t i) { return this->Temporal(predictor, i); },
      [&](std::size_t i, double prediction)
      {
        const std::size_t tuple = i / components;
        const double value = ValueAt(input, i);
        exceptions[tuple] = 0;
        if (step == 0.0)
        {
          residuals[tuple] =
            OrderedResidual(input, OrderedAt(input, i), OrderedOfPrediction(input, prediction));
          coded[i] = Saturated(residuals[tuple]);
          return Finite(value);
        }
        const double steps = std::nearbyint((value - prediction) / step);
        if (std::isfinite(value) && std::fabs(steps) <= LargestStep)
        {
          const double rebuilt = Stored(input, prediction + steps * step);
          if (std::fabs(rebuilt - value) <= bound)
          {
            residuals[tuple] = static_cast<std::int64_t>(steps);
            coded[i] = Saturated(residuals[tuple]);
            SetValue(reconstruction, i, rebuilt);
            return rebuilt;
          }
        }
        exceptions[tuple] = 1;
        anyException = true;
        return Finite(value);
      });
    coder.Encode(this->HasExceptions, anyException ? 1 : 0);
    for (std::size_t tuple = 0; tuple < neighbours.Tuples(); ++tuple)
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
        ContextOf(tuple, i, c, components, neighbours, coded, this->LastResidual, this->Frames > 0);
      this->Models.EncodeWide(coder, context.Oriented(residuals[tuple]), context.Evidence);
    }
  }
  this->EndFrame(std::move(current), std::move(coded));
}

void FieldCoder::Decode(RangeDecoder& coder,
  const MeshNeighbours& neighbours,
  const DataArray* companion,
  DataArray& reconstruction)
{
  this->BeginFrame(reconstruction, companion);
  const std::uint32_t components = reconstruction.Components;
  const std::size_t values = reconstruction.Tuples * components;
  std::vector<double> current(values, 0.0);
  std::vector<std::int32_t> coded(values, 0);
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
    if (history == static_cast<std::uint32_t>(History::Norm) && this->CompanionNorms.empty())
    {
      throw CodecError("array '" + reconstruction.Name + "' component " + std::to_string(c) +
        " is predicted from the norms of an array it has none of");
    }
    predictor.Temporal = static_cast<History>(history);
    if (predictor.Temporal == History::Fitted)
    {
      for (float& weight : predictor.Weights)
      {
        const std::uint32_t bits = coder.DecodeDirect(32);
        std::memcpy(&weight, &bits, 4);
        if (!std::isfinite(weight))
        {
          throw CodecError("array '" + reconstruction.Name + "' component " + std::to_string(c) +
            " has a non-finite predictor weight");
        }
      }
    }
    predictor.Neighbours = coder.Decode(this->NeighboursModel) == 1;
    const bool anyException = coder.Decode(this->HasExceptions) == 1;
    PredictComponent(
      c,
      components,
      predictor.Neighbours,
      neighbours,
      current,
      [&](std::size_t i) { return this->Temporal(predictor, i); },
      [&](std::size_t i, double prediction)
      {
        const std::size_t tuple = i / components;
        if (anyException && coder.Decode(this->IsException) == 1)
        {
          std::uint64_t bits = 0;
          if (!IsFloat32(reconstruction))
          {
            bits = std::uint64_t{ coder.DecodeDirect(32) } << 32;
          }
          bits |= coder.DecodeDirect(32);
          SetOrdered(reconstruction, i, static_cast<std::int64_t>(bits));
          return Finite(ValueAt(reconstruction, i));
        }
        const ResidualContext context = ContextOf(
          tuple, i, c, components, neighbours, coded, this->LastResidual, this->Frames > 0);
        const std::int64_t residual =
          context.Oriented(this->Models.DecodeWide(coder, context.Evidence));
        coded[i] = Saturated(residual);
        if (step == 0.0)
        {
          SetOrdered(reconstruction,
            i,
            AddOrdered(OrderedOfPrediction(reconstruction, prediction), residual));
          return Finite(ValueAt(reconstruction, i));
        }
        const double rebuilt =
          Stored(reconstruction, prediction + static_cast<double>(residual) * step);
        SetValue(reconstruction, i, rebuilt);
        return Finite(rebuilt);
      });
  }
  this->EndFrame(std::move(current), std::move(coded));
}

std::size_t FieldCoder::StateBytes() const
{
  return sizeof(*this) + ElementBytes(this->Last) + ElementBytes(this->BeforeLast) +
    ElementBytes(this->ThirdLast) + ElementBytes(this->CompanionNorms) +
    ElementBytes(this->LastResidual) + ElementBytes(this->Minimum) + ElementBytes(this->Maximum) +
    ElementBytes(this->Bound);
}

} // namespace aoc
