#include "vtkAffineOctreeWriter.h"

#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"
#include "vtkAffineOctreeArrays.h"
#include "vtkAffineOctreeBoundary.h"
#include "vtkAffineOctreeData.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCommunicator.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <map>
#include <string>
#include <vector>

struct vtkAffineOctreeWriter::Internals
{
  std::unique_ptr<aoc::FileWriter> File;
  /// Set when the input has no packets of its own.
  std::unique_ptr<aoc::FrameEncoder> Encoder;
  aoc::CodecParameters Parameters;
  std::vector<float> Scratch;
  std::map<std::string, aoc::ArrayBound> ArrayBounds;
  /// Set when a WriteData() walked every frame (and, on the writing rank, committed the file).
  bool Completed = false;
};

vtkStandardNewMacro(vtkAffineOctreeWriter);

//------------------------------------------------------------------------------
vtkAffineOctreeWriter::vtkAffineOctreeWriter()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkAffineOctreeWriter::~vtkAffineOctreeWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
vtkAffineOctreeDefineCodecSetters(vtkAffineOctreeWriter);
vtkAffineOctreeDefineFieldSetters(vtkAffineOctreeWriter);

//------------------------------------------------------------------------------
int vtkAffineOctreeWriter::Write()
{
  this->Internal->Completed = false;
  const int written = this->Superclass::Write();
  // The executive updates the input for the first frame before WriteData() runs; when that
  // fails WriteData() never runs, and vtkWriter::Write() would report success.
  if (written && !this->Internal->Completed)
  {
    vtkErrorMacro("Frame 0: the input failed; " << (this->FileName ? this->FileName : "the file")
                                                << " is not written");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  return written;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeWriter::AgreeAcrossRanks(int frame, bool success, vtkDataObject* input)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return success;
  }
  // Ranks other than the first may hold a copy of the mesh (serial readers in parallel runs do);
  // a different vertex count means the mesh is split.
  auto* mesh = vtkDataSet::SafeDownCast(input);
  const vtkIdType points = mesh ? mesh->GetNumberOfPoints() : 0;
  const bool first = controller->GetLocalProcessId() == 0;
  const vtkIdType local[3] = { success ? 0 : 1, first ? points : 0, first ? 0 : points };
  vtkIdType global[3] = { 0, 0, 0 };
  controller->AllReduce(local, global, 3, vtkCommunicator::MAX_OP);
  const bool split = global[2] > 0 && global[2] != global[1];
  if (split && first)
  {
    vtkErrorMacro("Frame " << frame << ": the mesh is split over "
                           << controller->GetNumberOfProcesses()
                           << " ranks; the .aoc writer needs it whole on the first rank "
                              "(vtkAffineOctreePieceWriter writes every rank's piece)");
  }
  else if (global[0] && success)
  {
    vtkErrorMacro(
      "Frame " << frame << ": another rank failed; " << this->FileName << " is not written");
  }
  return global[0] == 0 && !split;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeWriter::WriteData()
try
{
  Internals& internal = *this->Internal;
  this->BytesWritten = 0;
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName to write to");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
  auto* producer = connection
    ? vtkStreamingDemandDrivenPipeline::SafeDownCast(connection->GetProducer()->GetExecutive())
    : nullptr;
  if (!producer)
  {
    vtkErrorMacro("No input to write to " << this->FileName);
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  const int port = connection->GetIndex();
  vtkAffineOctreeData::TimeSteps timeSteps;
  timeSteps.Read(producer->GetOutputInformation(port));
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool writes = this->WritesOnThisRank();

  // The writer state lives for one Write(): destroying an uncommitted file writer removes its
  // temporary file, so every early return below leaves the target untouched.
  internal.File.reset();
  internal.Encoder.reset();
  vtkAffineOctreeData::FrameCheck frameCheck;
  const int frames = timeSteps.NumberOfFrames();
  for (int frame = 0; frame < frames; ++frame)
  {
    vtkNew<vtkInformationVector> requests;
    requests->SetNumberOfInformationObjects(port + 1);
    vtkInformation* request = requests->GetInformationObject(port);
    timeSteps.RequestFrame(frame, producer->GetOutputInformation(port));
    timeSteps.RequestFrame(frame, request);
    if (controller)
    {
      request->Set(
        vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), controller->GetLocalProcessId());
      request->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(),
        controller->GetNumberOfProcesses());
    }
    bool success = producer->Update(port, requests) != 0;
    vtkDataObject* input = producer->GetOutputData(port);
    if (!success)
    {
      vtkErrorMacro("Frame " << frame << ": the input failed to produce time "
                             << timeSteps.TimeOf(frame) << "; " << this->FileName
                             << " is not written");
    }
    else if (writes && !frameCheck.Accept(timeSteps, frame, input))
    {
      vtkErrorMacro("Frame " << frame << ": asked the input for time " << timeSteps.TimeOf(frame)
                             << " and got the data of another time (an upstream algorithm that "
                                "reports TIME_STEPS must report TIME_RANGE too)");
      success = false;
    }
    else if (writes)
    {
      success = this->WriteFrame(frame, timeSteps.TimeOf(frame), input);
    }
    if (!this->AgreeAcrossRanks(frame, success, input))
    {
      if (this->GetErrorCode() == vtkErrorCode::NoError)
      {
        this->SetErrorCode(vtkErrorCode::UserError);
      }
      return;
    }
    this->UpdateProgress(static_cast<double>(frame + 1) / frames);
  }

  internal.Completed = this->CommitFiles();
  internal.File.reset();
  internal.Encoder.reset();
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(
    this, std::string("Cannot write ") + (this->FileName ? this->FileName : "the file"));
  // An uncommitted file writer removes its temporary file: the target stays untouched.
  this->Internal->File.reset();
  this->Internal->Encoder.reset();
  this->SetErrorCode(vtkErrorCode::UserError);
}

//------------------------------------------------------------------------------
void vtkAffineOctreeWriter::CopyCodecProperties(vtkAffineOctreeWriter* target) const
{
  target->MaximumError = this->MaximumError;
  target->QuantizationBits = this->QuantizationBits;
  target->KeyframeInterval = this->KeyframeInterval;
  target->Mode = this->Mode;
  target->NumberOfThreads = this->NumberOfThreads;
  target->FieldError = this->FieldError;
  target->Internal->ArrayBounds = this->Internal->ArrayBounds;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeWriter::WritesOnThisRank()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return !controller || controller->GetLocalProcessId() == 0;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeWriter::CommitFiles()
{
  return !this->WritesOnThisRank() || this->CommitFile();
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeWriter::CommitFile()
{
  try
  {
    this->Internal->File->Commit();
    this->BytesWritten = this->Internal->File->BytesWritten();
    return true;
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro("Cannot complete " << this->FileName << ": " << error.what());
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return false;
  }
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeWriter::WriteFrame(int frame, double time, vtkDataObject* input)
{
  Internals& internal = *this->Internal;
  vtkFieldData* fieldData = input ? input->GetFieldData() : nullptr;
  const std::uint8_t* packetData = nullptr;
  std::size_t packetSize = 0;
  const bool hasPacket = vtkAffineOctreeData::FindPacket(fieldData, packetData, packetSize);
  try
  {
    if (frame == 0)
    {
      if (hasPacket)
      {
        if (!vtkAffineOctreeData::FindParameters(fieldData, internal.Parameters))
        {
          vtkErrorMacro("Frame 0: the input has \""
            << vtkAffineOctreeData::PacketArrayName << "\" but no \""
            << vtkAffineOctreeData::ParametersArrayName << "\" field data");
          return false;
        }
      }
      else
      {
        internal.Parameters = vtkAffineOctreeData::MakeParameters(this->MaximumError,
          this->QuantizationBits,
          this->KeyframeInterval,
          this->Mode,
          this->NumberOfThreads);
        internal.Parameters.Fields.FieldError = this->FieldError;
        internal.Parameters.Fields.Overrides = internal.ArrayBounds;
        internal.Encoder.reset(new aoc::FrameEncoder(internal.Parameters));
      }
      internal.Parameters.Validate();
      internal.File.reset(new aoc::FileWriter);
      internal.File->Open(this->FileName, internal.Parameters);
    }

    std::vector<std::uint8_t> packet;
    bool intra = false;
    if (!internal.Encoder)
    {
      if (!hasPacket)
      {
        vtkErrorMacro("Frame " << frame << ": the input has no \""
                               << vtkAffineOctreeData::PacketArrayName
                               << "\" field data although frame 0 had");
        return false;
      }
      packet.assign(packetData, packetData + packetSize);
      intra = aoc::FrameDecoder::IsIntraPacket(packetData, packetSize);
    }
    else
    {
      auto* mesh = vtkPointSet::SafeDownCast(input);
      if (!mesh || mesh->GetNumberOfPoints() == 0)
      {
        vtkErrorMacro("Frame " << frame << ": the input is "
                               << (mesh ? std::string("an empty ") + mesh->GetClassName()
                                        : std::string(input ? input->GetClassName() : "missing"))
                               << "; the writer encodes non-empty vtkPolyData, "
                                  "vtkUnstructuredGrid or other vtkPointSet only");
        return false;
      }
      const aoc::Topology topology = vtkAffineOctreeData::ExtractTopology(mesh);
      const aoc::AttributeSet attributes =
        vtkAffineOctreeArrays::ExtractAttributes(mesh, nullptr, nullptr, nullptr);
      const bool scheduledIntra = vtkAffineOctreeData::ScheduledKeyframeAtOrBefore(
                                    frame, internal.Parameters.KeyframeInterval) == frame;
      const bool first = !internal.Encoder->HasReference();
      const std::string intraCause = first
        ? ""
        : vtkAffineOctreeData::DescribeIntraCause(
            *internal.Encoder, topology.NumberOfPoints, attributes);
      aoc::FrameStatistics statistics;
      packet =
        internal.Encoder->Encode(vtkAffineOctreeData::PointCoordinates(mesh, internal.Scratch),
          topology,
          attributes,
          scheduledIntra,
          &statistics);
      intra = statistics.Intra;
      if (intra && !scheduledIntra && !first)
      {
        vtkWarningMacro("Frame " << frame << ": " << intraCause);
      }
    }
    internal.File->WriteFrame(time, packet, intra);
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro("Frame " << frame << " of " << this->FileName << ": " << error.what());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MaximumError: " << this->MaximumError << "\n";
  os << indent << "QuantizationBits: " << this->QuantizationBits << "\n";
  os << indent << "KeyframeInterval: " << this->KeyframeInterval << "\n";
  os << indent << "Mode: " << this->Mode << " ("
     << aoc::CodingModeName(static_cast<aoc::CodingMode>(this->Mode)) << ")\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "FieldError: " << this->FieldError << "\n";
  os << indent << "ArrayBounds: " << this->Internal->ArrayBounds.size() << "\n";
  os << indent << "BytesWritten: " << this->BytesWritten << "\n";
}
