#include "vtkAffineOctreePieceWriter.h"

#include "AffineOctreeCodec.h"
#include "PieceIndex.h"
#include "vtkAffineOctreePieces.h"

#include "vtkCommunicator.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

struct vtkAffineOctreePieceWriter::Internals
{
  struct Piece
  {
    vtkSmartPointer<vtkAffineOctreeWriter> Writer;
    std::vector<aoc::HierarchyLevel> Path;
    /// Relative to the index.
    std::string FileName;
  };
  std::vector<Piece> Local;
  aoc::PieceHierarchy Hierarchy = aoc::PieceHierarchy::Partitioned;
  std::vector<double> TimeValues;
};

vtkStandardNewMacro(vtkAffineOctreePieceWriter);

namespace
{
int LocalRank()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller ? controller->GetLocalProcessId() : 0;
}

int NumberOfRanks()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller ? controller->GetNumberOfProcesses() : 1;
}

/// True on every rank if `success` is true on every rank.
bool AllSucceeded(bool success)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return success;
  }
  const int failed = success ? 0 : 1;
  int anyFailed = 0;
  controller->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
  return anyFailed == 0;
}
}

//------------------------------------------------------------------------------
vtkAffineOctreePieceWriter::vtkAffineOctreePieceWriter()
  : Pieces(new Internals)
{
}

//------------------------------------------------------------------------------
vtkAffineOctreePieceWriter::~vtkAffineOctreePieceWriter() = default;

//------------------------------------------------------------------------------
int vtkAffineOctreePieceWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreePieceWriter::WriteFrame(int frame, double time, vtkDataObject* input)
{
  Internals& pieces = *this->Pieces;
  const std::vector<vtkAffineOctreePieces::Leaf> leaves =
    vtkAffineOctreePieces::NonEmptyLeaves(input);
  if (frame == 0)
  {
    pieces.Local.clear();
    pieces.TimeValues.clear();
    this->NumberOfLocalPieces = 0;
    this->NumberOfPieces = 0;
    pieces.Hierarchy = vtkAffineOctreePieces::HierarchyOf(input);
    for (std::size_t leaf = 0; leaf < leaves.size(); ++leaf)
    {
      Internals::Piece piece;
      piece.FileName = aoc::PieceFileName(this->FileName, LocalRank(), static_cast<int>(leaf));
      piece.Path = leaves[leaf].Path;
      piece.Writer = vtkSmartPointer<vtkAffineOctreeWriter>::New();
      piece.Writer->SetFileName(
        aoc::PieceFilePath(this->FileName, aoc::PieceEntry{ piece.FileName, {}, 0, 0 }).c_str());
      this->CopyCodecProperties(piece.Writer);
      pieces.Local.push_back(piece);
    }
    if (!leaves.empty())
    {
      const std::filesystem::path folder =
        std::filesystem::path(pieces.Local.front().Writer->GetFileName()).parent_path();
      std::error_code error;
      std::filesystem::create_directories(folder, error);
      if (error)
      {
        vtkErrorMacro(
          "Cannot create the piece folder " << folder.string() << ": " << error.message());
        return false;
      }
    }
  }
  bool same = leaves.size() == pieces.Local.size();
  for (std::size_t leaf = 0; same && leaf < leaves.size(); ++leaf)
  {
    same = leaves[leaf].Path == pieces.Local[leaf].Path;
  }
  if (!same)
  {
    vtkErrorMacro("Frame " << frame << ": rank " << LocalRank() << " holds " << leaves.size()
                           << " pieces with points, frame 0 had " << pieces.Local.size()
                           << " (or others); the pieces must stay the same over time");
    return false;
  }
  pieces.TimeValues.push_back(time);
  for (std::size_t leaf = 0; leaf < leaves.size(); ++leaf)
  {
    if (!pieces.Local[leaf].Writer->WriteFrame(frame, time, leaves[leaf].Data))
    {
      vtkErrorMacro("Frame " << frame << ": piece "
                             << vtkAffineOctreePieces::PathText(leaves[leaf].Path) << " of rank "
                             << LocalRank() << " failed; " << this->FileName << " is not written");
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreePieceWriter::AgreeAcrossRanks(int frame, bool success, vtkDataObject*)
{
  const bool all = AllSucceeded(success);
  if (success && !all)
  {
    vtkErrorMacro(
      "Frame " << frame << ": another rank failed; " << this->FileName << " is not written");
  }
  if (!all)
  {
    this->Pieces->Local.clear(); // removes the uncommitted piece files
  }
  return all;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreePieceWriter::CommitFiles()
{
  Internals& pieces = *this->Pieces;
  bool committed = true;
  this->BytesWritten = 0;
  for (Internals::Piece& piece : pieces.Local)
  {
    committed = piece.Writer->CommitFile() && committed;
    this->BytesWritten += piece.Writer->GetBytesWritten();
  }
  this->NumberOfLocalPieces = static_cast<int>(pieces.Local.size());
  const bool written = AllSucceeded(committed) && this->WriteIndex();
  pieces.Local.clear();
  return written;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreePieceWriter::WriteIndex()
{
  Internals& pieces = *this->Pieces;
  aoc::PieceIndex local;
  local.Hierarchy = pieces.Hierarchy;
  local.TimeValues = pieces.TimeValues;
  for (const Internals::Piece& piece : pieces.Local)
  {
    local.Pieces.push_back(aoc::PieceEntry{ piece.FileName,
      piece.Path,
      static_cast<std::uint32_t>(pieces.TimeValues.size()),
      piece.Writer->GetBytesWritten() });
  }
  const std::vector<std::uint8_t> bytes = aoc::SerializePieceIndex(local);

  // Every rank's own index, gathered on the first rank: a few bytes per piece.
  const int ranks = NumberOfRanks();
  std::vector<aoc::PieceIndex> rankIndices;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (ranks < 2)
  {
    rankIndices.push_back(local);
  }
  else
  {
    const vtkIdType length = static_cast<vtkIdType>(bytes.size());
    std::vector<vtkIdType> lengths(ranks, 0), offsets(ranks, 0);
    controller->Gather(&length, lengths.data(), 1, 0);
    vtkIdType total = 0;
    for (int rank = 0; rank < ranks; ++rank)
    {
      offsets[rank] = total;
      total += lengths[rank];
    }
    std::vector<std::uint8_t> gathered(static_cast<std::size_t>(total) + 1);
    controller->GatherV(bytes.data(), gathered.data(), length, lengths.data(), offsets.data(), 0);
    for (int rank = 0; LocalRank() == 0 && rank < ranks; ++rank)
    {
      rankIndices.push_back(aoc::ParsePieceIndex(gathered.data() + offsets[rank],
        static_cast<std::size_t>(lengths[rank]),
        "of rank " + std::to_string(rank)));
    }
  }

  int count = 0;
  if (LocalRank() == 0)
  {
    try
    {
      const aoc::PieceIndex merged = vtkAffineOctreePieces::MergeRankIndices(rankIndices);
      if (merged.Pieces.empty())
      {
        throw aoc::CodecError("the input holds no points on any rank");
      }
      aoc::WritePieceIndex(this->FileName, merged);
      count = static_cast<int>(merged.Pieces.size());
      this->BytesWritten += aoc::SerializePieceIndex(merged).size();
    }
    catch (const aoc::CodecError& error)
    {
      vtkErrorMacro("Cannot write the piece index " << this->FileName << ": " << error.what());
      this->SetErrorCode(vtkErrorCode::UserError);
      count = 0;
    }
  }
  if (ranks > 1)
  {
    controller->Broadcast(&count, 1, 0);
  }
  this->NumberOfPieces = count;
  if (count == 0 && LocalRank() != 0)
  {
    vtkErrorMacro("The first rank could not write the piece index " << this->FileName);
  }
  return count > 0;
}

//------------------------------------------------------------------------------
void vtkAffineOctreePieceWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLocalPieces: " << this->NumberOfLocalPieces << "\n";
  os << indent << "NumberOfPieces: " << this->NumberOfPieces << "\n";
}
