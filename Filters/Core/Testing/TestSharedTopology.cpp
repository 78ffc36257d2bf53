// FrameEncoder::Encode with a shared topology: the encoder holds the caller's mesh instead of a
// copy of it (64 bytes a vertex of a triangle mesh, at the encoder's peak), codes the very bytes
// the copying overload codes, and still sees a change of connectivity passed as a new mesh.
#include "AocTestSupport.h"
#include "SyntheticSequences.h"

#include <memory>

namespace
{

constexpr int Frames = 6;

void TestSharedMeshIsHeldNotCopied(aoc::CodingMode mode)
{
  const aoctest::SphereMesh sphere(30, 40);
  aoc::CodecParameters parameters;
  parameters.Mode = mode;
  parameters.Threads = 2;
  const auto shared = std::make_shared<const aoc::Topology>(sphere.Mesh);

  aoc::FrameEncoder copying(parameters), sharing(parameters);
  for (int f = 0; f < Frames; ++f)
  {
    const std::vector<float> positions = sphere.Frame(f);
    const std::vector<std::uint8_t> reference =
      copying.Encode(positions.data(), sphere.Mesh, aoc::AttributeSet(), false);
    AOC_CHECK_MSG(sharing.Encode(positions.data(), shared, aoc::AttributeSet(), false) == reference,
      "frame " + std::to_string(f) + ": the same packet as the copying overload");
    AOC_CHECK_MSG(&sharing.CurrentTopology() == shared.get(),
      "frame " + std::to_string(f) + ": the encoder holds the caller's mesh");
  }
  // The caller's pointer plus the encoder's: no third copy anywhere.
  AOC_CHECK(shared.use_count() == 2);
  // A copy of the encoder (a checkpoint) shares the same mesh too.
  const aoc::FrameEncoder checkpoint(sharing);
  AOC_CHECK(&checkpoint.CurrentTopology() == shared.get());

  // New connectivity passed as a new mesh is an intra frame carrying it; the old mesh is let go.
  aoc::Topology fewer = sphere.Mesh;
  fewer.Polys.Connectivity.resize(fewer.Polys.Connectivity.size() - 3);
  fewer.Polys.Offsets.pop_back();
  const auto changed = std::make_shared<const aoc::Topology>(fewer);
  aoc::FrameStatistics statistics;
  const std::vector<float> positions = sphere.Frame(Frames);
  AOC_CHECK(sharing.Encode(positions.data(), changed, aoc::AttributeSet(), false, &statistics) ==
    copying.Encode(positions.data(), fewer, aoc::AttributeSet(), false));
  AOC_CHECK(statistics.Intra);
  AOC_CHECK(&sharing.CurrentTopology() == changed.get());
}

void TestNullMeshIsRefused()
{
  aoc::FrameEncoder encoder{ aoc::CodecParameters() };
  const std::vector<float> positions(3, 0.0f);
  AOC_CHECK_THROWS(
    encoder.Encode(
      positions.data(), std::shared_ptr<const aoc::Topology>(), aoc::AttributeSet(), false),
    "FrameEncoder::Encode: no topology (a null pointer)");
  AOC_CHECK(!encoder.HasReference());
}

} // namespace

int main()
{
  for (aoc::CodingMode mode : { aoc::CodingMode::Paper, aoc::CodingMode::Predictive })
  {
    TestSharedMeshIsHeldNotCopied(mode);
  }
  TestNullMeshIsRefused();
  return aoctest::Finish("TestSharedTopology");
}
