// Conversions between the point, cell and field arrays of a VTK data set and the codec core's
// aoc::AttributeSet, shared by the AffineOctree filters, reader and writer and by the aoctree
// command-line tool (which links this module for its .vtu/.vtp/.vtk files). Every vtkDataArray
// type, vtkBitArray and vtkStringArray travels with its name, components, component names and
// attribute roles; DataArray::SourceType keeps the VTK type id, so a vtkIdTypeArray or a
// vtkCharArray comes back as the same class. Not wrapped: plain functions of the module.
#ifndef vtkAffineOctreeArrays_h
#define vtkAffineOctreeArrays_h

#include "AffineOctreeFiltersModule.h" // for export macro
#include "DataArrays.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkAbstractArray;
class vtkDataArraySelection;
class vtkDataSet;
class vtkFieldData;

namespace vtkAffineOctreeArrays
{
/// The core's value type of a VTK data type id (VTK_FLOAT, VTK_ID_TYPE, VTK_BIT, VTK_STRING...);
/// false for a type the codec cannot carry (vtkVariantArray's, opaque ones).
AFFINEOCTREEFILTERS_EXPORT bool ValueTypeOf(int vtkType, aoc::ValueType& type);
/// The VTK type id an array of `type` is rebuilt as when its SourceType does not name one.
AFFINEOCTREEFILTERS_EXPORT int DefaultVTKType(aoc::ValueType type);

/// One VTK array as the core sees it. Throws aoc::CodecError naming the array (and `location`)
/// if its type cannot be carried.
AFFINEOCTREEFILTERS_EXPORT aoc::DataArray ToDataArray(vtkAbstractArray* array,
  aoc::ArrayLocation location,
  std::uint32_t roles);
/// The VTK array `array` describes, of its SourceType's class (or DefaultVTKType's). Throws
/// aoc::CodecError naming the array if its values do not fit its layout.
AFFINEOCTREEFILTERS_EXPORT vtkSmartPointer<vtkAbstractArray> ToVTKArray(
  const aoc::DataArray& array);

/// Every point, cell and field array of `mesh`, in that order, with the active-attribute roles of
/// the point and cell arrays. Point (cell) arrays that `pointSelection` (`cellSelection`) does
/// not enable are left out, their names ("point array 'p'") appended to `dropped`; a null
/// selection takes every array. Field arrays the codec itself adds ("AffineOctree..." names) are
/// not data and are left out. Throws aoc::CodecError naming an array that cannot be carried.
AFFINEOCTREEFILTERS_EXPORT aoc::AttributeSet ExtractAttributes(vtkDataSet* mesh,
  vtkDataArraySelection* pointSelection,
  vtkDataArraySelection* cellSelection,
  std::vector<std::string>* dropped);

/// Replaces the point and cell data of `mesh` by the point and cell arrays of `attributes` (with
/// their roles) and adds its field arrays to the field data.
AFFINEOCTREEFILTERS_EXPORT void AssignAttributes(const aoc::AttributeSet& attributes,
  vtkDataSet* mesh);

/// Adds the name of every point (cell) array of `mesh` to `pointSelection` (`cellSelection`),
/// keeping the setting of the names already there, so that the selections list the input's
/// arrays.
AFFINEOCTREEFILTERS_EXPORT void RegisterArrayNames(vtkDataSet* mesh,
  vtkDataArraySelection* pointSelection,
  vtkDataArraySelection* cellSelection);

/// The name of the array that shows the reconstruction error of the array named `name`.
AFFINEOCTREEFILTERS_EXPORT std::string ReconstructionErrorName(const std::string& name);

/// Per tuple, the largest |reconstructed - input| over the components of a floating-point point
/// or cell array (0 where both hold the same NaN or infinity), named ReconstructionErrorName;
/// null if `input` is not a numeric array of the same shape.
AFFINEOCTREEFILTERS_EXPORT vtkSmartPointer<vtkAbstractArray> ReconstructionErrorArray(
  const aoc::DataArray& reconstructed,
  vtkAbstractArray* input);

/// True for the names of the field arrays the codec adds ("AffineOctreePacket", ...).
AFFINEOCTREEFILTERS_EXPORT bool IsCodecArrayName(const char* name);
}

#endif
