#include "vtkAffineOctreeTemporalAlgorithm.h"

#include "CheckpointCache.h"
#include "vtkAffineOctreeData.h"
#include "vtkAffineOctreeLeafSet.h"
#include "vtkAffineOctreeWalkExecutive.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkDataObjectTypes.h"
#include "vtkDataSet.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPointSet.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <set>

struct vtkAffineOctreeTemporalAlgorithm::Internals
{
  vtkAffineOctreeData::TimeSteps InputTimeSteps;
  vtkAffineOctreeData::FrameCheck InputCheck;
  /// The leaves of the input being coded, each with its codec state (one for a plain input).
  vtkAffineOctreeLeafSet Leaves;
  /// Frames seen to be intra besides the scheduled ones (e.g. a topology change).
  std::set<int> KnownIntraFrames;
  aoc::CheckpointCache<std::unique_ptr<CodecCheckpoint>> Checkpoints;
  /// The frame the codec state belongs to; -1 when there is none.
  int LastFrame = -1;
  int TargetFrame = 0;
  int NextFrame = 0;
  int FirstFrame = 0;
  bool Walking = false;
  vtkMTimeType PipelineMTime = 0;
  /// The request that carries CONTINUE_EXECUTING while a walk waits for its next input frame.
  vtkInformation* ContinuedRequest = nullptr;
};

//------------------------------------------------------------------------------
vtkAffineOctreeTemporalAlgorithm::vtkAffineOctreeTemporalAlgorithm()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkAffineOctreeTemporalAlgorithm::~vtkAffineOctreeTemporalAlgorithm() = default;

//------------------------------------------------------------------------------
vtkExecutive* vtkAffineOctreeTemporalAlgorithm::CreateDefaultExecutive()
{
  return vtkAffineOctreeWalkExecutive::New();
}

//------------------------------------------------------------------------------
void vtkAffineOctreeTemporalAlgorithm::AbortWalk()
{
  Internals& internal = *this->Internal;
  if (!internal.Walking)
  {
    return;
  }
  vtkErrorMacro("Frame " << internal.NextFrame << ": the input failed to produce time "
                         << internal.InputTimeSteps.TimeOf(internal.NextFrame));
  if (internal.ContinuedRequest)
  {
    this->StopWalk(internal.ContinuedRequest);
  }
  internal.Walking = false;
  this->Invalidate();
}

//------------------------------------------------------------------------------
int vtkAffineOctreeTemporalAlgorithm::FillInputPortInformation(int, vtkInformation* info)
{
  // Any dataset is accepted so that a wrong type gets an explanation rather than a type error.
  // Accepting composite data sets keeps the executive from running this one filter (one codec
  // state) over each leaf in turn: the leaves are coded here, each with its own state.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeTemporalAlgorithm::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeTemporalAlgorithm::RequestDataObject(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  const int type = vtkCompositeDataSet::SafeDownCast(input) ? input->GetDataObjectType()
                                                            : this->OutputDataType(input);
  vtkAffineOctreeData::EnsureOutputType(outputVector->GetInformationObject(0), type);
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkAffineOctreeTemporalAlgorithm::FrameLabel(int leaf, int frame) const
{
  return this->Internal->Leaves.FrameLabel(static_cast<std::size_t>(leaf), frame);
}

//------------------------------------------------------------------------------
void vtkAffineOctreeTemporalAlgorithm::Invalidate()
{
  Internals& internal = *this->Internal;
  internal.LastFrame = -1;
  internal.KnownIntraFrames.clear();
  internal.Leaves.Forget();
  internal.Checkpoints.Configure(static_cast<std::size_t>(this->CheckpointMemoryBudget) << 20,
    internal.InputTimeSteps.NumberOfFrames());
  this->ResetCodec(true);
}

//------------------------------------------------------------------------------
void vtkAffineOctreeTemporalAlgorithm::SetAbortExecute(vtkTypeBool abort)
{
  this->AbortExecute = abort;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeTemporalAlgorithm::SetAbortOutput(bool abort)
{
  // vtkAlgorithm's setter marks the algorithm modified, and the executive sets and clears the flag
  // around an aborted walk: that must not count as a change that discards the walk.
  const bool current = this->Internal->PipelineMTime == this->CurrentPipelineMTime();
  this->Superclass::SetAbortOutput(abort);
  if (current)
  {
    this->Internal->PipelineMTime = this->CurrentPipelineMTime();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkAffineOctreeTemporalAlgorithm::CurrentPipelineMTime()
{
  auto* executive = vtkDemandDrivenPipeline::SafeDownCast(this->GetExecutive());
  return std::max(this->GetMTime(), executive ? executive->GetPipelineMTime() : 0);
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeTemporalAlgorithm::AbortedWithinFrame()
{
  this->UpdateProgress(this->GetProgress());
  return this->CheckAbort();
}

//------------------------------------------------------------------------------
int vtkAffineOctreeTemporalAlgorithm::GetCheckpointSpacing() const
{
  return this->Internal->Checkpoints.GetSpacing();
}

//------------------------------------------------------------------------------
int vtkAffineOctreeTemporalAlgorithm::GetNumberOfCheckpoints() const
{
  return static_cast<int>(this->Internal->Checkpoints.GetNumberOfCheckpoints());
}

//------------------------------------------------------------------------------
vtkIdType vtkAffineOctreeTemporalAlgorithm::GetCheckpointBytes() const
{
  return static_cast<vtkIdType>(this->Internal->Checkpoints.GetStoredBytes());
}

//------------------------------------------------------------------------------
void vtkAffineOctreeTemporalAlgorithm::KeepCheckpoint(int frame)
{
  const std::size_t bytes = this->CodecStateBytes();
  if (this->Internal->Checkpoints.Wants(frame, bytes))
  {
    this->Internal->Checkpoints.Store(frame, this->SaveCheckpoint(), bytes);
  }
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeTemporalAlgorithm::RestoreNearestCheckpoint(int target,
  int restart,
  int firstFrameOfPlan)
{
  Internals& internal = *this->Internal;
  int checkpointFrame = -1;
  const auto* checkpoint = internal.Checkpoints.AtOrBefore(target, checkpointFrame);
  if (!checkpoint || checkpointFrame < restart || checkpointFrame + 1 <= firstFrameOfPlan)
  {
    return false;
  }
  this->RestoreCheckpoint(**checkpoint);
  internal.LastFrame = checkpointFrame;
  internal.FirstFrame = checkpointFrame + 1;
  internal.NextFrame = checkpointFrame + 1;
  return true;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeTemporalAlgorithm::StopAbortedWalk(vtkInformation* request,
  vtkDataObject* output)
{
  this->StopWalk(request);
  output->Initialize();
}

//------------------------------------------------------------------------------
void vtkAffineOctreeTemporalAlgorithm::StopWalk(vtkInformation* request)
{
  this->Internal->Walking = false;
  this->Internal->ContinuedRequest = nullptr;
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
}

//------------------------------------------------------------------------------
int vtkAffineOctreeTemporalAlgorithm::RequestInformation(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  const std::vector<double> previous = internal.InputTimeSteps.GetValues();
  internal.InputTimeSteps.Read(inputVector[0]->GetInformationObject(0));
  if (internal.InputTimeSteps.GetValues() != previous)
  {
    this->Invalidate();
  }
  internal.InputTimeSteps.Write(outputVector->GetInformationObject(0));
  return 1;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeTemporalAlgorithm::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  // Store the time at once: storing it after the walk would see the walk's own re-executions
  // as changes and restart forever.
  const vtkMTimeType pipelineMTime = this->CurrentPipelineMTime();
  if (pipelineMTime != internal.PipelineMTime)
  {
    internal.PipelineMTime = pipelineMTime;
    internal.Walking = false;
    this->Invalidate();
  }

  // A walk interrupted upstream (its RequestData never ran) is abandoned by a different request.
  const int target = internal.InputTimeSteps.RequestedFrame(outputVector->GetInformationObject(0));
  if (!internal.Walking || target != internal.TargetFrame)
  {
    internal.TargetFrame = target;
    int restart = this->ScheduledKeyframeAtOrBefore(target);
    auto known = internal.KnownIntraFrames.upper_bound(target);
    if (known != internal.KnownIntraFrames.begin())
    {
      restart = std::max(restart, *std::prev(known));
    }
    const auto plan = vtkAffineOctreeData::PlanWalk(target, restart, internal.LastFrame);
    if (!this->RestoreNearestCheckpoint(target, restart, plan.FirstFrame))
    {
      if (plan.Reset)
      {
        this->ResetCodec(false);
        internal.LastFrame = -1;
      }
      internal.FirstFrame = plan.FirstFrame;
      internal.NextFrame = plan.FirstFrame;
    }
    internal.Walking = true;
  }
  // With the state already at the target, the input is still needed at the target's time.
  const int frame = std::min(internal.NextFrame, internal.TargetFrame);
  internal.InputTimeSteps.RequestFrame(frame, inputVector[0]->GetInformationObject(0));
  return 1;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeTemporalAlgorithm::ProcessLeaves(vtkInformation* request,
  vtkDataObject* output,
  int& result)
{
  Internals& internal = *this->Internal;
  const vtkAffineOctreeLeafSet& leaves = internal.Leaves;
  const int frame = internal.NextFrame;
  const double span = internal.TargetFrame - internal.FirstFrame + 1;
  bool intra = true;
  for (std::size_t leaf = 0; leaf < leaves.Size(); ++leaf)
  {
    bool leafIntra = false;
    const bool abortedBefore = leaf > 0 && this->CheckAbort();
    if (abortedBefore ||
      !this->ProcessFrame(leaves.DataOf(leaf), static_cast<int>(leaf), frame, leafIntra))
    {
      result = 1;
      if (abortedBefore || this->GetAbortOutput())
      {
        this->StopAbortedWalk(request, output);
      }
      else
      {
        this->StopWalk(request);
        result = 0;
      }
      // Leaves before this one have coded the frame already: their states are no longer those of
      // the last frame, which an aborted walk would continue from.
      if (result == 0 || leaf > 0)
      {
        this->Invalidate();
      }
      return false;
    }
    intra = intra && leafIntra;
    if (leaf + 1 < leaves.Size())
    {
      this->UpdateProgress((frame - internal.FirstFrame + (leaf + 1.0) / leaves.Size()) / span);
    }
  }
  ++this->NumberOfProcessedFrames;
  if (intra)
  {
    internal.KnownIntraFrames.insert(frame);
  }
  internal.LastFrame = internal.NextFrame++;
  this->KeepCheckpoint(internal.LastFrame);
  // Reported once the frame counts as processed: an observer may abort on it.
  this->UpdateProgress((internal.NextFrame - internal.FirstFrame) / span);
  return true;
}

//------------------------------------------------------------------------------
bool vtkAffineOctreeTemporalAlgorithm::BuildLeafOutputs(vtkDataObject* input, vtkDataObject* output)
{
  const vtkAffineOctreeLeafSet& leaves = this->Internal->Leaves;
  const int frame = this->Internal->TargetFrame;
  if (!leaves.IsComposite())
  {
    auto* mesh = vtkPointSet::SafeDownCast(output);
    return mesh && this->BuildOutput(input, 0, frame, mesh);
  }
  leaves.CopyStructure(input, output);
  for (std::size_t leaf = 0; leaf < leaves.Size(); ++leaf)
  {
    vtkSmartPointer<vtkDataObject> made;
    made.TakeReference(
      vtkDataObjectTypes::NewDataObject(this->OutputDataType(leaves.DataOf(leaf))));
    auto* leafOutput = vtkPointSet::SafeDownCast(made);
    if (!leafOutput ||
      !this->BuildOutput(leaves.DataOf(leaf), static_cast<int>(leaf), frame, leafOutput))
    {
      return false;
    }
    try
    {
      leaves.Place(leaf, leafOutput, output);
    }
    catch (const aoc::CodecError& error)
    {
      vtkErrorMacro(<< leaves.FrameLabel(leaf, frame) << ": " << error.what());
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeTemporalAlgorithm::RequestData(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  if (!internal.Walking)
  {
    // Executed without an update-extent pass (cannot happen through an executive).
    vtkErrorMacro("RequestData called outside a time walk");
    return 0;
  }

  const int deliveredFrame = std::min(internal.NextFrame, internal.TargetFrame);
  std::string problem;
  if (!internal.Leaves.Take(input, deliveredFrame, problem))
  {
    vtkErrorMacro(<< problem);
    this->StopWalk(request);
    return 0;
  }
  const bool composite = internal.Leaves.IsComposite();

  // In a parallel run the ranks without a piece of the mesh get empty data: nothing to code.
  auto* inputMesh = vtkDataSet::SafeDownCast(input);
  const bool parallel = outputVector->GetInformationObject(0)->Get(
                          vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1;
  const bool nothingToCode =
    composite ? internal.Leaves.Size() == 0 : (inputMesh && inputMesh->GetNumberOfPoints() == 0);
  if (nothingToCode && (parallel || composite))
  {
    this->StopWalk(request);
    if (!composite)
    {
      output->Initialize();
      return 1;
    }
    internal.Leaves.CopyStructure(input, output);
    if (!parallel)
    {
      vtkErrorMacro("Frame " << deliveredFrame << ": no leaf of the " << input->GetClassName()
                             << " holds points");
      return 0;
    }
    return 1;
  }

  // Readers asked for a piece they do not hold may keep stale time stamps: check serial runs only.
  if (!parallel && !internal.InputCheck.Accept(internal.InputTimeSteps, deliveredFrame, input))
  {
    vtkErrorMacro("Frame " << deliveredFrame << ": asked the input for time "
                           << internal.InputTimeSteps.TimeOf(deliveredFrame)
                           << " and got the data of another time (an upstream algorithm that "
                              "reports TIME_STEPS must report TIME_RANGE too)");
    this->StopWalk(request);
    this->Invalidate();
    return 0;
  }

  if (internal.NextFrame <= internal.TargetFrame)
  {
    // An abort asked for while the last pass reported its progress ends the walk here.
    if (this->CheckAbort())
    {
      this->StopAbortedWalk(request, output);
      return 1;
    }
    int result = 1;
    if (!this->ProcessLeaves(request, output, result))
    {
      return result;
    }
    if (internal.LastFrame < internal.TargetFrame && this->CheckAbort())
    {
      this->StopAbortedWalk(request, output);
      return 1;
    }
  }

  if (internal.LastFrame < internal.TargetFrame)
  {
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    internal.ContinuedRequest = request;
    return 1;
  }
  this->StopWalk(request);
  if (!this->BuildLeafOutputs(input, output))
  {
    return 0;
  }
  if (internal.InputTimeSteps.IsTemporal())
  {
    output->GetInformation()->Set(
      vtkDataObject::DATA_TIME_STEP(), internal.InputTimeSteps.TimeOf(internal.TargetFrame));
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeTemporalAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfProcessedFrames: " << this->NumberOfProcessedFrames << "\n";
  os << indent << "NumberOfInputFrames: " << this->Internal->InputTimeSteps.NumberOfFrames()
     << "\n";
  os << indent << "CachedFrame: " << this->Internal->LastFrame << "\n";
  os << indent << "CheckpointMemoryBudget: " << this->CheckpointMemoryBudget << " MiB\n";
  os << indent << "CheckpointSpacing: " << this->GetCheckpointSpacing() << "\n";
  os << indent << "Checkpoints: " << this->GetNumberOfCheckpoints() << " ("
     << this->GetCheckpointBytes() << " bytes)\n";
}
