#include "vtkAffineOctreeLeafSet.h"

#include "vtkAffineOctreePieces.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"

//------------------------------------------------------------------------------
bool vtkAffineOctreeLeafSet::Take(vtkDataObject* input, int frame, std::string& problem)
{
  this->Data.clear();
  this->Paths.clear();
  this->Composite = vtkCompositeDataSet::SafeDownCast(input) != nullptr;
  if (!this->Composite)
  {
    this->Data.push_back(input);
    return true;
  }
  for (vtkAffineOctreePieces::Leaf& leaf : vtkAffineOctreePieces::NonEmptyLeaves(input))
  {
    this->Data.push_back(leaf.Data);
    this->Paths.push_back(std::move(leaf.Path));
  }
  if (this->FixedAt < 0)
  {
    this->FixedAt = frame;
    this->FixedPaths = this->Paths;
    return true;
  }
  if (this->Paths == this->FixedPaths)
  {
    return true;
  }
  auto list = [](const std::vector<std::vector<aoc::HierarchyLevel>>& paths)
  {
    std::string text;
    for (const auto& path : paths)
    {
      text += (text.empty() ? "" : ", ") + vtkAffineOctreePieces::PathText(path);
    }
    return text.empty() ? std::string("none") : text;
  };
  problem = "Frame " + std::to_string(frame) + ": the leaves with points of the " +
    input->GetClassName() + " are " + list(this->Paths) + ", those of frame " +
    std::to_string(this->FixedAt) + " were " + list(this->FixedPaths) +
    "; each leaf is coded over time on its own, so the leaves must stay the same";
  return false;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeLeafSet::Forget()
{
  this->FixedAt = -1;
  this->FixedPaths.clear();
}

//------------------------------------------------------------------------------
std::string vtkAffineOctreeLeafSet::FrameLabel(std::size_t leaf, int frame) const
{
  std::string label = "Frame " + std::to_string(frame);
  if (this->Composite && leaf < this->Paths.size())
  {
    label += ", block " + vtkAffineOctreePieces::PathText(this->Paths[leaf]);
  }
  return label;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeLeafSet::CopyStructure(vtkDataObject* input, vtkDataObject* output) const
{
  auto* tree = vtkCompositeDataSet::SafeDownCast(output);
  tree->CopyStructure(vtkCompositeDataSet::SafeDownCast(input));
  tree->GetFieldData()->ShallowCopy(input->GetFieldData());
}

//------------------------------------------------------------------------------
void vtkAffineOctreeLeafSet::Place(std::size_t leaf,
  vtkDataObject* leafOutput,
  vtkDataObject* output) const
{
  vtkAffineOctreePieces::PlaceInCopy(output, this->Paths[leaf], leafOutput);
}
