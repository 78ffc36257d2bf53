/**
 * @class   vtkAffineOctreeEncoder
 * @brief   compresses an animated mesh with the Affine-Octree codec and shows what it keeps
 *
 * The input is a temporal vtkPolyData or vtkUnstructuredGrid (or any other vtkPointSet, given back
 * as an unstructured grid) whose points move while its cells stay the same. Frame t is
 * coded against the reconstruction of frame t-1 (closed loop): an octree over the previous
 * reconstruction, one affine transform per leaf cube, leaves split until every vertex is within
 * MaximumError of its position. Mode chooses how the transforms and positions are coded (see
 * SetMode()); the guarantee is the same in both modes.
 *
 * The output at time t is the reconstruction of frame t, exactly as a decoder will rebuild it: the
 * input's cells with the decoded points and the decoded point, cell and field arrays (names,
 * types, components, component names and active attributes as in the input), a point array
 * "ReconstructionError" (distance to the input point, world units), per floating-point point or
 * cell array `<name>` an array `<name>ReconstructionError` (per tuple, the largest |error| over
 * its components), and field data holding the frame's packet ("AffineOctreePacket"),
 * the codec parameters ("AffineOctreeParameters": MaximumError, QuantizationBits,
 * KeyframeInterval, Mode) and statistics ("AffineOctreeFrame", "AffineOctreeBytes",
 * "AffineOctreeMatrices", "AffineOctreeDirectVertices", "AffineOctreeMaxError" as a fraction of
 * the root cube edge, "AffineOctreeRootCubeEdge", "AffineOctreeIntra"; the parts of the bytes:
 * "AffineOctreeTopologyBytes", "AffineOctreePositionBytes", and per array "AffineOctreeArrayBytes"
 * in the order of "AffineOctreeArrayNames", e.g. "point pressure").
 *
 * A composite input (vtkMultiBlockDataSet, vtkPartitionedDataSet,
 * vtkPartitionedDataSetCollection, a multi-part .pvd) gives an output of the same class, hierarchy
 * and block names, each leaf that holds points encoded on its own as described above (its own
 * packets, root cube and statistics, as a piece of vtkAffineOctreePieceWriter); the array
 * selections list the arrays of every leaf. See vtkAffineOctreeTemporalAlgorithm.
 *
 * Any time may be requested in any order; the result equals a sequential encode. Only the frames
 * needed are encoded (see vtkAffineOctreeTemporalAlgorithm). Every array is encoded: integer,
 * bit and string arrays exactly, floating-point arrays within FieldError or their entry in the
 * array bound table (see AddArrayBound()); point and cell arrays left out of the array
 * selections are dropped with a warning naming them. A frame whose vertex count, connectivity or
 * array layout differs from the previous one is intra coded, with a warning naming the frame.
 *
 * @sa vtkAffineOctreeDecoder vtkAffineOctreeWriter vtkAffineOctreeReader
 */

#ifndef vtkAffineOctreeEncoder_h
#define vtkAffineOctreeEncoder_h

#include "AffineOctreeFiltersModule.h" // for export macro
#include "vtkAffineOctreeTemporalAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkDataArraySelection;

class AFFINEOCTREEFILTERS_EXPORT vtkAffineOctreeEncoder : public vtkAffineOctreeTemporalAlgorithm
{
public:
  static vtkAffineOctreeEncoder* New();
  vtkTypeMacro(vtkAffineOctreeEncoder, vtkAffineOctreeTemporalAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * ME: the largest allowed distance of a reconstructed vertex from its input position, as a
   * fraction of the edge of the root cube (the bounding cube of the previous reconstruction).
   * Default 0.01 (1%), range [1e-6, 1], or 0 for lossless (predictive mode only: every coordinate
   * decodes bit for bit). Like every property here, a value outside the range is clamped with a
   * warning naming the value used, and NaN is refused with an error.
   */
  virtual void SetMaximumError(double value);
  vtkGetMacro(MaximumError, double);
  ///@}

  ///@{
  /**
   * k, paper mode only: bits per quantized affine-matrix entry and per directly stored
   * coordinate. More bits give fewer cube splits but larger matrices. Default 16, range [4, 24].
   */
  virtual void SetQuantizationBits(int value);
  vtkGetMacro(QuantizationBits, int);
  ///@}

  ///@{
  /**
   * Every KeyframeInterval-th frame (frame index multiple of it) is intra coded, which bounds the
   * work of random access and stops error propagation. 0 (default, the paper's setting): only the
   * first frame.
   */
  virtual void SetKeyframeInterval(int value);
  vtkGetMacro(KeyframeInterval, int);
  ///@}

  /// Values of the Mode property (the numbers stored in the .aoc header).
  enum CodingModes
  {
    PAPER = 0,
    PREDICTIVE = 1
  };

  ///@{
  /**
   * How frames are coded. Both modes keep every vertex within MaximumError of the root cube.
   * - PREDICTIVE (1, default): positions quantized in space with a step tied to MaximumError,
   *   each cluster's affine motion predicted from its parent and from the previous frame, sparse
   *   corrections, context-adaptive range coding; several times smaller files. Intra frames are
   *   lossy too, within MaximumError of their own root cube.
   * - PAPER (0): Wang & DeSouza as published: 12 affine entries quantized to QuantizationBits
   *   bits over a fixed range; intra frames are lossless. QuantizationBits matters in this mode
   *   only.
   * Decoders and readers follow the mode stored in the packets, whatever this setting.
   */
  virtual void SetMode(int value);
  vtkGetMacro(Mode, int);
  void SetModeToPaper() { this->SetMode(PAPER); }
  void SetModeToPredictive() { this->SetMode(PREDICTIVE); }
  ///@}

  ///@{
  /**
   * Threads used to code one frame: 0 (default) = one per hardware thread, 1 = the calling
   * thread only. The output (packets, reconstruction) is identical whatever the value.
   */
  virtual void SetNumberOfThreads(int value);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * The point and cell arrays to encode, by name. Every array is selected by default (the
   * selections' UnknownArraySetting is 1) and the selections list the input's arrays once the
   * encoder has seen them; an array disabled here is dropped from the output with a warning
   * naming it. Changing a selection discards the encoded frames.
   */
  vtkDataArraySelection* GetPointDataArraySelection();
  vtkDataArraySelection* GetCellDataArraySelection();
  ///@}

  ///@{
  /**
   * The bound of every floating-point array without an entry in the array bound table, relative
   * to the range of each component over the frames coded so far (frame 0 up to the current one):
   * every decoded value is within FieldError x that range of its input value. Default 1e-3,
   * range [0, 1], clamped with a warning naming the value used (NaN is refused with an error).
   */
  virtual void SetFieldError(double value);
  vtkGetMacro(FieldError, double);
  ///@}

  ///@{
  /**
   * The array bound table: the bound of the point, cell or field array named `name`, replacing
   * FieldError for it. `kind` is "absolute" (every decoded value within `value`, in the array's
   * units), "relative" (within `value` x each component's range so far, like FieldError) or
   * "lossless" (bit for bit; `value` is not used). An unknown kind or a negative, NaN or
   * (relative) above-1 value is refused with an error naming the array, leaving the table as it
   * was. A second entry for the same name replaces the first.
   */
  void AddArrayBound(const char* name, const char* kind, double value);
  void RemoveAllArrayBounds();
  int GetNumberOfArrayBounds() const;
  ///@}

protected:
  vtkAffineOctreeEncoder();
  ~vtkAffineOctreeEncoder() override;

  int RequestInformation(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int OutputDataType(vtkDataObject* input) override;
  int ScheduledKeyframeAtOrBefore(int frame) const override;
  void ResetCodec(bool inputChanged) override;
  bool ProcessFrame(vtkDataObject* input, int leaf, int frame, bool& intra) override;
  bool BuildOutput(vtkDataObject* input, int leaf, int frame, vtkPointSet* output) override;
  std::size_t CodecStateBytes() const override;
  std::unique_ptr<CodecCheckpoint> SaveCheckpoint() const override;
  void RestoreCheckpoint(const CodecCheckpoint& checkpoint) override;

  double MaximumError = 0.01;
  int QuantizationBits = 16;
  int KeyframeInterval = 0;
  int Mode = PREDICTIVE;
  int NumberOfThreads = 0;
  double FieldError = 1e-3;

private:
  vtkAffineOctreeEncoder(const vtkAffineOctreeEncoder&) = delete;
  void operator=(const vtkAffineOctreeEncoder&) = delete;

  /// Marks the encoder modified when a user changes an array selection.
  static void SelectionModified(vtkObject* selection, unsigned long event, void* self, void*);
  /// Lists the arrays of `mesh` in the selections without marking the encoder modified.
  void RegisterArrayNames(vtkDataObject* mesh);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
