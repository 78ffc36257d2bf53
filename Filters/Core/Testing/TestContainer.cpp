// The .aoc container on its own, with synthetic packets: exact round trip, checksums, recovery
// from truncation and corruption, version rules and the writer's never-harm-the-target promise.
#include "AffineOctreeContainer.h"
#include "AocTestSupport.h"

#include <csignal>
#include <cstring>
#include <random>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{

/// The header's size in this format version (FORMAT.md), where record 0 starts.
constexpr std::uint64_t HeaderBytes = 44;

struct SyntheticFrame
{
  double Time;
  std::vector<std::uint8_t> Packet;
  bool Intra;
};

std::vector<SyntheticFrame> MakeFrames()
{
  std::mt19937 random(20240611);
  const std::size_t sizes[] = { 37, 0, 1, 300, 8, 1000, 64 };
  // Regular steps (frames 1-3, 6) are stored implicitly, the jumps (frames 4, 5) explicitly.
  const double times[] = { 0.0, 1.0, 2.0, 3.0, 10.0, 10.5, 11.0 };
  const bool intra[] = { true, false, false, true, false, false, true };
  std::vector<SyntheticFrame> frames;
  for (std::size_t i = 0; i < std::size(sizes); ++i)
  {
    // A kind byte ('I' or 'P', which the container does not store), then `sizes[i]` bytes.
    std::vector<std::uint8_t> packet(1 + sizes[i]);
    packet[0] = intra[i] ? 'I' : 'P';
    for (std::size_t k = 1; k < packet.size(); ++k)
    {
      packet[k] = static_cast<std::uint8_t>(random());
    }
    frames.push_back({ times[i], packet, intra[i] });
  }
  return frames;
}

aoc::CodecParameters MakeParameters()
{
  aoc::CodecParameters parameters;
  parameters.MaximumError = 0.0125;
  parameters.QuantizationBits = 12;
  parameters.KeyframeInterval = 3;
  // Not the default mode, so that reading it back shows the header really carries it.
  parameters.Mode = aoc::CodingMode::Paper;
  return parameters;
}

void WriteFile(const std::string& path, const std::vector<SyntheticFrame>& frames)
{
  aoc::FileWriter writer;
  writer.Open(path, MakeParameters());
  for (const SyntheticFrame& frame : frames)
  {
    writer.WriteFrame(frame.Time, frame.Packet, frame.Intra);
  }
  writer.Commit();
}

/// Where each record starts, and last where the keyframe index starts, by FORMAT.md's rules alone.
std::vector<std::uint64_t> RecordOffsets(const std::vector<SyntheticFrame>& frames)
{
  std::vector<std::uint64_t> offsets{ HeaderBytes };
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    const double predicted = i == 0 ? -1.0
      : i == 1                      ? frames[0].Time + 1.0
                                    : 2.0 * frames[i - 1].Time - frames[i - 2].Time;
    const bool explicitTime = i == 0 || predicted != frames[i].Time;
    std::uint64_t descriptor =
      ((frames[i].Packet.size() - 1) << 2) | (explicitTime ? 2u : 0u) | (frames[i].Intra ? 1u : 0u);
    std::uint64_t varintBytes = 1;
    for (; descriptor >= 0x80; descriptor >>= 7)
    {
      ++varintBytes;
    }
    offsets.push_back(
      offsets.back() + varintBytes + (explicitTime ? 8 : 0) + frames[i].Packet.size() - 1 + 4);
  }
  return offsets;
}

void PutVarint(std::vector<std::uint8_t>& out, std::uint64_t value)
{
  for (; value >= 0x80; value >>= 7)
  {
    out.push_back(static_cast<std::uint8_t>(value | 0x80));
  }
  out.push_back(static_cast<std::uint8_t>(value));
}

std::uint32_t LoadU32(const std::vector<std::uint8_t>& bytes, std::size_t offset)
{
  return std::uint32_t(bytes[offset]) | (std::uint32_t(bytes[offset + 1]) << 8) |
    (std::uint32_t(bytes[offset + 2]) << 16) | (std::uint32_t(bytes[offset + 3]) << 24);
}

void StoreU32(std::vector<std::uint8_t>& bytes, std::size_t offset, std::uint32_t value)
{
  for (int i = 0; i < 4; ++i)
  {
    bytes[offset + i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

/// FORMAT.md's chained check of the block bytes[begin, end): its CRC-32 continued over the check
/// value stored before it, `ordinal` (the frame number, or for the index the frame count) and the
/// header's CRC.
std::uint32_t ChainedCheck(const std::vector<std::uint8_t>& bytes,
  std::size_t begin,
  std::size_t end,
  std::uint32_t ordinal,
  std::uint32_t crc = 0)
{
  std::vector<std::uint8_t> suffix(bytes.begin() + begin - 4, bytes.begin() + begin);
  for (int i = 0; i < 4; ++i)
  {
    suffix.push_back(static_cast<std::uint8_t>(ordinal >> (8 * i)));
  }
  suffix.insert(suffix.end(), bytes.begin() + HeaderBytes - 4, bytes.begin() + HeaderBytes);
  return aoc::Crc32(
    suffix.data(), suffix.size(), aoc::Crc32(bytes.data() + begin, end - begin, crc));
}

/// Rewrites the header's version and its checksum, as a writer of that version would.
void SetVersion(std::vector<std::uint8_t>& bytes, std::uint16_t major, std::uint16_t minor)
{
  bytes[8] = static_cast<std::uint8_t>(major);
  bytes[9] = static_cast<std::uint8_t>(major >> 8);
  bytes[10] = static_cast<std::uint8_t>(minor);
  bytes[11] = static_cast<std::uint8_t>(minor >> 8);
  const std::uint32_t headerSize = LoadU32(bytes, 12);
  StoreU32(bytes, headerSize - 4, aoc::Crc32(bytes.data(), headerSize - 4));
}

/// Rewrites every check value after the header, as a writer of that header would have: they all
/// cover the header's CRC.
void Rechain(std::vector<std::uint8_t>& bytes, const std::vector<SyntheticFrame>& frames)
{
  const std::vector<std::uint64_t> offsets = RecordOffsets(frames);
  for (std::size_t i = 0; i + 1 < offsets.size(); ++i)
  {
    StoreU32(bytes, offsets[i + 1] - 4, ChainedCheck(bytes, offsets[i], offsets[i + 1] - 4, i));
  }
  const std::size_t indexCheck = bytes.size() - 24 - 4;
  StoreU32(bytes,
    indexCheck,
    ChainedCheck(bytes, offsets.back(), indexCheck, frames.size(), aoc::Crc32("AOCK", 4)));
}

// Bit-at-a-time reference, independent of the table-driven implementation.
std::uint32_t ReferenceCrc32(const std::uint8_t* data, std::size_t size)
{
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i)
  {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit)
    {
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
  }
  return ~crc;
}

void TestCrc32()
{
  const char* check = "123456789";
  AOC_CHECK(aoc::Crc32(check, 9) == 0xCBF43926u);
  AOC_CHECK(aoc::Crc32(nullptr, 0) == 0u);
  std::mt19937 random(7);
  std::vector<std::uint8_t> data(1031);
  for (std::uint8_t& byte : data)
  {
    byte = static_cast<std::uint8_t>(random());
  }
  for (std::size_t length = 0; length <= data.size(); length += 1 + length / 7)
  {
    const std::uint32_t whole = aoc::Crc32(data.data(), length);
    AOC_CHECK_MSG(whole == ReferenceCrc32(data.data(), length), "length " + std::to_string(length));
    const std::size_t split = length / 3;
    AOC_CHECK(
      aoc::Crc32(data.data() + split, length - split, aoc::Crc32(data.data(), split)) == whole);
  }
}

void TestRoundTrip()
{
  aoctest::ScratchFolder folder("roundtrip");
  const std::string path = folder / "frames.aoc";
  const std::vector<SyntheticFrame> frames = MakeFrames();
  std::uint64_t bytesWritten = 0;
  {
    aoc::FileWriter writer;
    writer.Open(path, MakeParameters());
    for (const SyntheticFrame& frame : frames)
    {
      writer.WriteFrame(frame.Time, frame.Packet, frame.Intra);
    }
    writer.Commit();
    bytesWritten = writer.BytesWritten();
  }
  const std::vector<std::uint8_t> bytes = aoctest::ReadBytes(path);
  AOC_CHECK(bytes.size() == bytesWritten);
  // The layout of FORMAT.md: magic, little-endian version 10.0, 44-byte header holding the CRC of
  // record 0's bytes before its check value, then frame 0: descriptor 37 << 2 | explicit time |
  // intra as a two-byte varint, the time, payload, check value (its CRC continued over the 4
  // bytes before the record, the header's CRC, and its frame number 0); every later record
  // chained the same way over the check value of the one before it; the keyframe index right
  // after the last record (count, then frame and offset steps, tagged CRC chained over the last
  // record's check value and the frame count), the trailer pointing to it.
  const std::vector<std::uint64_t> offsets = RecordOffsets(frames);
  AOC_CHECK(std::memcmp(bytes.data(), "AOCTREE\0", 8) == 0);
  AOC_CHECK(bytes[8] == 10 && bytes[9] == 0 && bytes[10] == 0 && bytes[11] == 0);
  AOC_CHECK(LoadU32(bytes, 12) == HeaderBytes);
  AOC_CHECK(LoadU32(bytes, 36) == aoc::Crc32(bytes.data() + 44, 47));
  AOC_CHECK(LoadU32(bytes, 40) == aoc::Crc32(bytes.data(), 40));
  AOC_CHECK(bytes[44] == (0x80 | ((37 << 2 | 3) & 0x7F)) && bytes[45] == 1);
  AOC_CHECK(std::memcmp(bytes.data() + 54, frames[0].Packet.data() + 1, 37) == 0);
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    const std::uint64_t end = offsets[i + 1] - 4;
    AOC_CHECK_MSG(LoadU32(bytes, end) == ChainedCheck(bytes, offsets[i], end, i),
      "the check value of frame " + std::to_string(i) +
        " is chained over the one before it and its frame number");
  }
  std::vector<std::uint8_t> keyframeSteps;
  std::uint64_t keyframes = 0, previousFrame = 0, previousOffset = HeaderBytes;
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    if (frames[i].Intra)
    {
      ++keyframes;
      PutVarint(keyframeSteps, i - previousFrame);
      PutVarint(keyframeSteps, offsets[i] - previousOffset);
      previousFrame = i;
      previousOffset = offsets[i];
    }
  }
  AOC_CHECK(keyframes >= 2);
  std::vector<std::uint8_t> keyframeIndex;
  PutVarint(keyframeIndex, keyframes);
  keyframeIndex.insert(keyframeIndex.end(), keyframeSteps.begin(), keyframeSteps.end());
  AOC_CHECK(std::equal(keyframeIndex.begin(), keyframeIndex.end(), bytes.begin() + offsets.back()));
  const std::size_t trailer = offsets.back() + keyframeIndex.size() + 4;
  AOC_CHECK(LoadU32(bytes, trailer - 4) ==
    ChainedCheck(bytes, offsets.back(), trailer - 4, frames.size(), aoc::Crc32("AOCK", 4)));
  AOC_CHECK(trailer + 24 == bytes.size() && LoadU32(bytes, trailer) == offsets.back() &&
    LoadU32(bytes, trailer + 8) == frames.size());
  AOC_CHECK(
    LoadU32(bytes, trailer + 20) == aoc::Crc32(bytes.data() + trailer, 20, aoc::Crc32("AOCE", 4)));

  aoc::FileReader reader;
  reader.Open(path);
  AOC_CHECK(reader.Damage().empty());
  AOC_CHECK(reader.MajorVersion() == aoc::FormatMajorVersion);
  AOC_CHECK(reader.MinorVersion() == aoc::FormatMinorVersion);
  AOC_CHECK(reader.FileSize() == bytes.size());
  AOC_CHECK(reader.Parameters().MaximumError == 0.0125);
  AOC_CHECK(reader.Parameters().QuantizationBits == 12);
  AOC_CHECK(reader.Parameters().KeyframeInterval == 3);
  AOC_CHECK(bytes[32] == static_cast<std::uint8_t>(aoc::CodingMode::Paper));
  AOC_CHECK(reader.Parameters().Mode == aoc::CodingMode::Paper);
  AOC_CHECK(reader.NumberOfFrames() == frames.size());
  std::vector<double> expectedTimes;
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    expectedTimes.push_back(frames[i].Time);
    AOC_CHECK(reader.Frame(i).Intra == frames[i].Intra);
    AOC_CHECK(reader.Frame(i).Size + 1 == frames[i].Packet.size());
    AOC_CHECK(reader.Frame(i).Offset == offsets[i]);
    AOC_CHECK_MSG(reader.ReadPacket(i) == frames[i].Packet, "frame " + std::to_string(i));
  }
  AOC_CHECK(reader.TimeValues() == expectedTimes);
  // Random access in any order gives the same bytes.
  AOC_CHECK(reader.ReadPacket(5) == frames[5].Packet);
  AOC_CHECK(reader.ReadPacket(0) == frames[0].Packet);

  const std::size_t expectedKeyframes[] = { 0, 0, 0, 3, 3, 3, 6 };
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    AOC_CHECK_MSG(reader.KeyframeAtOrBefore(i) == expectedKeyframes[i], std::to_string(i));
  }
  AOC_CHECK_THROWS(reader.ReadPacket(7), "frame 7", "out of range");
  AOC_CHECK_THROWS(reader.KeyframeAtOrBefore(7), "frame 7", "out of range");

  // Every mode is stored in the header byte and read back as written.
  for (int mode = 0; mode < aoc::NumberOfCodingModes; ++mode)
  {
    aoc::CodecParameters parameters = MakeParameters();
    parameters.Mode = static_cast<aoc::CodingMode>(mode);
    const std::string modePath = folder / ("mode" + std::to_string(mode) + ".aoc");
    aoc::FileWriter writer;
    writer.Open(modePath, parameters);
    writer.WriteFrame(0.0, frames[0].Packet, true);
    writer.Commit();
    AOC_CHECK_MSG(aoctest::ReadBytes(modePath)[32] == mode, "mode byte " + std::to_string(mode));
    reader.Open(modePath);
    AOC_CHECK_MSG(reader.Parameters().Mode == parameters.Mode, "mode " + std::to_string(mode));
  }

  // A file with no frames is valid and empty.
  const std::string emptyPath = folder / "empty.aoc";
  WriteFile(emptyPath, {});
  reader.Open(emptyPath);
  AOC_CHECK(reader.NumberOfFrames() == 0 && reader.Damage().empty());
}

void TestWriterRejectsBadFrames()
{
  aoctest::ScratchFolder folder("badframes");
  aoc::FileWriter writer;
  writer.Open(folder / "x.aoc", MakeParameters());
  AOC_CHECK_THROWS(writer.WriteFrame(0.0, { 'P', 2 }, false), "first frame", "intra");
  // The kind byte must agree with the intra flag: the container stores the flag instead.
  AOC_CHECK_THROWS(writer.WriteFrame(0.0, { 'P', 2 }, true), "frame 0", "kind 'I'");
  AOC_CHECK_THROWS(writer.WriteFrame(0.0, {}, true), "frame 0", "not an intra codec packet");
  writer.WriteFrame(0.0, { 'I', 2 }, true);
  AOC_CHECK_THROWS(writer.WriteFrame(1.0, { 'I', 3 }, false), "frame 1", "kind 'P'");
  AOC_CHECK_THROWS(writer.WriteFrame(std::nan(""), { 'P', 3 }, false), "frame 1", "time");
  AOC_CHECK_THROWS(writer.Open(folder / "y.aoc", MakeParameters()), "already writing");
  aoc::CodecParameters bad = MakeParameters();
  bad.QuantizationBits = 99;
  aoc::FileWriter other;
  AOC_CHECK_THROWS(other.Open(folder / "z.aoc", bad), "QuantizationBits");
  AOC_CHECK_THROWS(other.WriteFrame(0.0, { 'I' }, true), "no open file");
  AOC_CHECK_THROWS(other.Commit(), "no open file");
}

void TestTruncation()
{
  aoctest::ScratchFolder folder("truncation");
  const std::string original = folder / "original.aoc";
  const std::vector<SyntheticFrame> frames = MakeFrames();
  WriteFile(original, frames);
  const std::vector<std::uint8_t> bytes = aoctest::ReadBytes(original);
  const std::vector<std::uint64_t> offsets = RecordOffsets(frames);
  const std::vector<std::uint64_t> recordEnds(offsets.begin() + 1, offsets.end());
  const std::uint64_t indexOffset = offsets.back();

  const std::string cut = folder / "cut.aoc";
  for (std::size_t length = 0; length < bytes.size(); ++length)
  {
    aoctest::WriteBytes(cut, bytes.data(), length);
    aoc::FileReader reader;
    const std::string at = "length " + std::to_string(length);
    if (length < 8)
    {
      AOC_CHECK_THROWS(reader.Open(cut), "not an AffineOctree file");
      continue;
    }
    if (length < HeaderBytes)
    {
      AOC_CHECK_THROWS(reader.Open(cut), "truncated header");
      continue;
    }
    try
    {
      reader.Open(cut);
    }
    catch (const aoc::CodecError& error)
    {
      AOC_CHECK_MSG(false, at + ": " + error.what());
      continue;
    }
    std::size_t intact = 0;
    while (intact < recordEnds.size() && recordEnds[intact] <= length)
    {
      ++intact;
    }
    AOC_CHECK_MSG(reader.NumberOfFrames() == intact, at);
    for (std::size_t i = 0; i < reader.NumberOfFrames(); ++i)
    {
      AOC_CHECK_MSG(reader.ReadPacket(i) == frames[i].Packet, at);
      AOC_CHECK(reader.Frame(i).Time == frames[i].Time);
    }
    const std::string& damage = reader.Damage();
    if (intact < frames.size())
    {
      const std::uint64_t badOffset = intact == 0 ? HeaderBytes : recordEnds[intact - 1];
      const std::string named =
        "frame " + std::to_string(intact) + " at byte " + std::to_string(badOffset);
      AOC_CHECK_MSG(damage.find(named) != std::string::npos, at + ": " + damage);
    }
    else
    {
      // Cut in the keyframe index or the trailer: every frame is intact, and the message says
      // where the records end.
      const std::string named = "at byte " + std::to_string(indexOffset);
      AOC_CHECK_MSG(damage.find(named) != std::string::npos, at + ": " + damage);
    }
  }
}

void TestCorruption()
{
  aoctest::ScratchFolder folder("corruption");
  const std::string original = folder / "original.aoc";
  const std::vector<SyntheticFrame> frames = MakeFrames();
  WriteFile(original, frames);
  const std::vector<std::uint8_t> bytes = aoctest::ReadBytes(original);
  const std::string damaged = folder / "damaged.aoc";
  const std::vector<std::uint64_t> offsets = RecordOffsets(frames);
  const std::uint64_t indexOffset = offsets.back();

  // A flipped payload byte: the record headers are fine, so Open() finds every frame; only that
  // packet is refused.
  {
    std::vector<std::uint8_t> copy = bytes;
    copy[offsets[3] + 150] ^= 0x10; // inside its 300-byte payload
    aoctest::WriteBytes(damaged, copy);
    aoc::FileReader reader;
    reader.Open(damaged);
    AOC_CHECK(reader.NumberOfFrames() == frames.size());
    AOC_CHECK_THROWS(
      reader.ReadPacket(3), "frame 3 at byte " + std::to_string(offsets[3]), "checksum mismatch");
    AOC_CHECK(reader.ReadPacket(2) == frames[2].Packet);
    AOC_CHECK(reader.ReadPacket(4) == frames[4].Packet);
  }
  // Every single byte of every record: that frame is refused, naming it and its offset, either
  // when its packet is read (payload, checksum) or at Open(), by the scan that a damaged record
  // header leads to (then the frames after it are lost); every frame before it is intact. The
  // next record's check is chained over this one's check value, so damage there refuses the next
  // frame too, and damage anywhere else does not.
  for (std::size_t frame = 0; frame < frames.size(); ++frame)
  {
    const std::uint64_t recordSize = offsets[frame + 1] - offsets[frame];
    const std::string named =
      "frame " + std::to_string(frame) + " at byte " + std::to_string(offsets[frame]);
    for (std::uint64_t byte = 0; byte < recordSize; ++byte)
    {
      std::vector<std::uint8_t> copy = bytes;
      copy[offsets[frame] + byte] ^= 0xA5;
      aoctest::WriteBytes(damaged, copy);
      aoc::FileReader reader;
      reader.Open(damaged);
      const std::string at = named + ", byte " + std::to_string(byte) + ": " + reader.Damage();
      if (reader.Damage().empty())
      {
        AOC_CHECK_MSG(reader.NumberOfFrames() == frames.size(), at);
        AOC_CHECK_THROWS(reader.ReadPacket(frame), named);
        if (frame + 1 < frames.size() && byte >= recordSize - 4)
        {
          AOC_CHECK_THROWS(reader.ReadPacket(frame + 1),
            "frame " + std::to_string(frame + 1) + " at byte " + std::to_string(offsets[frame + 1]),
            "checksum mismatch");
        }
        else if (frame + 1 < frames.size())
        {
          AOC_CHECK_MSG(reader.ReadPacket(frame + 1) == frames[frame + 1].Packet, at);
        }
      }
      else
      {
        AOC_CHECK_MSG(reader.NumberOfFrames() == frame, at);
        AOC_CHECK_MSG(reader.Damage().find(named) != std::string::npos, at);
      }
      for (std::size_t i = 0; i < frame && i < reader.NumberOfFrames(); ++i)
      {
        AOC_CHECK_MSG(reader.ReadPacket(i) == frames[i].Packet, at);
      }
    }
  }
  // Every byte of the keyframe index and the trailer: a forward scan recovers all frames and names
  // the offset where the records end.
  for (std::uint64_t byte = indexOffset; byte < bytes.size(); ++byte)
  {
    std::vector<std::uint8_t> copy = bytes;
    copy[byte] ^= 0x01;
    aoctest::WriteBytes(damaged, copy);
    aoc::FileReader reader;
    reader.Open(damaged);
    AOC_CHECK_MSG(reader.NumberOfFrames() == frames.size(), "byte " + std::to_string(byte));
    AOC_CHECK_MSG(
      reader.Damage().find("at byte " + std::to_string(indexOffset)) != std::string::npos,
      reader.Damage());
    for (std::size_t i = 0; i < frames.size(); ++i)
    {
      AOC_CHECK(reader.ReadPacket(i) == frames[i].Packet);
    }
  }
  // Every byte of the header is refused at Open().
  for (std::size_t byte = 0; byte < HeaderBytes; ++byte)
  {
    std::vector<std::uint8_t> copy = bytes;
    copy[byte] ^= 0x40;
    aoctest::WriteBytes(damaged, copy);
    aoc::FileReader reader;
    AOC_CHECK_THROWS(reader.Open(damaged), "damaged.aoc");
  }
  // A damaged record and a damaged trailer: the scan stops at that record and names it.
  {
    std::vector<std::uint8_t> copy = bytes;
    copy[offsets[5] - 1] ^= 0xFF; // the last byte of frame 4's checksum
    copy[bytes.size() - 1] ^= 0xFF;
    aoctest::WriteBytes(damaged, copy);
    aoc::FileReader reader;
    reader.Open(damaged);
    AOC_CHECK(reader.NumberOfFrames() == 4);
    AOC_CHECK_MSG(
      reader.Damage().find("frame 4 at byte " + std::to_string(offsets[4])) != std::string::npos,
      reader.Damage());
    AOC_CHECK(reader.Damage().find("checksum mismatch") != std::string::npos);
    AOC_CHECK(reader.KeyframeAtOrBefore(3) == 3);
  }
}

/// The file of `frames` with its records rearranged: `order` lists which original record goes
/// at each place; the keyframe index and the trailer stay as they were.
std::vector<std::uint8_t> Rearranged(const std::vector<std::uint8_t>& bytes,
  const std::vector<SyntheticFrame>& frames,
  const std::vector<std::size_t>& order)
{
  const std::vector<std::uint64_t> offsets = RecordOffsets(frames);
  std::vector<std::uint8_t> result(bytes.begin(), bytes.begin() + HeaderBytes);
  for (std::size_t record : order)
  {
    result.insert(
      result.end(), bytes.begin() + offsets[record], bytes.begin() + offsets[record + 1]);
  }
  result.insert(result.end(), bytes.begin() + offsets.back(), bytes.end());
  return result;
}

/// Records in the wrong place are named as such, with the frame and the byte offset where each
/// was found and the frame it belongs to, not blamed on the keyframe index they displace.
void TestRecordsOutOfPlace()
{
  aoctest::ScratchFolder folder("misplaced");
  const std::string original = folder / "original.aoc";
  const std::vector<SyntheticFrame> frames = MakeFrames();
  WriteFile(original, frames);
  const std::vector<std::uint8_t> bytes = aoctest::ReadBytes(original);
  const std::vector<std::uint64_t> offsets = RecordOffsets(frames);
  const std::string damaged = folder / "damaged.aoc";
  aoc::FileReader reader;

  // Frames 1 and 2 (both predicted) swapped: the headers still walk to the index, so Open()
  // sees nothing; each packet is refused when read, and so is frame 3's, which follows another
  // record than the one it was written after. Frame 1's record, found as frame 2, checks at the
  // place of frame 1 (after frame 0), which the message names.
  aoctest::WriteBytes(damaged, Rearranged(bytes, frames, { 0, 2, 1, 3, 4, 5, 6 }));
  reader.Open(damaged);
  AOC_CHECK(reader.NumberOfFrames() == frames.size() && reader.Damage().empty());
  const std::uint64_t secondPlace = offsets[1] + (offsets[3] - offsets[2]);
  AOC_CHECK_THROWS(reader.ReadPacket(1),
    "frame 1 at byte " + std::to_string(offsets[1]),
    "checksum mismatch",
    "a record out of place");
  AOC_CHECK_THROWS(reader.ReadPacket(2),
    "frame 2 at byte " + std::to_string(secondPlace),
    "a record out of place: it checks only as frame 1 (at byte " + std::to_string(offsets[1]));
  AOC_CHECK_THROWS(reader.ReadPacket(3), "frame 3 at byte " + std::to_string(offsets[3]));
  AOC_CHECK(reader.ReadPacket(0) == frames[0].Packet && reader.ReadPacket(4) == frames[4].Packet);

  // Frame 4's record twice: the scan stops at the copy and says what it is.
  aoctest::WriteBytes(damaged, Rearranged(bytes, frames, { 0, 1, 2, 3, 4, 4, 5, 6 }));
  reader.Open(damaged);
  AOC_CHECK(reader.NumberOfFrames() == 5);
  const std::string& duplicate = reader.Damage();
  AOC_CHECK_MSG(duplicate.find("frame 5 at byte " + std::to_string(offsets[5]) +
                  " holds a record out of place: it checks only as frame 4 (at byte " +
                  std::to_string(offsets[4])) != std::string::npos,
    duplicate);
  AOC_CHECK_MSG(duplicate.find("keyframe index") == std::string::npos, duplicate);

  // The last record twice, where the trailer says the keyframe index starts: a record out of
  // place, not a damaged index; every frame is intact.
  aoctest::WriteBytes(damaged, Rearranged(bytes, frames, { 0, 1, 2, 3, 4, 5, 6, 6 }));
  reader.Open(damaged);
  AOC_CHECK(reader.NumberOfFrames() == frames.size());
  const std::string& last = reader.Damage();
  AOC_CHECK_MSG(last.find("frame 7 at byte " + std::to_string(offsets[7]) +
                  " holds a record out of place: it checks only as frame 6") != std::string::npos,
    last);
  AOC_CHECK_MSG(last.find("keyframe index") == std::string::npos, last);
  AOC_CHECK_MSG(last.find("the 7 frames before it are intact") != std::string::npos, last);
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    AOC_CHECK(reader.ReadPacket(i) == frames[i].Packet);
  }

  // Frame 2 dropped: frame 3's record checks only as frame 3 after frame 2's, so nothing after
  // the gap passes for an earlier frame.
  aoctest::WriteBytes(damaged, Rearranged(bytes, frames, { 0, 1, 3, 4, 5, 6 }));
  reader.Open(damaged);
  AOC_CHECK(reader.NumberOfFrames() == 2);
  AOC_CHECK_MSG(reader.Damage().find("frame 2 at byte " + std::to_string(offsets[2]) +
                  ": checksum mismatch") != std::string::npos,
    reader.Damage());
}

void TestVersions()
{
  aoctest::ScratchFolder folder("versions");
  const std::string original = folder / "original.aoc";
  const std::vector<SyntheticFrame> frames = MakeFrames();
  WriteFile(original, frames);
  const std::vector<std::uint8_t> bytes = aoctest::ReadBytes(original);
  const std::string patched = folder / "patched.aoc";

  const std::uint16_t major = aoc::FormatMajorVersion;
  const std::string current = "version " + std::to_string(major) + ".0";
  const std::string newer = "version " + std::to_string(major + 1) + ".1";
  std::vector<std::uint8_t> newerMajor = bytes;
  SetVersion(newerMajor, major + 1, 1);
  aoctest::WriteBytes(patched, newerMajor);
  aoc::FileReader reader;
  AOC_CHECK_THROWS(reader.Open(patched), newer, current, "newer");
  // Refused on the version alone, even if the rest of the header is laid out differently.
  newerMajor[20] ^= 0xFF;
  aoctest::WriteBytes(patched, newerMajor);
  AOC_CHECK_THROWS(reader.Open(patched), newer, current);

  // The previous major version (4.0: records checked on their own, a 40-byte header) is refused
  // the same way, naming both versions and what to do.
  std::vector<std::uint8_t> olderMajor = bytes;
  SetVersion(olderMajor, major - 1, 0);
  aoctest::WriteBytes(patched, olderMajor);
  AOC_CHECK_THROWS(reader.Open(patched),
    "version " + std::to_string(major - 1) + ".0",
    current,
    "re-encode it from the original data");

  // Every check value covers the header's CRC: a header changed on its own disowns the records.
  std::vector<std::uint8_t> newerMinor = bytes;
  SetVersion(newerMinor, major, 7);
  aoctest::WriteBytes(patched, newerMinor);
  reader.Open(patched);
  AOC_CHECK(reader.NumberOfFrames() == 0);
  AOC_CHECK_MSG(
    reader.Damage().find("frame 0 at byte " + std::to_string(HeaderBytes)) != std::string::npos,
    reader.Damage());
  Rechain(newerMinor, frames);
  aoctest::WriteBytes(patched, newerMinor);
  reader.Open(patched);
  AOC_CHECK(reader.MajorVersion() == major && reader.MinorVersion() == 7);
  AOC_CHECK(reader.NumberOfFrames() == frames.size() && reader.Damage().empty());
  AOC_CHECK(reader.ReadPacket(6) == frames[6].Packet);

  aoctest::WriteBytes(patched, std::vector<std::uint8_t>{ 'P', 'K', 3, 4, 0, 0, 0, 0, 0, 0 });
  AOC_CHECK_THROWS(reader.Open(patched), "not an AffineOctree file");
  // A refused file leaves the reader closed, not holding the previous file's frames.
  AOC_CHECK(reader.NumberOfFrames() == 0);
  AOC_CHECK_THROWS(reader.ReadPacket(0), "no open file");
  AOC_CHECK_THROWS(reader.Open(folder / "missing.aoc"), "missing.aoc", "No such file");
  AOC_CHECK_THROWS(reader.Open(folder.Path().string()), "not a regular file");
}

bool UnnamedTemporaryFilesWork(const std::string& folder)
{
  const int descriptor = ::open(folder.c_str(), O_TMPFILE | O_WRONLY, 0600);
  if (descriptor < 0)
  {
    return false;
  }
  ::close(descriptor);
  return true;
}

void TestWriterNeverHarmsTarget()
{
  aoctest::ScratchFolder folder("writer");
  const std::string target = folder / "target.aoc";
  const std::vector<std::uint8_t> precious = { 'p', 'r', 'e', 'c', 'i', 'o', 'u', 's' };
  aoctest::WriteBytes(target, precious);
  const std::vector<SyntheticFrame> frames = MakeFrames();
  const auto onlyTarget = [&]()
  { return folder.Entries() == std::vector<std::string>{ "target.aoc" }; };

  {
    aoc::FileWriter writer;
    writer.Open(target, MakeParameters());
    writer.WriteFrame(frames[0].Time, frames[0].Packet, true);
    writer.Abort();
    writer.Abort(); // idempotent
  }
  AOC_CHECK(aoctest::ReadBytes(target) == precious);
  AOC_CHECK(onlyTarget());
  {
    aoc::FileWriter writer; // destroyed uncommitted
    writer.Open(target, MakeParameters());
    writer.WriteFrame(frames[0].Time, frames[0].Packet, true);
    writer.WriteFrame(frames[1].Time, frames[1].Packet, false);
  }
  AOC_CHECK(aoctest::ReadBytes(target) == precious);
  AOC_CHECK(onlyTarget());

  // A writer killed mid-way: the target is untouched; whatever remains is never the target.
  const pid_t child = ::fork();
  if (child == 0)
  {
    aoc::FileWriter writer;
    writer.Open(target, MakeParameters());
    for (const SyntheticFrame& frame : frames)
    {
      writer.WriteFrame(frame.Time, frame.Packet, frame.Intra);
    }
    ::raise(SIGKILL);
    ::_exit(0);
  }
  int status = 0;
  AOC_CHECK(child > 0 && ::waitpid(child, &status, 0) == child);
  AOC_CHECK(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  AOC_CHECK(aoctest::ReadBytes(target) == precious);
  if (UnnamedTemporaryFilesWork(folder.Path().string()))
  {
    AOC_CHECK_MSG(onlyTarget(), "an unnamed temporary file leaves nothing behind");
  }
  for (const std::string& name : folder.Entries())
  {
    AOC_CHECK_MSG(name == "target.aoc" || name.rfind("target.aoc.part-", 0) == 0, name);
    if (name != "target.aoc")
    {
      std::filesystem::remove(folder / name);
    }
  }

  WriteFile(target, frames);
  AOC_CHECK(onlyTarget());
  aoc::FileReader reader;
  reader.Open(target);
  AOC_CHECK(reader.NumberOfFrames() == frames.size());

  aoc::FileWriter writer;
  AOC_CHECK_THROWS(writer.Open(folder / "no-such-folder/out.aoc", MakeParameters()),
    "no-such-folder/out.aoc.part-",
    "No such file or directory");
}

} // namespace

/// FORMAT.md's prose must tell the order TestRoundTrip checks in the bytes: the keyframe index
/// right after the last record, the trailer last (it once said the trailer came first).
void TestFormatDocumentOrder(const std::string& formatDocument)
{
  const std::vector<std::uint8_t> bytes = aoctest::ReadBytes(formatDocument);
  AOC_CHECK_MSG(!bytes.empty(), "cannot read " + formatDocument);
  std::string text;
  for (std::uint8_t byte : bytes)
  {
    const bool space = byte == ' ' || byte == '\n';
    if (!space || (!text.empty() && text.back() != ' '))
    {
      text.push_back(space ? ' ' : static_cast<char>(byte));
    }
  }
  AOC_CHECK(text.find("the keyframe index starts right after the last record, and the trailer "
                      "follows the index as the file's last 24 bytes") != std::string::npos);
  AOC_CHECK(text.find("the trailer starts right after the last record") == std::string::npos);
}

int main(int argc, char* argv[])
{
  if (argc > 1)
  {
    TestFormatDocumentOrder(argv[1]);
  }
  TestCrc32();
  TestRoundTrip();
  TestWriterRejectsBadFrames();
  TestTruncation();
  TestCorruption();
  TestVersions();
  TestRecordsOutOfPlace();
  TestWriterNeverHarmsTarget();
  return aoctest::Finish("TestContainer");
}
