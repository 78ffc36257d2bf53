#include "vtkAffineOctreeArrays.h"

#include "AffineOctreeCodec.h"

#include "vtkBitArray.h"
#include "vtkCellData.h"
#include "vtkCharArray.h"
#include "vtkDataArray.h"
#include "vtkDataArraySelection.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkLongArray.h"
#include "vtkLongLongArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkSignedCharArray.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"
#include "vtkUnsignedLongArray.h"
#include "vtkUnsignedLongLongArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

namespace vtkAffineOctreeArrays
{
namespace
{
constexpr const char* CodecArrayPrefix = "AffineOctree";

template<typename Value>
aoc::ValueType NumericValueType()
{
  if (std::is_floating_point<Value>::value)
  {
    return sizeof(Value) == 4 ? aoc::ValueType::Float32 : aoc::ValueType::Float64;
  }
  const bool isSigned = std::is_signed<Value>::value;
  switch (sizeof(Value))
  {
    case 1:
      return isSigned ? aoc::ValueType::Int8 : aoc::ValueType::UInt8;
    case 2:
      return isSigned ? aoc::ValueType::Int16 : aoc::ValueType::UInt16;
    case 4:
      return isSigned ? aoc::ValueType::Int32 : aoc::ValueType::UInt32;
    default:
      return isSigned ? aoc::ValueType::Int64 : aoc::ValueType::UInt64;
  }
}

std::string Describe(aoc::ArrayLocation location, const char* name)
{
  return std::string(aoc::ArrayLocationName(location)) + " array '" + (name ? name : "") + "'";
}

std::string Describe(const aoc::DataArray& array)
{
  return Describe(array.Location, array.Name.c_str());
}

std::uint32_t RolesOf(vtkDataSetAttributes* attributes, vtkAbstractArray* array)
{
  std::uint32_t roles = 0;
  for (int role = 0; role < vtkDataSetAttributes::NUM_ATTRIBUTES; ++role)
  {
    if (attributes->GetAbstractAttribute(role) == array)
    {
      roles |= 1u << role;
    }
  }
  return roles;
}

void ExtractLocation(vtkFieldData* data,
  aoc::ArrayLocation location,
  vtkDataArraySelection* selection,
  std::vector<std::string>* dropped,
  aoc::AttributeSet& result)
{
  auto* attributes = vtkDataSetAttributes::SafeDownCast(data);
  for (int i = 0; i < data->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = data->GetAbstractArray(i);
    const char* name = array->GetName();
    if (location == aoc::ArrayLocation::Field && IsCodecArrayName(name))
    {
      continue;
    }
    if (selection && !selection->ArrayIsEnabled(name ? name : ""))
    {
      if (dropped)
      {
        dropped->push_back(Describe(location, name));
      }
      continue;
    }
    result.Arrays.push_back(
      ToDataArray(array, location, attributes ? RolesOf(attributes, array) : 0));
  }
}

void AssignLocation(const aoc::AttributeSet& attributes,
  aoc::ArrayLocation location,
  vtkFieldData* data)
{
  auto* roles = vtkDataSetAttributes::SafeDownCast(data);
  for (const aoc::DataArray& array : attributes.Arrays)
  {
    if (array.Location != location)
    {
      continue;
    }
    const int index = data->AddArray(ToVTKArray(array));
    for (int role = 0; roles && role < vtkDataSetAttributes::NUM_ATTRIBUTES; ++role)
    {
      if (array.Roles & (1u << role))
      {
        roles->SetActiveAttribute(index, role);
      }
    }
  }
}

void RegisterNames(vtkFieldData* data, vtkDataArraySelection* selection)
{
  for (int i = 0; selection && i < data->GetNumberOfArrays(); ++i)
  {
    const char* name = data->GetArrayName(i);
    if (!selection->ArrayExists(name ? name : ""))
    {
      selection->AddArray(name ? name : "", selection->GetUnknownArraySetting() != 0);
    }
  }
}

/// A new array of the usual class of `vtkType` (vtkAbstractArray::CreateArray makes the
/// fixed-size classes, vtkTypeFloat32Array for VTK_FLOAT, ...); null for other types.
vtkAbstractArray* NewArrayOfType(int vtkType)
{
  switch (vtkType)
  {
    case VTK_BIT:
      return vtkBitArray::New();
    case VTK_STRING:
      return vtkStringArray::New();
    case VTK_CHAR:
      return vtkCharArray::New();
    case VTK_SIGNED_CHAR:
      return vtkSignedCharArray::New();
    case VTK_UNSIGNED_CHAR:
      return vtkUnsignedCharArray::New();
    case VTK_SHORT:
      return vtkShortArray::New();
    case VTK_UNSIGNED_SHORT:
      return vtkUnsignedShortArray::New();
    case VTK_INT:
      return vtkIntArray::New();
    case VTK_UNSIGNED_INT:
      return vtkUnsignedIntArray::New();
    case VTK_LONG:
      return vtkLongArray::New();
    case VTK_UNSIGNED_LONG:
      return vtkUnsignedLongArray::New();
    case VTK_LONG_LONG:
      return vtkLongLongArray::New();
    case VTK_UNSIGNED_LONG_LONG:
      return vtkUnsignedLongLongArray::New();
    case VTK_ID_TYPE:
      return vtkIdTypeArray::New();
    case VTK_FLOAT:
      return vtkFloatArray::New();
    case VTK_DOUBLE:
      return vtkDoubleArray::New();
    default:
      return nullptr;
  }
}

/// |a - b|, 0 for identical values (NaN with NaN, infinities of one sign).
double Difference(double a, double b)
{
  if (a == b || (std::isnan(a) && std::isnan(b)))
  {
    return 0.0;
  }
  return std::abs(a - b);
}
} // namespace

bool ValueTypeOf(int vtkType, aoc::ValueType& type)
{
  switch (vtkType)
  {
    case VTK_BIT:
      type = aoc::ValueType::Bit;
      return true;
    case VTK_STRING:
      type = aoc::ValueType::String;
      return true;
      vtkTemplateMacro(type = NumericValueType<VTK_TT>(); return true);
    default:
      return false;
  }
}

int DefaultVTKType(aoc::ValueType type)
{
  switch (type)
  {
    case aoc::ValueType::Int8:
      return VTK_SIGNED_CHAR;
    case aoc::ValueType::UInt8:
      return VTK_UNSIGNED_CHAR;
    case aoc::ValueType::Int16:
      return VTK_SHORT;
    case aoc::ValueType::UInt16:
      return VTK_UNSIGNED_SHORT;
    case aoc::ValueType::Int32:
      return VTK_INT;
    case aoc::ValueType::UInt32:
      return VTK_UNSIGNED_INT;
    case aoc::ValueType::Int64:
      return VTK_LONG_LONG;
    case aoc::ValueType::UInt64:
      return VTK_UNSIGNED_LONG_LONG;
    case aoc::ValueType::Float32:
      return VTK_FLOAT;
    case aoc::ValueType::Float64:
      return VTK_DOUBLE;
    case aoc::ValueType::Bit:
      return VTK_BIT;
    case aoc::ValueType::String:
      return VTK_STRING;
  }
  return VTK_VOID;
}

aoc::DataArray ToDataArray(vtkAbstractArray* array,
  aoc::ArrayLocation location,
  std::uint32_t roles)
{
  aoc::DataArray result;
  result.Name = array->GetName() ? array->GetName() : "";
  result.Location = location;
  result.SourceType = array->GetDataType();
  if (!ValueTypeOf(result.SourceType, result.Type))
  {
    throw aoc::CodecError(Describe(location, array->GetName()) + " is a " + array->GetClassName() +
      ", which the codec cannot carry (deselect it to drop it)");
  }
  result.Components = static_cast<std::uint32_t>(array->GetNumberOfComponents());
  result.Tuples = static_cast<std::uint64_t>(array->GetNumberOfTuples());
  result.Roles = roles;
  bool named = false;
  for (int c = 0; c < array->GetNumberOfComponents(); ++c)
  {
    named = named || array->GetComponentName(c) != nullptr;
  }
  for (int c = 0; named && c < array->GetNumberOfComponents(); ++c)
  {
    const char* component = array->GetComponentName(c);
    result.ComponentNames.emplace_back(component ? component : "");
  }

  const vtkIdType values = array->GetNumberOfValues();
  if (auto* strings = vtkStringArray::SafeDownCast(array))
  {
    result.Strings.reserve(static_cast<std::size_t>(values));
    for (vtkIdType i = 0; i < values; ++i)
    {
      result.Strings.push_back(strings->GetValue(i));
    }
  }
  else if (auto* bits = vtkBitArray::SafeDownCast(array))
  {
    result.Values.resize(static_cast<std::size_t>(values));
    for (vtkIdType i = 0; i < values; ++i)
    {
      result.Values[i] = bits->GetValue(i) ? 1 : 0;
    }
  }
  else
  {
    // Arrays of other memory layouts (structure of arrays, implicit ones) are copied to the
    // usual interleaved layout first.
    vtkSmartPointer<vtkDataArray> contiguous = vtkDataArray::SafeDownCast(array);
    if (!contiguous->HasStandardMemoryLayout())
    {
      contiguous.TakeReference(vtkDataArray::CreateDataArray(result.SourceType));
      contiguous->DeepCopy(array);
    }
    result.Values.resize(static_cast<std::size_t>(values) * aoc::ValueBytes(result.Type));
    if (!result.Values.empty())
    {
      std::memcpy(result.Values.data(), contiguous->GetVoidPointer(0), result.Values.size());
    }
  }
  return result;
}

vtkSmartPointer<vtkAbstractArray> ToVTKArray(const aoc::DataArray& array)
{
  aoc::ValueType sourceValueType;
  const int vtkType =
    ValueTypeOf(array.SourceType, sourceValueType) && sourceValueType == array.Type
    ? array.SourceType
    : DefaultVTKType(array.Type);
  vtkSmartPointer<vtkAbstractArray> result;
  result.TakeReference(NewArrayOfType(vtkType));
  if (!result || array.Components == 0)
  {
    throw aoc::CodecError(Describe(array) + " has no VTK array class (type " +
      aoc::ValueTypeName(array.Type) + ", " + std::to_string(array.Components) + " components)");
  }
  result->SetName(array.Name.c_str());
  result->SetNumberOfComponents(static_cast<int>(array.Components));
  const std::uint64_t values = array.Tuples * array.Components;
  const bool isString = array.Type == aoc::ValueType::String;
  const std::size_t expected = isString ? array.Strings.size() : array.Values.size();
  const std::uint64_t bytes = isString ? values : values * aoc::ValueBytes(array.Type);
  if (expected != bytes)
  {
    throw aoc::CodecError(Describe(array) + " holds " + std::to_string(expected) +
      (isString ? " strings" : " bytes") + " for " + std::to_string(array.Tuples) + " tuples of " +
      std::to_string(array.Components));
  }
  result->SetNumberOfTuples(static_cast<vtkIdType>(array.Tuples));
  for (std::size_t c = 0; c < array.ComponentNames.size() && c < array.Components; ++c)
  {
    if (!array.ComponentNames[c].empty())
    {
      result->SetComponentName(static_cast<vtkIdType>(c), array.ComponentNames[c].c_str());
    }
  }
  if (auto* strings = vtkStringArray::SafeDownCast(result))
  {
    for (std::size_t i = 0; i < array.Strings.size(); ++i)
    {
      strings->SetValue(static_cast<vtkIdType>(i), array.Strings[i]);
    }
  }
  else if (auto* bits = vtkBitArray::SafeDownCast(result))
  {
    for (std::size_t i = 0; i < array.Values.size(); ++i)
    {
      bits->SetValue(static_cast<vtkIdType>(i), array.Values[i] ? 1 : 0);
    }
  }
  else if (!array.Values.empty())
  {
    std::memcpy(result->GetVoidPointer(0), array.Values.data(), array.Values.size());
  }
  return result;
}

aoc::AttributeSet ExtractAttributes(vtkDataSet* mesh,
  vtkDataArraySelection* pointSelection,
  vtkDataArraySelection* cellSelection,
  std::vector<std::string>* dropped)
{
  aoc::AttributeSet result;
  ExtractLocation(mesh->GetPointData(), aoc::ArrayLocation::Point, pointSelection, dropped, result);
  ExtractLocation(mesh->GetCellData(), aoc::ArrayLocation::Cell, cellSelection, dropped, result);
  ExtractLocation(mesh->GetFieldData(), aoc::ArrayLocation::Field, nullptr, nullptr, result);
  return result;
}

void AssignAttributes(const aoc::AttributeSet& attributes, vtkDataSet* mesh)
{
  mesh->GetPointData()->Initialize();
  mesh->GetCellData()->Initialize();
  AssignLocation(attributes, aoc::ArrayLocation::Point, mesh->GetPointData());
  AssignLocation(attributes, aoc::ArrayLocation::Cell, mesh->GetCellData());
  AssignLocation(attributes, aoc::ArrayLocation::Field, mesh->GetFieldData());
}

void RegisterArrayNames(vtkDataSet* mesh,
  vtkDataArraySelection* pointSelection,
  vtkDataArraySelection* cellSelection)
{
  RegisterNames(mesh->GetPointData(), pointSelection);
  RegisterNames(mesh->GetCellData(), cellSelection);
}

std::string ReconstructionErrorName(const std::string& name)
{
  return name + "ReconstructionError";
}

vtkSmartPointer<vtkAbstractArray> ReconstructionErrorArray(const aoc::DataArray& reconstructed,
  vtkAbstractArray* input)
{
  auto* inputValues = vtkDataArray::SafeDownCast(input);
  if (!aoc::IsFloatingPoint(reconstructed.Type) || !inputValues ||
    inputValues->GetNumberOfComponents() != static_cast<int>(reconstructed.Components) ||
    static_cast<std::uint64_t>(inputValues->GetNumberOfTuples()) != reconstructed.Tuples)
  {
    return nullptr;
  }
  const int components = static_cast<int>(reconstructed.Components);
  const bool isDouble = reconstructed.Type == aoc::ValueType::Float64;
  auto valueAt = [&](std::size_t index)
  {
    if (isDouble)
    {
      double value;
      std::memcpy(&value, reconstructed.Values.data() + 8 * index, 8);
      return value;
    }
    float value;
    std::memcpy(&value, reconstructed.Values.data() + 4 * index, 4);
    return static_cast<double>(value);
  };
  vtkNew<vtkDoubleArray> errors;
  errors->SetName(ReconstructionErrorName(reconstructed.Name).c_str());
  errors->SetNumberOfValues(static_cast<vtkIdType>(reconstructed.Tuples));
  for (vtkIdType tuple = 0; tuple < errors->GetNumberOfValues(); ++tuple)
  {
    double largest = 0.0;
    for (int c = 0; c < components; ++c)
    {
      largest = std::max(largest,
        Difference(valueAt(static_cast<std::size_t>(tuple) * components + c),
          inputValues->GetComponent(tuple, c)));
    }
    errors->SetValue(tuple, largest);
  }
  return errors;
}

bool IsCodecArrayName(const char* name)
{
  return name && std::strncmp(name, CodecArrayPrefix, std::strlen(CodecArrayPrefix)) == 0;
}
}
