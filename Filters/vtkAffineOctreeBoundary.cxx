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
