#include "vtkAffineOctreePieceReader.h"

#include "AffineOctreeCodec.h"
#include "PieceIndex.h"
#include "vtkAffineOctreeBoundary.h"
#include "vtkAffineOctreeData.h"
#include "vtkAffineOctreePieces.h"
#include "vtkAffineOctreeReader.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <filesystem>
#include <map>
#include <string>
#include <system_error>

struct vtkAffineOctreePieceReader::Internals
{
  aoc::PieceIndex Index;
  bool Opened = false;
  std::string OpenedName;
  std::filesystem::file_time_type OpenedWriteTime;
  vtkAffineOctreeData::TimeSteps FileTimeSteps;
  /// One reader per local piece, kept between requests so that playing forward decodes one
  /// packet per piece and time step.
  std::map<std::size_t, vtkSmartPointer<vtkAffineOctreeReader>> Readers;

  void Close()
  {
    this->Opened = false;
    this->OpenedName.clear();
    this->Index = aoc::PieceIndex();
    this->Readers.clear();
  }
};

vtkStandardNewMacro(vtkAffineOctreePieceReader);

//------------------------------------------------------------------------------
vtkAffineOctreePieceReader::vtkAffineOctreePieceReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkAffineOctreePieceReader::~vtkAffineOctreePieceReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkAffineOctreePieceReader::GetNumberOfPieces() const
{
  return this->Internal->Opened ? static_cast<int>(this->Internal->Index.Pieces.size()) : 0;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreePieceReader::CanReadFile(const char* fileName)
{
  return fileName && aoc::IsPieceIndexFile(fileName);
}

//------------------------------------------------------------------------------
int vtkAffineOctreePieceReader::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
int vtkAffineOctreePieceReader::OpenIndex()
{
  Internals& internal = *this->Internal;
  if (!this->FileName || !*this->FileName)
  {
    internal.Close();
    vtkErrorMacro("No FileName to read");
    return 0;
  }
  std::error_code timeError;
  const auto writeTime = std::filesystem::last_write_time(this->FileName, timeError);
  if (internal.Opened && internal.OpenedName == this->FileName && !timeError &&
    writeTime == internal.OpenedWriteTime)
  {
    return 1;
  }
  internal.Close();
  try
  {
    internal.Index = aoc::ReadPieceIndex(this->FileName);
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": " << error.what());
    internal.Close();
    return 0;
  }
  if (internal.Index.Pieces.empty() || internal.Index.TimeValues.empty())
  {
    vtkErrorMacro(<< this->FileName << " lists no piece or no frame");
    internal.Close();
    return 0;
  }
  internal.Opened = true;
  internal.OpenedName = this->FileName;
  internal.OpenedWriteTime = writeTime;
  return 1;
}

//------------------------------------------------------------------------------
int vtkAffineOctreePieceReader::RequestDataObject(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  if (!this->OpenIndex())
  {
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  vtkSmartPointer<vtkDataObject> made =
    vtkAffineOctreePieces::NewHierarchy(this->Internal->Index.Hierarchy);
  if (!output || !output->IsA(made->GetClassName()))
  {
    outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkAffineOctreePieceReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  if (!this->OpenIndex())
  {
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const std::vector<double>& times = internal.Index.TimeValues;
  outInfo->Set(
    vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  internal.FileTimeSteps.Read(outInfo);
  internal.FileTimeSteps.Write(outInfo);
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkAffineOctreePieceReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
try
{
  Internals& internal = *this->Internal;
  this->NumberOfLocalPieces = 0;
  if (!internal.Opened)
  {
    vtkErrorMacro(
      "No readable piece index (FileName: " << (this->FileName ? this->FileName : "none") << ")");
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  const int piece = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    : 0;
  const int pieces = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  const aoc::PieceRange share = aoc::PiecesOfRank(internal.Index.Pieces.size(), piece, pieces);
  const double time = internal.FileTimeSteps.TimeOf(internal.FileTimeSteps.RequestedFrame(outInfo));

  // Readers of pieces that left this share are dropped with their decoder state.
  for (auto kept = internal.Readers.begin(); kept != internal.Readers.end();)
  {
    kept = kept->first >= share.Begin && kept->first < share.End ? std::next(kept)
                                                                 : internal.Readers.erase(kept);
  }
  output->Initialize();
  vtkAffineOctreePieces::LayOut(internal.Index, output);
  for (std::size_t index = share.Begin; index < share.End; ++index)
  {
    const aoc::PieceEntry& entry = internal.Index.Pieces[index];
    vtkSmartPointer<vtkAffineOctreeReader>& reader = internal.Readers[index];
    if (!reader)
    {
      try
      {
        aoc::CheckPieceFile(this->FileName, internal.Index, index);
      }
      catch (const aoc::CodecError& error)
      {
        vtkErrorMacro(<< error.what());
        internal.Readers.erase(index);
        return 0;
      }
      reader = vtkSmartPointer<vtkAffineOctreeReader>::New();
      reader->SetFileName(aoc::PieceFilePath(this->FileName, entry).c_str());
    }
    if (!reader->UpdateTimeStep(time))
    {
      vtkErrorMacro("Cannot decode piece " << index << " (\"" << entry.FileName << "\", block "
                                           << vtkAffineOctreePieces::PathText(entry.Path) << ") of "
                                           << this->FileName << " at time " << time);
      internal.Readers.erase(index);
      return 0;
    }
    vtkDataObject* decoded = reader->GetOutputDataObject(0);
    vtkSmartPointer<vtkDataObject> leaf =
      vtkSmartPointer<vtkDataObject>::Take(decoded->NewInstance());
    leaf->ShallowCopy(decoded);
    vtkAffineOctreePieces::Place(output, internal.Index.Hierarchy, entry.Path, leaf);
    ++this->NumberOfLocalPieces;
    this->UpdateProgress(static_cast<double>(index - share.Begin + 1) / (share.End - share.Begin));
  }
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  return 1;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(
    this, std::string("Cannot read ") + (this->FileName ? this->FileName : "the piece index"));
  this->Internal->Readers.clear();
  return 0;
}

//------------------------------------------------------------------------------
void vtkAffineOctreePieceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfPieces: " << this->GetNumberOfPieces() << "\n";
  os << indent << "NumberOfLocalPieces: " << this->NumberOfLocalPieces << "\n";
}
