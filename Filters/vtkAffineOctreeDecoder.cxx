#include "vtkAffineOctreeDecoder.h"

#include "AffineOctreeCodec.h"
#include "vtkAffineOctreeArrays.h"
#include "vtkAffineOctreeBoundary.h"
#include "vtkAffineOctreeData.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkUnstructuredGrid.h"

struct vtkAffineOctreeDecoder::Internals
{
  std::unique_ptr<aoc::FrameDecoder> Decoder;
  aoc::CodecParameters Parameters;
  /// From the parameters of the last packet seen; until then only frame 0 is known to be intra.
  int KeyframeInterval = 0;

  struct Checkpoint : CodecCheckpoint
  {
    Checkpoint(const Internals& from)
      : Decoder(*from.Decoder)
      , Parameters(from.Parameters)
      , KeyframeInterval(from.KeyframeInterval)
    {
    }
    aoc::FrameDecoder Decoder;
    aoc::CodecParameters Parameters;
    int KeyframeInterval;
  };
};

vtkStandardNewMacro(vtkAffineOctreeDecoder);

//------------------------------------------------------------------------------
vtkAffineOctreeDecoder::vtkAffineOctreeDecoder()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkAffineOctreeDecoder::~vtkAffineOctreeDecoder() = default;

//------------------------------------------------------------------------------
int vtkAffineOctreeDecoder::FillInputPortInformation(int, vtkInformation* info)
{
  // The packets are in field data, so any data object can carry them.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeDecoder::OutputDataType(vtkDataObject* input)
{
  return vtkUnstructuredGrid::SafeDownCast(input) ? VTK_UNSTRUCTURED_GRID : VTK_POLY_DATA;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeDecoder::ScheduledKeyframeAtOrBefore(int frame) const
{
  return vtkAffineOctreeData::ScheduledKeyframeAtOrBefore(frame, this->Internal->KeyframeInterval);
}

//------------------------------------------------------------------------------
void vtkAffineOctreeDecoder::ResetCodec(bool inputChanged)
{
  this->Internal->Decoder.reset();
  if (inputChanged)
  {
    this->Internal->KeyframeInterval = 0;
  }
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeDecoder::ProcessFrame(vtkDataObject* input, int frame, bool& intra)
try
{
  Internals& internal = *this->Internal;
  vtkFieldData* fieldData = input ? input->GetFieldData() : nullptr;
  const std::uint8_t* packet = nullptr;
  std::size_t size = 0;
  aoc::CodecParameters parameters;
  if (!vtkAffineOctreeData::FindPacket(fieldData, packet, size) ||
    !vtkAffineOctreeData::FindParameters(fieldData, parameters))
  {
    vtkErrorMacro("Frame " << frame << ": the input has no \""
                           << vtkAffineOctreeData::PacketArrayName << "\" and \""
                           << vtkAffineOctreeData::ParametersArrayName
                           << "\" field data (is it the output of an AffineOctree encoder?)");
    return false;
  }
  try
  {
    parameters.Validate();
    intra = aoc::FrameDecoder::IsIntraPacket(packet, size);
    const bool sameParameters = parameters.MaximumError == internal.Parameters.MaximumError &&
      parameters.QuantizationBits == internal.Parameters.QuantizationBits &&
      parameters.Mode == internal.Parameters.Mode;
    if (!internal.Decoder || !sameParameters)
    {
      internal.Parameters = parameters;
      internal.Decoder.reset(new aoc::FrameDecoder(parameters));
    }
    internal.KeyframeInterval = parameters.KeyframeInterval;
    internal.Decoder->Decode(packet, size);
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro("Frame " << frame << " (packet of " << size << " bytes): " << error.what());
    return false;
  }
  return true;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(this, "Frame " + std::to_string(frame));
  return false;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeDecoder::BuildOutput(vtkDataObject* input, int frame, vtkPointSet* output)
try
{
  const aoc::FrameDecoder* decoder = this->Internal->Decoder.get();
  if (!decoder || !decoder->HasReference())
  {
    vtkErrorMacro("Frame " << frame << ": nothing was decoded");
    return false;
  }
  try
  {
    vtkAffineOctreeData::AssignTopology(decoder->CurrentTopology(), output);
    vtkAffineOctreeArrays::AssignAttributes(decoder->Attributes(), output);
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro("Frame " << frame << ": " << error.what());
    return false;
  }
  vtkAffineOctreeData::AssignPoints(decoder->Reconstruction(), output);
  vtkAffineOctreeData::PassCodecFieldData(input->GetFieldData(), output->GetFieldData());
  return true;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(this, "Frame " + std::to_string(frame));
  return false;
}

//------------------------------------------------------------------------------
std::size_t vtkAffineOctreeDecoder::CodecStateBytes() const
{
  return this->Internal->Decoder ? this->Internal->Decoder->StateBytes() : 0;
}

//------------------------------------------------------------------------------
auto vtkAffineOctreeDecoder::SaveCheckpoint() const -> std::unique_ptr<CodecCheckpoint>
{
  return std::unique_ptr<CodecCheckpoint>(new Internals::Checkpoint(*this->Internal));
}

//------------------------------------------------------------------------------
void vtkAffineOctreeDecoder::RestoreCheckpoint(const CodecCheckpoint& saved)
{
  Internals& internal = *this->Internal;
  const auto& checkpoint = static_cast<const Internals::Checkpoint&>(saved);
  if (internal.Decoder)
  {
    *internal.Decoder = checkpoint.Decoder;
  }
  else
  {
    internal.Decoder.reset(new aoc::FrameDecoder(checkpoint.Decoder));
  }
  internal.Parameters = checkpoint.Parameters;
  internal.KeyframeInterval = checkpoint.KeyframeInterval;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeDecoder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "KeyframeInterval (from the packets): " << this->Internal->KeyframeInterval
     << "\n";
}
