/**
 * @class   vtkAffineOctreeEncoder
 * @brief   compresses an animated mesh with the Affine-Octree codec and shows what it keeps
 *
 * The input is a temporal vtkPolyData whose points move while its cells stay the same. Frame t is
 * coded against the reconstruction of frame t-1 (closed loop): an octree over the previous
 * reconstruction, one affine transform per leaf cube, leaves split until every vertex is within
 * MaximumError of its position. Mode chooses how the transforms and positions are coded (see
 * SetMode()); the guarantee is the same in both modes.
 *
 * The output at time t is the reconstruction of frame t, exactly as a decoder will rebuild it: the
 * input's cells with the decoded points, a point array "ReconstructionError" (distance to the
 * input point, world units), and field data holding the frame's packet ("AffineOctreePacket"),
 * the codec parameters ("AffineOctreeParameters": MaximumError, QuantizationBits,
 * KeyframeInterval, Mode) and statistics ("AffineOctreeFrame", "AffineOctreeBytes",
 * "AffineOctreeMatrices", "AffineOctreeDirectVertices", "AffineOctreeMaxError" as a fraction of
 * the root cube edge, "AffineOctreeRootCubeEdge", "AffineOctreeIntra").
 *
 * Any time may be requested in any order; the result equals a sequential encode. Only the frames
 * needed are encoded (see vtkAffineOctreeTemporalAlgorithm). Point and cell data arrays of the
 * input are not encoded (a warning names them). A frame whose vertex count or connectivity
 * differs from the previous one is intra coded, with a warning.
 *
 * @sa vtkAffineOctreeDecoder vtkAffineOctreeWriter vtkAffineOctreeReader
 */

#ifndef vtkAffineOctreeEncoder_h
#define vtkAffineOctreeEncoder_h

#include "AffineOctreeFiltersModule.h" // for export macro
#include "vtkAffineOctreeTemporalAlgorithm.h"

#include <memory> // for std::unique_ptr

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

protected:
  vtkAffineOctreeEncoder();
  ~vtkAffineOctreeEncoder() override;

  int ScheduledKeyframeAtOrBefore(int frame) const override;
  void ResetCodec(bool inputChanged) override;
  bool ProcessFrame(vtkDataObject* input, int frame, bool& intra) override;
  bool BuildOutput(vtkDataObject* input, int frame, vtkPolyData* output) override;
  std::size_t CodecStateBytes() const override;
  std::unique_ptr<CodecCheckpoint> SaveCheckpoint() const override;
  void RestoreCheckpoint(const CodecCheckpoint& checkpoint) override;

  double MaximumError = 0.01;
  int QuantizationBits = 16;
  int KeyframeInterval = 0;
  int Mode = PREDICTIVE;
  int NumberOfThreads = 0;

private:
  vtkAffineOctreeEncoder(const vtkAffineOctreeEncoder&) = delete;
  void operator=(const vtkAffineOctreeEncoder&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
