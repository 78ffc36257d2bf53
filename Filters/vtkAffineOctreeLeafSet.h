// The leaves a temporal AffineOctree filter codes, each with a codec state of its own: the input
// itself when it is a plain data set (or any other non-composite data object), or every leaf that
// holds points of a composite input (vtkMultiBlockDataSet, vtkPartitionedDataSet,
// vtkPartitionedDataSetCollection), found and named as the piece writer finds them. The set is
// fixed by the first frame that takes it, so that leaf i keeps its codec state from frame to
// frame; and the output is the input's structure rebuilt around the leaves' outputs. Not wrapped.
#ifndef vtkAffineOctreeLeafSet_h
#define vtkAffineOctreeLeafSet_h

#include "PieceIndex.h"

#include <cstddef>
#include <string>
#include <vector>

class vtkDataObject;

class vtkAffineOctreeLeafSet
{
public:
  /**
   * Takes the leaves of `input`, the data of `frame`. False, with `problem` naming the frame,
   * when a composite input holds other leaves with points than the frame that fixed the set.
   */
  bool Take(vtkDataObject* input, int frame, std::string& problem);
  /// The next Take() fixes the set anew (the input changed).
  void Forget();

  bool IsComposite() const { return this->Composite; }
  /// Leaves taken by the last Take(): 1 for a plain input, possibly 0 for a composite one.
  std::size_t Size() const { return this->Data.size(); }
  vtkDataObject* DataOf(std::size_t leaf) const { return this->Data[leaf]; }
  /// "Frame 3", or "Frame 3, block /fluid/[2]" for a leaf of a composite input: how messages
  /// name the frame of a leaf.
  std::string FrameLabel(std::size_t leaf, int frame) const;

  /**
   * Makes `output` (of the input's class) a copy of the input's structure without its leaves,
   * with the input's field data.
   */
  void CopyStructure(vtkDataObject* input, vtkDataObject* output) const;
  /// Puts `leafOutput` at the place of `leaf` in `output` (made by CopyStructure()).
  void Place(std::size_t leaf, vtkDataObject* leafOutput, vtkDataObject* output) const;

private:
  bool Composite = false;
  std::vector<vtkDataObject*> Data;
  std::vector<std::vector<aoc::HierarchyLevel>> Paths;
  /// The frame that fixed the set; -1 when none did yet.
  int FixedAt = -1;
  std::vector<std::vector<aoc::HierarchyLevel>> FixedPaths;
};

#endif
