/**
 * @class   vtkAffineOctreePieceReader
 * @brief   reads a piece index (.aoc written by vtkAffineOctreePieceWriter) on any number of ranks
 *
 * The output is the composite data set the pieces came from (vtkPartitionedDataSet for a plain
 * data set split over ranks, vtkMultiBlockDataSet, vtkPartitionedDataSetCollection), with every
 * block name and the hierarchy kept and the same layout on every rank. Asked for piece r of M
 * (as ParaView asks each of its M ranks), it decodes its contiguous share of the P pieces (M < P,
 * M = P and M > P all work; ranks past P get the layout with no data), opening only the files of
 * its own pieces. A request for one piece (the serial GUI, pvpython) decodes them all. Each piece
 * is decoded by a vtkAffineOctreeReader of its own, seeking by keyframe (and checkpoint) in its
 * own file, so every piece equals its serial decode bit for bit.
 *
 * A missing or replaced piece file is an error naming the piece and the file.
 *
 * @sa vtkAffineOctreePieceWriter vtkAffineOctreeReader
 */

#ifndef vtkAffineOctreePieceReader_h
#define vtkAffineOctreePieceReader_h

#include "AffineOctreeFiltersModule.h" // for export macro
#include "vtkDataObjectAlgorithm.h"

#include <memory> // for std::unique_ptr

class AFFINEOCTREEFILTERS_EXPORT vtkAffineOctreePieceReader : public vtkDataObjectAlgorithm
{
public:
  static vtkAffineOctreePieceReader* New();
  vtkTypeMacro(vtkAffineOctreePieceReader, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The piece index to read.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * Pieces listed in the index (after the last RequestInformation), 0 if none was opened.
   */
  int GetNumberOfPieces() const;

  /**
   * Pieces this reader decoded (and whose files it opened) in the last request.
   */
  vtkGetMacro(NumberOfLocalPieces, int);

  /**
   * True if the file is a piece index (checks its magic).
   */
  static bool CanReadFile(const char* fileName);

protected:
  vtkAffineOctreePieceReader();
  ~vtkAffineOctreePieceReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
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
  int NumberOfLocalPieces = 0;

private:
  vtkAffineOctreePieceReader(const vtkAffineOctreePieceReader&) = delete;
  void operator=(const vtkAffineOctreePieceReader&) = delete;

  /// Reads FileName's index unless it is the one already read, unchanged on disk; 0 on failure.
  int OpenIndex();

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
