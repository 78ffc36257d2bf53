#include "vtkAffineOctreeEncoder.h"

#include "AffineOctreeCodec.h"
#include "vtkAffineOctreeBoundary.h"
#include "vtkAffineOctreeData.h"

#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <set>
#include <string>
#include <vector>

struct vtkAffineOctreeEncoder::Internals
{
  std::unique_ptr<aoc::FrameEncoder> Encoder;
  std::vector<std::uint8_t> Packet;
  aoc::FrameStatistics Statistics;
  std::vector<float> Scratch;
  std::set<std::string> WarnedArrays;

  /// The encoder after a frame, with that frame's packet and statistics for BuildOutput.
  struct Checkpoint : CodecCheckpoint
  {
    Checkpoint(const Internals& from)
      : Encoder(*from.Encoder)
      , Packet(from.Packet)
      , Statistics(from.Statistics)
    {
    }
    aoc::FrameEncoder Encoder;
    std::vector<std::uint8_t> Packet;
    aoc::FrameStatistics Statistics;
  };
};

vtkStandardNewMacro(vtkAffineOctreeEncoder);

static_assert(vtkAffineOctreeEncoder::PAPER == static_cast<int>(aoc::CodingMode::Paper) &&
    vtkAffineOctreeEncoder::PREDICTIVE == static_cast<int>(aoc::CodingMode::Predictive) &&
    vtkAffineOctreeEncoder::PREDICTIVE + 1 == aoc::NumberOfCodingModes,
  "the Mode property values are the core's coding modes");

//------------------------------------------------------------------------------
vtkAffineOctreeEncoder::vtkAffineOctreeEncoder()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkAffineOctreeEncoder::~vtkAffineOctreeEncoder() = default;

//------------------------------------------------------------------------------
vtkAffineOctreeDefineCodecSetters(vtkAffineOctreeEncoder);

//------------------------------------------------------------------------------
int vtkAffineOctreeEncoder::ScheduledKeyframeAtOrBefore(int frame) const
{
  return vtkAffineOctreeData::ScheduledKeyframeAtOrBefore(frame, this->KeyframeInterval);
}

//------------------------------------------------------------------------------
void vtkAffineOctreeEncoder::ResetCodec(bool)
{
  // Dropping the encoder (rather than Reset()) picks up changed properties.
  this->Internal->Encoder.reset();
  this->Internal->Packet.clear();
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeEncoder::ProcessFrame(vtkDataObject* inputObject, int frame, bool& intra)
try
{
  Internals& internal = *this->Internal;
  auto* input = vtkPolyData::SafeDownCast(inputObject);
  if (!input)
  {
    vtkErrorMacro("Frame " << frame << ": the input is a "
                           << (inputObject ? inputObject->GetClassName() : "null data object")
                           << ", the encoder needs a vtkPolyData (apply Extract Surface first)");
    return false;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Frame " << frame << ": the input has no points");
    return false;
  }

  std::string newArrays;
  for (const std::string& name : vtkAffineOctreeData::UnencodedArrayNames(input))
  {
    if (internal.WarnedArrays.insert(name).second)
    {
      newArrays += (newArrays.empty() ? "" : ", ") + name;
    }
  }
  if (!newArrays.empty())
  {
    vtkWarningMacro(
      "Only point coordinates and cells are encoded; these input arrays are not: " << newArrays);
  }

  const bool firstOfWalk = !internal.Encoder;
  if (firstOfWalk)
  {
    internal.Encoder.reset(
      new aoc::FrameEncoder(vtkAffineOctreeData::MakeParameters(this->MaximumError,
        this->QuantizationBits,
        this->KeyframeInterval,
        this->Mode,
        this->NumberOfThreads)));
    internal.Encoder->SetCancelCheck([this] { return this->AbortedWithinFrame(); });
  }
  const bool scheduledIntra = this->ScheduledKeyframeAtOrBefore(frame) == frame;
  const std::uint64_t previousPoints =
    firstOfWalk ? 0 : internal.Encoder->CurrentTopology().NumberOfPoints;
  try
  {
    const aoc::Topology topology = vtkAffineOctreeData::ExtractTopology(input);
    internal.Packet =
      internal.Encoder->Encode(vtkAffineOctreeData::PointCoordinates(input, internal.Scratch),
        topology,
        scheduledIntra || firstOfWalk,
        &internal.Statistics);
  }
  catch (const aoc::CodecCancelled&)
  {
    return false;
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro("Frame " << frame << ": " << error.what());
    return false;
  }
  intra = internal.Statistics.Intra;
  if (intra && !scheduledIntra && !firstOfWalk)
  {
    vtkWarningMacro("Frame " << frame << ": the vertex count or connectivity changed ("
                             << previousPoints << " -> " << input->GetNumberOfPoints()
                             << " points); the frame is intra coded");
  }
  return true;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(this, "Frame " + std::to_string(frame));
  return false;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeEncoder::BuildOutput(vtkDataObject* inputObject, int frame, vtkPolyData* output)
try
{
  Internals& internal = *this->Internal;
  auto* input = vtkPolyData::SafeDownCast(inputObject);
  if (!input || !internal.Encoder ||
    input->GetNumberOfPoints() !=
      static_cast<vtkIdType>(internal.Encoder->CurrentTopology().NumberOfPoints))
  {
    vtkErrorMacro("Frame " << frame << ": the input changed during the time walk");
    return false;
  }
  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  output->SetPolys(input->GetPolys());
  output->SetStrips(input->GetStrips());
  vtkAffineOctreeData::AssignPoints(internal.Encoder->Reconstruction(), output);

  const std::vector<float>& errors = internal.Encoder->ReconstructionError();
  vtkNew<vtkFloatArray> errorArray;
  errorArray->SetName(vtkAffineOctreeData::ReconstructionErrorArrayName);
  errorArray->SetNumberOfValues(static_cast<vtkIdType>(errors.size()));
  std::copy(errors.begin(), errors.end(), errorArray->GetPointer(0));
  output->GetPointData()->SetScalars(errorArray);

  vtkFieldData* fieldData = output->GetFieldData();
  vtkAffineOctreeData::AddPacket(internal.Packet, fieldData);
  vtkAffineOctreeData::AddParameters(internal.Encoder->Parameters(), fieldData);
  vtkAffineOctreeData::AddStatistics(frame, internal.Statistics, fieldData);
  return true;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(this, "Frame " + std::to_string(frame));
  return false;
}

//------------------------------------------------------------------------------
std::size_t vtkAffineOctreeEncoder::CodecStateBytes() const
{
  const Internals& internal = *this->Internal;
  return internal.Encoder ? internal.Encoder->StateBytes() + internal.Packet.size() : 0;
}

//------------------------------------------------------------------------------
auto vtkAffineOctreeEncoder::SaveCheckpoint() const -> std::unique_ptr<CodecCheckpoint>
{
  return std::unique_ptr<CodecCheckpoint>(new Internals::Checkpoint(*this->Internal));
}

//------------------------------------------------------------------------------
void vtkAffineOctreeEncoder::RestoreCheckpoint(const CodecCheckpoint& saved)
{
  Internals& internal = *this->Internal;
  const auto& checkpoint = static_cast<const Internals::Checkpoint&>(saved);
  if (internal.Encoder)
  {
    *internal.Encoder = checkpoint.Encoder;
  }
  else
  {
    internal.Encoder.reset(new aoc::FrameEncoder(checkpoint.Encoder));
    internal.Encoder->SetCancelCheck([this] { return this->AbortedWithinFrame(); });
  }
  internal.Packet = checkpoint.Packet;
  internal.Statistics = checkpoint.Statistics;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeEncoder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumError: " << this->MaximumError << "\n";
  os << indent << "QuantizationBits: " << this->QuantizationBits << "\n";
  os << indent << "KeyframeInterval: " << this->KeyframeInterval << "\n";
  os << indent << "Mode: " << this->Mode << " ("
     << aoc::CodingModeName(static_cast<aoc::CodingMode>(this->Mode)) << ")\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
