#include "FieldCoder.h"

#include "ModeCoder.h"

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

std::uint32_t Magnitude(std::int64_t residual)
{
  const std::uint64_t magnitude =
    residual < 0 ? 0 - static_cast<std::uint64_t>(residual) : static_cast<std::uint64_t>(residual);
  return magnitude > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<std::uint32_t>(magnitude);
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
/// `value` (index of the value, its prediction) returns the value's reconstruction.
template<class Temporal, class Visit>
void PredictComponent(std::uint32_t component,
  std::uint32_t components,
  bool spatial,
  const MeshNeighbours& neighbours,
  std::vector<double>& current,
  const Temporal& temporal,
  const Visit& visit)
{
  const std::size_t tuples = neighbours.Tuples();
  for (std::size_t tuple = 0; tuple < tuples; ++tuple)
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

ResidualEvidence EvidenceOf(std::size_t tuple,
  std::size_t index,
  std::uint32_t component,
  std::uint32_t components,
  const MeshNeighbours& neighbours,
  const std::vector<std::uint32_t>& magnitudes,
  const std::vector<std::uint32_t>& lastMagnitudes,
  bool hasLast)
{
  ResidualEvidence evidence;
  for (std::uint32_t k = neighbours.Offsets[tuple]; k < neighbours.Offsets[tuple + 1]; ++k)
  {
    evidence.Add(magnitudes[std::size_t{ neighbours.Ids[k] } * components + component]);
  }
  if (hasLast)
  {
    evidence.Add(lastMagnitudes[index]);
  }
  return evidence;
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

void FieldCoder::BeginFrame(const DataArray& layout)
{
  const std::size_t values = layout.Tuples * layout.Components;
  if (this->Last.size() != values)
  {
    // A field array whose tuple count changed has no earlier frame to predict from.
    this->Frames = 0;
    this->Last.assign(values, 0.0);
    this->BeforeLast.clear();
    this->LastMagnitude.assign(values, 0);
  }
  this->Bound.resize(layout.Components, -1.0f);
}

void FieldCoder::EndFrame(std::vector<double>&& current, std::vector<std::uint32_t>&& magnitudes)
{
  this->BeforeLast = std::move(this->Last);
  this->Last = std::move(current);
  this->LastMagnitude = std::move(magnitudes);
  ++this->Frames;
}

void FieldCoder::Repeat()
{
  this->BeforeLast = this->Last;
  std::fill(this->LastMagnitude.begin(), this->LastMagnitude.end(), 0u);
  ++this->Frames;
}

double FieldCoder::Temporal(Predictor predictor, std::size_t value) const
{
  if (this->Frames == 0)
  {
    return 0.0;
  }
  if ((predictor == Extrapolated || predictor == ExtrapolatedAndNeighbours) && this->Frames >= 2)
  {
    return 2.0 * this->Last[value] - this->BeforeLast[value];
  }
  return this->Last[value];
}

FieldCoder::Predictor FieldCoder::Choose(const DataArray& input,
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
  Predictor best = Previous;
  double bestCost = std::numeric_limits<double>::infinity();
  for (const Predictor predictor :
    { Previous, Extrapolated, PreviousAndNeighbours, ExtrapolatedAndNeighbours })
  {
    if (this->Frames < 2 && (predictor == Extrapolated || predictor == ExtrapolatedAndNeighbours))
    {
      continue;
    }
    double cost = 0.0;
    PredictComponent(
      component,
      input.Components,
      predictor == PreviousAndNeighbours || predictor == ExtrapolatedAndNeighbours,
      neighbours,
      current,
      [&](std::size_t i) { return this->Temporal(predictor, i); },
      [&](std::size_t i, double prediction)
      {
        const double residual = step > 0.0
          ? std::fabs(current[i] - prediction) / step
          : std::fabs(static_cast<double>(
              OrderedResidual(input, OrderedAt(input, i), OrderedOfPrediction(input, prediction))));
        cost += std::log2(1.0 + residual);
        return current[i];
      });
    if (cost < bestCost)
    {
      bestCost = cost;
      best = predictor;
    }
  }
  return best;
}

void FieldCoder::Encode(RangeEncoder& coder,
  const DataArray& input,
  const std::vector<double>& allowed,
  const MeshNeighbours& neighbours,
  DataArray& reconstruction)
{
  this->BeginFrame(input);
  const std::uint32_t components = input.Components;
  const std::size_t values = input.Tuples * components;
  reconstruction = input;
  std::vector<double> current(values, 0.0);
  std::vector<std::uint32_t> magnitudes(values, 0);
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
    const Predictor predictor = this->Choose(input, c, step, neighbours);
    this->PredictorModel.Encode(coder, predictor);
    bool anyException = false;
    PredictComponent(
      c,
      components,
      predictor == PreviousAndNeighbours || predictor == ExtrapolatedAndNeighbours,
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
          magnitudes[i] = Magnitude(residuals[tuple]);
          return Finite(value);
        }
        const double steps = std::nearbyint((value - prediction) / step);
        if (std::isfinite(value) && std::fabs(steps) <= LargestStep)
        {
          const double rebuilt = Stored(input, prediction + steps * step);
          if (std::fabs(rebuilt - value) <= bound)
          {
            residuals[tuple] = static_cast<std::int64_t>(steps);
            magnitudes[i] = Magnitude(residuals[tuple]);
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
      this->Models.EncodeWide(coder,
        residuals[tuple],
        EvidenceOf(
          tuple, i, c, components, neighbours, magnitudes, this->LastMagnitude, this->Frames > 0));
    }
  }
  this->EndFrame(std::move(current), std::move(magnitudes));
}

void FieldCoder::Decode(RangeDecoder& coder,
  const MeshNeighbours& neighbours,
  DataArray& reconstruction)
{
  this->BeginFrame(reconstruction);
  const std::uint32_t components = reconstruction.Components;
  const std::size_t values = reconstruction.Tuples * components;
  std::vector<double> current(values, 0.0);
  std::vector<std::uint32_t> magnitudes(values, 0);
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
    const auto predictor = static_cast<Predictor>(this->PredictorModel.Decode(coder));
    const bool anyException = coder.Decode(this->HasExceptions) == 1;
    PredictComponent(
      c,
      components,
      predictor == PreviousAndNeighbours || predictor == ExtrapolatedAndNeighbours,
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
        const std::int64_t residual = this->Models.DecodeWide(coder,
          EvidenceOf(tuple,
            i,
            c,
            components,
            neighbours,
            magnitudes,
            this->LastMagnitude,
            this->Frames > 0));
        magnitudes[i] = Magnitude(residual);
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
  this->EndFrame(std::move(current), std::move(magnitudes));
}

std::size_t FieldCoder::StateBytes() const
{
  return sizeof(*this) + ElementBytes(this->Last) + ElementBytes(this->BeforeLast) +
    ElementBytes(this->LastMagnitude) + ElementBytes(this->Minimum) + ElementBytes(this->Maximum) +
    ElementBytes(this->Bound);
}

} // namespace aoc
