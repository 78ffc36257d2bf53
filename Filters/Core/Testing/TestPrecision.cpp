// Tests of the tight bounds and the lossless mode: round trips at ME 1e-5 and 1e-6 within the
// bound in both coding modes, lossless sequences (odd floats included: denormals, -0.0, huge
// values) decoded bit for bit, with and without keyframes, through a written and read file; the
// paper mode refusing ME 0; lossless frames following a turning mesh with the clusters' motion;
// the raw fallback keeping incompressible frames at their float size; and the residual coder's
// float map and contexts on their own.
#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"
#include "AocCodecTestSupport.h"
#include "AocTestSupport.h"
#include "RawPositions.h"
#include "ResidualCoder.h"
#include "SyntheticSequences.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{

std::vector<std::vector<float>> SphereFrames(const aoctest::SphereMesh& sphere, int count)
{
  std::vector<std::vector<float>> frames;
  for (int f = 0; f < count; ++f)
  {
    frames.push_back(sphere.Frame(f));
  }
  return frames;
}

void TestTightBounds()
{
  const aoctest::SphereMesh sphere(14, 20);
  const std::vector<std::vector<float>> frames = SphereFrames(sphere, 12);
  for (const aoc::CodingMode mode : { aoc::CodingMode::Predictive, aoc::CodingMode::Paper })
  {
    for (const double maximumError : { 1e-5, 1e-6 })
    {
      for (const int keyframeInterval : { 0, 5 })
      {
        const std::string label = std::string(aoc::CodingModeName(mode)) + " ME " +
          std::to_string(maximumError) + " keyframes " + std::to_string(keyframeInterval);
        double worst = 0.0;
        const std::string broken =
          aoctest::VerifyRoundTrip(aoctest::CodecSettings(mode, maximumError, keyframeInterval),
            frames,
            { sphere.Mesh },
            &worst);
        AOC_CHECK_MSG(broken.empty(), label + ": " + broken);
        AOC_CHECK_MSG(worst <= 1.0, label + ": worst error / bound " + std::to_string(worst));
      }
    }
  }
}

/// The sphere frames with odd floats planted in them: a denormal, -0.0 and +0.0, the largest
/// float, values near 1e30 and 1e-30, some of them moving, some constant.
std::vector<std::vector<float>> OddFrames(const aoctest::SphereMesh& sphere, int count)
{
  std::vector<std::vector<float>> frames = SphereFrames(sphere, count);
  const float denormal = std::numeric_limits<float>::denorm_min() * 37.0f;
  for (int f = 0; f < count; ++f)
  {
    std::vector<float>& frame = frames[f];
    frame[0] = -0.0f;
    frame[1] = 0.0f;
    frame[2] = f % 2 == 0 ? -0.0f : 0.0f;
    frame[3] = denormal * static_cast<float>(f + 1);
    frame[4] = -denormal;
    frame[5] = std::numeric_limits<float>::max();
    frame[6] = 1e30f * (1.0f + 0.125f * static_cast<float>(f));
    frame[7] = -1e-30f * static_cast<float>(f);
    frame[8] = std::numeric_limits<float>::lowest();
  }
  return frames;
}

bool SameBits(const std::vector<float>& a, const std::vector<float>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

/// `compressible`: the frames are smooth enough that coding them must beat the raw floats.
void CheckLossless(const std::vector<std::vector<float>>& frames,
  const aoc::Topology& topology,
  int keyframeInterval,
  const std::string& label,
  bool compressible = true)
{
  const aoc::CodecParameters parameters = aoctest::CodecSettings(
    aoc::CodingMode::Predictive, aoc::CodecParameters::Lossless, keyframeInterval);
  const aoctest::EncodedSequence encoded =
    aoctest::EncodeSequence(parameters, frames, { topology });
  aoctest::ScratchFolder scratch("precision");
  const std::string path = scratch / "lossless.aoc";
  const aoctest::DecodedFile decoded = aoctest::WriteAndDecodeAll(path, parameters, encoded);
  AOC_CHECK_MSG(decoded.Parameters.MaximumError == 0.0, label + ": ME 0 read back");
  AOC_CHECK_MSG(decoded.RefusedPackets == 0, label);
  std::size_t raw = 0, coded = 0;
  for (std::size_t f = 0; f < frames.size(); ++f)
  {
    AOC_CHECK_MSG(SameBits(encoded.Reconstructions[f], frames[f]),
      label + ": encoder reconstruction of frame " + std::to_string(f) + " is not bit-exact");
    AOC_CHECK_MSG(decoded.Frames[f] && SameBits(*decoded.Frames[f], frames[f]),
      label + ": decoded frame " + std::to_string(f) + " is not bit-exact");
    raw += frames[f].size() * sizeof(float);
    coded += encoded.Packets[f].size();
  }
  AOC_CHECK_MSG(!compressible || coded < raw,
    label + ": lossless packets (" + std::to_string(coded) +
      " bytes) are not smaller than the raw floats (" + std::to_string(raw) + ")");
}

void TestLossless()
{
  const aoctest::SphereMesh sphere(14, 20);
  for (const int keyframeInterval : { 0, 4 })
  {
    const std::string suffix = " keyframes " + std::to_string(keyframeInterval);
    CheckLossless(SphereFrames(sphere, 10), sphere.Mesh, keyframeInterval, "sphere" + suffix);
    CheckLossless(OddFrames(sphere, 10), sphere.Mesh, keyframeInterval, "odd floats" + suffix);
  }
  // Points with no connectivity: every prediction from the previous vertex and from time only.
  aoc::Topology cloud;
  cloud.NumberOfPoints = 40;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> jitter(-1.0f, 1.0f);
  std::vector<std::vector<float>> frames(6, std::vector<float>(3 * cloud.NumberOfPoints));
  for (std::size_t f = 0; f < frames.size(); ++f)
  {
    for (float& value : frames[f])
    {
      value = 1000.0f * jitter(random);
    }
  }
  CheckLossless(frames, cloud, 0, "random point cloud", false);
}

/// The sphere frames turned about the z axis, by an angle that grows faster and faster (no
/// extrapolation of a vertex's own path follows it; the clusters' rotation does).
std::vector<std::vector<float>> TurningFrames(const aoctest::SphereMesh& sphere, int count)
{
  std::vector<std::vector<float>> frames;
  for (int f = 0; f < count; ++f)
  {
    const double angle = 0.02 * f * f;
    const double c = std::cos(angle), s = std::sin(angle);
    std::vector<float> frame(sphere.Rest.size());
    for (std::size_t i = 0; i < frame.size(); i += 3)
    {
      const double x = 10.0 * sphere.Rest[i], y = 10.0 * sphere.Rest[i + 1];
      frame[i] = static_cast<float>(c * x - s * y);
      frame[i + 1] = static_cast<float>(s * x + c * y);
      frame[i + 2] = static_cast<float>(10.0 * sphere.Rest[i + 2]);
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}

/// Lossless frames code the clusters' motion: the predicted frames of a turning sphere cost well
/// under what they did when lossless frames kept the motion at zero (123,978 bytes then, 66,168
/// with the motion; the raw floats 316,800).
void TestLosslessMotion()
{
  const aoctest::SphereMesh sphere(40, 60);
  const std::vector<std::vector<float>> frames = TurningFrames(sphere, 12);
  CheckLossless(frames, sphere.Mesh, 0, "turning sphere");
  const aoctest::EncodedSequence encoded = aoctest::EncodeSequence(
    aoctest::CodecSettings(aoc::CodingMode::Predictive, aoc::CodecParameters::Lossless, 0),
    frames,
    { sphere.Mesh });
  std::size_t predicted = 0;
  for (std::size_t f = 1; f < frames.size(); ++f)
  {
    predicted += encoded.Packets[f].size();
  }
  AOC_CHECK_MSG(predicted < 90000,
    "turning sphere: " + std::to_string(predicted) + " bytes of lossless predicted packets");
}

/// Frames of uniform noise: no predictor, in space or in time, says anything about them.
std::vector<std::vector<float>> NoiseFrames(std::size_t numberOfPoints, int count)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<float> jitter(-1.0f, 1.0f);
  std::vector<std::vector<float>> frames(count, std::vector<float>(3 * numberOfPoints));
  for (std::vector<float>& frame : frames)
  {
    for (float& value : frame)
    {
      value = 1000.0f * jitter(random);
    }
  }
  return frames;
}

/// Incompressible positions are stored raw: every lossless frame's positions take exactly its
/// float32 bytes (the coded residuals took about 1.4 times that before the fallback), no frame's
/// more, the round trip holds, and the frames after a raw one decode as the encoder rebuilt them.
void TestRawFallback()
{
  aoc::Topology cloud;
  cloud.NumberOfPoints = 40;
  const aoctest::SphereMesh sphere(14, 20);
  const aoc::Topology* const topologies[] = { &cloud, &sphere.Mesh };
  for (const aoc::Topology* topology : topologies)
  {
    const std::size_t raw = aoc::RawPositionBytes(topology->NumberOfPoints);
    const std::vector<std::vector<float>> frames = NoiseFrames(topology->NumberOfPoints, 7);
    for (const double maximumError : { 0.0, 1e-6 })
    {
      for (const int keyframeInterval : { 0, 3 })
      {
        const std::string label = std::to_string(topology->NumberOfPoints) + " noise points ME " +
          std::to_string(maximumError) + " keyframes " + std::to_string(keyframeInterval);
        const aoc::CodecParameters parameters =
          aoctest::CodecSettings(aoc::CodingMode::Predictive, maximumError, keyframeInterval);
        const std::string broken = aoctest::VerifyRoundTrip(parameters, frames, { *topology });
        AOC_CHECK_MSG(broken.empty(), label + ": " + broken);
        const aoctest::EncodedSequence encoded =
          aoctest::EncodeSequence(parameters, frames, { *topology });
        for (std::size_t f = 0; f < frames.size(); ++f)
        {
          const aoc::FrameStatistics& frame = encoded.Statistics[f];
          // Lossless noise is all fallback; a lossy bound drops low bits, which may pay.
          const std::size_t lengthField = encoded.Intra[f] ? 2 : 0;
          AOC_CHECK_MSG(maximumError == 0.0 ? frame.PositionBytes == raw + lengthField
                                            : frame.PositionBytes <= raw + lengthField,
            label + ": frame " + std::to_string(f) + " positions take " +
              std::to_string(frame.PositionBytes) + " bytes, raw floats " + std::to_string(raw));
          // The kind byte, and for intra frames the topology and the two length fields.
          AOC_CHECK_MSG(encoded.Packets[f].size() <= raw + 3 + frame.TopologyBytes,
            label + ": frame " + std::to_string(f) + " packet of " +
              std::to_string(encoded.Packets[f].size()) + " bytes");
        }
      }
    }
    CheckLossless(frames, *topology, 0, "noise", false);
  }
  // A burst of noise amid smooth frames: the frames after the raw ones are coded again, from the
  // period's history restarted on both sides alike.
  std::vector<std::vector<float>> frames = SphereFrames(sphere, 10);
  const std::vector<std::vector<float>> noise = NoiseFrames(sphere.Mesh.NumberOfPoints, 2);
  frames[4] = noise[0];
  frames[5] = noise[1];
  for (const double maximumError : { 0.0, 1e-6, 1e-3 })
  {
    const std::string label = "noise burst ME " + std::to_string(maximumError);
    const aoc::CodecParameters parameters =
      aoctest::CodecSettings(aoc::CodingMode::Predictive, maximumError, 0);
    const std::string broken = aoctest::VerifyRoundTrip(parameters, frames, { sphere.Mesh });
    AOC_CHECK_MSG(broken.empty(), label + ": " + broken);
    const aoctest::EncodedSequence encoded =
      aoctest::EncodeSequence(parameters, frames, { sphere.Mesh });
    const std::size_t raw = aoc::RawPositionBytes(sphere.Mesh.NumberOfPoints);
    // Coded, not stored raw: well under the floats before the burst and after it.
    AOC_CHECK_MSG(encoded.Statistics[3].PositionBytes < raw * 3 / 4 &&
        encoded.Statistics[8].PositionBytes < raw * 3 / 4,
      label + ": smooth frames take " + std::to_string(encoded.Statistics[3].PositionBytes) +
        " and " + std::to_string(encoded.Statistics[8].PositionBytes) + " bytes");
    AOC_CHECK_MSG(encoded.Statistics[4].PositionBytes == raw || maximumError > 0.0,
      label + ": the first noise frame takes " +
        std::to_string(encoded.Statistics[4].PositionBytes));
  }
  CheckLossless(frames, sphere.Mesh, 0, "noise burst", false);
}

void TestPaperRefusesLossless()
{
  AOC_CHECK_THROWS(aoctest::CodecSettings(aoc::CodingMode::Paper, 0.0, 0).Validate(),
    "MaximumError 0 (lossless) needs the predictive mode");
  AOC_CHECK_THROWS(aoctest::CodecSettings(aoc::CodingMode::Predictive, 5e-7, 0).Validate(),
    "is outside [0.000001, 1.000000] (or 0 for lossless)");
  // The encoder refuses it too, before coding anything.
  AOC_CHECK_THROWS(aoc::FrameEncoder(aoctest::CodecSettings(aoc::CodingMode::Paper, 0.0, 0)),
    "needs the predictive mode");
}

void TestOrderedFloats()
{
  const float specials[] = { 0.0f,
    -0.0f,
    std::numeric_limits<float>::denorm_min(),
    -std::numeric_limits<float>::denorm_min(),
    std::numeric_limits<float>::min(),
    std::numeric_limits<float>::max(),
    std::numeric_limits<float>::lowest(),
    std::numeric_limits<float>::infinity(),
    -std::numeric_limits<float>::infinity(),
    1.0f,
    -1.0f };
  for (const float value : specials)
  {
    const float back = aoc::FloatFromOrdered(aoc::OrderedFromFloat(value));
    AOC_CHECK_MSG(std::memcmp(&back, &value, sizeof value) == 0,
      "ordered map of " + std::to_string(value) + " is not bit-exact");
  }
  AOC_CHECK(aoc::OrderedFromFloat(-0.0f) == -1 && aoc::OrderedFromFloat(0.0f) == 0);
  AOC_CHECK(aoc::OrderedFromFloat(std::numeric_limits<float>::denorm_min()) == 1);
  AOC_CHECK(aoc::OrderedFromFloat(1.0f) < aoc::OrderedFromFloat(std::nextafter(1.0f, 2.0f)));
  AOC_CHECK(aoc::OrderedFromFloat(-2.0f) < aoc::OrderedFromFloat(-1.0f));
  AOC_CHECK(aoc::OrderedFromFloat(std::nextafter(1.0f, 2.0f)) - aoc::OrderedFromFloat(1.0f) == 1);
}

void TestResidualModels()
{
  // Residuals of every size class, each coded with evidence of its own size and decoded back.
  std::mt19937_64 random(11);
  std::vector<std::int64_t> values;
  std::vector<aoc::ResidualEvidence> evidence;
  for (int i = 0; i < 4000; ++i)
  {
    const int bits = static_cast<int>(random() % 34);
    const auto magnitude = static_cast<std::int64_t>(random() & ((std::uint64_t{ 1 } << bits) - 1));
    values.push_back(random() % 2 ? magnitude : -magnitude);
    aoc::ResidualEvidence known;
    for (unsigned k = 0; k < random() % 4; ++k)
    {
      known.Add(values.back() / 2 + static_cast<std::int64_t>(random() % 3));
    }
    evidence.push_back(known);
  }
  aoc::RangeEncoder encoder;
  aoc::ResidualModels encoding;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    encoding.Encode(encoder, values[i], evidence[i]);
  }
  const std::vector<std::uint8_t> bytes = encoder.Finish();
  aoc::RangeDecoder decoder(bytes.data(), bytes.size());
  aoc::ResidualModels decoding;
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    mismatches += decoding.Decode(decoder, evidence[i]) != values[i] ? 1 : 0;
  }
  AOC_CHECK_MSG(mismatches == 0, std::to_string(mismatches) + " residuals decoded wrong");
  AOC_CHECK(!decoder.IsOverrun());

  // Classes: none for no evidence, 0 for zeros, growing with the mean, capped below "none".
  aoc::ResidualEvidence none, zeros, ones, huge;
  zeros.Add(0);
  zeros.Add(0);
  ones.Add(1);
  huge.Add(std::int64_t{ 1 } << 40);
  AOC_CHECK(aoc::ResidualModels::ClassOf(none) == aoc::ResidualModels::Classes - 1);
  AOC_CHECK(aoc::ResidualModels::ClassOf(zeros) == 0);
  AOC_CHECK(aoc::ResidualModels::ClassOf(ones) == 5);
  AOC_CHECK(aoc::ResidualModels::ClassOf(huge) == aoc::ResidualModels::Classes - 2);
}

/// The evidence classes as first defined, by division: the half octave of floor(4 S / n), with
/// 4 S wrapping modulo 2^64. ClassOf must give these bit for bit, or old files decode wrong.
int ClassByDivision(std::uint64_t magnitudeSum, std::uint32_t count)
{
  const std::uint64_t scaled = 4 * magnitudeSum / count;
  if (scaled == 0)
  {
    return 0;
  }
  int octave = 0;
  while (octave < 63 && (scaled >> (octave + 1)) != 0)
  {
    ++octave;
  }
  const int half = octave > 0 ? static_cast<int>((scaled >> (octave - 1)) & 1u) : 0;
  return std::min(1 + 2 * octave + half, aoc::ResidualModels::Classes - 2);
}

void TestResidualClassesMatchDivision()
{
  std::size_t checked = 0, wrong = 0;
  auto check = [&](std::uint64_t magnitudeSum, std::uint32_t count)
  {
    aoc::ResidualEvidence evidence;
    evidence.MagnitudeSum = magnitudeSum;
    evidence.Count = count;
    if (aoc::ResidualModels::ClassOf(evidence) != ClassByDivision(magnitudeSum, count) &&
      ++wrong <= 5)
    {
      std::cerr << "class of S = " << magnitudeSum << ", n = " << count << " differs\n";
    }
    ++checked;
  };
  // Every sum up to 2^16 over the neighbour counts a mesh gives (and some).
  for (std::uint32_t count = 1; count <= 40; ++count)
  {
    for (std::uint64_t magnitudeSum = 0; magnitudeSum <= (1u << 16); ++magnitudeSum)
    {
      check(magnitudeSum, count);
    }
  }
  // Both sides of every threshold n (2^k + 2^(k-1)) / 4, for counts up to the 32-bit limit,
  // including sums whose quadruple wraps.
  const std::uint32_t counts[] = { 1, 2, 3, 5, 6, 7, 12, 13, 255, 65537, 0x7FFFFFFFu, 0xFFFFFFFFu };
  for (const std::uint32_t count : counts)
  {
    for (int octave = 0; octave < 64; ++octave)
    {
      for (const std::uint64_t quotient :
        { std::uint64_t{ 1 } << octave, (std::uint64_t{ 3 } << octave) >> 1 })
      {
        const std::uint64_t quadruple = quotient * count;
        for (std::int64_t step = -8; step <= 8; ++step)
        {
          check((quadruple + static_cast<std::uint64_t>(step)) / 4, count);
        }
      }
    }
    for (std::int64_t step = 0; step < 8; ++step)
    {
      check(~std::uint64_t{ 0 } - static_cast<std::uint64_t>(step), count);
      check((std::uint64_t{ 1 } << 62) + static_cast<std::uint64_t>(step) - 4, count);
    }
  }
  std::mt19937_64 random(11);
  for (int i = 0; i < 2000000; ++i)
  {
    const std::uint64_t magnitudeSum = random() >> (random() % 64);
    const auto count = static_cast<std::uint32_t>(random() >> (32 + random() % 32));
    check(magnitudeSum, count == 0 ? 1 : count);
  }
  AOC_CHECK_MSG(wrong == 0,
    std::to_string(wrong) + " of " + std::to_string(checked) + " evidence classes differ");
}

/// Bytes of `bits` coded in `contexts` interleaved contexts (bit i in context i mod contexts),
/// one model of type Bit each.
template<class Bit>
std::size_t CodedBytes(const std::vector<int>& bits, std::size_t contexts)
{
  aoc::RangeEncoder encoder;
  std::vector<Bit> models(contexts);
  for (std::size_t i = 0; i < bits.size(); ++i)
  {
    encoder.Encode(models[i % contexts], bits[i]);
  }
  return encoder.Finish().size();
}

void TestDualRateModel()
{
  // Bits at P(1) = 0.05, spread over 24 contexts that each see them 1,000 times (a steady
  // statistic) or over 1,000 that each see them 24 times (the sparse contexts of the residual
  // classes, fresh every intra period). The dual-rate model learns a sparse context faster (2,085
  // bytes against the single-rate model's 2,152) and follows a steady one about as well (940
  // against 938; ideal 859), by these exact byte counts.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<int> bits;
  for (int i = 0; i < 24000; ++i)
  {
    bits.push_back(uniform(random) < 0.05 ? 1 : 0);
  }
  const double ideal = 24000 * -(0.05 * std::log2(0.05) + 0.95 * std::log2(0.95)) / 8.0;
  for (const std::size_t contexts : { std::size_t{ 24 }, std::size_t{ 1000 } })
  {
    const std::size_t dual = CodedBytes<aoc::DualRateBitModel>(bits, contexts);
    const std::size_t single = CodedBytes<aoc::BitModel>(bits, contexts);
    std::cout << contexts << " contexts: ideal " << ideal << " bytes, dual-rate " << dual
              << ", single-rate " << single << "\n";
    const std::size_t expectedDual = contexts == 24 ? 940 : 2085;
    const std::size_t expectedSingle = contexts == 24 ? 938 : 2152;
    AOC_CHECK_MSG(dual == expectedDual && single == expectedSingle,
      std::to_string(contexts) + " contexts: dual-rate " + std::to_string(dual) +
        " bytes, single-rate " + std::to_string(single));
  }

  // Decodes back, and saturates exactly where BitModel does (MaximumSymbols relies on it).
  aoc::RangeEncoder encoder;
  aoc::DualRateBitModel encoding;
  for (const int bit : bits)
  {
    encoder.Encode(encoding, bit);
  }
  const std::vector<std::uint8_t> bytes = encoder.Finish();
  aoc::RangeDecoder decoder(bytes.data(), bytes.size());
  aoc::DualRateBitModel decoding;
  std::size_t mismatches = 0;
  for (const int bit : bits)
  {
    mismatches += decoder.Decode(decoding) != bit ? 1 : 0;
  }
  AOC_CHECK_MSG(mismatches == 0, std::to_string(mismatches) + " bits decoded wrong");
  aoc::DualRateBitModel zeros, ones;
  aoc::BitModel singleZeros, singleOnes;
  for (int i = 0; i < 2000; ++i)
  {
    aoc::LearnZero(zeros);
    aoc::LearnOne(ones);
    aoc::LearnZero(singleZeros);
    aoc::LearnOne(singleOnes);
  }
  AOC_CHECK_MSG(aoc::ProbabilityOfZero(zeros) == aoc::ProbabilityOfZero(singleZeros) &&
      aoc::ProbabilityOfZero(zeros) == 4065,
    std::to_string(aoc::ProbabilityOfZero(zeros)));
  AOC_CHECK_MSG(aoc::ProbabilityOfZero(ones) == aoc::ProbabilityOfZero(singleOnes) &&
      aoc::ProbabilityOfZero(ones) == 31,
    std::to_string(aoc::ProbabilityOfZero(ones)));
}

} // namespace

int main()
{
  TestTightBounds();
  TestLossless();
  TestRawFallback();
  TestLosslessMotion();
  TestPaperRefusesLossless();
  TestOrderedFloats();
  TestResidualModels();
  TestResidualClassesMatchDivision();
  TestDualRateModel();
  return aoctest::Finish("TestPrecision");
}
