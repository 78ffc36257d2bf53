// Reading and writing one value of a float32 or float64 DataArray as a double: the arrays hold
// raw bytes, so every reader of a float field goes through these (the codec and its tests alike).
#ifndef AffineOctreeFloatValues_h
#define AffineOctreeFloatValues_h

#include "AffineOctreeCodec.h"

#include <cmath>
#include <cstddef>
#include <cstring>

namespace aoc
{

inline bool IsFloat32(const DataArray& array)
{
  return array.Type == ValueType::Float32;
}

/// Value `index` (tuple x components + component) of a float32 or float64 array.
inline double FloatValueAt(const DataArray& array, std::size_t index)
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

/// Calls visit(valueAt) once, valueAt(index) reading FloatValueAt of `array` in the array's type
/// alone: a loop over every value then decides the type once, not once a value.
template<class Visit>
void WithFloatValues(const DataArray& array, const Visit& visit)
{
  const auto* bytes = array.Values.data();
  if (IsFloat32(array))
  {
    visit(
      [bytes](std::size_t index)
      {
        float value;
        std::memcpy(&value, bytes + 4 * index, 4);
        return static_cast<double>(value);
      });
  }
  else
  {
    visit(
      [bytes](std::size_t index)
      {
        double value;
        std::memcpy(&value, bytes + 8 * index, 8);
        return value;
      });
  }
}

/// Stores `value` at `index`, rounded to float32 in a float32 array.
inline void SetFloatValue(DataArray& array, std::size_t index, double value)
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

/// `value`, or 0 for NaN and infinities: the predictions read a non-finite value (which the field
/// coder keeps exactly) as 0.
inline double Finite(double value)
{
  return std::isfinite(value) ? value : 0.0;
}

} // namespace aoc

#endif
