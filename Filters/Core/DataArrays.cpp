// The value types of DataArrays.h: their names and sizes, array equality, and the validation of
// the arrays and bounds a front end hands the encoder.
#include "AffineOctreeCodec.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace aoc
{

std::size_t ValueBytes(ValueType type)
{
  switch (type)
  {
    case ValueType::Int8:
    case ValueType::UInt8:
    case ValueType::Bit:
      return 1;
    case ValueType::Int16:
    case ValueType::UInt16:
      return 2;
    case ValueType::Int32:
    case ValueType::UInt32:
    case ValueType::Float32:
      return 4;
    case ValueType::Int64:
    case ValueType::UInt64:
    case ValueType::Float64:
      return 8;
    case ValueType::String:
      return 0;
  }
  return 0;
}

bool IsFloatingPoint(ValueType type)
{
  return type == ValueType::Float32 || type == ValueType::Float64;
}

const char* ValueTypeName(ValueType type)
{
  switch (type)
  {
    case ValueType::Int8:
      return "int8";
    case ValueType::UInt8:
      return "uint8";
    case ValueType::Int16:
      return "int16";
    case ValueType::UInt16:
      return "uint16";
    case ValueType::Int32:
      return "int32";
    case ValueType::UInt32:
      return "uint32";
    case ValueType::Int64:
      return "int64";
    case ValueType::UInt64:
      return "uint64";
    case ValueType::Float32:
      return "float32";
    case ValueType::Float64:
      return "float64";
    case ValueType::Bit:
      return "bit";
    case ValueType::String:
      return "string";
  }
  return "unknown";
}

const char* ArrayLocationName(ArrayLocation location)
{
  switch (location)
  {
    case ArrayLocation::Point:
      return "point";
    case ArrayLocation::Cell:
      return "cell";
    case ArrayLocation::Field:
      return "field";
  }
  return "unknown";
}

bool DataArray::SameLayout(const DataArray& other) const
{
  return this->Name == other.Name && this->Location == other.Location && this->Type == other.Type &&
    this->SourceType == other.SourceType && this->Components == other.Components &&
    this->ComponentNames == other.ComponentNames && this->Roles == other.Roles;
}

bool DataArray::operator==(const DataArray& other) const
{
  // Values compare as bytes, so NaNs with the same payload are equal and -0.0 differs from 0.0.
  return this->SameLayout(other) && this->Tuples == other.Tuples && this->Values == other.Values &&
    this->Strings == other.Strings;
}

void AttributeSet::Validate(std::uint64_t points, std::uint64_t cells) const
{
  for (const DataArray& array : this->Arrays)
  {
    const std::string where =
      std::string(ArrayLocationName(array.Location)) + " array '" + array.Name + "'";
    if (static_cast<int>(array.Type) < 0 || static_cast<int>(array.Type) >= NumberOfValueTypes)
    {
      throw CodecError(
        where + " has an unknown value type " + std::to_string(static_cast<int>(array.Type)));
    }
    if (static_cast<int>(array.Location) > static_cast<int>(ArrayLocation::Field))
    {
      throw CodecError("array '" + array.Name + "' has an unknown location " +
        std::to_string(static_cast<int>(array.Location)));
    }
    if (array.Components == 0)
    {
      throw CodecError(where + " has no components");
    }
    if (!array.ComponentNames.empty() && array.ComponentNames.size() != array.Components)
    {
      throw CodecError(where + " has " + std::to_string(array.ComponentNames.size()) +
        " component names for " + std::to_string(array.Components) + " components");
    }
    if (array.Location == ArrayLocation::Point && array.Tuples != points)
    {
      throw CodecError(where + " has " + std::to_string(array.Tuples) +
        " tuples but the mesh has " + std::to_string(points) + " points");
    }
    if (array.Location == ArrayLocation::Cell && array.Tuples != cells)
    {
      throw CodecError(where + " has " + std::to_string(array.Tuples) +
        " tuples but the mesh has " + std::to_string(cells) + " cells");
    }
    const std::uint64_t values = array.Tuples * array.Components;
    if (array.Type == ValueType::String)
    {
      if (array.Strings.size() != values || !array.Values.empty())
      {
        throw CodecError(where + " holds " + std::to_string(array.Strings.size()) +
          " strings for " + std::to_string(values) + " values");
      }
      continue;
    }
    if (!array.Strings.empty() || array.Values.size() != values * ValueBytes(array.Type))
    {
      throw CodecError(where + " holds " + std::to_string(array.Values.size()) + " bytes for " +
        std::to_string(values) + " " + ValueTypeName(array.Type) + " values");
    }
    if (array.Type == ValueType::Bit)
    {
      for (std::size_t i = 0; i < array.Values.size(); ++i)
      {
        if (array.Values[i] > 1)
        {
          throw CodecError(where + " holds " + std::to_string(array.Values[i]) + " at value " +
            std::to_string(i) + " (bit arrays hold 0 or 1)");
        }
      }
    }
  }
  for (std::size_t i = 0; i < this->Arrays.size(); ++i)
  {
    for (std::size_t j = 0; j < i; ++j)
    {
      if (this->Arrays[i].Name == this->Arrays[j].Name &&
        this->Arrays[i].Location == this->Arrays[j].Location)
      {
        throw CodecError(std::string("two ") + ArrayLocationName(this->Arrays[i].Location) +
          " arrays are named '" + this->Arrays[i].Name + "'");
      }
    }
  }
}

std::string DescribeLayoutChange(const AttributeSet& previous, const AttributeSet& next)
{
  auto describe = [](const DataArray& array)
  { return std::string(ArrayLocationName(array.Location)) + " array '" + array.Name + "'"; };
  auto holds = [](const AttributeSet& set, const DataArray& array)
  {
    return std::any_of(set.Arrays.begin(),
      set.Arrays.end(),
      [&](const DataArray& other)
      { return other.Name == array.Name && other.Location == array.Location; });
  };
  std::string changes;
  auto add = [&](const std::string& change) { changes += (changes.empty() ? "" : ", ") + change; };
  for (const DataArray& array : next.Arrays)
  {
    if (!holds(previous, array))
    {
      add(describe(array) + " added");
    }
  }
  for (const DataArray& array : previous.Arrays)
  {
    if (!holds(next, array))
    {
      add(describe(array) + " removed");
    }
  }
  if (changes.empty() && previous.Arrays.size() == next.Arrays.size())
  {
    for (std::size_t i = 0; i < next.Arrays.size(); ++i)
    {
      if (!previous.Arrays[i].SameLayout(next.Arrays[i]))
      {
        add(describe(next.Arrays[i]) + " changed its type, components or roles, or moved");
      }
    }
  }
  return changes;
}

namespace
{
void ValidateBound(const ArrayBound& bound, const std::string& what)
{
  if (bound.Type == ArrayBound::Kind::Lossless)
  {
    return;
  }
  if (bound.Type != ArrayBound::Kind::Relative && bound.Type != ArrayBound::Kind::Absolute)
  {
    throw CodecError(
      what + " has an unknown bound kind " + std::to_string(static_cast<int>(bound.Type)));
  }
  if (!(bound.Value >= 0.0) || !std::isfinite(bound.Value))
  {
    throw CodecError(what + " " + std::to_string(bound.Value) + " is not a finite bound >= 0");
  }
  if (bound.Type == ArrayBound::Kind::Relative && bound.Value > 1.0)
  {
    throw CodecError(
      what + " " + std::to_string(bound.Value) + " is a relative bound above 1 (the whole range)");
  }
}
}

void FieldSettings::Validate() const
{
  ValidateBound({ ArrayBound::Kind::Relative, this->FieldError }, "FieldError");
  for (const auto& entry : this->Overrides)
  {
    ValidateBound(entry.second, "the bound of array '" + entry.first + "'");
  }
}

ArrayBound FieldSettings::BoundOf(const std::string& name) const
{
  const auto found = this->Overrides.find(name);
  if (found != this->Overrides.end())
  {
    return found->second;
  }
  return { ArrayBound::Kind::Relative, this->FieldError };
}

} // namespace aoc
