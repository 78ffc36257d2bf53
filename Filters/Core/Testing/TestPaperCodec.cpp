// Unit tests of the codec core's paper mode and the pieces it is built from.
#include "AffineFit.h"
#include "AffineOctreeCodec.h"
#include "AocTestSupport.h"
#include "RangeCoder.h"
#include "SyntheticSequences.h"
#include "TopologyCoder.h"

#include <cmath>
#include <limits>
#include <random>

namespace
{

/// Predictive is the default mode; the paper's behaviour must be asked for.
aoc::CodecParameters PaperParameters()
{
  aoc::CodecParameters parameters;
  parameters.Mode = aoc::CodingMode::Paper;
  return parameters;
}

void TestRangeCoderRoundTrip()
{
  std::mt19937_64 random(7);
  std::vector<int> bits;
  std::vector<std::uint32_t> raw, trees;
  std::vector<std::int64_t> signedValues;
  aoc::RangeEncoder encoder;
  aoc::BitModel skewed;
  aoc::BitTreeModel tree(6);
  aoc::SignedIntegerModel integers;
  for (int i = 0; i < 20000; ++i)
  {
    bits.push_back(random() % 10 == 0);
    raw.push_back(static_cast<std::uint32_t>(random()) & 0x1FFFF);
    trees.push_back(static_cast<std::uint32_t>(random() % 64));
    const int magnitudeBits = static_cast<int>(random() % 34);
    std::int64_t value = static_cast<std::int64_t>(random() & ((1ull << magnitudeBits) - 1));
    signedValues.push_back(random() % 2 ? -value : value);
    encoder.Encode(skewed, bits.back());
    encoder.EncodeDirect(raw.back(), 17);
    tree.Encode(encoder, trees.back());
    integers.Encode(encoder, signedValues.back());
  }
  const std::vector<std::uint8_t> bytes = encoder.Finish();

  aoc::RangeDecoder decoder(bytes.data(), bytes.size());
  aoc::BitModel skewedCopy;
  aoc::BitTreeModel treeCopy(6);
  aoc::SignedIntegerModel integersCopy;
  bool exact = true;
  for (int i = 0; i < 20000; ++i)
  {
    exact = exact && decoder.Decode(skewedCopy) == bits[i];
    exact = exact && decoder.DecodeDirect(17) == raw[i];
    exact = exact && treeCopy.Decode(decoder) == trees[i];
    exact = exact && integersCopy.Decode(decoder) == signedValues[i];
  }
  AOC_CHECK(exact);
  AOC_CHECK(!decoder.IsOverrun());
}

void TestTopologyRoundTrip()
{
  std::mt19937 random(3);
  aoc::Topology topology;
  topology.NumberOfPoints = 500;
  aoc::CellArray* kinds[] = { &topology.Verts, &topology.Lines, &topology.Polys, &topology.Strips };
  for (aoc::CellArray* cells : kinds)
  {
    for (int c = 0; c < 300; ++c)
    {
      const int size = 1 + static_cast<int>(random() % 7);
      for (int k = 0; k < size; ++k)
      {
        cells->Connectivity.push_back(random() % 500);
      }
      cells->Offsets.push_back(static_cast<std::int64_t>(cells->Connectivity.size()));
    }
  }
  const std::vector<std::uint8_t> bytes = aoc::EncodeTopology(topology);
  AOC_CHECK(aoc::DecodeTopology({ bytes.data(), bytes.size() }) == topology);

  aoc::Topology empty;
  const std::vector<std::uint8_t> emptyBytes = aoc::EncodeTopology(empty);
  AOC_CHECK(aoc::DecodeTopology({ emptyBytes.data(), emptyBytes.size() }) == empty);

  // Every truncation either fails cleanly or yields a topology that passes validation.
  for (std::size_t cut = 0; cut < bytes.size(); cut += 7)
  {
    try
    {
      aoc::DecodeTopology({ bytes.data(), cut }).Validate();
    }
    catch (const aoc::CodecError&)
    {
    }
  }

  aoc::Topology broken = topology;
  broken.Polys.Connectivity[5] = 500;
  AOC_CHECK_THROWS(broken.Validate(), "polys", "point 500");
}

void TestAffineFit()
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double truth[12] = { 1.1, 0.05, -0.02, 0.1, -0.03, 0.95, 0.04, -0.2, 0.01, 0.02, 1.2, 0.3 };
  aoc::AffineMatrix expected;
  std::copy(truth, truth + 12, expected.Entries);

  std::vector<double> from, to;
  std::vector<std::uint32_t> ids;
  for (std::uint32_t i = 0; i < 50; ++i)
  {
    double p[3] = { unit(random), unit(random), unit(random) }, q[3];
    expected.Apply(p, q);
    from.insert(from.end(), p, p + 3);
    to.insert(to.end(), q, q + 3);
    ids.push_back(i);
  }
  const aoc::AffineMatrix fitted = aoc::FitAffine(from, to, ids, 0, ids.size());
  double worst = 0.0;
  for (int e = 0; e < 12; ++e)
  {
    worst = std::max(worst, std::fabs(fitted.Entries[e] - truth[e]));
  }
  AOC_CHECK_MSG(worst < 1e-9, "general position: worst entry error " + std::to_string(worst));

  // Coplanar vertices (z = 0.5): the normal matrix is singular, the eigen fallback must still
  // reproduce the motion of every vertex of the plane.
  for (std::size_t i = 0; i < from.size(); i += 3)
  {
    from[i + 2] = 0.5;
    expected.Apply(&from[i], &to[i]);
  }
  const aoc::AffineMatrix planar = aoc::FitAffine(from, to, ids, 0, ids.size());
  double residual = 0.0;
  for (std::size_t i = 0; i < from.size(); i += 3)
  {
    double q[3];
    planar.Apply(&from[i], q);
    for (int axis = 0; axis < 3; ++axis)
    {
      residual = std::max(residual, std::fabs(q[axis] - to[i + axis]));
    }
    AOC_CHECK(std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]));
  }
  AOC_CHECK_MSG(residual < 0.05, "coplanar: residual " + std::to_string(residual));
}

/// Encodes `frames` frames of the sphere, decoding each packet as it goes, and checks the
/// guarantee and the bit-exactness of the decoder on every vertex. Returns the total bytes.
std::size_t RoundTrip(const aoc::CodecParameters& parameters, int frames, double scale)
{
  const aoctest::SphereMesh sphere(24, 32);
  aoc::FrameEncoder encoder(parameters);
  aoc::FrameDecoder decoder(parameters);
  std::size_t bytes = 0;
  double worst = 0.0;
  bool identical = true;
  std::vector<float> previous;
  for (int f = 0; f < frames; ++f)
  {
    const std::vector<float> original = sphere.Frame(f, scale);
    const bool intra = parameters.KeyframeInterval > 0 && f % parameters.KeyframeInterval == 0;
    aoc::FrameStatistics statistics;
    const std::vector<std::uint8_t> packet =
      encoder.Encode(original.data(), sphere.Mesh, intra, &statistics);
    bytes += packet.size();
    AOC_CHECK(statistics.Intra == (f == 0 || intra));
    AOC_CHECK(aoc::FrameDecoder::IsIntraPacket(packet.data(), packet.size()) == statistics.Intra);
    const std::vector<float>& decoded = decoder.Decode(packet.data(), packet.size());
    identical = identical && decoded == encoder.Reconstruction();
    const double cube = aoctest::RootCubeEdgeOf(previous.empty() ? decoded : previous);
    worst = std::max(worst, aoctest::MaximumDistance(decoded, original.data()) / cube);
    previous = decoded;
  }
  AOC_CHECK_MSG(identical, "decoder output equals the encoder's reconstruction");
  AOC_CHECK_MSG(worst <= parameters.MaximumError * (1 + 1e-9),
    "worst error " + std::to_string(worst) + " vs ME " + std::to_string(parameters.MaximumError) +
      " at k=" + std::to_string(parameters.QuantizationBits));
  AOC_CHECK(decoder.CurrentTopology() == sphere.Mesh);
  return bytes;
}

void TestPaperModeGuarantee()
{
  aoc::CodecParameters parameters = PaperParameters();
  const std::size_t fine = RoundTrip(parameters, 30, 10.0);
  parameters.MaximumError = 0.05;
  const std::size_t coarse = RoundTrip(parameters, 30, 10.0);
  AOC_CHECK_MSG(coarse < fine, "a looser bound costs fewer bytes");

  // Too few bits for the grid to hold ME: the escape path keeps the guarantee.
  parameters.MaximumError = 0.001;
  parameters.QuantizationBits = 4;
  RoundTrip(parameters, 10, 10.0);
  // Extreme scales.
  parameters = PaperParameters();
  RoundTrip(parameters, 8, 1e-20);
  RoundTrip(parameters, 8, 1e20);
  // Keyframes.
  parameters.KeyframeInterval = 7;
  RoundTrip(parameters, 20, 10.0);
}

void TestIntraIsLosslessAndSelfContained()
{
  const aoctest::SphereMesh sphere(10, 12);
  const aoc::CodecParameters parameters = PaperParameters();
  aoc::FrameEncoder encoder(parameters);
  const std::vector<float> first = sphere.Frame(3);
  const std::vector<std::uint8_t> packet = encoder.Encode(first.data(), sphere.Mesh, true);
  aoc::FrameDecoder decoder(parameters);
  AOC_CHECK(decoder.Decode(packet.data(), packet.size()) == first);
  AOC_CHECK(decoder.CurrentTopology() == sphere.Mesh);
}

void TestErrors(aoc::CodingMode mode)
{
  const aoctest::SphereMesh sphere(6, 8);
  aoc::CodecParameters parameters;
  parameters.Mode = mode;
  aoc::FrameEncoder encoder(parameters);
  std::vector<float> frame = sphere.Frame(0);
  frame[3 * 17 + 1] = std::numeric_limits<float>::quiet_NaN();
  AOC_CHECK_THROWS(encoder.Encode(frame.data(), sphere.Mesh, false), "vertex 17", "y");
  frame[3 * 17 + 1] = std::numeric_limits<float>::infinity();
  AOC_CHECK_THROWS(encoder.Encode(frame.data(), sphere.Mesh, false), "vertex 17");

  encoder.Encode(sphere.Frame(0).data(), sphere.Mesh, false);
  const std::vector<float> next = sphere.Frame(1);
  const std::vector<std::uint8_t> predicted = encoder.Encode(next.data(), sphere.Mesh, false);
  aoc::FrameDecoder decoder(parameters);
  AOC_CHECK_THROWS(decoder.Decode(predicted.data(), predicted.size()), "no previous frame");
  const std::uint8_t unknown[] = { 'X', 1, 2 };
  AOC_CHECK_THROWS(decoder.Decode(unknown, sizeof(unknown)), "packet kind");
  AOC_CHECK_THROWS(decoder.Decode(unknown, 0), "empty packet");

  aoc::CodecParameters bad;
  bad.QuantizationBits = 40;
  AOC_CHECK_THROWS(aoc::FrameEncoder{ bad }, "QuantizationBits");
  bad = aoc::CodecParameters();
  bad.MaximumError = 5e-7; // below 1e-6 and not 0 (lossless)
  AOC_CHECK_THROWS(aoc::FrameEncoder{ bad }, "MaximumError");
}

void TestTopologyChangeStartsIntraFrame(aoc::CodingMode mode)
{
  const aoctest::SphereMesh small(6, 8), large(8, 10);
  aoc::CodecParameters parameters;
  parameters.Mode = mode;
  aoc::FrameEncoder encoder(parameters);
  aoc::FrameDecoder decoder(parameters);
  const std::vector<std::pair<const aoctest::SphereMesh*, int>> frames = {
    { &small, 0 }, { &small, 1 }, { &large, 2 }, { &large, 3 }, { &small, 4 }
  };
  for (const auto& [mesh, f] : frames)
  {
    const std::vector<float> positions = mesh->Frame(f);
    aoc::FrameStatistics statistics;
    const std::vector<std::uint8_t> packet =
      encoder.Encode(positions.data(), mesh->Mesh, false, &statistics);
    AOC_CHECK(statistics.Intra == (f == 0 || f == 2 || f == 4));
    AOC_CHECK(decoder.Decode(packet.data(), packet.size()) == encoder.Reconstruction());
    AOC_CHECK(decoder.CurrentTopology() == mesh->Mesh);
  }
}

} // namespace

int main()
{
  TestRangeCoderRoundTrip();
  TestTopologyRoundTrip();
  TestAffineFit();
  TestPaperModeGuarantee();
  TestIntraIsLosslessAndSelfContained();
  // Generic behaviour, the same in every mode.
  for (int mode = 0; mode < aoc::NumberOfCodingModes; ++mode)
  {
    TestErrors(static_cast<aoc::CodingMode>(mode));
    TestTopologyChangeStartsIntraFrame(static_cast<aoc::CodingMode>(mode));
  }
  return aoctest::Finish("TestPaperCodec");
}
