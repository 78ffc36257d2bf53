#include "PaperModeCoder.h"

#include "AffineFit.h"
#include "FiniteCheck.h"
#include "OctreePartition.h"
#include "PositionCoder.h"
#include "Quantizer.h"
#include "RangeCoder.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace aoc
{

namespace
{

constexpr int AffineEntries = 12;
// Quantized entries are coded as an adaptive top byte, an adaptive next byte and raw low bits:
// the top bits carry nearly all the information, the low bits are close to uniform.
constexpr int ModeledBitsPerLevel = 8;

/// Adaptive models of one predicted frame; fresh for every frame so each packet decodes alone.
struct PaperModels
{
  explicit PaperModels(int bits)
    : HighBits(std::min(bits, ModeledBitsPerLevel))
    , MiddleBits(std::min(bits - HighBits, ModeledBitsPerLevel))
    , RawBits(bits - HighBits - MiddleBits)
  {
    for (int entry = 0; entry < AffineEntries; ++entry)
    {
      this->High.emplace_back(HighBits);
      this->Middle.emplace_back(MiddleBits);
    }
  }

  void EncodeEntry(RangeEncoder& coder, int entry, std::uint32_t code)
  {
    this->High[entry].Encode(coder, code >> (this->MiddleBits + this->RawBits));
    this->Middle[entry].Encode(
      coder, (code >> this->RawBits) & ((std::uint32_t{ 1 } << this->MiddleBits) - 1));
    coder.EncodeDirect(code & ((std::uint32_t{ 1 } << this->RawBits) - 1), this->RawBits);
  }

  std::uint32_t DecodeEntry(RangeDecoder& coder, int entry)
  {
    std::uint32_t code = this->High[entry].Decode(coder);
    code = (code << this->MiddleBits) | this->Middle[entry].Decode(coder);
    return (code << this->RawBits) | coder.DecodeDirect(this->RawBits);
  }

  int HighBits, MiddleBits, RawBits;
  BitModel Split[MaximumOctreeDepth + 1];
  std::vector<BitTreeModel> High, Middle;
  BitModel Escape;
  SignedIntegerModel DirectOffset[3];
};

/// What both sides share while walking one predicted frame's octree.
struct FrameGeometry
{
  FrameGeometry(const std::vector<float>& previous, int bits)
    : NumberOfPoints(previous.size() / 3)
    , Cube(ComputeRootCube(previous.data(), NumberOfPoints))
    , Previous(Normalize(previous.data(), NumberOfPoints, Cube))
    , Ids(NumberOfPoints)
    , Entries(AffineEntryMinimum, AffineEntryMaximum, bits)
    , DirectGrid(PaperModeCoder::DirectGridSpan / static_cast<double>((1u << bits) - 1))
  {
    std::iota(this->Ids.begin(), this->Ids.end(), 0u);
  }

  OctreeCell Root() const
  {
    OctreeCell root;
    root.End = this->NumberOfPoints;
    return root;
  }

  bool IsDirect(const OctreeCell& cell) const
  {
    return cell.Count() <= PaperModeCoder::DirectVertexLimit || cell.Depth >= MaximumOctreeDepth;
  }

  void ReconstructLeaf(const AffineMatrix& affine, const OctreeCell& cell, float* output) const
  {
    for (std::size_t i = cell.Begin; i < cell.End; ++i)
    {
      const std::size_t id = this->Ids[i];
      double moved[3];
      affine.Apply(&this->Previous[3 * id], moved);
      for (int axis = 0; axis < 3; ++axis)
      {
        output[3 * id + axis] = Denormalize(moved[axis], this->Cube, axis);
      }
    }
  }

  bool PreviousGridCode(std::size_t id, int axis, std::int64_t& code) const
  {
    return this->DirectGrid.Quantize(this->Previous[3 * id + axis], code);
  }

  float ReconstructDirect(std::int64_t code, int axis) const
  {
    return Denormalize(this->DirectGrid.Dequantize(code), this->Cube, axis);
  }

  std::size_t NumberOfPoints;
  RootCube Cube;
  std::vector<double> Previous;
  std::vector<std::uint32_t> Ids;
  RangeQuantizer Entries;
  LatticeQuantizer DirectGrid;
};

void EncodeExactVertex(RangeEncoder& coder, const float* position)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    coder.EncodeDirect(OrderedBits(position[axis]), 32);
  }
}

void DecodeExactVertex(RangeDecoder& coder, float* position)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    position[axis] = FromOrderedBits(coder.DecodeDirect(32));
  }
}

double Distance(const float* a, const float* b)
{
  const double dx = static_cast<double>(a[0]) - b[0];
  const double dy = static_cast<double>(a[1]) - b[1];
  const double dz = static_cast<double>(a[2]) - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

class PredictedFrameEncoder
{
public:
  PredictedFrameEncoder(const std::vector<float>& previous,
    const float* current,
    const CodecParameters& parameters,
    FrameStatistics& statistics)
    : Geometry(previous, parameters.QuantizationBits)
    , Models(parameters.QuantizationBits)
    , Current(current)
    , CurrentNormalized(Normalize(current, Geometry.NumberOfPoints, Geometry.Cube))
    , Tolerance(parameters.MaximumError * Geometry.Cube.Edge)
    , Reconstruction(previous.size())
    , Statistics(statistics)
  {
    this->Statistics.RootCubeEdge = this->Geometry.Cube.Edge;
  }

  std::vector<std::uint8_t> Encode(std::vector<float>& reconstruction)
  {
    this->EncodeCell(this->Geometry.Root());
    reconstruction.swap(this->Reconstruction);
    return this->Coder.Finish();
  }

private:
  void EncodeCell(const OctreeCell& cell)
  {
    if (cell.Count() == 0)
    {
      return;
    }
    ++this->Statistics.OctreeNodes;
    if (this->Geometry.IsDirect(cell))
    {
      this->EncodeDirectVertices(cell);
      return;
    }
    AffineMatrix affine = FitAffine(
      this->Geometry.Previous, this->CurrentNormalized, this->Geometry.Ids, cell.Begin, cell.End);
    std::uint32_t codes[AffineEntries];
    for (int entry = 0; entry < AffineEntries; ++entry)
    {
      codes[entry] = this->Geometry.Entries.Quantize(affine.Entries[entry]);
      affine.Entries[entry] = this->Geometry.Entries.Dequantize(codes[entry]);
    }
    this->Geometry.ReconstructLeaf(affine, cell, this->Reconstruction.data());
    if (this->WithinTolerance(cell))
    {
      this->Coder.Encode(this->Models.Split[cell.Depth], 0);
      for (int entry = 0; entry < AffineEntries; ++entry)
      {
        this->Models.EncodeEntry(this->Coder, entry, codes[entry]);
      }
      ++this->Statistics.Matrices;
      return;
    }
    this->Coder.Encode(this->Models.Split[cell.Depth], 1);
    for (const OctreeCell& child : SplitCell(cell, this->Geometry.Previous, this->Geometry.Ids))
    {
      this->EncodeCell(child);
    }
  }

  bool WithinTolerance(const OctreeCell& cell) const
  {
    for (std::size_t i = cell.Begin; i < cell.End; ++i)
    {
      const std::size_t id = this->Geometry.Ids[i];
      if (Distance(&this->Reconstruction[3 * id], this->Current + 3 * id) > this->Tolerance)
      {
        return false;
      }
    }
    return true;
  }

  void EncodeDirectVertices(const OctreeCell& cell)
  {
    for (std::size_t i = cell.Begin; i < cell.End; ++i)
    {
      const std::size_t id = this->Geometry.Ids[i];
      float* output = &this->Reconstruction[3 * id];
      std::int64_t offsets[3];
      bool representable = true;
      for (int axis = 0; axis < 3 && representable; ++axis)
      {
        std::int64_t previous, current;
        representable = this->Geometry.PreviousGridCode(id, axis, previous) &&
          this->Geometry.DirectGrid.Quantize(this->CurrentNormalized[3 * id + axis], current);
        offsets[axis] = current - previous;
        output[axis] = this->Geometry.ReconstructDirect(current, axis);
      }
      ++this->Statistics.DirectVertices;
      if (representable && Distance(output, this->Current + 3 * id) <= this->Tolerance)
      {
        this->Coder.Encode(this->Models.Escape, 0);
        for (int axis = 0; axis < 3; ++axis)
        {
          this->Models.DirectOffset[axis].Encode(this->Coder, offsets[axis]);
        }
      }
      else
      {
        // The grid cannot hold this vertex within ME (too coarse for k, or out of range): send
        // its exact coordinates so the guarantee never depends on the parameters.
        this->Coder.Encode(this->Models.Escape, 1);
        EncodeExactVertex(this->Coder, this->Current + 3 * id);
        std::copy_n(this->Current + 3 * id, 3, output);
      }
    }
  }

  FrameGeometry Geometry;
  PaperModels Models;
  const float* Current;
  std::vector<double> CurrentNormalized;
  double Tolerance;
  std::vector<float> Reconstruction;
  FrameStatistics& Statistics;
  RangeEncoder Coder;
};

class PredictedFrameDecoder
{
public:
  PredictedFrameDecoder(const std::vector<float>& previous, ByteSpan payload, int bits)
    : Geometry(previous, bits)
    , Models(bits)
    , Coder(payload.Data, payload.Size)
    , Reconstruction(previous.size())
  {
  }

  void Decode(std::vector<float>& reconstruction)
  {
    this->DecodeCell(this->Geometry.Root());
    if (this->Coder.IsOverrun())
    {
      throw CodecError("predicted frame payload is truncated");
    }
    reconstruction.swap(this->Reconstruction);
  }

  /// Leaf matrices and directly stored vertices of the decoded frame.
  const FrameStatistics& Counts() const { return this->Statistics; }

private:
  void DecodeCell(const OctreeCell& cell)
  {
    if (cell.Count() == 0)
    {
      return;
    }
    if (this->Geometry.IsDirect(cell))
    {
      this->DecodeDirectVertices(cell);
      return;
    }
    if (this->Coder.Decode(this->Models.Split[cell.Depth]) == 0)
    {
      AffineMatrix affine;
      for (int entry = 0; entry < AffineEntries; ++entry)
      {
        affine.Entries[entry] =
          this->Geometry.Entries.Dequantize(this->Models.DecodeEntry(this->Coder, entry));
      }
      this->Geometry.ReconstructLeaf(affine, cell, this->Reconstruction.data());
      ++this->Statistics.Matrices;
      return;
    }
    for (const OctreeCell& child : SplitCell(cell, this->Geometry.Previous, this->Geometry.Ids))
    {
      this->DecodeCell(child);
    }
  }

  void DecodeDirectVertices(const OctreeCell& cell)
  {
    this->Statistics.DirectVertices += cell.Count();
    for (std::size_t i = cell.Begin; i < cell.End; ++i)
    {
      const std::size_t id = this->Geometry.Ids[i];
      float* output = &this->Reconstruction[3 * id];
      if (this->Coder.Decode(this->Models.Escape) == 1)
      {
        DecodeExactVertex(this->Coder, output);
        continue;
      }
      for (int axis = 0; axis < 3; ++axis)
      {
        std::int64_t previous = 0;
        if (!this->Geometry.PreviousGridCode(id, axis, previous))
        {
          throw CodecError("predicted frame codes a vertex off the direct grid (corrupt)");
        }
        const std::int64_t offset = this->Models.DirectOffset[axis].Decode(this->Coder);
        output[axis] = this->Geometry.ReconstructDirect(previous + offset, axis);
      }
    }
  }

  FrameGeometry Geometry;
  PaperModels Models;
  RangeDecoder Coder;
  std::vector<float> Reconstruction;
  FrameStatistics Statistics;
};

} // namespace

PaperModeCoder::PaperModeCoder(const CodecParameters& parameters)
  : Parameters(parameters)
{
}

std::unique_ptr<ModeCoder> PaperModeCoder::Clone() const
{
  auto copy = std::make_unique<PaperModeCoder>(this->Parameters);
  copy->Decoded = this->Decoded;
  return copy;
}

std::vector<std::uint8_t> PaperModeCoder::EncodeIntra(const float* positions,
  const Topology& topology,
  std::vector<float>& reconstruction,
  FrameStatistics& statistics)
{
  const std::size_t numberOfPoints = topology.NumberOfPoints;
  RangeEncoder coder;
  LosslessPositionCoder().Encode(coder, positions, numberOfPoints);
  reconstruction.assign(positions, positions + 3 * numberOfPoints);
  statistics.DirectVertices = numberOfPoints;
  statistics.RootCubeEdge = ComputeRootCube(positions, numberOfPoints).Edge;
  return coder.Finish();
}

void PaperModeCoder::DecodeIntra(ByteSpan payload,
  const Topology& topology,
  std::vector<float>& reconstruction)
{
  RangeDecoder coder(payload.Data, payload.Size);
  this->Decoding.resize(3 * topology.NumberOfPoints);
  LosslessPositionCoder().Decode(coder, this->Decoding.data(), topology.NumberOfPoints);
  if (coder.IsOverrun())
  {
    throw CodecError("intra frame payload is truncated");
  }
  this->Commit(reconstruction);
  this->Decoded = FrameStatistics();
  this->Decoded.DirectVertices = topology.NumberOfPoints;
}

std::vector<std::uint8_t> PaperModeCoder::EncodePredicted(const float* positions,
  std::vector<float>& reconstruction,
  FrameStatistics& statistics)
{
  return PredictedFrameEncoder(reconstruction, positions, this->Parameters, statistics)
    .Encode(reconstruction);
}

void PaperModeCoder::DecodePredicted(ByteSpan payload, std::vector<float>& reconstruction)
{
  this->Decoding = reconstruction;
  PredictedFrameDecoder decoder(this->Decoding, payload, this->Parameters.QuantizationBits);
  decoder.Decode(this->Decoding);
  this->Commit(reconstruction);
  this->Decoded = decoder.Counts();
}

void PaperModeCoder::Commit(std::vector<float>& reconstruction)
{
  RequireFiniteDecoded(this->Decoding, "paper");
  reconstruction.swap(this->Decoding);
}

} // namespace aoc
