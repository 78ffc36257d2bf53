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

#include <algorithm>
#include <vector>

struct vtkAffineOctreeDecoder::Internals
{
  /// The codec state of one leaf (the whole input when it is not composite).
  struct Leaf
  {
    std::unique_ptr<aoc::FrameDecoder> Decoder;
    aoc::CodecParameters Parameters;
    /// The cells of the leaf's last output, given again to the next one while they stay the same.
    vtkAffineOctreeData::TopologyAssigner Topology;
  };
  std::vector<Leaf> Leaves;
  /// Per leaf, from the parameters of the last packet seen; until then only frame 0 is known to
  /// be intra.
  std::vector<int> KeyframeIntervals;

  Leaf& LeafAt(int leaf)
  {
    if (static_cast<std::size_t>(leaf) >= this->Leaves.size())
    {
      this->Leaves.resize(static_cast<std::size_t>(leaf) + 1);
    }
    return this->Leaves[leaf];
  }

  /// The interval every leaf's packets give; 0 (only frame 0 is intra for all) when they differ.
  int CommonKeyframeInterval() const
  {
    for (int interval : this->KeyframeIntervals)
    {
      if (interval != this->KeyframeIntervals.front())
      {
        return 0;
      }
    }
    return this->KeyframeIntervals.empty() ? 0 : this->KeyframeIntervals.front();
  }

  struct Checkpoint : CodecCheckpoint
  {
    struct LeafCopy
    {
      aoc::FrameDecoder Decoder;
      aoc::CodecParameters Parameters;
    };
    Checkpoint(const Internals& from)
      : KeyframeIntervals(from.KeyframeIntervals)
    {
      for (const Leaf& leaf : from.Leaves)
      {
        this->Leaves.push_back(LeafCopy{ *leaf.Decoder, leaf.Parameters });
      }
    }
    std::vector<LeafCopy> Leaves;
    std::vector<int> KeyframeIntervals;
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
  return vtkAffineOctreeData::ScheduledKeyframeAtOrBefore(
    frame, this->Internal->CommonKeyframeInterval());
}

//------------------------------------------------------------------------------
void vtkAffineOctreeDecoder::ResetCodec(bool inputChanged)
{
  this->Internal->Leaves.clear();
  if (inputChanged)
  {
    this->Internal->KeyframeIntervals.clear();
  }
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeDecoder::ProcessFrame(vtkDataObject* input,
  int leafIndex,
  int frame,
  bool& intra)
try
{
  Internals& internal = *this->Internal;
  Internals::Leaf& leaf = internal.LeafAt(leafIndex);
  vtkFieldData* fieldData = input ? input->GetFieldData() : nullptr;
  const std::uint8_t* packet = nullptr;
  std::size_t size = 0;
  aoc::CodecParameters parameters;
  if (!vtkAffineOctreeData::FindPacket(fieldData, packet, size) ||
    !vtkAffineOctreeData::FindParameters(fieldData, parameters))
  {
    vtkErrorMacro(<< this->FrameLabel(leafIndex, frame) << ": the input has no \""
                  << vtkAffineOctreeData::PacketArrayName << "\" and \""
                  << vtkAffineOctreeData::ParametersArrayName
                  << "\" field data (is it the output of an AffineOctree encoder?)");
    return false;
  }
  try
  {
    parameters.Validate();
    intra = aoc::FrameDecoder::IsIntraPacket(packet, size);
    const bool sameParameters = parameters.MaximumError == leaf.Parameters.MaximumError &&
      parameters.QuantizationBits == leaf.Parameters.QuantizationBits &&
      parameters.Mode == leaf.Parameters.Mode;
    if (!leaf.Decoder || !sameParameters)
    {
      leaf.Parameters = parameters;
      leaf.Decoder.reset(new aoc::FrameDecoder(parameters));
    }
    internal.KeyframeIntervals.resize(
      std::max(internal.KeyframeIntervals.size(), internal.Leaves.size()));
    internal.KeyframeIntervals[leafIndex] = parameters.KeyframeInterval;
    leaf.Decoder->Decode(packet, size);
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro(<< this->FrameLabel(leafIndex, frame) << " (packet of " << size
                  << " bytes): " << error.what());
    return false;
  }
  return true;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(this, this->FrameLabel(leafIndex, frame));
  return false;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeDecoder::BuildOutput(vtkDataObject* input,
  int leafIndex,
  int frame,
  vtkPointSet* output)
try
{
  Internals::Leaf& leaf = this->Internal->LeafAt(leafIndex);
  const aoc::FrameDecoder* decoder = leaf.Decoder.get();
  if (!decoder || !decoder->HasReference())
  {
    vtkErrorMacro(<< this->FrameLabel(leafIndex, frame) << ": nothing was decoded");
    return false;
  }
  try
  {
    leaf.Topology.Assign(decoder->CurrentTopology(), output);
    vtkAffineOctreeArrays::AssignAttributes(decoder->Attributes(), output);
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro(<< this->FrameLabel(leafIndex, frame) << ": " << error.what());
    return false;
  }
  vtkAffineOctreeData::AssignPoints(decoder->Reconstruction(), output);
  vtkAffineOctreeData::PassCodecFieldData(input->GetFieldData(), output->GetFieldData());
  return true;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(this, this->FrameLabel(leafIndex, frame));
  return false;
}

//------------------------------------------------------------------------------
std::size_t vtkAffineOctreeDecoder::CodecStateBytes() const
{
  std::size_t bytes = 0;
  for (const Internals::Leaf& leaf : this->Internal->Leaves)
  {
    bytes += leaf.Decoder ? leaf.Decoder->StateBytes() : 0;
  }
  return bytes;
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
  RestoreLeaves(internal.Leaves,
    checkpoint.Leaves,
    [](Internals::Leaf& leaf, const Internals::Checkpoint::LeafCopy& copy)
    {
      RestoreState(leaf.Decoder, copy.Decoder);
      leaf.Parameters = copy.Parameters;
    });
  internal.KeyframeIntervals = checkpoint.KeyframeIntervals;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeDecoder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "KeyframeInterval (from the packets): " << this->Internal->CommonKeyframeInterval() << "\n";
}
