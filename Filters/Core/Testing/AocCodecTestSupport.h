// Helpers shared by the codec robustness tests: encode a sequence once, remembering exactly what a
// decoder must rebuild, and decode a (possibly damaged) .aoc file the way a reader does.
#ifndef AocCodecTestSupport_h
#define AocCodecTestSupport_h

#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"

#include "SyntheticSequences.h"
#include <algorithm> // SyntheticSequences.h needs it and does not include it

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace aoctest
{

/// Parameters of `mode` at `maximumError`, the other settings at their defaults.
inline aoc::CodecParameters CodecSettings(aoc::CodingMode mode,
  double maximumError,
  int keyframeInterval = 0)
{
  aoc::CodecParameters parameters;
  parameters.Mode = mode;
  parameters.MaximumError = maximumError;
  parameters.KeyframeInterval = keyframeInterval;
  return parameters;
}

struct EncodedSequence
{
  std::vector<std::vector<std::uint8_t>> Packets;
  std::vector<bool> Intra;
  std::vector<std::vector<float>> Reconstructions;
  std::vector<aoc::Topology> Topologies;
  std::vector<aoc::FrameStatistics> Statistics;
};

/// Encodes frames[i] (with topologies[i], or topologies[0] if only one is given, and
/// attributes[i] if any are given), marking every keyframeInterval-th frame intra as the VTK
/// encoder does.
inline EncodedSequence EncodeSequence(const aoc::CodecParameters& parameters,
  const std::vector<std::vector<float>>& frames,
  const std::vector<aoc::Topology>& topologies,
  const std::vector<aoc::AttributeSet>& attributes = {})
{
  const aoc::AttributeSet none;
  EncodedSequence encoded;
  aoc::FrameEncoder encoder(parameters);
  for (std::size_t f = 0; f < frames.size(); ++f)
  {
    const aoc::Topology& topology = topologies.size() == 1 ? topologies[0] : topologies[f];
    const bool keyframe = parameters.KeyframeInterval > 0 &&
      f % static_cast<std::size_t>(parameters.KeyframeInterval) == 0;
    aoc::FrameStatistics statistics;
    encoded.Packets.push_back(encoder.Encode(frames[f].data(),
      topology,
      attributes.empty() ? none : attributes[f],
      keyframe,
      &statistics));
    encoded.Intra.push_back(statistics.Intra);
    encoded.Reconstructions.push_back(encoder.Reconstruction());
    encoded.Topologies.push_back(encoder.CurrentTopology());
    encoded.Statistics.push_back(statistics);
  }
  return encoded;
}

inline bool SameBits(const std::vector<float>& a, const std::vector<float>& b)
{
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), 4 * a.size()) == 0);
}

/// Encodes a sequence and decodes its packets. Returns what broke (empty if nothing did) among the
/// codec's promises: the decoder rebuilds the encoder's reconstruction bit for bit and each
/// frame's topology; keyframes and topology changes are intra coded; every vertex of a predicted
/// frame is within ME x the previous decoded frame's root cube edge, of an intra frame within ME x
/// its own. `worstRatio` (if given) receives the largest error / allowed error seen.
inline std::string VerifyRoundTrip(const aoc::CodecParameters& parameters,
  const std::vector<std::vector<float>>& frames,
  const std::vector<aoc::Topology>& topologies,
  double* worstRatio = nullptr)
{
  const EncodedSequence encoded = EncodeSequence(parameters, frames, topologies);
  aoc::FrameDecoder decoder(parameters);
  for (std::size_t f = 0; f < frames.size(); ++f)
  {
    const std::string frame = "frame " + std::to_string(f) + ": ";
    const aoc::Topology& topology = topologies.size() == 1 ? topologies[0] : topologies[f];
    const std::vector<std::uint8_t>& packet = encoded.Packets[f];
    const std::vector<float> decoded = decoder.Decode(packet.data(), packet.size());
    if (!SameBits(decoded, encoded.Reconstructions[f]))
    {
      return frame + "the decoder's output differs from the encoder's reconstruction";
    }
    if (decoder.CurrentTopology() != topology || encoded.Topologies[f] != topology)
    {
      return frame + "the decoded topology differs from the input's";
    }
    const int interval = parameters.KeyframeInterval;
    const bool mustBeIntra = f == 0 ||
      (interval > 0 && f % static_cast<std::size_t>(interval) == 0) ||
      topology != (topologies.size() == 1 ? topologies[0] : topologies[f - 1]);
    if (mustBeIntra && !encoded.Intra[f])
    {
      return frame + "a keyframe or topology change was not intra coded";
    }
    if (encoded.Intra[f] != aoc::FrameDecoder::IsIntraPacket(packet.data(), packet.size()))
    {
      return frame + "the statistics and the packet disagree about intra coding";
    }
    const double edge = RootCubeEdgeOf(encoded.Intra[f] ? decoded : encoded.Reconstructions[f - 1]);
    const double allowed = parameters.MaximumError * edge;
    const double error = MaximumDistance(decoded, frames[f].data());
    if (worstRatio)
    {
      const double ratio = allowed > 0 ? error / allowed : (error > 0 ? INFINITY : 0.0);
      *worstRatio = std::max(*worstRatio, ratio);
    }
    if (!(error <= allowed))
    {
      return frame + "vertex error " + std::to_string(error) +
        " exceeds ME x edge = " + std::to_string(allowed);
    }
  }
  return std::string();
}

inline void WriteSequence(const std::string& path,
  const aoc::CodecParameters& parameters,
  const EncodedSequence& encoded)
{
  aoc::FileWriter writer;
  writer.Open(path, parameters);
  for (std::size_t f = 0; f < encoded.Packets.size(); ++f)
  {
    writer.WriteFrame(0.25 * static_cast<double>(f), encoded.Packets[f], encoded.Intra[f]);
  }
  writer.Commit();
}

/// What a reader gets from an opened file: each frame decoded, or nothing if its packet (or one
/// it depends on) was refused. After a refused frame, decoding resumes at the next keyframe.
struct DecodedFile
{
  std::vector<std::optional<std::vector<float>>> Frames;
  std::vector<aoc::Topology> Topologies;
  std::size_t RefusedPackets = 0;
  /// The codec parameters the file's header declares.
  aoc::CodecParameters Parameters;
};

inline DecodedFile DecodeAll(aoc::FileReader& reader)
{
  DecodedFile decoded;
  decoded.Parameters = reader.Parameters();
  aoc::FrameDecoder decoder(reader.Parameters());
  bool usable = false;
  for (std::size_t f = 0; f < reader.NumberOfFrames(); ++f)
  {
    decoded.Frames.emplace_back();
    decoded.Topologies.emplace_back();
    if (!usable && !reader.Frame(f).Intra)
    {
      continue;
    }
    try
    {
      const std::vector<std::uint8_t> packet = reader.ReadPacket(f);
      decoded.Frames.back() = decoder.Decode(packet.data(), packet.size());
      decoded.Topologies.back() = decoder.CurrentTopology();
      usable = true;
    }
    catch (const aoc::CodecError&)
    {
      ++decoded.RefusedPackets;
      decoder.Reset();
      usable = false;
    }
  }
  return decoded;
}

/// Writes `encoded` to an .aoc file at `path` and decodes it back as a reader does.
inline DecodedFile WriteAndDecodeAll(const std::string& path,
  const aoc::CodecParameters& parameters,
  const EncodedSequence& encoded)
{
  WriteSequence(path, parameters, encoded);
  aoc::FileReader reader;
  reader.Open(path);
  return DecodeAll(reader);
}

} // namespace aoctest

#endif
