// Unit tests of the predictive coding mode: the error bound on every decoded vertex, decoding
// bit-identical to the encoder, degenerate inputs, refusal of a wrong reference or a truncated
// packet, and (when the shared data are present) Chicken at ME 1%.
#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"
#include "AocCodecTestSupport.h"
#include "AocTestSupport.h"
#include "ModeCoder.h"
#include "NpzArchive.h"
#include "SyntheticSequences.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace
{

/// Encodes, writes, reads back and decodes `frames`; checks that the decoder rebuilds the
/// encoder's reconstruction bit for bit and that every vertex is within the bound (against the
/// decoded previous frame's root cube, an intra frame against its own). Returns the file size.
std::uintmax_t CheckRoundTrip(const aoc::CodecParameters& parameters,
  const std::vector<std::vector<float>>& frames,
  const aoc::Topology& topology,
  const std::string& label)
{
  const aoctest::EncodedSequence encoded =
    aoctest::EncodeSequence(parameters, frames, { topology });
  aoctest::ScratchFolder scratch("predictive");
  const std::string path = scratch / "sequence.aoc";
  const aoctest::DecodedFile decoded = aoctest::WriteAndDecodeAll(path, parameters, encoded);
  AOC_CHECK_MSG(decoded.RefusedPackets == 0, label);

  double worstRatio = 0.0;
  bool identical = true;
  for (std::size_t f = 0; f < frames.size() && decoded.Frames[f]; ++f)
  {
    const std::vector<float>& frame = *decoded.Frames[f];
    identical = identical && frame == encoded.Reconstructions[f];
    const std::vector<float>& reference = encoded.Intra[f] ? frame : *decoded.Frames[f - 1];
    const double bound = parameters.MaximumError * aoctest::RootCubeEdgeOf(reference);
    const double distance = aoctest::MaximumDistance(frame, frames[f].data());
    AOC_CHECK_MSG(distance <= bound,
      label + ": frame " + std::to_string(f) + " is " + std::to_string(distance) +
        " from the original, bound " + std::to_string(bound));
    worstRatio = std::max(worstRatio, bound > 0.0 ? distance / bound : 0.0);
  }
  AOC_CHECK_MSG(identical, label + ": decoded frames differ from the encoder's reconstruction");
  const std::uintmax_t bytes = std::filesystem::file_size(path);
  std::cout << label << ": " << frames.size() << " frames, " << bytes << " bytes, ratio "
            << 12.0 * frames.size() * topology.NumberOfPoints / static_cast<double>(bytes)
            << ", worst error / bound " << worstRatio << "\n";
  return bytes;
}

void TestSyntheticSequence()
{
  const aoctest::SphereMesh sphere(24, 32);
  std::vector<std::vector<float>> frames;
  for (int f = 0; f < 60; ++f)
  {
    frames.push_back(sphere.Frame(f));
  }
  for (double maximumError : { 0.002, 0.01, 0.05 })
  {
    for (int keyframeInterval : { 0, 17 })
    {
      const std::string label = "sphere ME " + std::to_string(maximumError) + " keyframes every " +
        std::to_string(keyframeInterval);
      const std::uintmax_t predictive = CheckRoundTrip(
        aoctest::CodecSettings(aoc::CodingMode::Predictive, maximumError, keyframeInterval),
        frames,
        sphere.Mesh,
        label);
      aoc::CodecParameters paper =
        aoctest::CodecSettings(aoc::CodingMode::Predictive, maximumError, keyframeInterval);
      paper.Mode = aoc::CodingMode::Paper;
      const std::uintmax_t paperBytes =
        CheckRoundTrip(paper, frames, sphere.Mesh, label + " (paper)");
      AOC_CHECK_MSG(predictive < paperBytes, label + ": predictive mode is not smaller than paper");
    }
  }
}

/// Coincident points (a zero root cube, hence a zero bound) and a topology without cells: the
/// coder must fall back to exact floats and spatial clusters, never break the bound.
void TestDegenerateInputs()
{
  aoc::Topology cloud;
  cloud.NumberOfPoints = 50;
  std::vector<std::vector<float>> still(5, std::vector<float>(150, 3.25f));
  CheckRoundTrip(
    aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01), still, cloud, "coincident points");

  std::vector<std::vector<float>> drifting;
  for (int f = 0; f < 8; ++f)
  {
    std::vector<float> positions;
    for (int i = 0; i < 50; ++i)
    {
      positions.insert(positions.end(),
        { 0.1f * i + 0.01f * f * f, std::sin(0.3f * i + 0.2f * f), 1e6f + 0.5f * i });
    }
    drifting.push_back(positions);
  }
  CheckRoundTrip(aoctest::CodecSettings(aoc::CodingMode::Predictive, 1e-6),
    drifting,
    cloud,
    "point cloud far from the origin");
}

void TestRefusesWrongReferenceAndTruncation()
{
  const aoctest::SphereMesh sphere(12, 16);
  const aoc::CodecParameters parameters = aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01);
  const std::unique_ptr<aoc::ModeCoder> encoder = aoc::ModeCoder::Create(parameters);
  std::vector<float> reconstruction;
  aoc::FrameStatistics statistics;
  const std::vector<float> first = sphere.Frame(0), second = sphere.Frame(1);
  const std::vector<std::uint8_t> intra =
    encoder->EncodeIntra(first.data(), sphere.Mesh, reconstruction, statistics);
  const std::vector<std::uint8_t> predicted =
    encoder->EncodePredicted(second.data(), reconstruction, statistics);

  // The coders keep a checksum of their reference, not a copy: a change anywhere in the frame,
  // an exchange of two coordinates too, is still refused, on either side.
  const std::vector<float> third = sphere.Frame(2);
  for (const std::size_t changed : { std::size_t{ 0 }, reconstruction.size() - 1 })
  {
    std::vector<float> wrongReference = reconstruction;
    wrongReference[changed] += 1.0f;
    AOC_CHECK_THROWS(encoder->EncodePredicted(third.data(), wrongReference, statistics),
      "the reference is not the frame this encoder coded last");
  }
  std::vector<float> exchanged = reconstruction;
  std::swap(exchanged[1], exchanged[5]);
  AOC_CHECK_THROWS(encoder->EncodePredicted(third.data(), exchanged, statistics),
    "the reference is not the frame this encoder coded last");

  const std::unique_ptr<aoc::ModeCoder> decoder = aoc::ModeCoder::Create(parameters);
  std::vector<float> decoded;
  decoder->DecodeIntra({ intra.data(), intra.size() }, sphere.Mesh, decoded);
  for (const std::size_t changed : { std::size_t{ 0 }, decoded.size() - 1 })
  {
    std::vector<float> wrongReference = decoded;
    wrongReference[changed] += 1.0f;
    AOC_CHECK_THROWS(
      decoder->DecodePredicted({ predicted.data(), predicted.size() }, wrongReference),
      "must follow the frame this decoder decoded last");
  }
  AOC_CHECK_THROWS(
    decoder->DecodePredicted({ predicted.data(), predicted.size() / 2 }, decoded), "truncated");
  // A refused packet leaves the decoder on its last good frame: the intact packet still decodes.
  decoder->DecodePredicted({ predicted.data(), predicted.size() }, decoded);
  AOC_CHECK(decoded == reconstruction);
}

/// From its second predicted frame on, a decoder brings its working copy of the models back to
/// the sequence's by copying only the residual classes the frames before touched: packets refused
/// half way, whose residuals had adapted that copy, leave every later frame (several vertex
/// blocks, residuals at a tight bound) decoding as the encoder coded it.
void TestRefusedPacketsLaterInThePeriod()
{
  const aoctest::SphereMesh sphere(64, 96);
  const aoc::CodecParameters parameters = aoctest::CodecSettings(aoc::CodingMode::Predictive, 1e-4);
  const std::unique_ptr<aoc::ModeCoder> encoder = aoc::ModeCoder::Create(parameters);
  std::vector<float> reconstruction;
  aoc::FrameStatistics statistics;
  const std::vector<float> first = sphere.Frame(0);
  const std::vector<std::uint8_t> intra =
    encoder->EncodeIntra(first.data(), sphere.Mesh, reconstruction, statistics);
  std::vector<std::vector<std::uint8_t>> packets;
  std::vector<std::vector<float>> reconstructions;
  for (int f = 1; f < 10; ++f)
  {
    const std::vector<float> frame = sphere.Frame(f);
    packets.push_back(encoder->EncodePredicted(frame.data(), reconstruction, statistics));
    reconstructions.push_back(reconstruction);
  }
  const std::unique_ptr<aoc::ModeCoder> decoder = aoc::ModeCoder::Create(parameters);
  std::vector<float> decoded;
  decoder->DecodeIntra({ intra.data(), intra.size() }, sphere.Mesh, decoded);
  for (std::size_t f = 0; f < packets.size(); ++f)
  {
    const std::vector<std::uint8_t>& packet = packets[f];
    if (f % 3 == 2)
    {
      AOC_CHECK_THROWS(
        decoder->DecodePredicted({ packet.data(), 3 * packet.size() / 4 }, decoded), "truncated");
    }
    decoder->DecodePredicted({ packet.data(), packet.size() }, decoded);
    AOC_CHECK_MSG(aoctest::SameBits(decoded, reconstructions[f]),
      "predicted frame " + std::to_string(f + 1) + " decodes differently");
  }
}

/// Threads share a frame's vertex blocks, never its bits: packets and decodes must be identical
/// whatever the thread count, on a mesh large enough for several blocks.
void TestThreadCountDoesNotChangeBytes()
{
  const aoctest::SphereMesh sphere(64, 96);
  std::vector<std::vector<float>> frames;
  for (int f = 0; f < 24; ++f)
  {
    frames.push_back(sphere.Frame(f));
  }
  for (double maximumError : { 0.002, 0.01, 0.05 })
  {
    const std::string label = "sphere of " + std::to_string(sphere.Mesh.NumberOfPoints) +
      " points, ME " + std::to_string(maximumError);
    aoc::CodecParameters single =
      aoctest::CodecSettings(aoc::CodingMode::Predictive, maximumError, 10);
    single.Threads = 1;
    const aoctest::EncodedSequence reference =
      aoctest::EncodeSequence(single, frames, { sphere.Mesh });
    AOC_CHECK_MSG(aoctest::VerifyRoundTrip(single, frames, { sphere.Mesh }).empty(), label);
    for (int threads : { 2, 3, 0 })
    {
      aoc::CodecParameters parameters = single;
      parameters.Threads = threads;
      const std::string run = label + ", " + std::to_string(threads) + " threads";
      const aoctest::EncodedSequence encoded =
        aoctest::EncodeSequence(parameters, frames, { sphere.Mesh });
      AOC_CHECK_MSG(encoded.Packets == reference.Packets, run + ": packets differ from 1 thread's");
      aoc::FrameDecoder decoder(parameters);
      for (std::size_t f = 0; f < frames.size(); ++f)
      {
        const std::vector<std::uint8_t>& packet = reference.Packets[f];
        AOC_CHECK_MSG(aoctest::SameBits(
                        decoder.Decode(packet.data(), packet.size()), reference.Reconstructions[f]),
          run + ": frame " + std::to_string(f) + " decodes differently");
      }
    }
  }
}

/// From 65,536 vertices on the encoder measures each vertex's error on two threads: the same
/// per-vertex errors and the same largest as on one. An encoder that keeps no per-vertex errors
/// measures the same largest, and codes the same bytes.
void TestErrorMeasureDoesNotDependOnThreads()
{
  const aoctest::SphereMesh sphere(300, 250);
  AOC_CHECK(sphere.Mesh.NumberOfPoints >= 65536);
  aoc::CodecParameters single = aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01, 10);
  single.Threads = 1;
  aoc::CodecParameters two = single;
  two.Threads = 2;
  aoc::FrameEncoder oneThread(single), twoThreads(two), largestOnly(two);
  largestOnly.SetKeepsVertexErrors(false);
  for (int f = 0; f < 3; ++f)
  {
    const std::vector<float> frame = sphere.Frame(f);
    aoc::FrameStatistics one, both, largest;
    const std::vector<std::uint8_t> packet =
      oneThread.Encode(frame.data(), sphere.Mesh, f == 0, &one);
    twoThreads.Encode(frame.data(), sphere.Mesh, f == 0, &both);
    const std::string label = "frame " + std::to_string(f);
    AOC_CHECK_MSG(oneThread.ReconstructionError().size() == sphere.Mesh.NumberOfPoints, label);
    AOC_CHECK_MSG(
      aoctest::SameBits(oneThread.ReconstructionError(), twoThreads.ReconstructionError()), label);
    AOC_CHECK_MSG(one.MaxError == both.MaxError && one.MaxError > 0.0 && one.MaxError <= 0.01,
      label + ": " + std::to_string(one.MaxError) + " and " + std::to_string(both.MaxError));
    AOC_CHECK_MSG(largestOnly.Encode(frame.data(), sphere.Mesh, f == 0, &largest) == packet, label);
    AOC_CHECK_MSG(largestOnly.ReconstructionError().empty(), label);
    AOC_CHECK_MSG(largest.MaxError == one.MaxError,
      label + ": " + std::to_string(largest.MaxError) + " without per-vertex errors, " +
        std::to_string(one.MaxError) + " with them");
  }
}

/// The clusters' motion costs ~ K per frame and the corrections it leaves ~ N / K, so the cluster
/// count grows with the square root of the mesh size beyond the 10,000 vertices its scale was
/// measured on (48 at ME 1%), and shrinks at larger bounds: a constant count gave a
/// 1,000,000-vertex mesh clusters of 20,000 vertices. Lossless frames correct every vertex, and
/// keep 48.
void TestClusterCountFollowsMeshSize()
{
  struct Expected
  {
    int Rings, Segments;
    double MaximumError;
    std::size_t Clusters;
  };
  for (const Expected& expected : { Expected{ 100, 100, 0.01, 48 },
         Expected{ 200, 200, 0.01, 96 },
         Expected{ 200, 200, 0.05, 48 },
         Expected{ 200, 200, 0.0, 48 },
         Expected{ 400, 250, 0.01, 152 } })
  {
    const aoctest::SphereMesh sphere(expected.Rings, expected.Segments);
    const std::unique_ptr<aoc::ModeCoder> encoder = aoc::ModeCoder::Create(
      aoctest::CodecSettings(aoc::CodingMode::Predictive, expected.MaximumError));
    std::vector<float> reconstruction;
    aoc::FrameStatistics statistics;
    const std::vector<float> first = sphere.Frame(0);
    encoder->EncodeIntra(first.data(), sphere.Mesh, reconstruction, statistics);
    AOC_CHECK_MSG(statistics.OctreeNodes == expected.Clusters,
      "sphere of " + std::to_string(sphere.Mesh.NumberOfPoints) + " points at ME " +
        std::to_string(expected.MaximumError) + ": " + std::to_string(statistics.OctreeNodes) +
        " clusters, expected " + std::to_string(expected.Clusters));
  }
}

void TestChickenAtOnePercent(const std::filesystem::path& folder)
{
  const std::filesystem::path path = folder / "chicken_crossing" / "chicken_crossing.npz";
  if (!std::filesystem::exists(path))
  {
    std::cout << "skipping Chicken at ME 1%: " << path << " is absent\n";
    return;
  }
  aoctree::NpzReader archive(path.string());
  aoctree::NpyHeader facesHeader;
  const std::vector<std::int64_t> faces = archive.ReadIntegerArray("faces", &facesHeader);
  aoc::Topology topology;
  for (std::size_t c = 0; c < faces.size() / 3; ++c)
  {
    topology.Polys.Connectivity.insert(
      topology.Polys.Connectivity.end(), faces.begin() + 3 * c, faces.begin() + 3 * c + 3);
    topology.Polys.Offsets.push_back(static_cast<std::int64_t>(3 * (c + 1)));
  }
  const aoctree::NpyHeader header = archive.OpenArray("positions");
  const std::size_t numberOfFrames = header.Shape[0], numberOfPoints = header.Shape[1];
  topology.NumberOfPoints = numberOfPoints;
  std::vector<std::vector<float>> frames(numberOfFrames, std::vector<float>(3 * numberOfPoints));
  for (std::vector<float>& frame : frames)
  {
    archive.Read(frame.data(), frame.size() * sizeof(float));
  }
  CheckRoundTrip(
    aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01), frames, topology, "Chicken ME 1%");
}

} // namespace

int main(int argc, char** argv)
{
  AOC_CHECK_MSG(aoc::CodecParameters().Mode == aoc::CodingMode::Predictive,
    "predictive is the default coding mode");
  TestSyntheticSequence();
  TestDegenerateInputs();
  TestRefusesWrongReferenceAndTruncation();
  TestRefusedPacketsLaterInThePeriod();
  TestThreadCountDoesNotChangeBytes();
  TestErrorMeasureDoesNotDependOnThreads();
  TestClusterCountFollowsMeshSize();
  TestChickenAtOnePercent(aoctest::SharedDataFolder(argc, argv));
  return aoctest::Finish("TestPredictiveMode");
}
