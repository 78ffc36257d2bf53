#include "CellTypeTable.h"

#include <array>

namespace aoc
{

namespace
{
constexpr int Variable = -1;

struct NumberedType
{
  std::uint8_t Type;
  CellTypeInfo Info;
};

constexpr NumberedType KnownTypes[] = {
  { 0, { "EMPTY_CELL", 0 } },
  { 1, { "VERTEX", 1 } },
  { 2, { "POLY_VERTEX", Variable } },
  { 3, { "LINE", 2 } },
  { 4, { "POLY_LINE", Variable } },
  { 5, { "TRIANGLE", 3 } },
  { 6, { "TRIANGLE_STRIP", Variable } },
  { 7, { "POLYGON", Variable } },
  { 8, { "PIXEL", 4 } },
  { 9, { "QUAD", 4 } },
  { 10, { "TETRA", 4 } },
  { 11, { "VOXEL", 8 } },
  { 12, { "HEXAHEDRON", 8 } },
  { 13, { "WEDGE", 6 } },
  { 14, { "PYRAMID", 5 } },
  { 15, { "PENTAGONAL_PRISM", 10 } },
  { 16, { "HEXAGONAL_PRISM", 12 } },
  { 21, { "QUADRATIC_EDGE", 3 } },
  { 22, { "QUADRATIC_TRIANGLE", 6 } },
  { 23, { "QUADRATIC_QUAD", 8 } },
  { 24, { "QUADRATIC_TETRA", 10 } },
  { 25, { "QUADRATIC_HEXAHEDRON", 20 } },
  { 26, { "QUADRATIC_WEDGE", 15 } },
  { 27, { "QUADRATIC_PYRAMID", 13 } },
  { 28, { "BIQUADRATIC_QUAD", 9 } },
  { 29, { "TRIQUADRATIC_HEXAHEDRON", 27 } },
  { 30, { "QUADRATIC_LINEAR_QUAD", 6 } },
  { 31, { "QUADRATIC_LINEAR_WEDGE", 12 } },
  { 32, { "BIQUADRATIC_QUADRATIC_WEDGE", 18 } },
  { 33, { "BIQUADRATIC_QUADRATIC_HEXAHEDRON", 24 } },
  { 34, { "BIQUADRATIC_TRIANGLE", 7 } },
  { 35, { "CUBIC_LINE", 4 } },
  { 36, { "QUADRATIC_POLYGON", Variable } },
  { 37, { "TRIQUADRATIC_PYRAMID", 19 } },
  { 41, { "CONVEX_POINT_SET", Variable } },
  { 42, { "POLYHEDRON", Variable } },
  { 51, { "PARAMETRIC_CURVE", Variable } },
  { 52, { "PARAMETRIC_SURFACE", Variable } },
  { 53, { "PARAMETRIC_TRI_SURFACE", Variable } },
  { 54, { "PARAMETRIC_QUAD_SURFACE", Variable } },
  { 55, { "PARAMETRIC_TETRA_REGION", Variable } },
  { 56, { "PARAMETRIC_HEX_REGION", Variable } },
  { 60, { "HIGHER_ORDER_EDGE", Variable } },
  { 61, { "HIGHER_ORDER_TRIANGLE", Variable } },
  { 62, { "HIGHER_ORDER_QUAD", Variable } },
  { 63, { "HIGHER_ORDER_POLYGON", Variable } },
  { 64, { "HIGHER_ORDER_TETRAHEDRON", Variable } },
  { 65, { "HIGHER_ORDER_WEDGE", Variable } },
  { 66, { "HIGHER_ORDER_PYRAMID", Variable } },
  { 67, { "HIGHER_ORDER_HEXAHEDRON", Variable } },
  { 68, { "LAGRANGE_CURVE", Variable } },
  { 69, { "LAGRANGE_TRIANGLE", Variable } },
  { 70, { "LAGRANGE_QUADRILATERAL", Variable } },
  { 71, { "LAGRANGE_TETRAHEDRON", Variable } },
  { 72, { "LAGRANGE_HEXAHEDRON", Variable } },
  { 73, { "LAGRANGE_WEDGE", Variable } },
  { 74, { "LAGRANGE_PYRAMID", Variable } },
  { 75, { "BEZIER_CURVE", Variable } },
  { 76, { "BEZIER_TRIANGLE", Variable } },
  { 77, { "BEZIER_QUADRILATERAL", Variable } },
  { 78, { "BEZIER_TETRAHEDRON", Variable } },
  { 79, { "BEZIER_HEXAHEDRON", Variable } },
  { 80, { "BEZIER_WEDGE", Variable } },
  { 81, { "BEZIER_PYRAMID", Variable } },
};

/// Indexed by type value: Name is null for the values VTK leaves undefined.
std::array<CellTypeInfo, 256> MakeTypeIndex()
{
  std::array<CellTypeInfo, 256> index{};
  for (const NumberedType& known : KnownTypes)
  {
    index[known.Type] = known.Info;
  }
  return index;
}

const std::array<CellTypeInfo, 256> TypeIndex = MakeTypeIndex();
}

const CellTypeInfo* FindCellType(std::uint8_t type)
{
  return TypeIndex[type].Name ? &TypeIndex[type] : nullptr;
}

std::string CellTypeLabel(std::uint8_t type)
{
  const CellTypeInfo* info = FindCellType(type);
  if (!info)
  {
    return "unknown cell type " + std::to_string(type);
  }
  return std::string("VTK_") + info->Name + " (" + std::to_string(type) + ")";
}

} // namespace aoc
