#include "SequenceFile.h"

#include <chrono>
#include <filesystem>

namespace aoc
{

bool IsScheduledKeyframe(const CodecParameters& parameters, std::size_t frame)
{
  return frame == 0 ||
    (parameters.KeyframeInterval > 0 &&
      frame % static_cast<std::size_t>(parameters.KeyframeInterval) == 0);
}

void OpenIntactFile(FileReader& reader, const std::string& path)
{
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
  {
    throw CodecError(path + ": cannot open: no such file");
  }
  reader.Open(path);
  if (!reader.Damage().empty())
  {
    throw CodecError(path + ": damaged file: " + reader.Damage());
  }
  if (reader.NumberOfFrames() == 0)
  {
    throw CodecError(path + ": the file holds no frames");
  }
}

double DecodeFile(FileReader& reader,
  const std::string& path,
  int threads,
  const std::function<void(std::size_t, const FrameDecoder&)>& visit)
{
  using Clock = std::chrono::steady_clock;
  CodecParameters parameters = reader.Parameters();
  parameters.Threads = threads;
  FrameDecoder decoder(parameters);
  double seconds = 0.0;
  for (std::size_t f = 0; f < reader.NumberOfFrames(); ++f)
  {
    const std::vector<std::uint8_t> packet = reader.ReadPacket(f);
    const Clock::time_point start = Clock::now();
    try
    {
      decoder.Decode(packet.data(), packet.size());
    }
    catch (const CodecError& error)
    {
      throw CodecError(path + ": frame " + std::to_string(f) + " (byte " +
        std::to_string(reader.Frame(f).Offset) + "): " + error.what());
    }
    seconds += std::chrono::duration<double>(Clock::now() - start).count();
    visit(f, decoder);
  }
  return seconds;
}

std::size_t CellCount(const Topology& topology)
{
  return topology.Verts.NumberOfCells() + topology.Lines.NumberOfCells() +
    topology.Polys.NumberOfCells() + topology.Strips.NumberOfCells() +
    topology.Cells.NumberOfCells();
}

} // namespace aoc
