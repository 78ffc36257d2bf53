// Copies of FrameEncoder and FrameDecoder are checkpoints: a copy taken after frame k, even one
// restored into a coder that went on to other frames, codes and decodes the frames after k to the
// very bytes of an uninterrupted run. A cancelled Encode leaves the encoder as it was. And
// CheckpointCache keeps its budget with the spacing it promises.
#include "AocCodecTestSupport.h"
#include "AocTestSupport.h"
#include "CheckpointCache.h"

#include <iostream>

namespace
{

constexpr int Frames = 10;

aoc::CodecParameters ParametersFor(aoc::CodingMode mode)
{
  aoc::CodecParameters parameters;
  parameters.Mode = mode;
  parameters.Threads = 2;
  return parameters;
}

/// A deforming sphere and its uninterrupted encoding: what every restored coder must reproduce.
struct Sequence
{
  explicit Sequence(aoc::CodingMode mode)
    : Sphere(40, 60)
    , Parameters(ParametersFor(mode))
  {
    for (int f = 0; f < Frames; ++f)
    {
      this->Positions.push_back(this->Sphere.Frame(f));
    }
    this->Reference =
      aoctest::EncodeSequence(this->Parameters, this->Positions, { this->Sphere.Mesh });
  }
  aoctest::SphereMesh Sphere;
  aoc::CodecParameters Parameters;
  std::vector<std::vector<float>> Positions;
  aoctest::EncodedSequence Reference;
};

void TestEncoderCopies(aoc::CodingMode mode)
{
  const Sequence sequence(mode);

  aoc::FrameEncoder encoder(sequence.Parameters);
  std::vector<aoc::FrameEncoder> checkpoints;
  for (int f = 0; f < Frames; ++f)
  {
    encoder.Encode(sequence.Positions[f].data(), sequence.Sphere.Mesh, false);
    checkpoints.push_back(encoder);
  }
  AOC_CHECK(checkpoints[3].StateBytes() >= 4 * sequence.Positions[3].size());
  // Restored into an encoder that has gone on to the last frame, the copy of frame 3 carries on
  // with frame 4's bytes; a second copy of it (copy construction) does too.
  encoder = checkpoints[3];
  aoc::FrameEncoder constructed(checkpoints[6]);
  for (int f = 4; f < Frames; ++f)
  {
    AOC_CHECK_MSG(encoder.Encode(sequence.Positions[f].data(), sequence.Sphere.Mesh, false) ==
        sequence.Reference.Packets[f],
      "restored encoder, frame " + std::to_string(f));
    AOC_CHECK_MSG(
      aoctest::SameBits(encoder.Reconstruction(), sequence.Reference.Reconstructions[f]),
      "restored encoder reconstruction, frame " + std::to_string(f));
    if (f > 6)
    {
      AOC_CHECK_MSG(constructed.Encode(sequence.Positions[f].data(), sequence.Sphere.Mesh, false) ==
          sequence.Reference.Packets[f],
        "copy-constructed encoder, frame " + std::to_string(f));
    }
  }
  AOC_CHECK(encoder.CurrentTopology() == sequence.Sphere.Mesh);
}

void TestDecoderCopies(aoc::CodingMode mode)
{
  const Sequence sequence(mode);
  aoc::FrameDecoder decoder(sequence.Parameters);
  std::vector<aoc::FrameDecoder> checkpoints;
  for (int f = 0; f < Frames; ++f)
  {
    decoder.Decode(sequence.Reference.Packets[f].data(), sequence.Reference.Packets[f].size());
    checkpoints.push_back(decoder);
  }
  // Back and forth: each restored copy decodes the following packets to the encoder's frames.
  for (int from : { 7, 2, 5, 0 })
  {
    decoder = checkpoints[from];
    for (int f = from + 1; f < Frames; ++f)
    {
      decoder.Decode(sequence.Reference.Packets[f].data(), sequence.Reference.Packets[f].size());
      AOC_CHECK_MSG(
        aoctest::SameBits(decoder.Reconstruction(), sequence.Reference.Reconstructions[f]),
        "decoder restored at " + std::to_string(from) + ", frame " + std::to_string(f));
    }
    AOC_CHECK(decoder.CurrentTopology() == sequence.Sphere.Mesh);
  }
  // The checkpoints themselves were not changed by the decoders restored from them.
  aoc::FrameDecoder again(checkpoints[7]);
  again.Decode(sequence.Reference.Packets[8].data(), sequence.Reference.Packets[8].size());
  AOC_CHECK(aoctest::SameBits(again.Reconstruction(), sequence.Reference.Reconstructions[8]));
}

void TestCancelledEncode(aoc::CodingMode mode)
{
  const Sequence sequence(mode);
  aoc::FrameEncoder encoder(sequence.Parameters);
  int polls = 0;
  int cancelAtPoll = -1;
  encoder.SetCancelCheck([&] { return ++polls == cancelAtPoll; });
  for (int f = 0; f < 4; ++f)
  {
    encoder.Encode(sequence.Positions[f].data(), sequence.Sphere.Mesh, false);
  }
  const int pollsPerFrame = [&]
  {
    const int before = polls;
    aoc::FrameEncoder probe(encoder);
    probe.SetCancelCheck([&] { return ++polls == -1; });
    probe.Encode(sequence.Positions[4].data(), sequence.Sphere.Mesh, false);
    return polls - before;
  }();
  // Predictive predicted frames poll between their stages; paper frames have none to poll.
  AOC_CHECK(mode == aoc::CodingMode::Paper || pollsPerFrame >= 2);
  for (int stage = 1; stage <= pollsPerFrame; ++stage)
  {
    cancelAtPoll = polls + stage;
    aoctest::ExpectCodecError([&]
      { encoder.Encode(sequence.Positions[4].data(), sequence.Sphere.Mesh, false); },
      { "cancelled" },
      __FILE__,
      __LINE__);
    AOC_CHECK_MSG(
      aoctest::SameBits(encoder.Reconstruction(), sequence.Reference.Reconstructions[3]),
      "a cancelled frame leaves the reconstruction of the frame before, stage " +
        std::to_string(stage));
  }
  cancelAtPoll = -1;
  for (int f = 4; f < Frames; ++f)
  {
    AOC_CHECK_MSG(encoder.Encode(sequence.Positions[f].data(), sequence.Sphere.Mesh, false) ==
        sequence.Reference.Packets[f],
      "after cancelled attempts, frame " + std::to_string(f) + " has the uninterrupted bytes");
  }
  // An intra frame polls once its connectivity is coded, before the encoder's state changes.
  aoc::FrameEncoder intra(sequence.Parameters);
  intra.SetCancelCheck([] { return true; });
  aoctest::ExpectCodecError([&]
    { intra.Encode(sequence.Positions[0].data(), sequence.Sphere.Mesh, true); },
    { "cancelled" },
    __FILE__,
    __LINE__);
  AOC_CHECK(!intra.HasReference());
}

void TestCheckpointCache()
{
  aoc::CheckpointCache<int> cache;
  const std::size_t state = 1000;
  // 20 frames of 1000 bytes in 5000: a checkpoint every 4 frames.
  cache.Configure(5000, 20);
  int stored = 0;
  for (int f = 0; f < 20; ++f)
  {
    if (cache.Wants(f, state))
    {
      cache.Store(f, f, state);
      ++stored;
    }
  }
  AOC_CHECK_MSG(cache.GetSpacing() == 4, std::to_string(cache.GetSpacing()));
  AOC_CHECK(stored == 5 && cache.GetStoredBytes() == 5000);
  int at = -1;
  const int* value = cache.AtOrBefore(11, at);
  AOC_CHECK(value && *value == 8 && at == 8);
  AOC_CHECK(cache.AtOrBefore(-1, at) == nullptr);
  // States grown past the budget: the spacing doubles and every other checkpoint goes.
  AOC_CHECK(!cache.Wants(4, state));
  cache.Configure(5000, 20);
  for (int f = 0; f < 20; ++f)
  {
    if (cache.Wants(f, f < 8 ? state : 2 * state))
    {
      cache.Store(f, f, f < 8 ? state : 2 * state);
    }
  }
  AOC_CHECK_MSG(cache.GetSpacing() == 8, std::to_string(cache.GetSpacing()));
  AOC_CHECK(cache.GetStoredBytes() <= 5000 && cache.AtOrBefore(19, at) && at == 16);
  AOC_CHECK(cache.AtOrBefore(7, at) && at == 0);
  // No budget, or a state larger than it: no checkpoint.
  cache.Configure(0, 20);
  AOC_CHECK(!cache.Wants(0, state));
  cache.Configure(500, 20);
  AOC_CHECK(!cache.Wants(0, state) && cache.GetNumberOfCheckpoints() == 0);
}

}

int main()
{
  for (aoc::CodingMode mode : { aoc::CodingMode::Paper, aoc::CodingMode::Predictive })
  {
    TestEncoderCopies(mode);
    TestDecoderCopies(mode);
    TestCancelledEncode(mode);
  }
  TestCheckpointCache();
  return aoctest::Finish("TestCheckpoints");
}
