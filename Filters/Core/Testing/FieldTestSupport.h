// Helpers of the array tests: typed arrays built from plain values, and the check of the field
// guarantee (every decoded float within its bound, every other value exact) over a sequence.
#ifndef AocFieldTestSupport_h
#define AocFieldTestSupport_h

#include "AffineOctreeCodec.h"
#include "FloatValues.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace aoctest
{

/// An array of `tuples` x `components` values of type T (its bytes as DataArray holds them).
template<class T>
aoc::DataArray MakeArray(const std::string& name,
  aoc::ArrayLocation location,
  aoc::ValueType type,
  std::uint32_t components,
  const std::vector<T>& values)
{
  aoc::DataArray array;
  array.Name = name;
  array.Location = location;
  array.Type = type;
  array.SourceType = static_cast<int>(type) + 100;
  array.Components = components;
  array.Tuples = values.size() / components;
  array.Values.resize(values.size() * sizeof(T));
  if (!values.empty())
  {
    std::memcpy(array.Values.data(), values.data(), array.Values.size());
  }
  return array;
}

using aoc::FloatValueAt;

/// Checks the field guarantee frame by frame: feed it each frame's input and decoded arrays.
/// Float arrays: every value within the bound settings give it (relative: of the component's
/// range over the frames seen so far), non-finite values and zero bounds bit for bit; every other
/// array equal. Worst() is the largest error / bound seen (0 for exact arrays).
class FieldGuarantee
{
public:
  explicit FieldGuarantee(aoc::FieldSettings settings)
    : Settings(std::move(settings))
  {
  }

  /// Empty if the frame holds its promises, else what broke.
  std::string Check(const aoc::AttributeSet& input, const aoc::AttributeSet& decoded, int frame)
  {
    const std::string where = "frame " + std::to_string(frame) + ": ";
    if (input.Arrays.size() != decoded.Arrays.size())
    {
      return where + "decoded " + std::to_string(decoded.Arrays.size()) + " arrays of " +
        std::to_string(input.Arrays.size());
    }
    for (std::size_t a = 0; a < input.Arrays.size(); ++a)
    {
      const aoc::DataArray& in = input.Arrays[a];
      const aoc::DataArray& out = decoded.Arrays[a];
      const std::string array = where + "array '" + in.Name + "' ";
      if (!in.SameLayout(out) || in.Tuples != out.Tuples)
      {
        return array + "comes back with another layout";
      }
      if (!aoc::IsFloatingPoint(in.Type))
      {
        if (in != out)
        {
          return array + "differs from its input";
        }
        continue;
      }
      const std::string key = aoc::ArrayLocationName(in.Location) + (" " + in.Name);
      std::vector<double>& low = this->Minimum[key];
      std::vector<double>& high = this->Maximum[key];
      low.resize(in.Components, std::numeric_limits<double>::infinity());
      high.resize(in.Components, -std::numeric_limits<double>::infinity());
      const std::size_t values = in.Tuples * in.Components;
      for (std::size_t i = 0; i < values; ++i)
      {
        const double value = FloatValueAt(in, i);
        if (std::isfinite(value))
        {
          low[i % in.Components] = std::min(low[i % in.Components], value);
          high[i % in.Components] = std::max(high[i % in.Components], value);
        }
      }
      const aoc::ArrayBound bound = this->Settings.BoundOf(in.Name);
      for (std::size_t i = 0; i < values; ++i)
      {
        const std::size_t c = i % in.Components;
        double allowed = 0.0;
        if (bound.Type == aoc::ArrayBound::Kind::Absolute)
        {
          allowed = bound.Value;
        }
        else if (bound.Type == aoc::ArrayBound::Kind::Relative && high[c] > low[c])
        {
          allowed = bound.Value * (high[c] - low[c]);
        }
        const double value = FloatValueAt(in, i), rebuilt = FloatValueAt(out, i);
        const std::size_t bytes = aoc::ValueBytes(in.Type);
        if (allowed == 0.0 || !std::isfinite(value))
        {
          if (std::memcmp(in.Values.data() + bytes * i, out.Values.data() + bytes * i, bytes) != 0)
          {
            return array + "value " + std::to_string(i) + " is not bit for bit its input";
          }
          continue;
        }
        const double error = std::fabs(rebuilt - value);
        if (!(error <= allowed))
        {
          return array + "value " + std::to_string(i) + " is off by " + std::to_string(error) +
            ", beyond its bound " + std::to_string(allowed);
        }
        this->Worst = std::max(this->Worst, error / allowed);
      }
    }
    return std::string();
  }

  double WorstRatio() const { return this->Worst; }

private:
  aoc::FieldSettings Settings;
  std::map<std::string, std::vector<double>> Minimum, Maximum;
  double Worst = 0.0;
};

} // namespace aoctest

#endif
