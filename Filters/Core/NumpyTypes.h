// numpy's element types (kind character and size, as in a dtype string "<f4") for the codec's
// value types: the one table the command-line tool's .npz files and the Python package share.
#ifndef AffineOctreeNumpyTypes_h
#define AffineOctreeNumpyTypes_h

#include "DataArrays.h"

#include <cstddef>

namespace aoc
{

struct NumpyType
{
  /// 'b' bool, 'i' signed, 'u' unsigned integer, 'f' floating point.
  char Kind;
  std::size_t Size;
  ValueType Type;
};

constexpr NumpyType NumpyTypes[] = { { 'b', 1, ValueType::Bit },
  { 'i', 1, ValueType::Int8 },
  { 'u', 1, ValueType::UInt8 },
  { 'i', 2, ValueType::Int16 },
  { 'u', 2, ValueType::UInt16 },
  { 'i', 4, ValueType::Int32 },
  { 'u', 4, ValueType::UInt32 },
  { 'i', 8, ValueType::Int64 },
  { 'u', 8, ValueType::UInt64 },
  { 'f', 4, ValueType::Float32 },
  { 'f', 8, ValueType::Float64 } };

/// The numpy type of `kind` and `size`; null for types the codec cannot take (float16, complex,
/// strings, objects).
inline const NumpyType* FindNumpyType(char kind, std::size_t size)
{
  for (const NumpyType& type : NumpyTypes)
  {
    if (type.Kind == kind && type.Size == size)
    {
      return &type;
    }
  }
  return nullptr;
}

/// The numpy type values of `type` are held as; null for strings.
inline const NumpyType* FindNumpyType(ValueType type)
{
  for (const NumpyType& numpy : NumpyTypes)
  {
    if (numpy.Type == type)
    {
      return &numpy;
    }
  }
  return nullptr;
}

} // namespace aoc

#endif
