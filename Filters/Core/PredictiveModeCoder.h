// The predictive coding mode: positions are quantized in world space with a step tied to the error
// bound, and predicted frames are coded as a per-cluster affine motion plus sparse per-vertex
// corrections.
//
// Intra frame: positions on a uniform grid whose step keeps every vertex within ME x the decoded
// frame's own root cube; each grid point is coded as the difference from the rounded mean of its
// already coded mesh neighbours. The mesh is then split into a fixed set of vertex clusters that
// both sides derive from the topology and the intra reconstruction alone.
//
// Predicted frame: every cluster either keeps its previous frame's motion (t, D), updates only the
// translation t, updates all 12 entries, or stands still (its motion becomes zero, which keeps
// its previous positions); entries are coded as integer steps from the previous frame's values
// (motion is smooth in time). A vertex is predicted as r + t + D (r - centroid), r its
// reconstruction in the frame's reference: the previous frame, or an earlier one of the period
// (ReferenceWindow.h) where the encoder finds it closer, as in periodic motion. Where the
// prediction is already within the bound nothing more is coded, elsewhere a residual on a grid
// of step 2 ME E / sqrt(3) (or, if float rounding still misses the bound, the exact float32
// coordinates). The encoder checks every
// reconstructed float against the bound, so the guarantee holds by construction. The vertices of a
// predicted frame are coded as a few independent index-ordered blocks (substreams), which threads
// code in parallel, and within a block group by group (a group: one cluster's vertices in that
// block), a group without corrections costing a single flag; models learn across the frames of an
// intra period (Docs/FORMAT.md, "Packet payload").
#ifndef AffineOctreePredictiveModeCoder_h
#define AffineOctreePredictiveModeCoder_h

#include "CodeMagnitudeTable.h"
#include "DeviationPredictor.h"
#include "ModeCoder.h"
#include "NeighbourPartEnds.h"
#include "RangeCoder.h"
#include "ReferenceWindow.h"
#include "ResidualCoder.h"

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

namespace aoc
{

class PredictiveModeCoder : public ModeCoder
{
public:
  explicit PredictiveModeCoder(const CodecParameters& parameters);
  ~PredictiveModeCoder() override;

  std::vector<std::uint8_t> EncodeIntra(const float* positions,
    const Topology& topology,
    std::vector<float>& reconstruction,
    FrameStatistics& statistics) override;
  void DecodeIntra(ByteSpan payload,
    const Topology& topology,
    std::vector<float>& reconstruction) override;
  std::vector<std::uint8_t> EncodePredicted(const float* positions,
    std::vector<float>& reconstruction,
    FrameStatistics& statistics) override;
  void DecodePredicted(ByteSpan payload, std::vector<float>& reconstruction) override;
  /// The edge the state measured of its reference, as ComputeRootCube measures it (the box of the
  /// floats, the longest side in doubles).
  std::optional<double> ReferenceRootCubeEdge() const override
  {
    return this->State.LastRootCubeEdge;
  }
  /// Measured as the blocks were rebuilt.
  std::optional<double> CodedLargestSquaredError() const override
  {
    return this->State.CodedLargestSquaredError;
  }
  std::unique_ptr<ModeCoder> Clone() const override;
  std::size_t StateBytes() const override;

  /// Motion entries of one cluster: translation (3) then the row-major 3x3 D of x' = x + t + D x.
  using Motion = std::array<double, 12>;
  enum class MotionUpdate : std::uint8_t
  {
    Keep = 0,
    Translation = 1,
    Full = 2,
    /// The motion becomes zero: the cluster keeps its previous positions. Coded as a translation
    /// by zero steps, which would otherwise change nothing (keep says that in one flag).
    Still = 3,
  };
  static constexpr int MotionUpdateKinds = 4;

  /// Adaptive models of the per-cluster motion updates; they learn over the frames of one intra
  /// period (each intra frame starts them afresh).
  struct MotionModels
  {
    /// Whether the frame is predicted from an earlier frame of the window than the previous one.
    /// It starts as sure of 0 as a model can be (P0 = 4065, where adaptation stops): most
    /// sequences never use a long-term reference, and learning that from 1/2 cost cow_elastic 15
    /// bytes at 1e-2 (9 from 4065).
    BitModel LongTermReference{ (1u << ProbabilityBits) - (1u << AdaptationShift) + 1 };
    BitModel Updated[MotionUpdateKinds];
    BitModel FullUpdate[MotionUpdateKinds];
    SignedIntegerModel Entry[12];
  };
  /// Adaptive models of one vertex block's substream, learning over the intra period too: the
  /// flags' few models, and the residuals' (most of the bytes, which a decoder copies class by
  /// class: StaleResidualClasses.h).
  struct VertexFlagModels
  {
    /// Whether a group has any correction; context: it had one in the previous frame x its
    /// cluster's update in this frame (keep, translation, full, still).
    BitModel GroupCorrected[2][MotionUpdateKinds];
    /// Context: corrected in the previous frame x neighbours in the block already coded as
    /// corrected in this frame (0, 1, 2+).
    BitModel Corrected[2][3];
    BitModel Escape;
    /// The deviation predictor of a corrected group; context: the one its cluster used last.
    BitModel Predictor[NumberOfDeviationPredictors][NumberOfDeviationPredictors - 1];
  };
  struct VertexModels : VertexFlagModels
  {
    ResidualModels Residual[3];
  };

  /// What an intra frame derives from its topology and reconstruction, and the predicted frames of
  /// its period only read: shared by copies of the coder (it is most of the state).
  struct ClusterTables
  {
    std::size_t NumberOfPoints = 0;
    /// Each vertex's cluster, until the groups are built from it (BuildGroups).
    std::vector<std::uint32_t> ClusterOfVertex;
    std::vector<std::uint32_t> ClusterSize;
    /// RMS radius of each cluster in the intra frame: turns D steps into position steps.
    std::vector<double> ClusterRadius;
    /// Mesh neighbours (CSR), for the intra predictor and the clusters; once the groups are
    /// built, each vertex's list in the parts of OrderNeighboursForCoding, the first two of which
    /// NeighbourEnds counts.
    std::vector<std::uint32_t> NeighbourOffsets, Neighbours;
    NeighbourPartEnds NeighbourEnds;
    /// Group b x clusters + c holds cluster c's vertices in vertex block b, in index order (CSR).
    /// Predicted frames visit the vertices group by group: a group's motion stays in registers.
    std::vector<std::uint32_t> GroupOffsets, GroupMembers;
  };

  /// What a decoder carries from one frame to the next; rebuilt by every intra frame.
  struct SequenceState
  {
    /// Filled while an intra frame builds its state, never changed after.
    std::shared_ptr<ClusterTables> Tables = std::make_shared<ClusterTables>();
    std::vector<Motion> ClusterMotion;
    std::vector<MotionUpdate> LastUpdate;
    std::vector<std::uint8_t> CorrectedLastFrame;
    /// Per vertex and axis, the magnitude of the previous frame's correction code (0 where none
    /// was coded; only magnitudes are evidence, and a lossless code's fits 32 bits) and its
    /// deviation (reconstruction minus the motion's prediction): the evidence and the temporal
    /// predictors of this frame's corrections. The deviations are held per vertex block (the
    /// block's vertices in index order), which only the block's own vertices read.
    CodeMagnitudeTable LastCodeMagnitudes;
    std::vector<std::vector<double>> LastDeviation;
    /// Per group, the deviation predictor of its last corrected frame.
    std::vector<DeviationPredictor> GroupPredictorLastFrame;
    /// The frame this state belongs to, which a predicted packet must be coded against: per
    /// vertex block, the checksum of its positions (PositionChecksum.h; not a copy of the frame,
    /// which the caller holds anyway: 12 bytes a vertex less on either side).
    std::vector<std::uint64_t> ReferenceBlockChecksum;
    /// Root cube edge and cluster centroids of that frame (its positions summed group by group,
    /// the blocks added in order), which the next predicted frame's bound and motion use.
    double LastRootCubeEdge = 0.0;
    std::vector<std::array<double, 3>> LastCentroids;
    /// The encoder's: the largest squared distance of a vertex of the frame it coded last from
    /// its position (CodedLargestSquaredError), kept with the state of the coding it keeps.
    double CodedLargestSquaredError = 0.0;
    std::vector<std::uint8_t> GroupCorrectedLastFrame;
    MotionModels MotionContexts;
    std::vector<VertexModels> VertexContexts;
    /// Names the VertexContexts as a decoder left them after a frame (ids never repeat within a
    /// process); 0 after an intra frame, and while an encoder changes them in place. A decoder's
    /// working copy of the contexts made from the ones so named needs only its stale classes
    /// copied again.
    std::uint64_t DecodedContextsId = 0;
    /// The period's latest reconstructions, which a predicted frame may be predicted from.
    ReferenceWindow Window;
    /// The cluster centroids of the window's stored frames (element k - 1 those of entry k), kept
    /// as each frame's were measured when it was the last, so that a long-term reference is not
    /// measured again. Empty where frames were pushed without theirs.
    std::deque<std::vector<std::array<double, 3>>> WindowCentroids;
  };

private:
  /// EncodePredicted against the state's reference, entry `referenceBack` of the window (which
  /// `reconstruction` holds): at ME 0 both with the fitted motion and with every cluster still.
  /// Nothing, as EncodePredictedFrame, once the payload is bound to reach `giveUpBytes`.
  std::optional<std::vector<std::uint8_t>> EncodeAgainstReference(const float* positions,
    std::vector<float>& reconstruction,
    FrameStatistics& statistics,
    std::size_t referenceBack,
    std::size_t giveUpBytes);
  /// One coding of the frame, with the motion fitted or with every cluster's update forced to
  /// still. The frame `reconstruction` held is left in the workspace's Current buffer, also when
  /// the coding is given up (nothing returned) once its payload is bound to reach `giveUpBytes`
  /// (NeverGiveUp: never): `reconstruction` then holds nothing of use, and the state is the
  /// caller's to restore.
  std::optional<std::vector<std::uint8_t>> EncodePredictedFrame(const float* positions,
    std::vector<float>& reconstruction,
    FrameStatistics& statistics,
    std::size_t referenceBack,
    bool allStill,
    std::size_t giveUpBytes);
  static constexpr std::size_t NeverGiveUp = static_cast<std::size_t>(-1);

  struct PredictedWorkspace;
  /// Made on first use, so that clones kept as checkpoints hold neither buffers nor threads.
  PredictedWorkspace& Work();

  CodecParameters Parameters;
  SequenceState State;
  /// Scratch buffers of predicted frames, reused so that frames do not allocate, and the threads.
  std::unique_ptr<PredictedWorkspace> Workspace;
};

} // namespace aoc

#endif
