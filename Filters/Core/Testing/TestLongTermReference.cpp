// Long-term references (ReferenceWindow.h): a periodic sequence, whose second period repeats the
// first exactly or under small noise, costs a fraction of the first once its frames are predicted
// from a period ago; every bound holds, ME 0 stays bit-exact, the decoder rebuilds the encoder's
// reconstruction, a seek (from the keyframe, or from a copy of the decoder as the readers'
// checkpoint caches keep) decodes what a sequential pass does, a keyframe interval that cuts the
// period still works, the bytes do not depend on the thread count, and a packet naming a frame the
// window does not hold is refused with the decoder left on its last good frame.
#include "AocCodecTestSupport.h"
#include "AocTestSupport.h"
#include "ReferenceWindow.h"

#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{

constexpr int Period = 8;

/// Periods x Period frames of a deforming sphere, frame f showing the pose of f mod Period (poses
/// `poseStep` frames of SphereMesh::Frame apart: 3 moves consecutive frames far); past the first
/// period every coordinate gets uniform noise of +-`noise` x the sphere's size.
std::vector<std::vector<float>> PeriodicFrames(const aoctest::SphereMesh& sphere,
  int periods,
  double noise,
  int poseStep = 3)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  std::vector<std::vector<float>> frames;
  for (int f = 0; f < periods * Period; ++f)
  {
    std::vector<float> frame = sphere.Frame(poseStep * (f % Period));
    const double amplitude = f >= Period ? noise * aoctest::RootCubeEdgeOf(frame) : 0.0;
    for (float& value : frame)
    {
      value = static_cast<float>(value + amplitude * jitter(random));
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}

std::size_t PacketBytes(const aoctest::EncodedSequence& encoded, int first, int last)
{
  std::size_t bytes = 0;
  for (int f = first; f < last; ++f)
  {
    bytes += encoded.Packets[f].size();
  }
  return bytes;
}

aoc::CodecParameters Settings(double maximumError, int keyframeInterval, int threads = 0)
{
  aoc::CodecParameters parameters =
    aoctest::CodecSettings(aoc::CodingMode::Predictive, maximumError, keyframeInterval);
  parameters.Threads = threads;
  return parameters;
}

/// The second period's packets cost at most `fraction` of the first period's predicted ones.
void CheckRepeatedPeriod(double maximumError, double noise, double fraction, int poseStep = 3)
{
  const aoctest::SphereMesh sphere(40, 60);
  const std::vector<std::vector<float>> frames = PeriodicFrames(sphere, 2, noise, poseStep);
  const aoc::CodecParameters parameters = Settings(maximumError, 0);
  const std::string label = [&]
  {
    std::ostringstream text;
    text << "ME " << maximumError << " noise " << noise << " pose step " << poseStep;
    return text.str();
  }();
  double worst = 0.0;
  const std::string broken = aoctest::VerifyRoundTrip(parameters, frames, { sphere.Mesh }, &worst);
  AOC_CHECK_MSG(broken.empty(), label + ": " + broken);
  AOC_CHECK_MSG(worst <= 1.0, label + ": worst error / bound " + std::to_string(worst));

  const aoctest::EncodedSequence encoded =
    aoctest::EncodeSequence(parameters, frames, { sphere.Mesh });
  const std::size_t first = PacketBytes(encoded, 1, Period);
  const std::size_t second = PacketBytes(encoded, Period, 2 * Period);
  AOC_CHECK_MSG(static_cast<double>(second) < fraction * static_cast<double>(first),
    label + ": the repeated period takes " + std::to_string(second) +
      " bytes, the first period's predicted frames " + std::to_string(first) + " (at most " +
      std::to_string(fraction) + " of them allowed)");
  std::cout << label << ": first period's predicted frames " << first << " bytes, second period "
            << second << "\n";
  if (maximumError == 0.0)
  {
    for (std::size_t f = 0; f < frames.size(); ++f)
    {
      AOC_CHECK_MSG(aoctest::SameBits(encoded.Reconstructions[f], frames[f]),
        label + ": frame " + std::to_string(f) + " is not bit-exact");
    }
  }
  const aoctest::EncodedSequence oneThread =
    aoctest::EncodeSequence(Settings(maximumError, 0, 1), frames, { sphere.Mesh });
  AOC_CHECK_MSG(oneThread.Packets == encoded.Packets,
    label + ": one thread codes other bytes than all of them");
}

void TestRepeatedPeriod()
{
  // A coarse bound on small motion: the reconstruction errors exceed a frame's motion, so the
  // frames after the first long-term one are found only by a screen that asks for no more than
  // nearer than the previous frame (a quarter of its squared distance found none: 498 and 465
  // bytes of 513).
  CheckRepeatedPeriod(5e-2, 0.0, 0.15, 1);
  CheckRepeatedPeriod(5e-2, 1e-3, 0.25, 1);
  CheckRepeatedPeriod(1e-4, 0.0, 0.05);
  CheckRepeatedPeriod(1e-4, 1e-5, 0.25);
  CheckRepeatedPeriod(0.0, 0.0, 0.05);
  // At ME 0 every bit of the noise is coded: a few units in the last place of each float.
  CheckRepeatedPeriod(0.0, 1e-7, 0.5);
}

/// The frame `last` as a copy of `decoder` decodes it from frame `start` on (`decoder` fresh and
/// `start` an intra frame, or `decoder` a checkpoint taken after frame `start` - 1).
std::vector<float> DecodeFrom(aoc::FrameDecoder decoder,
  aoc::FileReader& reader,
  std::size_t start,
  std::size_t last)
{
  std::vector<float> positions;
  for (std::size_t f = start; f <= last; ++f)
  {
    const std::vector<std::uint8_t> packet = reader.ReadPacket(f);
    positions = decoder.Decode(packet.data(), packet.size());
  }
  return positions;
}

/// Seeks into the later periods through a written file: from the keyframe at or before the frame,
/// and from a decoder copied after an earlier frame (a checkpoint), against a sequential pass.
void CheckSeeks(int keyframeInterval, double maximumError)
{
  const aoctest::SphereMesh sphere(40, 60);
  const std::vector<std::vector<float>> frames =
    PeriodicFrames(sphere, 3, maximumError > 0.0 ? 1e-5 : 1e-7);
  const aoc::CodecParameters parameters = Settings(maximumError, keyframeInterval);
  const std::string label =
    "keyframes " + std::to_string(keyframeInterval) + " ME " + std::to_string(maximumError);
  const std::string broken = aoctest::VerifyRoundTrip(parameters, frames, { sphere.Mesh });
  AOC_CHECK_MSG(broken.empty(), label + ": " + broken);

  const aoctest::EncodedSequence encoded =
    aoctest::EncodeSequence(parameters, frames, { sphere.Mesh });
  // Frames whose pose the window holds cost a fraction of the first period's: without keyframes
  // frames 8..14 (poses 0..6, a period back); with keyframes at 0, 11 and 22, frames 19..21
  // (poses 3..5, last seen at frames 11..13; poses 0..2 at frames 16..18 were last seen before
  // the keyframe, out of reach).
  const int repeatFirst = keyframeInterval > 0 ? 19 : Period;
  const int repeatCount = keyframeInterval > 0 ? 3 : Period - 1;
  const std::size_t repeated = PacketBytes(encoded, repeatFirst, repeatFirst + repeatCount);
  const std::size_t first = PacketBytes(encoded, 1, 1 + repeatCount);
  AOC_CHECK_MSG(repeated < first / 2,
    label + ": repeated frames take " + std::to_string(repeated) + " bytes against " +
      std::to_string(first));

  aoctest::ScratchFolder scratch("long-term");
  const std::string path = scratch / "periodic.aoc";
  aoctest::WriteSequence(path, parameters, encoded);
  aoc::FileReader reader;
  reader.Open(path);
  const aoctest::DecodedFile sequential = aoctest::DecodeAll(reader);
  AOC_CHECK_MSG(sequential.RefusedPackets == 0, label);
  for (std::size_t f = 0; f < frames.size(); ++f)
  {
    AOC_CHECK_MSG(
      sequential.Frames[f] && aoctest::SameBits(*sequential.Frames[f], encoded.Reconstructions[f]),
      label + ": sequential decoding of frame " + std::to_string(f) + " differs");
  }
  aoc::FrameDecoder checkpointed(reader.Parameters());
  const std::size_t checkpointFrame = Period + 2;
  for (std::size_t f = 0; f <= checkpointFrame; ++f)
  {
    const std::vector<std::uint8_t> packet = reader.ReadPacket(f);
    checkpointed.Decode(packet.data(), packet.size());
  }
  for (std::size_t target = Period + 1; target < frames.size(); target += 3)
  {
    std::size_t keyframe = target;
    while (!reader.Frame(keyframe).Intra)
    {
      --keyframe;
    }
    const std::string what = label + ": frame " + std::to_string(target);
    AOC_CHECK_MSG(aoctest::SameBits(
                    DecodeFrom(aoc::FrameDecoder(reader.Parameters()), reader, keyframe, target),
                    encoded.Reconstructions[target]),
      what + " decoded from keyframe " + std::to_string(keyframe) + " differs");
    if (target > checkpointFrame &&
      (keyframeInterval == 0 ||
        static_cast<int>(target / keyframeInterval) ==
          static_cast<int>(checkpointFrame / keyframeInterval)))
    {
      AOC_CHECK_MSG(aoctest::SameBits(DecodeFrom(checkpointed, reader, checkpointFrame + 1, target),
                      encoded.Reconstructions[target]),
        what + " decoded from the checkpoint after frame " + std::to_string(checkpointFrame) +
          " differs");
    }
  }
}

void TestSeeks()
{
  for (const double maximumError : { 1e-4, 0.0 })
  {
    CheckSeeks(0, maximumError);
    // Keyframes at 0, 11 and 22 cut the period of 8: frames 16..21 can only reach back to 11.
    CheckSeeks(11, maximumError);
  }
}

/// A packet predicted from a period ago, given out of order to a decoder whose window does not
/// reach that far (its models, five frames behind, read the field as some entry past 2).
void TestReferenceOutsideWindow()
{
  const aoctest::SphereMesh sphere(40, 60);
  const std::vector<std::vector<float>> frames = PeriodicFrames(sphere, 2, 0.0);
  const aoc::CodecParameters parameters = Settings(1e-4, 0);
  const aoctest::EncodedSequence encoded =
    aoctest::EncodeSequence(parameters, frames, { sphere.Mesh });
  aoc::FrameDecoder decoder(parameters);
  for (int f = 0; f < 3; ++f)
  {
    decoder.Decode(encoded.Packets[f].data(), encoded.Packets[f].size());
  }
  const std::vector<std::uint8_t>& late = encoded.Packets[Period];
  AOC_CHECK_THROWS(decoder.Decode(late.data(), late.size()),
    "predictive predicted packet is predicted from the frame ",
    " frames back, but the window holds 3 frames");
  const std::vector<float>& next =
    decoder.Decode(encoded.Packets[3].data(), encoded.Packets[3].size());
  AOC_CHECK_MSG(aoctest::SameBits(next, encoded.Reconstructions[3]),
    "after the refused packet the decoder no longer decodes frame 3 as the encoder coded it");
}

/// Past the window's capacity each push drops a frame, whose buffer the coder reuses for the next
/// frame unless a copy of the coder shares it: a copy taken after frame 32 of 40, its window full,
/// still codes and decodes the frames after it (predicted from a period ago) as an uninterrupted
/// run does once the coder it was copied from has gone on to the last frame, dropping the frames
/// they share.
void TestCopiesPastCapacity()
{
  const aoctest::SphereMesh sphere(40, 60);
  const std::vector<std::vector<float>> frames = PeriodicFrames(sphere, 5, 1e-5);
  const aoc::CodecParameters parameters = Settings(1e-4, 0);
  const aoctest::EncodedSequence encoded =
    aoctest::EncodeSequence(parameters, frames, { sphere.Mesh });
  constexpr int copiedAfter = 32;
  constexpr int last = 5 * Period;
  static_assert(
    copiedAfter > static_cast<int>(aoc::MaximumEarlierFrames), "the copy's window must be full");

  aoc::FrameEncoder encoder(parameters);
  aoc::FrameDecoder decoder(parameters);
  for (int f = 0; f <= copiedAfter; ++f)
  {
    encoder.Encode(frames[f].data(), sphere.Mesh, false);
    decoder.Decode(encoded.Packets[f].data(), encoded.Packets[f].size());
  }
  aoc::FrameEncoder encoderCopy(encoder);
  aoc::FrameDecoder decoderCopy(decoder);
  for (int f = copiedAfter + 1; f < last; ++f)
  {
    encoder.Encode(frames[f].data(), sphere.Mesh, false);
    decoder.Decode(encoded.Packets[f].data(), encoded.Packets[f].size());
  }
  // They are predicted from a period ago, so a shared frame overwritten would show.
  const std::size_t repeated = PacketBytes(encoded, copiedAfter + 1, last);
  const std::size_t first = PacketBytes(encoded, 1, last - copiedAfter);
  AOC_CHECK_MSG(repeated < first / 2,
    "frames 33 to 39 take " + std::to_string(repeated) + " bytes against " + std::to_string(first));
  for (int f = copiedAfter + 1; f < last; ++f)
  {
    const std::string frame = "frame " + std::to_string(f);
    AOC_CHECK_MSG(encoderCopy.Encode(frames[f].data(), sphere.Mesh, false) == encoded.Packets[f],
      "the encoder copied after frame 32 codes " + frame + " differently");
    AOC_CHECK_MSG(
      aoctest::SameBits(decoderCopy.Decode(encoded.Packets[f].data(), encoded.Packets[f].size()),
        encoded.Reconstructions[f]),
      "the decoder copied after frame 32 decodes " + frame + " differently");
  }
}

/// The window's capacity: 31 frames besides the previous one, fewer where they would pass 32 MiB;
/// the frame a push drops.
void TestWindowCapacity()
{
  aoc::ReferenceWindow window;
  window.Reset(2400, true);
  AOC_CHECK(window.StoredCapacity() == aoc::MaximumEarlierFrames && window.Stores());
  window.Reset(1000000, true);
  AOC_CHECK_MSG(window.StoredCapacity() == 2, std::to_string(window.StoredCapacity()));
  window.Reset(3000000, true);
  AOC_CHECK_MSG(!window.Stores(), std::to_string(window.StoredCapacity()));
  window.Push(std::make_shared<std::vector<float>>(9000000, 1.0f), 0);
  AOC_CHECK(window.Entries() == 1 && window.StateBytes() == 0);
  window.Reset(3, true);
  for (int f = 0; f < 40; ++f)
  {
    // Past the capacity each push hands back the oldest frame, for its buffer to be reused.
    const std::shared_ptr<std::vector<float>> dropped =
      window.Push(std::make_shared<std::vector<float>>(9, static_cast<float>(f)), 0);
    AOC_CHECK_MSG(f < 31 ? !dropped : (dropped && (*dropped)[0] == static_cast<float>(f - 31)),
      "push of frame " + std::to_string(f) + " dropped " +
        (dropped ? std::to_string((*dropped)[0]) : std::string("nothing")));
  }
  AOC_CHECK(window.Entries() == 32);
  AOC_CHECK(window.Earlier(1)[0] == 39.0f && window.Earlier(31)[0] == 9.0f);
  AOC_CHECK(window.StateBytes() == 31 * (36 + 72));
  const std::vector<float> previous(9, 40.0f);
  const std::vector<float> nearFrame20(9, 20.1f);
  AOC_CHECK_MSG(window.NearerEntry(nearFrame20.data(), previous.data()) == 20,
    std::to_string(window.NearerEntry(nearFrame20.data(), previous.data())));
  const std::vector<float> nearPrevious(9, 39.6f);
  AOC_CHECK(window.NearerEntry(nearPrevious.data(), previous.data()) == 0);
}

/// The encoder's choice between a long-term coding and the previous frame's: a change of
/// reference saves more than the margin, following the last frame's reference needs no saving.
void TestReferenceChoice()
{
  constexpr std::size_t margin = aoc::ReferenceWindow::ReferenceChangeMargin;
  aoc::ReferenceWindow window;
  window.Reset(3, true);
  window.Push(std::make_shared<std::vector<float>>(9, 0.0f), 0);
  AOC_CHECK(window.LastReference() == 0);
  AOC_CHECK(window.KeepsLongTerm(5, 100 - margin - 1, 100));
  AOC_CHECK(!window.KeepsLongTerm(5, 100 - margin, 100));
  window.Push(std::make_shared<std::vector<float>>(9, 1.0f), 5);
  AOC_CHECK(window.LastReference() == 5);
  AOC_CHECK(window.KeepsLongTerm(5, 100 + margin - 1, 100));
  AOC_CHECK(!window.KeepsLongTerm(5, 100 + margin, 100));
  AOC_CHECK(window.KeepsLongTerm(3, 99, 100) && !window.KeepsLongTerm(3, 100, 100));
  // The fewest previous-frame bytes that keep the long-term coding, by which the encoder gives
  // the previous frame's coding up: the same rule at its edge, and 0 below the margin.
  AOC_CHECK(window.PreviousBytesYielding(5, 100 + margin) == 101);
  AOC_CHECK(window.PreviousBytesYielding(5, margin - 1) == 0);
  AOC_CHECK(window.PreviousBytesYielding(3, 99) == 100);
  window.Reset(3, true);
  AOC_CHECK(window.PreviousBytesYielding(5, 100 - margin - 1) == 100);
  AOC_CHECK(window.LastReference() == 0);
}

} // namespace

int main()
{
  TestWindowCapacity();
  TestReferenceChoice();
  TestRepeatedPeriod();
  TestSeeks();
  TestReferenceOutsideWindow();
  TestCopiesPastCapacity();
  return aoctest::Finish("TestLongTermReference");
}
