// Still frames and still regions: in both modes a frame equal to the one before costs its packet's
// kind byte alone and decodes to the previous reconstruction bit for bit, also through an .aoc
// file, with the error bound held throughout; a repeated frame whose previous reconstruction
// misses its own (smaller) root cube's bound is coded, never kept; in predictive mode a part of
// the mesh that stops keeps its previous positions exactly while the rest moves on.
#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"
#include "AocCodecTestSupport.h"
#include "AocTestSupport.h"
#include "SyntheticSequences.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace
{

/// A still frame is a predicted packet of its kind byte alone (the container adds its record's
/// descriptor and checksum).
constexpr std::size_t StillFramePacketBytes = 1;

std::string Describe(const aoc::CodecParameters& parameters)
{
  return std::string(aoc::CodingModeName(parameters.Mode)) + " mode, ME " +
    std::to_string(parameters.MaximumError) + ", keyframes every " +
    std::to_string(parameters.KeyframeInterval);
}

void TestRepeatedFramesOfAStruckSheet()
{
  const aoctest::StruckSheet sheet(33);
  std::vector<std::vector<float>> frames;
  for (int f = 0; f < aoctest::StruckSheet::NumberOfFrames(); ++f)
  {
    frames.push_back(sheet.Frame(f));
    AOC_CHECK(aoctest::StruckSheet::RepeatsPrevious(f) == (f > 0 && frames[f] == frames[f - 1]));
  }
  for (int mode = 0; mode < aoc::NumberOfCodingModes; ++mode)
  {
    for (double maximumError : { 0.01, 0.001 })
    {
      for (int keyframeInterval : { 0, 9 })
      {
        const aoc::CodecParameters parameters = aoctest::CodecSettings(
          static_cast<aoc::CodingMode>(mode), maximumError, keyframeInterval);
        const std::string label = "struck sheet, " + Describe(parameters);
        const std::string broken = aoctest::VerifyRoundTrip(parameters, frames, { sheet.Mesh });
        AOC_CHECK_MSG(broken.empty(), label + ": " + broken);

        const aoctest::EncodedSequence encoded =
          aoctest::EncodeSequence(parameters, frames, { sheet.Mesh });
        aoctest::ScratchFolder scratch("still");
        const aoctest::DecodedFile decoded =
          aoctest::WriteAndDecodeAll(scratch / "sheet.aoc", parameters, encoded);
        AOC_CHECK_MSG(decoded.RefusedPackets == 0, label);

        std::size_t stillFrames = 0, stillBytes = 0, movingBytes = 0;
        for (std::size_t f = 0; f < frames.size(); ++f)
        {
          const std::string frame = label + ", frame " + std::to_string(f);
          AOC_CHECK_MSG(
            decoded.Frames[f] && aoctest::SameBits(*decoded.Frames[f], encoded.Reconstructions[f]),
            frame + ": the file decodes to another reconstruction than the encoder's");
          const std::size_t bytes = encoded.Packets[f].size();
          if (!aoctest::StruckSheet::RepeatsPrevious(static_cast<int>(f)) || encoded.Intra[f])
          {
            movingBytes += bytes;
            continue;
          }
          ++stillFrames;
          stillBytes += bytes;
          AOC_CHECK_MSG(bytes <= StillFramePacketBytes,
            frame + " repeats the frame before it but costs " + std::to_string(bytes) + " bytes");
          AOC_CHECK_MSG(decoded.Frames[f] && decoded.Frames[f - 1] &&
              aoctest::SameBits(*decoded.Frames[f], *decoded.Frames[f - 1]),
            frame + " repeats the frame before it but decodes to other positions");
        }
        std::cout << label << ": " << stillFrames << " still frames, "
                  << static_cast<double>(stillBytes) / static_cast<double>(stillFrames)
                  << " packet bytes each; the other " << frames.size() - stillFrames << " frames "
                  << movingBytes << " bytes\n";
      }
    }
  }
}

/// Frame 1 shrinks the sphere and jitters its vertices by nearly frame 0's bound; frame 2 repeats
/// frame 1, but it is held to the smaller root cube of frame 1's reconstruction, which that
/// reconstruction misses: the encoder must code frame 2 rather than keep frame 1.
void TestRepeatHeldToAShrunkRootCubeIsCoded()
{
  const aoctest::SphereMesh sphere(16, 24);
  constexpr double maximumError = 0.01;
  const std::vector<float> first = sphere.Frame(0);
  const double firstBound = maximumError * aoctest::RootCubeEdgeOf(first);
  std::vector<float> shrunk = first;
  for (std::size_t i = 0; i < shrunk.size(); ++i)
  {
    const double jitter = 0.5 * std::sin(12.9898 * static_cast<double>(i) + 78.233);
    shrunk[i] = static_cast<float>(0.5 * first[i] + 0.9 * firstBound * jitter);
  }
  const std::vector<std::vector<float>> frames = { first, shrunk, shrunk, shrunk };
  for (int mode = 0; mode < aoc::NumberOfCodingModes; ++mode)
  {
    const aoc::CodecParameters parameters =
      aoctest::CodecSettings(static_cast<aoc::CodingMode>(mode), maximumError, 0);
    const std::string label = "shrinking sphere, " + Describe(parameters);
    const aoctest::EncodedSequence encoded =
      aoctest::EncodeSequence(parameters, frames, { sphere.Mesh });
    const std::vector<float>& previous = encoded.Reconstructions[1];
    const double bound = maximumError * aoctest::RootCubeEdgeOf(previous);
    AOC_CHECK_MSG(aoctest::MaximumDistance(previous, frames[2].data()) > bound,
      label + ": frame 1's reconstruction holds frame 2, so the case is not tested");
    AOC_CHECK_MSG(encoded.Packets[2].size() > StillFramePacketBytes,
      label + ": frame 2 was kept although frame 1's reconstruction misses its bound");
    const std::string broken = aoctest::VerifyRoundTrip(parameters, frames, { sphere.Mesh });
    AOC_CHECK_MSG(broken.empty(), label + ": " + broken);
  }
}

/// Two sheets, separate components (so no cluster holds vertices of both): the large one, which
/// spans the root cube, rises for a few frames and then stops; the small one above it ripples
/// throughout. From the frame the large sheet stops on, its clusters keep their previous
/// positions instead of their motion: every one of its vertices decodes bit for bit as in the
/// frame before, so none is corrected.
void TestStoppedPartKeepsItsPositions()
{
  constexpr int largeSide = 31, smallSide = 9, stopFrame = 6, numberOfFrames = 16;
  constexpr std::size_t largePoints = largeSide * largeSide;
  const aoctest::StruckSheet large(largeSide, 20.0), small(smallSide, 5.0);
  aoc::Topology mesh = large.Mesh;
  mesh.NumberOfPoints += small.Mesh.NumberOfPoints;
  for (std::size_t k = 1; k < small.Mesh.Polys.Offsets.size(); ++k)
  {
    mesh.Polys.Offsets.push_back(static_cast<std::int64_t>(large.Mesh.Polys.Connectivity.size()) +
      small.Mesh.Polys.Offsets[k]);
  }
  for (std::int64_t id : small.Mesh.Polys.Connectivity)
  {
    mesh.Polys.Connectivity.push_back(id + static_cast<std::int64_t>(largePoints));
  }

  std::vector<std::vector<float>> frames;
  for (int f = 0; f < numberOfFrames; ++f)
  {
    std::vector<float> positions = large.Frame(0);
    const std::vector<float> top = small.Frame(0);
    positions.insert(positions.end(), top.begin(), top.end());
    const int largeTime = std::min(f, stopFrame - 1);
    for (std::size_t i = 0; i < positions.size() / 3; ++i)
    {
      const double x = positions[3 * i], y = positions[3 * i + 1];
      const double z = i < largePoints
        ? 0.3 * std::sin(0.3 * x) * std::sin(0.2 * y) + 0.6 * largeTime
        : 6.0 + std::sin(0.5 * x + 0.7 * f);
      positions[3 * i + 2] = static_cast<float>(z);
    }
    frames.push_back(positions);
  }

  const aoc::CodecParameters parameters =
    aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01, 0);
  const std::string broken = aoctest::VerifyRoundTrip(parameters, frames, { mesh });
  AOC_CHECK_MSG(broken.empty(), "stopping sheet: " + broken);
  const aoctest::EncodedSequence encoded = aoctest::EncodeSequence(parameters, frames, { mesh });
  for (int f = stopFrame; f < numberOfFrames; ++f)
  {
    const std::vector<float>& now = encoded.Reconstructions[f];
    const std::vector<float>& before = encoded.Reconstructions[f - 1];
    std::size_t moved = 0;
    for (std::size_t i = 0; i < largePoints; ++i)
    {
      moved += std::memcmp(&now[3 * i], &before[3 * i], 3 * sizeof(float)) == 0 ? 0 : 1;
    }
    AOC_CHECK_MSG(moved == 0,
      "stopping sheet, frame " + std::to_string(f) + ": " + std::to_string(moved) +
        " vertices of the stopped sheet moved");
    std::cout << "stopping sheet, frame " << f << ": " << encoded.Packets[f].size()
              << " packet bytes, " << encoded.Statistics[f].DirectVertices
              << " corrected vertices\n";
  }
}

} // namespace

int main()
{
  TestRepeatedFramesOfAStruckSheet();
  TestRepeatHeldToAShrunkRootCubeIsCoded();
  TestStoppedPartKeepsItsPositions();
  return aoctest::Finish("TestStillFrames");
}
