// What a float array of a frame may be predicted from among the arrays of the same frame coded
// before it (FieldCoder's companion prediction): a point array from the cell array of the same
// quantity (a solver's element stress averaged to the points is the mean of its cells), or a
// magnitude array from the norms of its vector array.
#ifndef AffineOctreeArrayCompanion_h
#define AffineOctreeArrayCompanion_h

#include "AffineOctreeCodec.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoc
{

/// The cells each point belongs to, in cell order, as compressed rows: the cells of point i are
/// Cells[Offsets[i]] .. Cells[Offsets[i+1]-1]. Cells count in the order of cell arrays (verts,
/// lines, polys, strips, or an unstructured grid's cells), a cell listing a point twice twice.
struct PointCells
{
  std::vector<std::uint64_t> Offsets{ 0 };
  std::vector<std::uint32_t> Cells;

  static PointCells Of(const Topology& topology);
  /// One value a value of a point array with `cells`' components: the mean (float64, summed in
  /// the rows' order, non-finite values read as 0) of the reconstruction `cells` over the point's
  /// cells; 0 for a point in no cell.
  std::vector<double> Means(const DataArray& cells) const;
  std::size_t Bytes() const;
};

/// One value a tuple of a one-component array: the Euclidean norm (float64, components in order,
/// non-finite values read as 0) of each tuple of `vectors`.
std::vector<double> TupleNorms(const DataArray& vectors);

} // namespace aoc

#endif
