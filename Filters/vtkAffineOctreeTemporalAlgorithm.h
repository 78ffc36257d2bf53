/**
 * @class   vtkAffineOctreeTemporalAlgorithm
 * @brief   base of the AffineOctree filters that walk their temporal input frame by frame
 *
 * A closed-loop codec produces frame t from its state after frame t-1, so answering a request for
 * time t means running the codec over every frame from an intra frame up to t. This class plans
 * and drives that walk: it keeps the codec state of the last frame it processed, continues from it
 * when the request lies after it (sequential playback costs one frame per request), and otherwise
 * restarts from the nearest intra frame or checkpoint at or before the target. Checkpoints are
 * copies of the codec state kept while walking, every CheckpointSpacing frames, within
 * CheckpointMemoryBudget: once a frame has been passed, stepping back to it costs fewer than
 * CheckpointSpacing frames (scrubbing the time slider). Each step asks the input for one time step
 * (UPDATE_TIME_STEP) and re-executes with CONTINUE_EXECUTING, as vtkTemporalStatistics does. Any
 * change upstream or of a property discards the cached state and the checkpoints.
 *
 * Abort (SetAbortExecute, CheckAbort) is honoured between frames and between the stages of a long
 * frame. An aborted walk produces an empty output marked ABORTED and keeps the frames walked so
 * far: the next request (once the caller cleared the flag with SetAbortExecute(0), as VTK 9.2
 * wants) continues from them, even for the same time. Setting AbortExecute does not mark the
 * filter modified (vtkAlgorithm's setter does, which would discard the walk).
 *
 * A request without UPDATE_TIME_STEP is a request for the first frame; an input without
 * TIME_STEPS is a one-frame sequence. In a parallel run, a rank whose piece of the input is empty
 * produces an empty output. Subclasses provide the codec step, the output and its data set type
 * (vtkPolyData or vtkUnstructuredGrid).
 *
 * A composite input (vtkMultiBlockDataSet, vtkPartitionedDataSet, vtkPartitionedDataSetCollection,
 * e.g. a multi-part .pvd) is coded leaf by leaf: each leaf that holds points has a codec state of
 * its own (its frames are coded against its own earlier frames, within its own root cube), all of
 * them stepped together through the same walk and kept in the same checkpoints. The output has the
 * input's class, hierarchy and block names, each leaf its leaf's output. The leaves must be the
 * same at every time step (an error names the frame where they differ); a frame is a restart
 * point only when every leaf coded it intra. Progress is reported leaf by leaf. An abort within
 * a frame of a composite input, once some of its leaves have been coded, discards the walk (the
 * leaves would be at different frames). In a parallel run each rank codes the leaves it holds.
 */

#ifndef vtkAffineOctreeTemporalAlgorithm_h
#define vtkAffineOctreeTemporalAlgorithm_h

#include "AffineOctreeFiltersModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"

#include <cstddef> // for std::size_t
#include <memory>  // for std::unique_ptr
#include <string>  // for std::string
#include <vector>  // for std::vector

class vtkPointSet;

class AFFINEOCTREEFILTERS_EXPORT vtkAffineOctreeTemporalAlgorithm : public vtkDataSetAlgorithm
{
public:
  vtkTypeMacro(vtkAffineOctreeTemporalAlgorithm, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Number of frames run through the codec since construction: a measure of the work the
   * caching saves (sequential playback adds one per requested frame).
   */
  vtkGetMacro(NumberOfProcessedFrames, vtkIdType);

  ///@{
  /**
   * Memory, in MiB, the checkpoints may take (0: keep none). The checkpoint spacing is chosen from
   * it, the size of the codec state and the number of input frames, so that one pass over the
   * whole series fills it at most. Default 1024 (a 1M-vertex triangle mesh's encoder state is about
   * 70 MB). A script that walks time forward only (pvpython, pvbatch) never uses them: 0 saves
   * that memory (0.7 GB for the encoder of a 1M-vertex mesh of 10 frames).
   */
  vtkSetClampMacro(CheckpointMemoryBudget, int, 0, VTK_INT_MAX);
  vtkGetMacro(CheckpointMemoryBudget, int);
  ///@}

  /**
   * Frames between two checkpoints, chosen at the first frame of a walk; 0 before it (or without
   * a budget). Any frame already passed is reached by processing fewer frames than this.
   */
  int GetCheckpointSpacing() const;
  /// Checkpoints held now, and the bytes they take.
  int GetNumberOfCheckpoints() const;
  vtkIdType GetCheckpointBytes() const;

  /**
   * Sets the abort flag without marking the filter modified, so that aborting (and clearing the
   * flag afterwards) keeps the frames already walked.
   */
  void SetAbortExecute(vtkTypeBool abort) override;
  /** The executive's flag for an aborted output; setting it keeps the walk too. */
  void SetAbortOutput(bool abort) override;

protected:
  vtkAffineOctreeTemporalAlgorithm();
  ~vtkAffineOctreeTemporalAlgorithm() override;

  vtkExecutive* CreateDefaultExecutive() override;
  /** A data set or a composite data set (whose leaves are coded one by one). */
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  /**
   * Creates the output of the type OutputDataType() names for the input, or of the input's class
   * for a composite input.
   */
  int RequestDataObject(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestInformation(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /**
   * The data set type of the output for `input` (the input's data object or a leaf of it,
   * possibly not yet updated): VTK_POLY_DATA or VTK_UNSTRUCTURED_GRID.
   */
  virtual int OutputDataType(vtkDataObject* input) = 0;
  /**
   * The latest intra frame at or before `frame` known before any data is seen (frame 0 always is).
   */
  virtual int ScheduledKeyframeAtOrBefore(int frame) const = 0;
  /**
   * Discards the codec state of every leaf; `inputChanged` also discards what was learned about
   * the input.
   */
  virtual void ResetCodec(bool inputChanged) = 0;
  /**
   * Runs the codec of leaf `leaf` (0 for a plain input; see the class description) over `frame`
   * of `input`, that leaf's data; sets `intra` if that frame turned out to be intra. On failure
   * reports the error (naming it with FrameLabel()) and returns false. A codec that polls
   * CheckAbort() within the frame returns false without an error when it gave the frame up, its
   * state left on the previous frame.
   */
  virtual bool ProcessFrame(vtkDataObject* input, int leaf, int frame, bool& intra) = 0;
  /**
   * Fills `output` (of OutputDataType()) from the codec state of `leaf` after `frame`; `input`
   * is that leaf's data of that frame.
   */
  virtual bool BuildOutput(vtkDataObject* input, int leaf, int frame, vtkPointSet* output) = 0;
  /**
   * "Frame 3", or "Frame 3, block /fluid/[2]" for a leaf of a composite input: how the messages
   * of ProcessFrame() and BuildOutput() name the frame.
   */
  std::string FrameLabel(int leaf, int frame) const;

  /// A copy of a subclass's codec state after a frame, and what BuildOutput needs of it.
  struct CodecCheckpoint
  {
    virtual ~CodecCheckpoint() = default;
  };
  /** Bytes a checkpoint of the current codec state takes (0 if there is no state). */
  virtual std::size_t CodecStateBytes() const = 0;
  virtual std::unique_ptr<CodecCheckpoint> SaveCheckpoint() const = 0;
  /** Puts the codec in the state `checkpoint` was saved from (the caller keeps `checkpoint`). */
  virtual void RestoreCheckpoint(const CodecCheckpoint& checkpoint) = 0;
  /**
   * Makes `state` (a leaf's coder) a copy of `saved`, in place when it exists; true when it was
   * made anew (so that the caller sets it up).
   */
  template<class State>
  static bool RestoreState(std::unique_ptr<State>& state, const State& saved)
  {
    if (state)
    {
      *state = saved;
      return false;
    }
    state.reset(new State(saved));
    return true;
  }
  /**
   * Gives the leaves back the number a checkpoint holds, and each its copy by `restoreLeaf(leaf,
   * copy)`: how both subclasses' RestoreCheckpoint() walk their leaves.
   */
  template<class Leaf, class LeafCopy, class RestoreLeaf>
  static void RestoreLeaves(std::vector<Leaf>& leaves,
    const std::vector<LeafCopy>& copies,
    RestoreLeaf restoreLeaf)
  {
    leaves.resize(copies.size());
    for (std::size_t index = 0; index < copies.size(); ++index)
    {
      restoreLeaf(leaves[index], copies[index]);
    }
  }
  /**
   * For the codec's cancel check, between the stages of a long frame: reports the progress again
   * (ParaView handles its abort button while it shows progress), then CheckAbort().
   */
  bool AbortedWithinFrame();

  int CheckpointMemoryBudget = 1024;

private:
  vtkAffineOctreeTemporalAlgorithm(const vtkAffineOctreeTemporalAlgorithm&) = delete;
  void operator=(const vtkAffineOctreeTemporalAlgorithm&) = delete;

  void Invalidate();
  void StopWalk(vtkInformation* request);
  /// Ends an aborted walk keeping its state; the output is left empty.
  void StopAbortedWalk(vtkInformation* request, vtkDataObject* output);
  void KeepCheckpoint(int frame);
  /// This algorithm's and its inputs' latest modification.
  vtkMTimeType CurrentPipelineMTime();
  /// Continues from the checkpoint nearest before `target` if it beats `plan`.
  bool RestoreNearestCheckpoint(int target, int restart, int firstFrameOfPlan);
  /// Called by the executive when the input failed during a walk.
  void AbortWalk();
  /// Runs the codec of every leaf over the next frame; false when it failed or was aborted.
  bool ProcessLeaves(vtkInformation* request, vtkDataObject* output, int& result);
  /// Fills `output` from every leaf's codec state after the target frame.
  bool BuildLeafOutputs(vtkDataObject* input, vtkDataObject* output);
  friend class vtkAffineOctreeWalkExecutive;

  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkIdType NumberOfProcessedFrames = 0;
};

#endif
