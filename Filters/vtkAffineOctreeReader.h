/**
 * @class   vtkAffineOctreeReader
 * @brief   reads an Affine-Octree (.aoc) file as a temporal vtkPolyData or vtkUnstructuredGrid
 *
 * The output is of the kind of data set the file was encoded from (vtkPolyData or
 * vtkUnstructuredGrid, known by decoding the first frame when the file is opened), with every
 * point, cell and field array the file carries. Reports the time values stored in the file as
 * TIME_STEPS. A request for time t is snapped to the
 * last frame at or before t and decoded from the nearest keyframe or checkpoint at or before it;
 * the decoder state is kept, so playing forward decodes one packet per time step. Checkpoints
 * (copies of the decoder state, every CheckpointSpacing frames within CheckpointMemoryBudget)
 * are kept while decoding, so going back to a frame already passed decodes fewer than
 * CheckpointSpacing packets. Abort is honoured between packets: the output is then empty and the
 * decoder state kept, so the next request continues. The output carries the
 * frame's packet and codec parameters in field data (as vtkAffineOctreeEncoder's output does), so
 * it can be decoded again or re-written without re-encoding.
 *
 * A file whose tail is damaged is readable up to the damage (a warning says where); a file that
 * cannot be read at all is reported with the byte offset of the problem.
 *
 * @sa vtkAffineOctreeWriter vtkAffineOctreeDecoder
 */

#ifndef vtkAffineOctreeReader_h
#define vtkAffineOctreeReader_h

#include "AffineOctreeFiltersModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"

#include <memory> // for std::unique_ptr

class AFFINEOCTREEFILTERS_EXPORT vtkAffineOctreeReader : public vtkDataSetAlgorithm
{
public:
  static vtkAffineOctreeReader* New();
  vtkTypeMacro(vtkAffineOctreeReader, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .aoc file to read.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * Number of frames in the file (after the last RequestInformation), 0 if none was opened.
   */
  int GetNumberOfFrames() const;

  /**
   * Number of packets decoded since construction: shows the cost of random access.
   */
  vtkGetMacro(NumberOfDecodedFrames, vtkIdType);

  ///@{
  /**
   * Memory, in MiB, the decoder checkpoints may take (0: keep none); the spacing is chosen from
   * it, the decoder state's size and the number of frames, so one pass fills it at most.
   * Default 1024 (a 1M-vertex triangle mesh's decoder state is about 50 MB, its topology shared by
   * all). A script that walks time forward only (pvpython, pvbatch) never uses them: 0 saves
   * that memory (about 0.5 GB for a 1M-vertex mesh of 10 frames).
   */
  vtkSetClampMacro(CheckpointMemoryBudget, int, 0, VTK_INT_MAX);
  vtkGetMacro(CheckpointMemoryBudget, int);
  ///@}

  /// Frames between two checkpoints (0 before the first decode or without a budget).
  int GetCheckpointSpacing() const;

  /// Sets the abort flag without marking the reader modified (which would drop its state).
  void SetAbortExecute(vtkTypeBool abort) override;

  /**
   * True if the file looks like an .aoc file (checks its header).
   */
  static bool CanReadFile(const char* fileName);

protected:
  vtkAffineOctreeReader();
  ~vtkAffineOctreeReader() override;

  vtkExecutive* CreateDefaultExecutive() override;
  /** Creates the output of the kind of data set the file holds. */
  int RequestDataObject(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestInformation(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  vtkIdType NumberOfDecodedFrames = 0;
  int CheckpointMemoryBudget = 1024;

private:
  vtkAffineOctreeReader(const vtkAffineOctreeReader&) = delete;
  void operator=(const vtkAffineOctreeReader&) = delete;

  /// Opens FileName unless it is the file already open, unchanged on disk; 0 on failure.
  int OpenFile();
  /// The data set type of the open file's frames (decodes its first frame once per file).
  int FileDataType();

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
