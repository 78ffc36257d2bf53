#include "AffineOctreeCodec.h"

#include "AttributeCoder.h"
#include "BoundTest.h"
#include "FiniteCheck.h"
#include "ModeCoder.h"
#include "OctreePartition.h"
#include "PacketLayout.h"
#include "StillFrame.h"
#include "TopologyCoder.h"
#include "WorkerPool.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <optional>
#include <string>
#include <thread>

namespace aoc
{

namespace
{
/// The threads that code an intra frame's connectivity parts while the calling thread codes its
/// positions (which it joins them after): the frame's (CodecParameters::Threads, 0 for every
/// hardware thread) but that one: one more would only hold a further part's edge tables beside
/// the positions' (1M-vertex torus, 30 frames on 2 threads: peak RSS 203,000-232,000 ->
/// 197,000-213,000 KiB).
int ConnectivityThreads(int threads)
{
  const int all = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, all - 1);
}
}

struct FrameEncoder::Internals
{
  CodecParameters Parameters;
  std::unique_ptr<ModeCoder> Coder;
  /// Shared by copies: it only changes at intra frames, and is the largest part of the state.
  std::shared_ptr<const Topology> CurrentTopology = std::make_shared<const Topology>();
  std::vector<float> Reconstruction;
  std::vector<float> Error;
  bool KeepsVertexErrors = true;
  AttributeCoder Attributes;
  bool HasReference = false;
  CancelCheck Cancel;
  /// The frame encoder's own threads: the reconstruction error's and the still-frame check's; and
  /// the connectivity's, which is coded beside the mode coder's positions and so takes one thread
  /// fewer (ConnectivityThreads).
  std::unique_ptr<WorkerPool> Pool, ConnectivityPool;
};

FrameEncoder::FrameEncoder(const CodecParameters& parameters)
  : State(new Internals)
{
  this->State->Parameters = parameters;
  this->State->Coder = ModeCoder::Create(parameters);
  this->State->Pool = std::make_unique<WorkerPool>(parameters.Threads);
  this->State->ConnectivityPool =
    std::make_unique<WorkerPool>(ConnectivityThreads(parameters.Threads));
}

FrameEncoder::~FrameEncoder() = default;
FrameEncoder::FrameEncoder(FrameEncoder&&) noexcept = default;
FrameEncoder& FrameEncoder::operator=(FrameEncoder&&) noexcept = default;

FrameEncoder::FrameEncoder(const FrameEncoder& other)
  : State(new Internals)
{
  *this = other;
}

FrameEncoder& FrameEncoder::operator=(const FrameEncoder& other)
{
  if (this != &other)
  {
    const Internals& from = *other.State;
    Internals& to = *this->State;
    to.Parameters = from.Parameters;
    to.Coder = from.Coder->Clone();
    to.Coder->SetCancelCheck(to.Cancel);
    to.Pool = std::make_unique<WorkerPool>(from.Parameters.Threads);
    to.ConnectivityPool =
      std::make_unique<WorkerPool>(ConnectivityThreads(from.Parameters.Threads));
    to.CurrentTopology = from.CurrentTopology;
    to.Reconstruction = from.Reconstruction;
    to.Error = from.Error;
    to.KeepsVertexErrors = from.KeepsVertexErrors;
    to.Attributes = from.Attributes;
    to.HasReference = from.HasReference;
  }
  return *this;
}

std::size_t FrameEncoder::StateBytes() const
{
  return sizeof(Internals) + ElementBytes(this->State->Reconstruction) +
    ElementBytes(this->State->Error) + this->State->Coder->StateBytes() +
    this->State->Attributes.StateBytes();
}

void FrameEncoder::SetCancelCheck(CancelCheck check)
{
  this->State->Cancel = check;
  this->State->Coder->SetCancelCheck(std::move(check));
}

namespace
{
void RequireFinite(const float* positions, std::size_t numberOfPoints)
{
  if (AllFinite(positions, 3 * numberOfPoints))
  {
    return;
  }
  const std::size_t i = FirstNonFinite(positions, 3 * numberOfPoints);
  static const char* const axes[] = { "x", "y", "z" };
  throw CodecError("vertex " + std::to_string(i / 3) + " has a non-finite " + axes[i % 3] +
    " coordinate (" + std::to_string(positions[i]) + ")");
}

/// Whether `threads` (CodecParameters::Threads: 0 for every hardware thread) allows a second one.
bool UsesSecondThread(int threads)
{
  return threads > 1 || (threads <= 0 && std::thread::hardware_concurrency() > 1);
}

/// The largest distance of a vertex from its reconstruction; with `error` (sized to the vertices)
/// each vertex's too. A pass over every vertex of every frame after the coder's threads are done:
/// on one thread it was 7% of a predicted frame of the 1M-vertex torus. Without `error` it takes
/// one square root, of the largest squared distance: the same largest distance, since a rounded
/// square root never decreases as its argument grows.
double MeasureError(WorkerPool& pool,
  const float* positions,
  const std::vector<float>& reconstruction,
  std::size_t numberOfPoints,
  float* error)
{
  const float* rebuilt = reconstruction.data();
  const auto measure = [&](std::size_t begin, std::size_t end)
  {
    double maximum = 0.0;
    const auto add = [&](std::size_t i, double squared)
    {
      if (error)
      {
        const double distance = std::sqrt(squared);
        error[i] = static_cast<float>(distance);
        maximum = std::max(maximum, distance);
      }
      else
      {
        maximum = std::max(maximum, squared);
      }
    };
    // The squares of the coordinates' differences a run of vertices at a time, in a loop over
    // contiguous values that the compiler vectorizes, then summed vertex by vertex axis by axis
    // as SquaredDistance sums them (the same sums): the scalar loop took 27 instructions a vertex.
    constexpr std::size_t runVertices = 8;
    double squares[3 * runVertices];
    std::size_t i = begin;
    for (; i + runVertices <= end; i += runVertices)
    {
      const float* runRebuilt = rebuilt + 3 * i;
      const float* runPositions = positions + 3 * i;
      for (std::size_t k = 0; k < 3 * runVertices; ++k)
      {
        const double d = static_cast<double>(runRebuilt[k]) - static_cast<double>(runPositions[k]);
        squares[k] = d * d;
      }
      for (std::size_t v = 0; v < runVertices; ++v)
      {
        add(i + v, squares[3 * v] + squares[3 * v + 1] + squares[3 * v + 2]);
      }
    }
    for (; i < end; ++i)
    {
      add(i, SquaredDistance(rebuilt + 3 * i, positions + 3 * i));
    }
    return maximum;
  };
  const std::vector<double> maxima = ResultsOfParts<double>(pool, numberOfPoints, measure);
  const double maximum = *std::max_element(maxima.begin(), maxima.end());
  return error ? maximum : std::sqrt(maximum);
}
}

std::vector<std::uint8_t> FrameEncoder::Encode(const float* positions,
  const Topology& topology,
  bool intra,
  FrameStatistics* statistics)
{
  return this->Encode(positions, topology, AttributeSet(), intra, statistics);
}

namespace
{
void AppendSized(std::vector<std::uint8_t>& packet, const std::vector<std::uint8_t>& bytes)
{
  AppendVarint(packet, bytes.size());
  packet.insert(packet.end(), bytes.begin(), bytes.end());
}
}

std::vector<std::uint8_t> FrameEncoder::Encode(const float* positions,
  const Topology& topology,
  const AttributeSet& attributes,
  bool intra,
  FrameStatistics* statistics)
{
  return this->EncodeFrame(positions, topology, nullptr, attributes, intra, statistics);
}

std::vector<std::uint8_t> FrameEncoder::Encode(const float* positions,
  std::shared_ptr<const Topology> topology,
  const AttributeSet& attributes,
  bool intra,
  FrameStatistics* statistics)
{
  if (!topology)
  {
    throw CodecError("FrameEncoder::Encode: no topology (a null pointer)");
  }
  const Topology& mesh = *topology;
  return this->EncodeFrame(positions, mesh, std::move(topology), attributes, intra, statistics);
}

std::vector<std::uint8_t> FrameEncoder::EncodeFrame(const float* positions,
  const Topology& topology,
  std::shared_ptr<const Topology> shared,
  const AttributeSet& attributes,
  bool intra,
  FrameStatistics* statistics)
{
  Internals& state = *this->State;
  RequireFinite(positions, topology.NumberOfPoints);
  const bool topologyChanged = !state.HasReference ||
    (&topology != state.CurrentTopology.get() && topology != *state.CurrentTopology);
  if (topologyChanged)
  {
    topology.Validate();
  }
  attributes.Validate(topology.NumberOfPoints, NumberOfCells(topology));
  FrameStatistics frame;
  frame.Intra = intra || topologyChanged || state.Attributes.SchemaDiffers(attributes);
  // The arrays are coded into a copy, kept only once the positions are coded too, so that a
  // cancelled frame leaves the encoder on its previous frame.
  AttributeCoder nextAttributes = state.Attributes;
  std::vector<std::uint8_t> packet;
  packet.push_back(PacketKindByte(frame.Intra));
  // Where the mode coder measured the reconstruction's error while it coded the frame.
  std::optional<double> codedSquaredError;
  if (frame.Intra)
  {
    std::vector<std::uint8_t> topologyBytes, section, payload;
    if (UsesSecondThread(state.Parameters.Threads))
    {
      // The connectivity is coded independently of the arrays and the positions: on threads of
      // its own (it is the long part) while the arrays and the positions are coded here, then on
      // this thread too. All start only if not cancelled.
      StopIfCancelled(state.Cancel);
      TopologyEncoding connectivity(topology);
      std::future<void> connectivityThreads = std::async(std::launch::async,
        [&connectivity, &pool = *state.ConnectivityPool]
        { pool.ForEach(pool.Size(), [&connectivity](std::size_t) { connectivity.Code(); }); });
      section =
        nextAttributes.EncodeIntra(attributes, topology, state.Parameters.Fields, frame.Arrays);
      payload = state.Coder->EncodeIntra(positions, topology, state.Reconstruction, frame);
      connectivity.Code();
      connectivityThreads.get();
      topologyBytes = connectivity.Finish();
    }
    else
    {
      topologyBytes = EncodeTopology(topology);
      section =
        nextAttributes.EncodeIntra(attributes, topology, state.Parameters.Fields, frame.Arrays);
      // Coding the connectivity and the arrays is the long part of an intra frame, and changed
      // no state.
      StopIfCancelled(state.Cancel);
      payload = state.Coder->EncodeIntra(positions, topology, state.Reconstruction, frame);
    }
    AppendSized(packet, topologyBytes);
    frame.TopologyBytes = packet.size() - 1;
    AppendSized(packet, payload);
    frame.PositionBytes = packet.size() - 1 - frame.TopologyBytes;
    packet.insert(packet.end(), section.begin(), section.end());
    if (topologyChanged)
    {
      state.CurrentTopology =
        shared ? std::move(shared) : std::make_shared<const Topology>(topology);
    }
  }
  else
  {
    // A frame the previous reconstruction already holds (a still frame) is the kind byte alone;
    // the mode coder does not see it, so its state stays that of the frame it repeats.
    // The predictive coder's state holds the edge (measured while it reconstructed, a pass over
    // the frame less: 2% of elephant_gallop's encoding at 1%).
    const std::optional<double> knownEdge = state.Coder->ReferenceRootCubeEdge();
    const StillFrameCheck still = CheckStillFrame(positions,
      state.Reconstruction,
      knownEdge
        ? *knownEdge
        : ComputeRootCube(state.Reconstruction.data(), state.Reconstruction.size() / 3, *state.Pool)
            .Edge,
      state.Parameters.MaximumError);
    frame.RootCubeEdge = still.RootCubeEdge;
    bool arraysRepeat = true;
    std::vector<std::uint8_t> section;
    if (state.Attributes.HasArrays())
    {
      section = nextAttributes.EncodePredicted(
        attributes, state.Parameters.Fields, frame.Arrays, arraysRepeat);
      StopIfCancelled(state.Cancel);
    }
    std::vector<std::uint8_t> payload;
    if (!still.PreviousHolds)
    {
      payload = state.Coder->EncodePredicted(positions, state.Reconstruction, frame);
      codedSquaredError = state.Coder->CodedLargestSquaredError();
      // Every mode's predicted payload ends in a range-coded stream, whose decoder reads zeros
      // past its end: a zero byte keeps a coded frame from reading as a still one.
      if (payload.empty())
      {
        payload.push_back(0);
      }
    }
    if (!state.Attributes.HasArrays())
    {
      packet.insert(packet.end(), payload.begin(), payload.end());
      frame.PositionBytes = payload.size();
    }
    else if (!(still.PreviousHolds && arraysRepeat))
    {
      AppendSized(packet, payload);
      frame.PositionBytes = packet.size() - 1;
      packet.insert(packet.end(), section.begin(), section.end());
    }
  }
  state.Attributes = std::move(nextAttributes);
  state.HasReference = true;

  const std::size_t numberOfPoints = topology.NumberOfPoints;
  state.Error.resize(state.KeepsVertexErrors ? numberOfPoints : 0);
  // Without the vertices' errors the largest alone, which the coder may have measured already.
  const double maximum = !state.KeepsVertexErrors && codedSquaredError
    ? std::sqrt(*codedSquaredError)
    : MeasureError(*state.Pool,
        positions,
        state.Reconstruction,
        numberOfPoints,
        state.KeepsVertexErrors ? state.Error.data() : nullptr);
  frame.MaxError =
    frame.RootCubeEdge > 0.0 ? maximum / frame.RootCubeEdge : (maximum > 0.0 ? INFINITY : 0.0);
  frame.Bytes = packet.size();
  if (statistics)
  {
    *statistics = frame;
  }
  return packet;
}

const AttributeSet& FrameEncoder::ReconstructedAttributes() const
{
  return this->State->Attributes.Reconstruction();
}

const std::vector<float>& FrameEncoder::Reconstruction() const
{
  return this->State->Reconstruction;
}

const Topology& FrameEncoder::CurrentTopology() const
{
  return *this->State->CurrentTopology;
}

const std::vector<float>& FrameEncoder::ReconstructionError() const
{
  return this->State->Error;
}

void FrameEncoder::SetKeepsVertexErrors(bool keeps)
{
  this->State->KeepsVertexErrors = keeps;
  if (!keeps)
  {
    this->State->Error.clear();
  }
}

bool FrameEncoder::HasReference() const
{
  return this->State->HasReference;
}

void FrameEncoder::Reset()
{
  this->State->HasReference = false;
  this->State->Reconstruction.clear();
  this->State->Error.clear();
  this->State->Attributes = AttributeCoder();
  this->State->CurrentTopology = std::make_shared<const Topology>();
  this->State->Coder = ModeCoder::Create(this->State->Parameters);
  this->State->Coder->SetCancelCheck(this->State->Cancel);
}

const CodecParameters& FrameEncoder::Parameters() const
{
  return this->State->Parameters;
}

} // namespace aoc
