#include "vtkAffineOctreeBoundary.h"

#include "AffineOctreeCodec.h"

#include "vtkObject.h"
#include "vtkSetGet.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <new>

namespace vtkAffineOctreeBoundary
{
namespace
{

template<typename Value>
void SetClamped(vtkObject* self,
  const char* property,
  Value value,
  Value minimum,
  Value maximum,
  Value& member)
{
  if (std::isnan(static_cast<double>(value)))
  {
    vtkErrorWithObjectMacro(self, << property << " cannot be NaN; it stays " << member);
    return;
  }
  const Value used = std::min(std::max(value, minimum), maximum);
  if (used != value)
  {
    vtkWarningWithObjectMacro(self,
      << property << " " << value << " is outside [" << minimum << ", " << maximum << "]; using "
      << used);
  }
  if (used != member)
  {
    member = used;
    self->Modified();
  }
}

} // namespace

void SetMaximumError(vtkObject* self, double value, double& member)
{
  if (value == aoc::CodecParameters::Lossless)
  {
    if (member != value)
    {
      member = value;
      self->Modified();
    }
    return;
  }
  SetClamped(self,
    "MaximumError",
    value,
    aoc::CodecParameters::MinimumMaximumError,
    aoc::CodecParameters::MaximumMaximumError,
    member);
}

void SetQuantizationBits(vtkObject* self, int value, int& member)
{
  SetClamped(self,
    "QuantizationBits",
    value,
    aoc::CodecParameters::MinimumQuantizationBits,
    aoc::CodecParameters::MaximumQuantizationBits,
    member);
}

void SetKeyframeInterval(vtkObject* self, int value, int& member)
{
  SetClamped(self, "KeyframeInterval", value, 0, std::numeric_limits<int>::max(), member);
}

void SetMode(vtkObject* self, int value, int& member)
{
  SetClamped(self,
    "Mode",
    value,
    static_cast<int>(aoc::CodingMode::Paper),
    aoc::NumberOfCodingModes - 1,
    member);
}

void SetNumberOfThreads(vtkObject* self, int value, int& member)
{
  SetClamped(self, "NumberOfThreads", value, 0, std::numeric_limits<int>::max(), member);
}

void SetFieldError(vtkObject* self, double value, double& member)
{
  SetClamped(self, "FieldError", value, 0.0, 1.0, member);
}

void AddArrayBound(vtkObject* self,
  const char* name,
  const char* kind,
  double value,
  std::map<std::string, aoc::ArrayBound>& bounds)
{
  const std::string array = name ? name : "";
  const std::string kindName = kind ? kind : "";
  aoc::ArrayBound bound;
  if (kindName == "absolute")
  {
    bound.Type = aoc::ArrayBound::Kind::Absolute;
  }
  else if (kindName == "relative")
  {
    bound.Type = aoc::ArrayBound::Kind::Relative;
  }
  else if (kindName == "lossless")
  {
    bound.Type = aoc::ArrayBound::Kind::Lossless;
    value = 0.0;
  }
  else
  {
    vtkErrorWithObjectMacro(self,
      << "The bound of array '" << array << "' has the kind '" << kindName
      << "'; use absolute, relative or lossless");
    return;
  }
  bound.Value = value;
  aoc::FieldSettings check;
  check.Overrides[array] = bound;
  try
  {
    check.Validate();
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorWithObjectMacro(self, << error.what());
    return;
  }
  const auto found = bounds.find(array);
  if (found == bounds.end() || found->second.Type != bound.Type ||
    found->second.Value != bound.Value)
  {
    bounds[array] = bound;
    self->Modified();
  }
}

void RemoveAllArrayBounds(vtkObject* self, std::map<std::string, aoc::ArrayBound>& bounds)
{
  if (!bounds.empty())
  {
    bounds.clear();
    self->Modified();
  }
}

void ReportCurrentException(vtkObject* self, const std::string& context)
{
  try
  {
    throw;
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorWithObjectMacro(self, << context << ": out of memory");
  }
  catch (const std::exception& error)
  {
    vtkErrorWithObjectMacro(self, << context << ": " << error.what());
  }
  catch (...)
  {
    vtkErrorWithObjectMacro(self, << context << ": unknown error");
  }
}
}
