/**
 * @class   vtkAffineOctreeWriter
 * @brief   writes every time step of an animated mesh to one Affine-Octree (.aoc) file
 *
 * One Write() walks all time steps of the input, in order, and streams one packet per frame into
 * a temporary file next to FileName, renamed onto FileName only once the last frame is written:
 * a failed write leaves no partial file and an existing file untouched.
 *
 * If the input carries "AffineOctreePacket" field data (the output of vtkAffineOctreeEncoder or
 * vtkAffineOctreeReader), those packets are written as they are, with the parameters they were
 * coded with. Otherwise the writer encodes the input (a vtkPolyData, vtkUnstructuredGrid or
 * other vtkPointSet) itself with its own MaximumError, QuantizationBits, KeyframeInterval, Mode
 * and NumberOfThreads, and every point, cell and field array of it under FieldError and the
 * array bound table (see vtkAffineOctreeEncoder; to leave arrays out, write the output of an
 * encoder whose array selections drop them). A non-temporal input is written as one frame.
 *
 * In a parallel run every rank walks time (the pipeline stays collective) and the first rank
 * writes the file from its data; the mesh must then be whole on the first rank (other ranks may
 * hold nothing or a copy, as serial readers deliver it): a mesh split over several ranks is
 * reported as an error rather than written in part: vtkAffineOctreePieceWriter writes such a
 * mesh, and composite data sets, as one file per piece.
 *
 * @sa vtkAffineOctreeReader vtkAffineOctreeEncoder vtkAffineOctreePieceWriter
 */

#ifndef vtkAffineOctreeWriter_h
#define vtkAffineOctreeWriter_h

#include "AffineOctreeFiltersModule.h" // for export macro
#include "vtkAffineOctreeEncoder.h"    // for CodingModes
#include "vtkWriter.h"

#include <memory> // for std::unique_ptr

class AFFINEOCTREEFILTERS_EXPORT vtkAffineOctreeWriter : public vtkWriter
{
public:
  static vtkAffineOctreeWriter* New();
  vtkTypeMacro(vtkAffineOctreeWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .aoc file to write.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * ME used when the input is not encoded yet: largest vertex error as a fraction of the root
   * cube edge. Default 0.01, range [1e-6, 1], or 0 for lossless (predictive mode). Like every
   * property here, a value outside the range is clamped with a warning naming the value used, and
   * NaN is refused with an error. See vtkAffineOctreeEncoder.
   */
  virtual void SetMaximumError(double value);
  vtkGetMacro(MaximumError, double);
  ///@}

  ///@{
  /**
   * Bits per quantized affine entry used when the input is not encoded yet, in paper mode.
   * Default 16, range [4, 24].
   */
  virtual void SetQuantizationBits(int value);
  vtkGetMacro(QuantizationBits, int);
  ///@}

  ///@{
  /**
   * Intra-frame interval used when the input is not encoded yet; 0 (default): first frame only.
   */
  virtual void SetKeyframeInterval(int value);
  vtkGetMacro(KeyframeInterval, int);
  ///@}

  ///@{
  /**
   * Coding mode used when the input is not encoded yet: vtkAffineOctreeEncoder::PREDICTIVE (1,
   * default; several times smaller files, intra frames within MaximumError of their own root
   * cube) or vtkAffineOctreeEncoder::PAPER (0; Wang & DeSouza as published, lossless intra
   * frames). Same guarantee in both; see vtkAffineOctreeEncoder::SetMode(). Packets already in
   * the input keep the mode they were coded with, which is the one the file records.
   */
  virtual void SetMode(int value);
  vtkGetMacro(Mode, int);
  void SetModeToPaper() { this->SetMode(vtkAffineOctreeEncoder::PAPER); }
  void SetModeToPredictive() { this->SetMode(vtkAffineOctreeEncoder::PREDICTIVE); }
  ///@}

  ///@{
  /**
   * Threads used to code one frame when the input is not encoded yet: 0 (default) = one per
   * hardware thread, 1 = the calling thread only. The file is identical whatever the value.
   */
  virtual void SetNumberOfThreads(int value);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Used when the input is not encoded yet: the relative bound of every floating-point array
   * without an entry in the array bound table. Default 1e-3, range [0, 1]. See
   * vtkAffineOctreeEncoder::SetFieldError().
   */
  virtual void SetFieldError(double value);
  vtkGetMacro(FieldError, double);
  ///@}

  ///@{
  /**
   * Used when the input is not encoded yet: the array bound table, `kind` "absolute",
   * "relative" or "lossless". See vtkAffineOctreeEncoder::AddArrayBound().
   */
  void AddArrayBound(const char* name, const char* kind, double value);
  void RemoveAllArrayBounds();
  int GetNumberOfArrayBounds() const;
  ///@}

  /**
   * Size of the last file written, in bytes (0 before a successful write).
   */
  vtkGetMacro(BytesWritten, vtkTypeUInt64);

  /**
   * Writes the file; 0 on any failure (reported with an error), including an input that fails on
   * its first frame.
   */
  int Write() override;

protected:
  vtkAffineOctreeWriter();
  ~vtkAffineOctreeWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  /**
   * Walks every time step of the input: updates the producer at each time and writes its
   * output. Driving the producer directly, rather than re-executing this writer with
   * CONTINUE_EXECUTING, lets a failure upstream end the walk.
   */
  void WriteData() override;

  char* FileName = nullptr;
  double MaximumError = 0.01;
  int QuantizationBits = 16;
  int KeyframeInterval = 0;
  int Mode = vtkAffineOctreeEncoder::PREDICTIVE;
  int NumberOfThreads = 0;
  double FieldError = 1e-3;
  vtkTypeUInt64 BytesWritten = 0;

  /// Writes one frame of `input` (opening the file at frame 0); false after reporting an error.
  virtual bool WriteFrame(int frame, double time, vtkDataObject* input);
  /// Every rank's outcome of a frame, so that all ranks stop together (collectively). False if
  /// any rank failed or a rank other than the first holds part of the mesh.
  virtual bool AgreeAcrossRanks(int frame, bool success, vtkDataObject* input);
  /// Whether this rank writes frames: the first rank only, which holds the whole mesh.
  virtual bool WritesOnThisRank();
  /// After the last frame, on every rank: completes what this rank wrote; false after an error.
  virtual bool CommitFiles();

private:
  vtkAffineOctreeWriter(const vtkAffineOctreeWriter&) = delete;
  void operator=(const vtkAffineOctreeWriter&) = delete;

  /// Writes each of its local pieces through a writer of this class of its own.
  friend class vtkAffineOctreePieceWriter;
  /// Completes the file written frame by frame; false after reporting an error.
  bool CommitFile();
  /// Gives `target` this writer's codec properties (every property that shapes the packets).
  void CopyCodecProperties(vtkAffineOctreeWriter* target) const;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
