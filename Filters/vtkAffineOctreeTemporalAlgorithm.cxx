#include "vtkAffineOctreeTemporalAlgorithm.h"

#include "CheckpointCache.h"
#include "vtkAffineOctreeData.h"
#include "vtkAffineOctreeWalkExecutive.h"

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
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkAffineOctreeTemporalAlgorithm::RequestDataObject(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  const int type = this->OutputDataType(vtkDataObject::GetData(inputVector[0], 0));
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  if (!output || output->GetDataObjectType() != type)
  {
    vtkSmartPointer<vtkDataObject> created;
    created.TakeReference(vtkDataObjectTypes::NewDataObject(type));
    outInfo->Set(vtkDataObject::DATA_OBJECT(), created);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkAffineOctreeTemporalAlgorithm::Invalidate()
{
  Internals& internal = *this->Internal;
  internal.LastFrame = -1;
  internal.KnownIntraFrames.clear();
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
int vtkAffineOctreeTemporalAlgorithm::RequestData(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPointSet* output = vtkPointSet::GetData(outputVector, 0);
  if (!internal.Walking)
  {
    // Executed without an update-extent pass (cannot happen through an executive).
    vtkErrorMacro("RequestData called outside a time walk");
    return 0;
  }

  // In a parallel run the ranks without a piece of the mesh get empty data: nothing to code.
  auto* inputMesh = vtkDataSet::SafeDownCast(input);
  const bool parallel = outputVector->GetInformationObject(0)->Get(
                          vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1;
  if (inputMesh && inputMesh->GetNumberOfPoints() == 0 && parallel)
  {
    this->StopWalk(request);
    output->Initialize();
    return 1;
  }

  const int deliveredFrame = std::min(internal.NextFrame, internal.TargetFrame);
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
    bool intra = false;
    if (!this->ProcessFrame(input, internal.NextFrame, intra))
    {
      if (this->GetAbortOutput())
      {
        this->StopAbortedWalk(request, output);
        return 1;
      }
      this->StopWalk(request);
      this->Invalidate();
      return 0;
    }
    ++this->NumberOfProcessedFrames;
    if (intra)
    {
      internal.KnownIntraFrames.insert(internal.NextFrame);
    }
    internal.LastFrame = internal.NextFrame++;
    this->KeepCheckpoint(internal.LastFrame);
    const int span = internal.TargetFrame - internal.FirstFrame + 1;
    this->UpdateProgress(static_cast<double>(internal.NextFrame - internal.FirstFrame) / span);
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
  if (!this->BuildOutput(input, internal.TargetFrame, output))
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
