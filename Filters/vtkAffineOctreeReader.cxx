#include "vtkAffineOctreeReader.h"

#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"
#include "vtkAffineOctreeBoundary.h"
#include "vtkAffineOctreeData.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <vector>

struct vtkAffineOctreeReader::Internals
{
  std::unique_ptr<aoc::FileReader> File;
  vtkAffineOctreeData::TimeSteps FileTimeSteps;
  std::unique_ptr<aoc::FrameDecoder> Decoder;
  /// The frame the decoder state belongs to; -1 when there is none.
  int LastFrame = -1;
  std::vector<std::uint8_t> LastPacket;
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
int vtkAffineOctreeReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
try
{
  Internals& internal = *this->Internal;
  internal.File.reset();
  internal.Decoder.reset();
  internal.LastFrame = -1;
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName to read");
    return 0;
  }
  try
  {
    internal.File.reset(new aoc::FileReader);
    internal.File->Open(this->FileName);
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": " << error.what());
    internal.File.reset();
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
    internal.File.reset();
    return 0;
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
  this->Internal->File.reset();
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
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  const int target = internal.FileTimeSteps.RequestedFrame(outInfo);
  const int keyframe = static_cast<int>(internal.File->KeyframeAtOrBefore(target));
  const auto plan = vtkAffineOctreeData::PlanWalk(target, keyframe, internal.LastFrame);
  if (plan.Reset)
  {
    internal.Decoder.reset(new aoc::FrameDecoder(internal.File->Parameters()));
    internal.LastFrame = -1;
  }

  for (int frame = plan.FirstFrame; frame <= target; ++frame)
  {
    try
    {
      internal.LastPacket = internal.File->ReadPacket(frame);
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
    this->UpdateProgress(
      static_cast<double>(frame - plan.FirstFrame + 1) / (target - plan.FirstFrame + 1));
  }

  vtkAffineOctreeData::AssignTopology(internal.Decoder->CurrentTopology(), output);
  vtkAffineOctreeData::AssignPoints(internal.Decoder->Reconstruction(), output);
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
void vtkAffineOctreeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfFrames: " << this->GetNumberOfFrames() << "\n";
  os << indent << "NumberOfDecodedFrames: " << this->NumberOfDecodedFrames << "\n";
}
