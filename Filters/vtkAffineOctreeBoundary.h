// Guards where VTK callers meet the codec core, shared by every AffineOctree class: the codec
// properties' setters (a value out of range is clamped with a warning naming the property, the
// value given and the value used; NaN is refused with an error and changes nothing), and the
// report of any exception at a pipeline entry point, so that none leaves a VTK class. Not
// wrapped: an implementation detail of the module.
#ifndef vtkAffineOctreeBoundary_h
#define vtkAffineOctreeBoundary_h

#include "DataArrays.h"

#include <map>
#include <string>

class vtkObject;

namespace vtkAffineOctreeBoundary
{
///@{
/// The setters of the properties the encoder and the writer share: `member` of `self` becomes
/// `value` clamped to the property's range (Modified() when it changes).
void SetMaximumError(vtkObject* self, double value, double& member);
void SetQuantizationBits(vtkObject* self, int value, int& member);
void SetKeyframeInterval(vtkObject* self, int value, int& member);
void SetMode(vtkObject* self, int value, int& member);
void SetNumberOfThreads(vtkObject* self, int value, int& member);
///@}

/// Defines the five setters above for `Class` (which declares them and has members of the
/// properties' names): one definition for the encoder and the writer.
#define vtkAffineOctreeDefineCodecSetters(Class)                                                   \
  void Class::SetMaximumError(double value)                                                        \
  {                                                                                                \
    vtkAffineOctreeBoundary::SetMaximumError(this, value, this->MaximumError);                     \
  }                                                                                                \
  void Class::SetQuantizationBits(int value)                                                       \
  {                                                                                                \
    vtkAffineOctreeBoundary::SetQuantizationBits(this, value, this->QuantizationBits);             \
  }                                                                                                \
  void Class::SetKeyframeInterval(int value)                                                       \
  {                                                                                                \
    vtkAffineOctreeBoundary::SetKeyframeInterval(this, value, this->KeyframeInterval);             \
  }                                                                                                \
  void Class::SetMode(int value)                                                                   \
  {                                                                                                \
    vtkAffineOctreeBoundary::SetMode(this, value, this->Mode);                                     \
  }                                                                                                \
  void Class::SetNumberOfThreads(int value)                                                        \
  {                                                                                                \
    vtkAffineOctreeBoundary::SetNumberOfThreads(this, value, this->NumberOfThreads);               \
  }                                                                                                \
  static_assert(true, "a semicolon follows the macro")

///@{
/// The array properties the encoder and the writer share: FieldError (clamped to [0, 1] like
/// the codec properties) and the array bound table, whose `kind` is "absolute", "relative" or
/// "lossless": an unknown kind or an invalid value is refused with an error naming the array.
void SetFieldError(vtkObject* self, double value, double& member);
void AddArrayBound(vtkObject* self,
  const char* name,
  const char* kind,
  double value,
  std::map<std::string, aoc::ArrayBound>& bounds);
void RemoveAllArrayBounds(vtkObject* self, std::map<std::string, aoc::ArrayBound>& bounds);
///@}

/// Defines SetFieldError, AddArrayBound, RemoveAllArrayBounds and GetNumberOfArrayBounds for
/// `Class`, which has a FieldError member and keeps its table in Internal->ArrayBounds.
#define vtkAffineOctreeDefineFieldSetters(Class)                                                   \
  void Class::SetFieldError(double value)                                                          \
  {                                                                                                \
    vtkAffineOctreeBoundary::SetFieldError(this, value, this->FieldError);                         \
  }                                                                                                \
  void Class::AddArrayBound(const char* name, const char* kind, double value)                      \
  {                                                                                                \
    vtkAffineOctreeBoundary::AddArrayBound(this, name, kind, value, this->Internal->ArrayBounds);  \
  }                                                                                                \
  void Class::RemoveAllArrayBounds()                                                               \
  {                                                                                                \
    vtkAffineOctreeBoundary::RemoveAllArrayBounds(this, this->Internal->ArrayBounds);              \
  }                                                                                                \
  int Class::GetNumberOfArrayBounds() const                                                        \
  {                                                                                                \
    return static_cast<int>(this->Internal->ArrayBounds.size());                                   \
  }                                                                                                \
  static_assert(true, "a semicolon follows the macro")

/// Reports the exception being handled (call it from a catch block) on `self` with
/// vtkErrorMacro: `context` (where: the frame, the file), then what went wrong.
void ReportCurrentException(vtkObject* self, const std::string& context);
}

#endif
