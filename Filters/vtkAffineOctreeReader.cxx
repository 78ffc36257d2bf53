#include "vtkAffineOctreeReader.h"

#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"
#include "CheckpointCache.h"
#include "vtkAffineOctreeArrays.h"
#include "vtkAffineOctreeBoundary.h"
#include "vtkAffineOctreeData.h"
#include "vtkAffineOctreeWalkExecutive.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <filesystem>
#include <system_error>
#include <vector>

struct vtkAffineOctreeReader::Internals
{
  /// The cells of the last output, given again to the next one while they stay the same.
  vtkAffineOctreeData::TopologyAssigner Topology;
  std::unique_ptr<aoc::FileReader> File;
  /// What was opened: a request after any property change keeps the decoder state and the
  /// checkpoints unless the file is another one or was rewritten.
  std::string OpenedName;
  std::filesystem::file_time_type OpenedWriteTime;
  std::uintmax_t OpenedSize = 0;
  vtkAffineOctreeData::TimeSteps FileTimeSteps;
  std::unique_ptr<aoc::FrameDecoder> Decoder;
  /// The frame the decoder state belongs to; -1 when there is none.
  int LastFrame = -1;
  std::vector<std::uint8_t> LastPacket;
  /// The frame LastPacket belongs to.
  int LastPacketFrame = -1;
  aoc::CheckpointCache<aoc::FrameDecoder> Checkpoints;
  int CheckpointBudget = -1;
  /// The data set type of the open file's frames; 0 until FileDataType() has decoded frame 0.
  int DataType = 0;
  /// Set when RequestDataObject reported that the file cannot be opened, so that the
  /// RequestInformation of the same update does not report it a second time.
  bool OpenFailureReported = false;

  /// Stores the decoder's state as the checkpoint of LastFrame if the cache wants it.
  void KeepCheckpoint()
  {
    const std::size_t stateBytes = this->Decoder ? this->Decoder->StateBytes() : 0;
    if (this->LastFrame >= 0 && this->Checkpoints.Wants(this->LastFrame, stateBytes))
    {
      this->Checkpoints.Store(this->LastFrame, *this->Decoder, stateBytes);
    }
  }

  void Close()
  {
    this->DataType = 0;
    this->File.reset();
    this->OpenedName.clear();
    this->Decoder.reset();
    this->LastFrame = -1;
    this->LastPacketFrame = -1;
    this->Checkpoints.Clear();
    this->CheckpointBudget = -1;
  }
};

vtkStandardNewMacro(vtkAffineOctreeReader);

//------------------------------------------------------------------------------
vtkAffineOctreeReader::vtkAffineOctreeReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkAffineOctreeReader::~vtkAffineOctreeReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
vtkExecutive* vtkAffineOctreeReader::CreateDefaultExecutive()
{
  return vtkAffineOctreeWalkExecutive::New();
}

//------------------------------------------------------------------------------
int vtkAffineOctreeReader::GetNumberOfFrames() const
{
  return this->Internal->File ? static_cast<int>(this->Internal->File->NumberOfFrames()) : 0;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return false;
  }
  try
  {
    aoc::FileReader file;
    file.Open(fileName);
    return true;
  }
  catch (...)
  {
    return false;
  }
}

//------------------------------------------------------------------------------
int vtkAffineOctreeReader::OpenFile()
{
  Internals& internal = *this->Internal;
  if (!this->FileName || !*this->FileName)
  {
    internal.Close();
    vtkErrorMacro("No FileName to read");
    return 0;
  }
  std::error_code sizeError, timeError;
  const std::uintmax_t size = std::filesystem::file_size(this->FileName, sizeError);
  const auto writeTime = std::filesystem::last_write_time(this->FileName, timeError);
  const bool unchanged = internal.File && internal.OpenedName == this->FileName && !sizeError &&
    !timeError && size == internal.OpenedSize && writeTime == internal.OpenedWriteTime;
  if (unchanged)
  {
    return 1;
  }
  internal.Close();
  try
  {
    internal.File.reset(new aoc::FileReader);
    internal.File->Open(this->FileName);
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": " << error.what());
    internal.Close();
    return 0;
  }
  if (!internal.File->Damage().empty())
  {
    vtkWarningMacro(<< this->FileName << " is damaged; reading the "
                    << internal.File->NumberOfFrames()
                    << " intact frames before the damage: " << internal.File->Damage());
  }
  if (internal.File->NumberOfFrames() == 0)
  {
    vtkErrorMacro(<< this->FileName << " holds no frame");
    internal.Close();
    return 0;
  }
  internal.OpenedName = this->FileName;
  internal.OpenedSize = sizeError ? 0 : size;
  internal.OpenedWriteTime = writeTime;
  return 1;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeReader::FileDataType()
{
  Internals& internal = *this->Internal;
  if (internal.DataType == 0)
  {
    // Only decoding frame 0 tells the kind of mesh. Its decoder becomes the reader's state at
    // frame 0, rather than being dropped: decoding the intra frame again for the first request
    // took as long as decoding a dozen predicted frames (and a second decoder's memory).
    auto probe =
      std::unique_ptr<aoc::FrameDecoder>(new aoc::FrameDecoder(internal.File->Parameters()));
    std::vector<std::uint8_t> packet = internal.File->ReadPacket(0);
    probe->Decode(packet.data(), packet.size());
    internal.DataType = vtkAffineOctreeData::DataSetTypeOf(probe->CurrentTopology().Kind);
    if (!internal.Decoder)
    {
      internal.Decoder = std::move(probe);
      internal.LastFrame = 0;
      internal.LastPacket = std::move(packet);
      internal.LastPacketFrame = 0;
      ++this->NumberOfDecodedFrames;
    }
  }
  return internal.DataType;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeReader::RequestDataObject(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
try
{
  Internals& internal = *this->Internal;
  internal.OpenFailureReported = false;
  int type = VTK_POLY_DATA;
  if (this->OpenFile())
  {
    try
    {
      type = this->FileDataType();
    }
    catch (const aoc::CodecError& error)
    {
      // RequestData reports the frame that cannot be decoded, with its offset.
      vtkDebugMacro("Frame 0 of " << this->FileName << " does not decode: " << error.what());
    }
  }
  else
  {
    internal.OpenFailureReported = true;
  }
  vtkAffineOctreeData::EnsureOutputType(outputVector->GetInformationObject(0), type);
  return 1;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(
    this, std::string("Cannot read ") + (this->FileName ? this->FileName : "the file"));
  this->Internal->Close();
  this->Internal->OpenFailureReported = true;
  return 1;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
try
{
  Internals& internal = *this->Internal;
  const bool reported = internal.OpenFailureReported;
  internal.OpenFailureReported = false;
  if (reported || !this->OpenFile())
  {
    return 0;
  }
  if (internal.CheckpointBudget != this->CheckpointMemoryBudget)
  {
    internal.CheckpointBudget = this->CheckpointMemoryBudget;
    internal.Checkpoints.Configure(static_cast<std::size_t>(this->CheckpointMemoryBudget) << 20,
      static_cast<int>(internal.File->NumberOfFrames()));
    // The state decoded already (frame 0, by FileDataType()) is offered as any decoded frame is.
    internal.KeepCheckpoint();
  }

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const std::vector<double> times = internal.File->TimeValues();
  outInfo->Set(
    vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  internal.FileTimeSteps.Read(outInfo);
  internal.FileTimeSteps.Write(outInfo);
  return 1;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(
    this, std::string("Cannot read ") + (this->FileName ? this->FileName : "the file"));
  this->Internal->Close();
  return 0;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
try
{
  Internals& internal = *this->Internal;
  if (!internal.File)
  {
    vtkErrorMacro(
      "No readable file (FileName: " << (this->FileName ? this->FileName : "none") << ")");
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPointSet* output = vtkPointSet::GetData(outInfo);
  const int target = internal.FileTimeSteps.RequestedFrame(outInfo);
  const int keyframe = static_cast<int>(internal.File->KeyframeAtOrBefore(target));
  auto plan = vtkAffineOctreeData::PlanWalk(target, keyframe, internal.LastFrame);
  int checkpointFrame = -1;
  const aoc::FrameDecoder* checkpoint = internal.Checkpoints.AtOrBefore(target, checkpointFrame);
  if (checkpoint && checkpointFrame >= keyframe && checkpointFrame + 1 > plan.FirstFrame)
  {
    if (internal.Decoder)
    {
      *internal.Decoder = *checkpoint;
    }
    else
    {
      internal.Decoder.reset(new aoc::FrameDecoder(*checkpoint));
    }
    internal.LastFrame = checkpointFrame;
    plan = vtkAffineOctreeData::WalkPlan{ checkpointFrame + 1, false };
  }
  else if (plan.Reset)
  {
    internal.Decoder.reset(new aoc::FrameDecoder(internal.File->Parameters()));
    internal.LastFrame = -1;
  }

  for (int frame = plan.FirstFrame; frame <= target; ++frame)
  {
    // Between packets: an aborted request leaves the decoder on the last frame it decoded.
    if (this->CheckAbort())
    {
      output->Initialize();
      return 1;
    }
    try
    {
      internal.LastPacket = internal.File->ReadPacket(frame);
      internal.LastPacketFrame = frame;
      internal.Decoder->Decode(internal.LastPacket.data(), internal.LastPacket.size());
    }
    catch (const aoc::CodecError& error)
    {
      vtkErrorMacro("Cannot decode frame "
        << frame << " of " << this->FileName << " (packet at byte offset "
        << internal.File->Frame(frame).Offset << "): " << error.what());
      internal.Decoder.reset();
      internal.LastFrame = -1;
      return 0;
    }
    internal.LastFrame = frame;
    ++this->NumberOfDecodedFrames;
    internal.KeepCheckpoint();
    this->UpdateProgress(
      static_cast<double>(frame - plan.FirstFrame + 1) / (target - plan.FirstFrame + 1));
  }

  if (internal.LastPacketFrame != target)
  {
    try
    {
      internal.LastPacket = internal.File->ReadPacket(target);
      internal.LastPacketFrame = target;
    }
    catch (const aoc::CodecError& error)
    {
      vtkErrorMacro("Cannot read frame "
        << target << " of " << this->FileName << " (packet at byte offset "
        << internal.File->Frame(target).Offset << "): " << error.what());
      return 0;
    }
  }
  internal.Topology.Assign(internal.Decoder->CurrentTopology(), output);
  vtkAffineOctreeData::AssignPoints(internal.Decoder->Reconstruction(), output);
  vtkAffineOctreeArrays::AssignAttributes(internal.Decoder->Attributes(), output);
  vtkFieldData* fieldData = output->GetFieldData();
  vtkAffineOctreeData::AddPacket(internal.LastPacket, fieldData);
  vtkAffineOctreeData::AddParameters(internal.File->Parameters(), fieldData);
  vtkAffineOctreeData::AddPacketStatistics(
    target, internal.LastPacket.size(), internal.File->Frame(target).Intra, fieldData);
  output->GetInformation()->Set(
    vtkDataObject::DATA_TIME_STEP(), internal.FileTimeSteps.TimeOf(target));
  return 1;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(
    this, std::string("Cannot decode ") + (this->FileName ? this->FileName : "the file"));
  this->Internal->Decoder.reset();
  this->Internal->LastFrame = -1;
  return 0;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeReader::GetCheckpointSpacing() const
{
  return this->Internal->Checkpoints.GetSpacing();
}

//------------------------------------------------------------------------------
void vtkAffineOctreeReader::SetAbortExecute(vtkTypeBool abort)
{
  this->AbortExecute = abort;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfFrames: " << this->GetNumberOfFrames() << "\n";
  os << indent << "NumberOfDecodedFrames: " << this->NumberOfDecodedFrames << "\n";
  os << indent << "CheckpointMemoryBudget: " << this->CheckpointMemoryBudget << " MiB\n";
  os << indent << "CheckpointSpacing: " << this->GetCheckpointSpacing() << "\n";
}
