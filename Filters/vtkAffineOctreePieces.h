// Between composite VTK data (vtkMultiBlockDataSet, vtkPartitionedDataSet(Collection), or a plain
// data set that is one piece of a distributed one) and the pieces of a piece index: which leaves
// a rank holds, with their place in the hierarchy, and the same hierarchy rebuilt around decoded
// leaves. Not wrapped: an implementation detail of the piece writer and reader, and of the
// encoder and decoder filters on composite input.
#ifndef vtkAffineOctreePieces_h
#define vtkAffineOctreePieces_h

#include "PieceIndex.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkDataSet;

namespace vtkAffineOctreePieces
{
struct Leaf
{
  std::vector<aoc::HierarchyLevel> Path;
  vtkDataSet* Data = nullptr;
};

/// The kind of hierarchy `data` is (a plain data set is a partition of a distributed one).
aoc::PieceHierarchy HierarchyOf(vtkDataObject* data);

/// The leaves of `data` that hold points, in the composite's order. A plain data set is one leaf
/// whose path is the single level {0, ""}.
std::vector<Leaf> NonEmptyLeaves(vtkDataObject* data);

/// "/a/b[2]": a path as messages show it (a level without a name shows its index).
std::string PathText(const std::vector<aoc::HierarchyLevel>& path);

/// Merges the pieces every rank wrote (in rank order) into one index. Partitions are numbered in
/// that order under their parent, so the partitions of every rank come out side by side; a block
/// of a multiblock held by two ranks is an error (CodecError naming the block).
aoc::PieceIndex MergeRankIndices(const std::vector<aoc::PieceIndex>& ranks);

/// A new empty data object of the hierarchy's type.
vtkSmartPointer<vtkDataObject> NewHierarchy(aoc::PieceHierarchy hierarchy);
/// Makes room for every piece of `index` in `root` (made by NewHierarchy), named as in the index,
/// with no data in it.
void LayOut(const aoc::PieceIndex& index, vtkDataObject* root);
/// Sets `leaf` at `path` in `root` (laid out by LayOut).
void Place(vtkDataObject* root,
  aoc::PieceHierarchy hierarchy,
  const std::vector<aoc::HierarchyLevel>& path,
  vtkDataObject* leaf);
/// Sets `leaf` at `path` (found by NonEmptyLeaves) in `copy`, a copy of the structure of the
/// composite the path was found in (vtkCompositeDataSet::CopyStructure), whatever its mix of
/// multiblocks and multi-piece data sets. Throws aoc::CodecError if the path does not fit.
void PlaceInCopy(vtkDataObject* copy,
  const std::vector<aoc::HierarchyLevel>& path,
  vtkDataObject* leaf);
}

#endif
