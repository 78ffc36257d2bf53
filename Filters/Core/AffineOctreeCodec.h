// The public interface of the VTK-free Affine-Octree codec core: plain arrays in, bytes out, and
// back.
#ifndef AffineOctreeCodec_h
#define AffineOctreeCodec_h

#include <cstddef>
#include <cstdint>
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
struct CellArray
{
  std::vector<std::int64_t> Offsets{ 0 };
  std::vector<std::int64_t> Connectivity;
  std::size_t NumberOfCells() const { return Offsets.empty() ? 0 : Offsets.size() - 1; }
  bool operator==(const CellArray& other) const
  {
    return Offsets == other.Offsets && Connectivity == other.Connectivity;
  }
  bool operator!=(const CellArray& other) const { return !(*this == other); }
};

/// Connectivity of one mesh: the four vtkPolyData cell kinds over NumberOfPoints points.
struct Topology
{
  std::uint64_t NumberOfPoints = 0;
  CellArray Verts, Lines, Polys, Strips;
  bool operator==(const Topology& other) const
  {
    return NumberOfPoints == other.NumberOfPoints && Verts == other.Verts && Lines == other.Lines &&
      Polys == other.Polys && Strips == other.Strips;
  }
  bool operator!=(const Topology& other) const { return !(*this == other); }
  /// Throws CodecError if an offset or point id is out of range.
  void Validate() const;
};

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
};

/// Closed-loop encoder of one sequence: each call codes one frame against the reconstruction
/// of the previous one. Holds one frame of state, whatever the sequence length.
class FrameEncoder
{
public:
  explicit FrameEncoder(const CodecParameters& parameters);
  ~FrameEncoder();
  FrameEncoder(const FrameEncoder&) = delete;
  FrameEncoder& operator=(const FrameEncoder&) = delete;

  /// Codes one frame. `positions` holds topology.NumberOfPoints x,y,z triples. The frame is intra
  /// coded (carrying its topology) when `intra` is set, when there is no reference yet, or when
  /// `topology` differs from the previous frame's. Throws CodecError on NaN/Inf coordinates
  /// (naming the vertex) or an invalid topology.
  std::vector<std::uint8_t> Encode(const float* positions,
    const Topology& topology,
    bool intra,
    FrameStatistics* statistics = nullptr);

  /// The reconstruction of the last coded frame, exactly as a decoder will produce it.
  const std::vector<float>& Reconstruction() const;
  const Topology& CurrentTopology() const;
  /// Per-vertex error of the last reconstruction, in world units.
  const std::vector<float>& ReconstructionError() const;
  bool HasReference() const;
  void Reset();
  const CodecParameters& Parameters() const;

private:
  struct Internals;
  std::unique_ptr<Internals> State;
};

class FrameDecoder
{
public:
  explicit FrameDecoder(const CodecParameters& parameters);
  ~FrameDecoder();
  FrameDecoder(const FrameDecoder&) = delete;
  FrameDecoder& operator=(const FrameDecoder&) = delete;

  /// Decodes one packet against the previous reconstruction. Throws CodecError on a malformed
  /// packet or a predicted packet with no reference; never reads outside [packet, packet+size).
  const std::vector<float>& Decode(const std::uint8_t* packet, std::size_t size);

  const std::vector<float>& Reconstruction() const;
  const Topology& CurrentTopology() const;
  /// The last decoded frame's Intra, Bytes, Matrices and DirectVertices, equal to the encoder's
  /// FrameStatistics for that packet (the decoder cannot know MaxError; RootCubeEdge is 0 too).
  const FrameStatistics& LastStatistics() const;
  bool HasReference() const;
  void Reset();

  /// True if the packet is intra coded (decodable without a reference). Throws on an empty packet.
  static bool IsIntraPacket(const std::uint8_t* packet, std::size_t size);

private:
  struct Internals;
  std::unique_ptr<Internals> State;
};

} // namespace aoc

#endif
