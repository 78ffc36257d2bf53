// The VTK cell types an unstructured grid may hold (VTK 9.2's VTKCellType numbering, without
// depending on VTK): their names, and how many point ids a cell of each type has.
#ifndef AffineOctreeCellTypeTable_h
#define AffineOctreeCellTypeTable_h

#include <cstdint>
#include <string>

namespace aoc
{

/// VTK_POLYHEDRON: the one type with a face stream (Topology::PolyhedronFaces).
constexpr std::uint8_t PolyhedronCellType = 42;

struct CellTypeInfo
{
  /// VTK's name without the prefix, e.g. "HEXAHEDRON".
  const char* Name = nullptr;
  /// The number of point ids every cell of the type has; -1 if it varies from cell to cell.
  int Points = -1;
};

/// The type's entry, or nullptr for a value VTK 9.2 does not define.
const CellTypeInfo* FindCellType(std::uint8_t type);

/// "VTK_HEXAHEDRON (12)", or "unknown cell type 99", for messages.
std::string CellTypeLabel(std::uint8_t type);

} // namespace aoc

#endif
