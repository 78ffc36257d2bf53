#include "vtkAffineOctreePieces.h"

#include "AffineOctreeCodec.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"

#include <map>
#include <utility>

namespace vtkAffineOctreePieces
{
namespace
{

std::string NameIn(vtkInformation* metaData)
{
  const char* name = metaData ? metaData->Get(vtkCompositeDataSet::NAME()) : nullptr;
  return name ? std::string(name) : std::string();
}

void AddIfNonEmpty(vtkDataObject* data,
  std::vector<aoc::HierarchyLevel> path,
  std::vector<Leaf>& out)
{
  auto* dataSet = vtkDataSet::SafeDownCast(data);
  if (dataSet && dataSet->GetNumberOfPoints() > 0)
  {
    out.push_back(Leaf{ std::move(path), dataSet });
  }
}

void AddPartitions(vtkPartitionedDataSet* partitioned,
  const std::vector<aoc::HierarchyLevel>& parent,
  std::vector<Leaf>& out)
{
  for (unsigned int j = 0; j < partitioned->GetNumberOfPartitions(); ++j)
  {
    std::vector<aoc::HierarchyLevel> path = parent;
    path.push_back({ j, partitioned->HasMetaData(j) ? NameIn(partitioned->GetMetaData(j)) : "" });
    AddIfNonEmpty(partitioned->GetPartitionAsDataObject(j), std::move(path), out);
  }
}

void AddBlocks(vtkDataObject* node,
  const std::vector<aoc::HierarchyLevel>& path,
  std::vector<Leaf>& out)
{
  if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(node))
  {
    for (unsigned int i = 0; i < blocks->GetNumberOfBlocks(); ++i)
    {
      std::vector<aoc::HierarchyLevel> child = path;
      child.push_back({ i, blocks->HasMetaData(i) ? NameIn(blocks->GetMetaData(i)) : "" });
      AddBlocks(blocks->GetBlock(i), child, out);
    }
  }
  else if (auto* pieces = vtkPartitionedDataSet::SafeDownCast(node)) // vtkMultiPieceDataSet too
  {
    AddPartitions(pieces, path, out);
  }
  else
  {
    AddIfNonEmpty(node, path, out);
  }
}

} // namespace

aoc::PieceHierarchy HierarchyOf(vtkDataObject* data)
{
  if (vtkPartitionedDataSetCollection::SafeDownCast(data))
  {
    return aoc::PieceHierarchy::PartitionedCollection;
  }
  if (vtkMultiBlockDataSet::SafeDownCast(data))
  {
    return aoc::PieceHierarchy::MultiBlock;
  }
  return aoc::PieceHierarchy::Partitioned;
}

std::vector<Leaf> NonEmptyLeaves(vtkDataObject* data)
{
  std::vector<Leaf> leaves;
  if (auto* collection = vtkPartitionedDataSetCollection::SafeDownCast(data))
  {
    for (unsigned int i = 0; i < collection->GetNumberOfPartitionedDataSets(); ++i)
    {
      if (vtkPartitionedDataSet* partitioned = collection->GetPartitionedDataSet(i))
      {
        AddPartitions(partitioned,
          { { i, collection->HasMetaData(i) ? NameIn(collection->GetMetaData(i)) : "" } },
          leaves);
      }
    }
  }
  else if (vtkMultiBlockDataSet::SafeDownCast(data))
  {
    AddBlocks(data, {}, leaves);
  }
  else if (auto* partitioned = vtkPartitionedDataSet::SafeDownCast(data))
  {
    AddPartitions(partitioned, {}, leaves);
  }
  else
  {
    AddIfNonEmpty(data, { { 0, "" } }, leaves);
  }
  return leaves;
}

std::string PathText(const std::vector<aoc::HierarchyLevel>& path)
{
  std::string text;
  for (const aoc::HierarchyLevel& level : path)
  {
    text += "/" + (level.Name.empty() ? "[" + std::to_string(level.ChildIndex) + "]" : level.Name);
  }
  return text.empty() ? "/" : text;
}

aoc::PieceIndex MergeRankIndices(const std::vector<aoc::PieceIndex>& ranks)
{
  aoc::PieceIndex merged;
  bool first = true;
  std::map<std::vector<aoc::HierarchyLevel>, std::size_t> holders;        // path -> rank
  std::map<std::vector<aoc::HierarchyLevel>, std::uint32_t> partitionsOf; // parent -> count
  for (std::size_t rank = 0; rank < ranks.size(); ++rank)
  {
    const aoc::PieceIndex& local = ranks[rank];
    if (local.Pieces.empty())
    {
      continue;
    }
    if (first)
    {
      merged.Hierarchy = local.Hierarchy;
      merged.TimeValues = local.TimeValues;
      first = false;
    }
    else if (local.Hierarchy != merged.Hierarchy || local.TimeValues != merged.TimeValues)
    {
      throw aoc::CodecError("rank " + std::to_string(rank) + " holds " +
        (local.Hierarchy != merged.Hierarchy ? "another kind of composite data set"
                                             : "other time steps") +
        " than the ranks before it");
    }
    for (aoc::PieceEntry piece : local.Pieces)
    {
      if (merged.Hierarchy == aoc::PieceHierarchy::MultiBlock)
      {
        const auto holder = holders.emplace(piece.Path, rank);
        if (!holder.second)
        {
          throw aoc::CodecError("block " + PathText(piece.Path) + " is held by ranks " +
            std::to_string(holder.first->second) + " and " + std::to_string(rank) +
            "; a block must be whole on one rank");
        }
      }
      else if (!piece.Path.empty())
      {
        std::vector<aoc::HierarchyLevel> parent(piece.Path.begin(), piece.Path.end() - 1);
        piece.Path.back().ChildIndex = partitionsOf[parent]++;
      }
      merged.Pieces.push_back(std::move(piece));
    }
  }
  return merged;
}

vtkSmartPointer<vtkDataObject> NewHierarchy(aoc::PieceHierarchy hierarchy)
{
  switch (hierarchy)
  {
    case aoc::PieceHierarchy::MultiBlock:
      return vtkSmartPointer<vtkMultiBlockDataSet>::New();
    case aoc::PieceHierarchy::PartitionedCollection:
      return vtkSmartPointer<vtkPartitionedDataSetCollection>::New();
    case aoc::PieceHierarchy::Partitioned:
      break;
  }
  return vtkSmartPointer<vtkPartitionedDataSet>::New();
}

namespace
{

/// The child slot `level` of `node`, made to exist (named); returns the child multiblock when
/// `makeBlocks` asks for one there.
vtkMultiBlockDataSet* LayOutBlock(vtkMultiBlockDataSet* node,
  const aoc::HierarchyLevel& level,
  bool makeBlocks)
{
  if (node->GetNumberOfBlocks() <= level.ChildIndex)
  {
    node->SetNumberOfBlocks(level.ChildIndex + 1);
  }
  if (!level.Name.empty())
  {
    node->GetMetaData(level.ChildIndex)->Set(vtkCompositeDataSet::NAME(), level.Name.c_str());
  }
  if (!makeBlocks)
  {
    return nullptr;
  }
  auto* child = vtkMultiBlockDataSet::SafeDownCast(node->GetBlock(level.ChildIndex));
  if (!child)
  {
    vtkNew<vtkMultiBlockDataSet> made;
    node->SetBlock(level.ChildIndex, made);
    child = made;
  }
  return child;
}

void LayOutPartition(vtkPartitionedDataSet* node, const aoc::HierarchyLevel& level)
{
  if (node->GetNumberOfPartitions() <= level.ChildIndex)
  {
    node->SetNumberOfPartitions(level.ChildIndex + 1);
  }
  if (!level.Name.empty())
  {
    node->GetMetaData(level.ChildIndex)->Set(vtkCompositeDataSet::NAME(), level.Name.c_str());
  }
}

vtkPartitionedDataSet* PartitionedOf(vtkPartitionedDataSetCollection* root,
  const aoc::HierarchyLevel& level)
{
  if (root->GetNumberOfPartitionedDataSets() <= level.ChildIndex)
  {
    root->SetNumberOfPartitionedDataSets(level.ChildIndex + 1);
  }
  if (!level.Name.empty())
  {
    root->GetMetaData(level.ChildIndex)->Set(vtkCompositeDataSet::NAME(), level.Name.c_str());
  }
  if (!root->GetPartitionedDataSet(level.ChildIndex))
  {
    vtkNew<vtkPartitionedDataSet> made;
    root->SetPartitionedDataSet(level.ChildIndex, made);
  }
  return root->GetPartitionedDataSet(level.ChildIndex);
}

} // namespace

void LayOut(const aoc::PieceIndex& index, vtkDataObject* root)
{
  for (const aoc::PieceEntry& piece : index.Pieces)
  {
    Place(root, index.Hierarchy, piece.Path, nullptr);
  }
}

void Place(vtkDataObject* root,
  aoc::PieceHierarchy hierarchy,
  const std::vector<aoc::HierarchyLevel>& path,
  vtkDataObject* leaf)
{
  if (path.empty())
  {
    throw aoc::CodecError("a piece has an empty block path");
  }
  if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(root))
  {
    for (std::size_t level = 0; level + 1 < path.size(); ++level)
    {
      blocks = LayOutBlock(blocks, path[level], true);
    }
    LayOutBlock(blocks, path.back(), false);
    if (leaf)
    {
      blocks->SetBlock(path.back().ChildIndex, leaf);
    }
    return;
  }
  vtkPartitionedDataSet* partitioned = vtkPartitionedDataSet::SafeDownCast(root);
  auto* collection = vtkPartitionedDataSetCollection::SafeDownCast(root);
  const bool fits = hierarchy == aoc::PieceHierarchy::PartitionedCollection
    ? (collection && path.size() == 2)
    : (partitioned && path.size() == 1);
  if (!fits)
  {
    throw aoc::CodecError(
      "the block path " + PathText(path) + " does not fit a " + root->GetClassName());
  }
  if (collection)
  {
    partitioned = PartitionedOf(collection, path[0]);
  }
  LayOutPartition(partitioned, path.back());
  if (leaf)
  {
    partitioned->SetPartition(path.back().ChildIndex, leaf);
  }
}

void PlaceInCopy(vtkDataObject* copy,
  const std::vector<aoc::HierarchyLevel>& path,
  vtkDataObject* leaf)
{
  vtkDataObject* node = copy;
  for (std::size_t level = 0; node && level < path.size(); ++level)
  {
    const unsigned int child = path[level].ChildIndex;
    const bool last = level + 1 == path.size();
    if (auto* collection = vtkPartitionedDataSetCollection::SafeDownCast(node))
    {
      node = !last && child < collection->GetNumberOfPartitionedDataSets()
        ? collection->GetPartitionedDataSet(child)
        : nullptr;
    }
    else if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(node))
    {
      if (last && child < blocks->GetNumberOfBlocks())
      {
        blocks->SetBlock(child, leaf);
        return;
      }
      node = child < blocks->GetNumberOfBlocks() ? blocks->GetBlock(child) : nullptr;
    }
    else if (auto* partitioned = vtkPartitionedDataSet::SafeDownCast(node))
    {
      if (last && child < partitioned->GetNumberOfPartitions())
      {
        partitioned->SetPartition(child, leaf);
        return;
      }
      node = nullptr;
    }
    else
    {
      node = nullptr;
    }
  }
  throw aoc::CodecError("the block path " + PathText(path) + " does not fit the " +
    (copy ? copy->GetClassName() : "null data object") + " it was found in");
}
}
