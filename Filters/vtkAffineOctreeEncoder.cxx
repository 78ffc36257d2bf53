#include "vtkAffineOctreeEncoder.h"

#include "AffineOctreeCodec.h"
#include "vtkAffineOctreeArrays.h"
#include "vtkAffineOctreeBoundary.h"
#include "vtkAffineOctreeData.h"
#include "vtkAffineOctreePieces.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArraySelection.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

#include <map>
#include <set>
#include <string>
#include <vector>

struct vtkAffineOctreeEncoder::Internals
{
  /// The codec state of one leaf (the whole input when it is not composite).
  struct Leaf
  {
    std::unique_ptr<aoc::FrameEncoder> Encoder;
    /// The last frame's packet and statistics, for BuildOutput.
    std::vector<std::uint8_t> Packet;
    aoc::FrameStatistics Statistics;
  };
  std::vector<Leaf> Leaves;
  std::vector<float> Scratch;
  std::set<std::string> WarnedArrays;
  std::map<std::string, aoc::ArrayBound> ArrayBounds;
  vtkNew<vtkDataArraySelection> PointSelection;
  vtkNew<vtkDataArraySelection> CellSelection;
  vtkNew<vtkCallbackCommand> SelectionObserver;
  /// Set while the encoder itself lists new arrays in the selections (not a user's change).
  bool RegisteringNames = false;

  Leaf& LeafAt(int leaf)
  {
    if (static_cast<std::size_t>(leaf) >= this->Leaves.size())
    {
      this->Leaves.resize(static_cast<std::size_t>(leaf) + 1);
    }
    return this->Leaves[leaf];
  }

  /// Every leaf's encoder after a frame, with that frame's packet and statistics.
  struct Checkpoint : CodecCheckpoint
  {
    struct LeafCopy
    {
      aoc::FrameEncoder Encoder;
      std::vector<std::uint8_t> Packet;
      aoc::FrameStatistics Statistics;
    };
    Checkpoint(const Internals& from)
    {
      for (const Leaf& leaf : from.Leaves)
      {
        this->Leaves.push_back(LeafCopy{ *leaf.Encoder, leaf.Packet, leaf.Statistics });
      }
    }
    std::vector<LeafCopy> Leaves;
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
  Internals& internal = *this->Internal;
  internal.SelectionObserver->SetCallback(&vtkAffineOctreeEncoder::SelectionModified);
  internal.SelectionObserver->SetClientData(this);
  for (vtkDataArraySelection* selection :
    { internal.PointSelection.Get(), internal.CellSelection.Get() })
  {
    selection->SetUnknownArraySetting(1);
    selection->AddObserver(vtkCommand::ModifiedEvent, internal.SelectionObserver);
  }
}

//------------------------------------------------------------------------------
vtkAffineOctreeEncoder::~vtkAffineOctreeEncoder()
{
  this->Internal->PointSelection->RemoveObserver(this->Internal->SelectionObserver);
  this->Internal->CellSelection->RemoveObserver(this->Internal->SelectionObserver);
}

//------------------------------------------------------------------------------
vtkAffineOctreeDefineCodecSetters(vtkAffineOctreeEncoder);
vtkAffineOctreeDefineFieldSetters(vtkAffineOctreeEncoder);

//------------------------------------------------------------------------------
vtkDataArraySelection* vtkAffineOctreeEncoder::GetPointDataArraySelection()
{
  return this->Internal->PointSelection;
}

//------------------------------------------------------------------------------
vtkDataArraySelection* vtkAffineOctreeEncoder::GetCellDataArraySelection()
{
  return this->Internal->CellSelection;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeEncoder::SelectionModified(vtkObject*, unsigned long, void* self, void*)
{
  auto* encoder = static_cast<vtkAffineOctreeEncoder*>(self);
  if (!encoder->Internal->RegisteringNames)
  {
    encoder->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkAffineOctreeEncoder::RegisterArrayNames(vtkDataObject* mesh)
{
  Internals& internal = *this->Internal;
  internal.RegisteringNames = true;
  if (auto* dataSet = vtkDataSet::SafeDownCast(mesh))
  {
    vtkAffineOctreeArrays::RegisterArrayNames(
      dataSet, internal.PointSelection, internal.CellSelection);
  }
  else if (vtkCompositeDataSet::SafeDownCast(mesh))
  {
    for (const vtkAffineOctreePieces::Leaf& leaf : vtkAffineOctreePieces::NonEmptyLeaves(mesh))
    {
      vtkAffineOctreeArrays::RegisterArrayNames(
        leaf.Data, internal.PointSelection, internal.CellSelection);
    }
  }
  internal.RegisteringNames = false;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeEncoder::RequestInformation(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  // The input's data of its last update (when there is one) lists its arrays before the first
  // frame is encoded, so that ParaView shows them in the array selections.
  this->RegisterArrayNames(vtkDataObject::GetData(inputVector[0], 0));
  return this->Superclass::RequestInformation(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkAffineOctreeEncoder::OutputDataType(vtkDataObject* input)
{
  auto* mesh = vtkPointSet::SafeDownCast(input);
  return mesh ? vtkAffineOctreeData::DataSetTypeOf(vtkAffineOctreeData::MeshKindOf(mesh))
              : VTK_POLY_DATA;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeEncoder::ScheduledKeyframeAtOrBefore(int frame) const
{
  return vtkAffineOctreeData::ScheduledKeyframeAtOrBefore(frame, this->KeyframeInterval);
}

//------------------------------------------------------------------------------
void vtkAffineOctreeEncoder::ResetCodec(bool)
{
  // Dropping the encoders (rather than Reset()) picks up changed properties.
  this->Internal->Leaves.clear();
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeEncoder::ProcessFrame(vtkDataObject* inputObject,
  int leafIndex,
  int frame,
  bool& intra)
try
{
  Internals& internal = *this->Internal;
  Internals::Leaf& leaf = internal.LeafAt(leafIndex);
  auto* input = vtkPointSet::SafeDownCast(inputObject);
  if (!input)
  {
    vtkErrorMacro(<< this->FrameLabel(leafIndex, frame) << ": the input is a "
                  << (inputObject ? inputObject->GetClassName() : "null data object")
                  << ", the encoder needs a vtkPolyData or vtkUnstructuredGrid (a "
                     "vtkPointSet)");
    return false;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< this->FrameLabel(leafIndex, frame) << ": the input has no points");
    return false;
  }

  this->RegisterArrayNames(input);
  std::vector<std::string> dropped;
  aoc::AttributeSet attributes;
  aoc::Topology extracted;
  // Cells that did not change are not copied again: the encoder's own copy stands for them.
  const bool sameCells = leaf.Encoder && leaf.Encoder->HasReference() &&
    vtkAffineOctreeData::SameTopology(input, leaf.Encoder->CurrentTopology());
  try
  {
    attributes = vtkAffineOctreeArrays::ExtractAttributes(
      input, internal.PointSelection, internal.CellSelection, &dropped);
    if (!sameCells)
    {
      extracted = vtkAffineOctreeData::ExtractTopology(input);
    }
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro(<< this->FrameLabel(leafIndex, frame) << ": " << error.what());
    return false;
  }
  std::string newlyDropped;
  for (const std::string& name : dropped)
  {
    if (internal.WarnedArrays.insert(name).second)
    {
      newlyDropped += (newlyDropped.empty() ? "" : ", ") + name;
    }
  }
  if (!newlyDropped.empty())
  {
    vtkWarningMacro(<< this->FrameLabel(leafIndex, frame)
                    << ": these arrays are not selected and are dropped: " << newlyDropped);
  }

  const aoc::Topology& topology = sameCells ? leaf.Encoder->CurrentTopology() : extracted;
  const bool firstOfWalk = !leaf.Encoder;
  if (firstOfWalk)
  {
    aoc::CodecParameters parameters = vtkAffineOctreeData::MakeParameters(this->MaximumError,
      this->QuantizationBits,
      this->KeyframeInterval,
      this->Mode,
      this->NumberOfThreads);
    parameters.Fields.FieldError = this->FieldError;
    parameters.Fields.Overrides = internal.ArrayBounds;
    leaf.Encoder.reset(new aoc::FrameEncoder(parameters));
    leaf.Encoder->SetCancelCheck([this] { return this->AbortedWithinFrame(); });
  }
  const bool scheduledIntra = this->ScheduledKeyframeAtOrBefore(frame) == frame;
  const std::string intraCause = firstOfWalk
    ? ""
    : vtkAffineOctreeData::DescribeIntraCause(*leaf.Encoder, topology.NumberOfPoints, attributes);
  try
  {
    leaf.Packet =
      leaf.Encoder->Encode(vtkAffineOctreeData::PointCoordinates(input, internal.Scratch),
        topology,
        attributes,
        scheduledIntra || firstOfWalk,
        &leaf.Statistics);
  }
  catch (const aoc::CodecCancelled&)
  {
    return false;
  }
  catch (const aoc::CodecError& error)
  {
    vtkErrorMacro(<< this->FrameLabel(leafIndex, frame) << ": " << error.what());
    return false;
  }
  intra = leaf.Statistics.Intra;
  if (intra && !scheduledIntra && !firstOfWalk)
  {
    vtkWarningMacro(<< this->FrameLabel(leafIndex, frame) << ": " << intraCause);
  }
  return true;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(this, this->FrameLabel(leafIndex, frame));
  return false;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeEncoder::BuildOutput(vtkDataObject* inputObject,
  int leafIndex,
  int frame,
  vtkPointSet* output)
try
{
  Internals& internal = *this->Internal;
  const Internals::Leaf& leaf = internal.LeafAt(leafIndex);
  auto* input = vtkPointSet::SafeDownCast(inputObject);
  if (!input || !leaf.Encoder ||
    input->GetNumberOfPoints() !=
      static_cast<vtkIdType>(leaf.Encoder->CurrentTopology().NumberOfPoints))
  {
    vtkErrorMacro(<< this->FrameLabel(leafIndex, frame)
                  << ": the input changed during the time walk");
    return false;
  }
  if (input->GetDataObjectType() == output->GetDataObjectType())
  {
    output->CopyStructure(input);
  }
  else
  {
    vtkAffineOctreeData::AssignTopology(leaf.Encoder->CurrentTopology(), output);
  }
  vtkAffineOctreeData::AssignPoints(leaf.Encoder->Reconstruction(), output);
  const aoc::AttributeSet& reconstructed = leaf.Encoder->ReconstructedAttributes();
  vtkAffineOctreeArrays::AssignAttributes(reconstructed, output);

  bool hasActiveScalars = false;
  for (const aoc::DataArray& array : reconstructed.Arrays)
  {
    if (array.Location == aoc::ArrayLocation::Field)
    {
      continue;
    }
    const bool onPoints = array.Location == aoc::ArrayLocation::Point;
    vtkFieldData* inputData = onPoints ? static_cast<vtkFieldData*>(input->GetPointData())
                                       : static_cast<vtkFieldData*>(input->GetCellData());
    vtkFieldData* outputData = onPoints ? static_cast<vtkFieldData*>(output->GetPointData())
                                        : static_cast<vtkFieldData*>(output->GetCellData());
    hasActiveScalars = hasActiveScalars || (onPoints && (array.Roles & aoc::ArrayRole::Scalars));
    if (auto errors = vtkAffineOctreeArrays::ReconstructionErrorArray(
          array, inputData->GetAbstractArray(array.Name.c_str())))
    {
      outputData->AddArray(errors);
    }
  }

  const std::vector<float>& errors = leaf.Encoder->ReconstructionError();
  vtkNew<vtkFloatArray> errorArray;
  errorArray->SetName(vtkAffineOctreeData::ReconstructionErrorArrayName);
  errorArray->SetNumberOfValues(static_cast<vtkIdType>(errors.size()));
  std::copy(errors.begin(), errors.end(), errorArray->GetPointer(0));
  // The input's active scalars stay active; without them the vertex error is.
  if (hasActiveScalars)
  {
    output->GetPointData()->AddArray(errorArray);
  }
  else
  {
    output->GetPointData()->SetScalars(errorArray);
  }

  vtkFieldData* fieldData = output->GetFieldData();
  vtkAffineOctreeData::AddPacket(leaf.Packet, fieldData);
  vtkAffineOctreeData::AddParameters(leaf.Encoder->Parameters(), fieldData);
  vtkAffineOctreeData::AddStatistics(frame, leaf.Statistics, reconstructed, fieldData);
  return true;
}
catch (...)
{
  vtkAffineOctreeBoundary::ReportCurrentException(this, this->FrameLabel(leafIndex, frame));
  return false;
}

//------------------------------------------------------------------------------
std::size_t vtkAffineOctreeEncoder::CodecStateBytes() const
{
  std::size_t bytes = 0;
  for (const Internals::Leaf& leaf : this->Internal->Leaves)
  {
    bytes += leaf.Encoder ? leaf.Encoder->StateBytes() + leaf.Packet.size() : 0;
  }
  return bytes;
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
  RestoreLeaves(internal.Leaves,
    checkpoint.Leaves,
    [this](Internals::Leaf& leaf, const Internals::Checkpoint::LeafCopy& copy)
    {
      if (RestoreState(leaf.Encoder, copy.Encoder))
      {
        leaf.Encoder->SetCancelCheck([this] { return this->AbortedWithinFrame(); });
      }
      leaf.Packet = copy.Packet;
      leaf.Statistics = copy.Statistics;
    });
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
  os << indent << "FieldError: " << this->FieldError << "\n";
  os << indent << "ArrayBounds:";
  for (const auto& entry : this->Internal->ArrayBounds)
  {
    os << " " << entry.first << "=" << vtkAffineOctreeData::BoundKindName(entry.second.Type) << ":"
       << entry.second.Value;
  }
  os << "\n";
  os << indent << "PointDataArraySelection:\n";
  this->Internal->PointSelection->PrintSelf(os, indent.GetNextIndent());
  os << indent << "CellDataArraySelection:\n";
  this->Internal->CellSelection->PrintSelf(os, indent.GetNextIndent());
}
