// The public interface of the VTK-free Affine-Octree codec core: plain arrays in, bytes out, and
// back.
#ifndef AffineOctreeCodec_h
#define AffineOctreeCodec_h

#include "DataArrays.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace aoc
{

/// Thrown for any malformed packet, container or input; the message says what and where.
class CodecError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Thrown by FrameEncoder::Encode when its cancel check asked it to stop. The encoder is left on
/// its previous frame, as if Encode had not been called.
class CodecCancelled : public CodecError
{
public:
  using CodecError::CodecError;
};

/// Polled by the encoder between the stages of a frame (so a long frame can be given up); true
/// means stop. Called from the thread that called Encode.
using CancelCheck = std::function<bool()>;

enum class CodingMode : std::uint8_t
{
  /// Wang & DeSouza, as published: 12 affine entries quantized to k bits over [a_min, a_max].
  Paper = 0,
  /// Position-space quantization with per-cluster affine motion prediction (PredictiveModeCoder.h).
  Predictive = 1,
};
constexpr int NumberOfCodingModes = 2;
/// "paper" or "predictive" ("unknown" for any other value), for messages, reports and options.
const char* CodingModeName(CodingMode mode);

struct CodecParameters
{
  /// ME: every vertex of frame f is within MaximumError x (edge of the root cube of f-1).
  double MaximumError = 0.01;
  /// k: bits per quantized affine entry (and per direct coordinate) in paper mode.
  int QuantizationBits = 16;
  /// Every KeyframeInterval-th frame is intra coded; 0 = only the first frame.
  int KeyframeInterval = 0;
  /// Predictive by default: the same guarantee in several times fewer bytes. Paper reproduces the
  /// published method (and keeps intra frames lossless); decoders follow the mode of the stream.
  CodingMode Mode = CodingMode::Predictive;
  /// Threads a predictive-mode coder may use within one frame: 0 (or less) = one per hardware
  /// thread, 1 = the calling thread only. The coded bytes are the same whatever the count.
  int Threads = 0;
  /// How the encoder codes the point, cell and field arrays it is given (encoder only: the
  /// stream stores the bound each array was coded under).
  FieldSettings Fields;

  /// MaximumError = Lossless (predictive mode only): every coordinate decodes bit for bit.
  static constexpr double Lossless = 0.0;
  static constexpr double MinimumMaximumError = 1e-6;
  static constexpr double MaximumMaximumError = 1.0;
  static constexpr int MinimumQuantizationBits = 4;
  static constexpr int MaximumQuantizationBits = 24;
  /// Throws CodecError naming the offending parameter.
  void Validate() const;
};

/// The predefined range every paper-mode affine entry is quantized over (normalized root cube).
constexpr double AffineEntryMinimum = -2.0;
constexpr double AffineEntryMaximum = 2.0;

/// VTK 9 cell array layout: Offsets has one entry per cell plus a final one (starts with 0).
/// Offsets and point ids are 32-bit (vtkCellArray's 32-bit storage): half the memory of the mesh,
/// which every phase holds. A mesh of 2^31 points or connectivity entries would not fit in memory
/// beside its coding state anyway; NarrowCellValues refuses one at every input.
struct CellArray
{
  using Value = std::int32_t;
  static constexpr std::int64_t MaximumValue = 0x7FFFFFFF;
  std::vector<Value> Offsets{ 0 };
  std::vector<Value> Connectivity;
  std::size_t NumberOfCells() const { return Offsets.empty() ? 0 : Offsets.size() - 1; }
  bool operator==(const CellArray& other) const
  {
    return Offsets == other.Offsets && Connectivity == other.Connectivity;
  }
  bool operator!=(const CellArray& other) const { return !(*this == other); }
};

/// The kind of data set the points and cells form; a decoder gives back the same kind.
enum class MeshKind : std::uint8_t
{
  /// vtkPolyData: Verts, Lines, Polys, Strips.
  PolyData = 0,
  /// vtkUnstructuredGrid: Cells with their CellTypes (and PolyhedronFaces).
  UnstructuredGrid = 1,
};

/// Connectivity of one mesh over NumberOfPoints points: the four vtkPolyData cell kinds, or the
/// cells of an unstructured grid.
struct Topology
{
  std::uint64_t NumberOfPoints = 0;
  MeshKind Kind = MeshKind::PolyData;
  /// PolyData only.
  CellArray Verts, Lines, Polys, Strips;
  /// UnstructuredGrid only: every cell in order, its point ids as vtkCellArray holds them.
  CellArray Cells;
  /// UnstructuredGrid only: one VTK cell type (VTKCellType) a cell.
  std::vector<std::uint8_t> CellTypes;
  /// UnstructuredGrid only: one entry per VTK_POLYHEDRON cell, in cell order, holding that
  /// cell's face stream as VTK 9.2 stores it (number of faces, then per face its number of point
  /// ids and the ids).
  CellArray PolyhedronFaces;
  bool operator==(const Topology& other) const
  {
    return NumberOfPoints == other.NumberOfPoints && Kind == other.Kind && Verts == other.Verts &&
      Lines == other.Lines && Polys == other.Polys && Strips == other.Strips &&
      Cells == other.Cells && CellTypes == other.CellTypes &&
      PolyhedronFaces == other.PolyhedronFaces;
  }
  bool operator!=(const Topology& other) const { return !(*this == other); }
  /// Throws CodecError if an offset or point id is out of range.
  void Validate() const;
};

/// `values` (point ids, offsets or face streams a front end read as 64-bit) as a CellArray holds
/// them. Throws CodecError "'<array>' holds <value>, beyond the 2^31 - 1 ..." if one does not fit.
std::vector<CellArray::Value> NarrowCellValues(const std::vector<std::int64_t>& values,
  const std::string& array);

/// One such value, for a front end that narrows as it copies: the same check and error, with
/// `subject` ("'<array>'", "a cell array") for the quoted array name.
CellArray::Value NarrowCellValue(std::int64_t value, const char* subject);

/// `connectivity` cut into cells of `corners` ids each (a faces [cells, corners] array). Throws
/// CodecError if the offsets pass CellArray::MaximumValue.
CellArray UniformCells(std::vector<CellArray::Value> connectivity, std::size_t corners);

/// The largest point id in `ids` (-1 if empty). Throws CodecError "'<array>' holds a negative
/// vertex id <id>" on the first negative id.
std::int64_t LargestPointId(const std::vector<CellArray::Value>& ids, const std::string& array);

/// Throws CodecError "inconsistent vertex count: ..." if the connectivity's `largestPointId`
/// is not a vertex of a `positionsArray` with `numberOfPoints` vertices a frame.
void RequirePointIdsBelow(std::int64_t largestPointId,
  std::uint64_t numberOfPoints,
  const std::string& positionsArray);

struct FrameStatistics
{
  bool Intra = false;
  std::size_t Bytes = 0;
  std::size_t Matrices = 0;
  std::size_t DirectVertices = 0;
  std::size_t OctreeNodes = 0;
  /// Largest vertex error of the reconstruction, as a fraction of the root cube edge.
  double MaxError = 0.0;
  /// Edge of the root cube (world units) the error is measured against.
  double RootCubeEdge = 0.0;
  /// The parts of Bytes: connectivity (intra frames), positions, and each array (in the
  /// AttributeSet's order; empty when the frame carries no arrays).
  std::size_t TopologyBytes = 0;
  std::size_t PositionBytes = 0;
  std::vector<ArrayStatistics> Arrays;
};

/// Closed-loop encoder of one sequence: each call codes one frame against the reconstruction
/// of the previous one. Holds one frame of state, whatever the sequence length.
///
/// A copy is a checkpoint: it carries on from the same frame exactly as the original would (the
/// same packets, the same reconstructions). Copies share the topology (it only changes at intra
/// frames) and neither scratch buffers, threads nor the cancel check, so a copy kept aside costs
/// StateBytes(); assigning one back keeps the target's cancel check.
class FrameEncoder
{
public:
  explicit FrameEncoder(const CodecParameters& parameters);
  ~FrameEncoder();
  FrameEncoder(const FrameEncoder& other);
  FrameEncoder& operator=(const FrameEncoder& other);
  FrameEncoder(FrameEncoder&&) noexcept;
  FrameEncoder& operator=(FrameEncoder&&) noexcept;

  /// Codes one frame. `positions` holds topology.NumberOfPoints x,y,z triples. The frame is intra
  /// coded (carrying its topology) when `intra` is set, when there is no reference yet, or when
  /// `topology` differs from the previous frame's. Throws CodecError on NaN/Inf coordinates
  /// (naming the vertex) or an invalid topology.
  std::vector<std::uint8_t> Encode(const float* positions,
    const Topology& topology,
    bool intra,
    FrameStatistics* statistics = nullptr);
  /// Codes one frame with its arrays, each under Parameters().Fields. A frame whose arrays differ
  /// in number, order or layout (DataArray::SameLayout) from the previous frame's is intra coded.
  /// Throws CodecError naming the array that cannot be coded.
  std::vector<std::uint8_t> Encode(const float* positions,
    const Topology& topology,
    const AttributeSet& attributes,
    bool intra,
    FrameStatistics* statistics = nullptr);
  /// As above, but a topology that becomes the current one is shared rather than copied, and
  /// the current one passed again is known unchanged without comparing: a caller that holds one
  /// mesh for every frame holds it once (64 bytes a vertex of a triangle mesh) and compares it
  /// never. `topology` must not be null, nor be changed once passed (pass a new one instead).
  std::vector<std::uint8_t> Encode(const float* positions,
    std::shared_ptr<const Topology> topology,
    const AttributeSet& attributes,
    bool intra,
    FrameStatistics* statistics = nullptr);
  /// The arrays of the last coded frame, exactly as a decoder will produce them.
  const AttributeSet& ReconstructedAttributes() const;

  /// The reconstruction of the last coded frame, exactly as a decoder will produce it.
  const std::vector<float>& Reconstruction() const;
  const Topology& CurrentTopology() const;
  /// Per-vertex error of the last reconstruction, in world units (empty while the encoder does
  /// not keep them).
  const std::vector<float>& ReconstructionError() const;
  /// Whether Encode keeps every vertex's error (ReconstructionError) or measures only the largest
  /// (FrameStatistics::MaxError, the same either way); kept unless told otherwise. A caller that
  /// never reads them saves a square root and a store per vertex and frame.
  void SetKeepsVertexErrors(bool keeps);
  bool HasReference() const;
  void Reset();
  const CodecParameters& Parameters() const;

  /// Bytes a copy of this encoder holds, the shared topology not counted.
  std::size_t StateBytes() const;
  /// Encode polls `check` between its stages and throws CodecCancelled when it returns true.
  void SetCancelCheck(CancelCheck check);

private:
  struct Internals;
  std::unique_ptr<Internals> State;

  /// Encode() of `topology`, which `shared` holds if not null.
  std::vector<std::uint8_t> EncodeFrame(const float* positions,
    const Topology& topology,
    std::shared_ptr<const Topology> shared,
    const AttributeSet& attributes,
    bool intra,
    FrameStatistics* statistics);
};

/// Decoder of one sequence. Copies are checkpoints, as FrameEncoder's are: a copy decodes the
/// next packets exactly as the original would, and shares only the topology with it.
class FrameDecoder
{
public:
  explicit FrameDecoder(const CodecParameters& parameters);
  ~FrameDecoder();
  FrameDecoder(const FrameDecoder& other);
  FrameDecoder& operator=(const FrameDecoder& other);
  FrameDecoder(FrameDecoder&&) noexcept;
  FrameDecoder& operator=(FrameDecoder&&) noexcept;

  /// Decodes one packet against the previous reconstruction. Throws CodecError on a malformed
  /// packet or a predicted packet with no reference; never reads outside [packet, packet+size).
  const std::vector<float>& Decode(const std::uint8_t* packet, std::size_t size);

  const std::vector<float>& Reconstruction() const;
  const Topology& CurrentTopology() const;
  /// The current topology itself, for a consumer that keeps it across frames (a frame sink):
  /// the same pointer for as long as the topology does not change.
  std::shared_ptr<const Topology> SharedTopology() const;
  /// The arrays of the last decoded frame (empty if the stream carries none).
  const AttributeSet& Attributes() const;
  /// The last decoded frame's Intra, Bytes, Matrices and DirectVertices, equal to the encoder's
  /// FrameStatistics for that packet (the decoder cannot know MaxError; RootCubeEdge is 0 too).
  const FrameStatistics& LastStatistics() const;
  bool HasReference() const;
  void Reset();
  /// Bytes a copy of this decoder holds, the shared topology not counted.
  std::size_t StateBytes() const;

  /// True if the packet is intra coded (decodable without a reference). Throws on an empty packet.
  static bool IsIntraPacket(const std::uint8_t* packet, std::size_t size);

private:
  struct Internals;
  std::unique_ptr<Internals> State;
};

} // namespace aoc

#endif
