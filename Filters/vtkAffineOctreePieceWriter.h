/**
 * @class   vtkAffineOctreePieceWriter
 * @brief   writes a data-parallel or composite time series as a piece index and one .aoc per piece
 *
 * Each leaf that holds points (a block of a vtkMultiBlockDataSet, a partition of a
 * vtkPartitionedDataSet or of a vtkPartitionedDataSetCollection, or the plain data set a rank holds
 * of a distributed one) is a piece with a codec state of its own: an ordinary .aoc file, written by
 * the rank that holds it, at the same time as the other ranks write theirs; no rank gathers the
 * mesh. FileName names the piece index (Docs/FORMAT.md, "Piece index"), written by the first rank
 * once every piece file is complete; the pieces go to "<stem>/<stem>_<rank>_<leaf>.aoc" beside it.
 * Like the .pvtp/.vtm writers, a serial run writes one piece per leaf. vtkAffineOctreePieceReader
 * reads it back, on any number of ranks.
 *
 * The codec properties are those of vtkAffineOctreeWriter; every piece keeps the guarantee
 * against its own root cube. The leaves a rank holds must be the same at every time step (a
 * simulation's partition); a change is an error naming the frame.
 *
 * @sa vtkAffineOctreePieceReader vtkAffineOctreeWriter
 */

#ifndef vtkAffineOctreePieceWriter_h
#define vtkAffineOctreePieceWriter_h

#include "AffineOctreeFiltersModule.h" // for export macro
#include "vtkAffineOctreeWriter.h"

#include <memory> // for std::unique_ptr

class AFFINEOCTREEFILTERS_EXPORT vtkAffineOctreePieceWriter : public vtkAffineOctreeWriter
{
public:
  static vtkAffineOctreePieceWriter* New();
  vtkTypeMacro(vtkAffineOctreePieceWriter, vtkAffineOctreeWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Pieces this rank wrote in the last Write().
   */
  vtkGetMacro(NumberOfLocalPieces, int);

  /**
   * Pieces listed in the index the last Write() produced, on every rank (0 after a failure).
   */
  vtkGetMacro(NumberOfPieces, int);

protected:
  vtkAffineOctreePieceWriter();
  ~vtkAffineOctreePieceWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  bool WriteFrame(int frame, double time, vtkDataObject* input) override;
  bool AgreeAcrossRanks(int frame, bool success, vtkDataObject* input) override;
  bool WritesOnThisRank() override { return true; }
  bool CommitFiles() override;

  int NumberOfLocalPieces = 0;
  int NumberOfPieces = 0;

private:
  vtkAffineOctreePieceWriter(const vtkAffineOctreePieceWriter&) = delete;
  void operator=(const vtkAffineOctreePieceWriter&) = delete;

  /// Collectively: the first rank merges every rank's pieces and writes the index.
  bool WriteIndex();

  struct Internals;
  std::unique_ptr<Internals> Pieces;
};

#endif
