/**
 * @class   vtkAffineOctreeDecoder
 * @brief   rebuilds an animated mesh from Affine-Octree packets carried in field data
 *
 * The input is a temporal dataset whose field data holds, at each time step, one encoded frame
 * ("AffineOctreePacket") and the codec parameters ("AffineOctreeParameters"), as produced by
 * vtkAffineOctreeEncoder or vtkAffineOctreeReader. The output at time t is frame t decoded from
 * the packets alone, with its point, cell and field arrays: the points, cells and arrays of the
 * input are never used, so the output is bit-identical to the encoder's reconstruction. The
 * output is a vtkUnstructuredGrid when the input is one (the encoder gives unstructured grids
 * back as such), a vtkPolyData otherwise; a stream of the other kind is an error. The codec's
 * field data (packet, parameters, statistics) is passed through.
 *
 * A composite input (the encoder's output for a composite input) gives an output of the same
 * class, hierarchy and block names, each leaf that holds points decoded from its own packets, bit
 * for bit the encoder's leaf. See vtkAffineOctreeTemporalAlgorithm.
 *
 * Random access decodes from the nearest intra frame at or before the request (known from the
 * keyframe interval once a packet has been seen, frame 0 otherwise); sequential requests decode
 * one packet each.
 *
 * @sa vtkAffineOctreeEncoder vtkAffineOctreeReader
 */

#ifndef vtkAffineOctreeDecoder_h
#define vtkAffineOctreeDecoder_h

#include "AffineOctreeFiltersModule.h" // for export macro
#include "vtkAffineOctreeTemporalAlgorithm.h"

#include <memory> // for std::unique_ptr

class AFFINEOCTREEFILTERS_EXPORT vtkAffineOctreeDecoder : public vtkAffineOctreeTemporalAlgorithm
{
public:
  static vtkAffineOctreeDecoder* New();
  vtkTypeMacro(vtkAffineOctreeDecoder, vtkAffineOctreeTemporalAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkAffineOctreeDecoder();
  ~vtkAffineOctreeDecoder() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int OutputDataType(vtkDataObject* input) override;
  int ScheduledKeyframeAtOrBefore(int frame) const override;
  void ResetCodec(bool inputChanged) override;
  bool ProcessFrame(vtkDataObject* input, int leaf, int frame, bool& intra) override;
  bool BuildOutput(vtkDataObject* input, int leaf, int frame, vtkPointSet* output) override;
  std::size_t CodecStateBytes() const override;
  std::unique_ptr<CodecCheckpoint> SaveCheckpoint() const override;
  void RestoreCheckpoint(const CodecCheckpoint& checkpoint) override;

private:
  vtkAffineOctreeDecoder(const vtkAffineOctreeDecoder&) = delete;
  void operator=(const vtkAffineOctreeDecoder&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
