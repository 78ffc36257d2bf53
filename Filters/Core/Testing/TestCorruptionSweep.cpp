// Damaged .aoc files and damaged packets: every truncation length, thousands of random
// corruptions (fixed seed) and every rearrangement of whole records (swaps, duplications,
// deletions, records spliced in from a second file of the same parameters, with the original
// keyframe index and trailer or with ones rebuilt to match) must give a clean CodecError or
// frames that are exactly right -- a rearrangement always reported --, and packets corrupted
// past the checksum (a sphere's, and an unstructured grid's of every cell type) must decode to a
// clean error or finite coordinates.
#include "AocCodecTestSupport.h"
#include "AocTestSupport.h"
#include "FieldTestSupport.h"
#include "UnstructuredGrids.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <random>

namespace
{

constexpr int NumberOfFrames = 12;
constexpr std::size_t RandomFileCorruptions = 3000;
constexpr std::size_t RandomPacketCorruptions = 3000;

aoc::CodecParameters SweepParameters(aoc::CodingMode mode)
{
  aoc::CodecParameters parameters;
  parameters.Mode = mode;
  parameters.MaximumError = 0.01;
  parameters.QuantizationBits = 12;
  parameters.KeyframeInterval = 5;
  return parameters;
}

/// A float point array that follows the motion, an integer cell array that changes every third
/// frame, and a string field array.
aoc::AttributeSet SphereArrays(const aoctest::SphereMesh& sphere, int f)
{
  aoc::AttributeSet set;
  const std::vector<float> positions = sphere.Frame(f);
  aoc::DataArray height = aoctest::MakeArray("height",
    aoc::ArrayLocation::Point,
    aoc::ValueType::Float32,
    1,
    std::vector<float>(sphere.Mesh.NumberOfPoints));
  for (std::size_t i = 0; i < sphere.Mesh.NumberOfPoints; ++i)
  {
    std::memcpy(height.Values.data() + 4 * i, &positions[3 * i + 2], 4);
  }
  set.Arrays.push_back(height);
  set.Arrays.push_back(aoctest::MakeArray("material",
    aoc::ArrayLocation::Cell,
    aoc::ValueType::Int32,
    1,
    std::vector<std::int32_t>(sphere.Mesh.Polys.NumberOfCells(), 7 + f / 3)));
  aoc::DataArray label;
  label.Name = "label";
  label.Location = aoc::ArrayLocation::Field;
  label.Type = aoc::ValueType::String;
  label.Strings = { "sphere " + std::to_string(f / 4) };
  label.Tuples = 1;
  set.Arrays.push_back(label);
  return set;
}

/// `phase` shifts the motion: another phase gives a second file of the same parameters.
aoctest::EncodedSequence EncodeSphere(const aoc::CodecParameters& parameters,
  bool withArrays,
  int phase = 0)
{
  const aoctest::SphereMesh sphere(8, 12);
  std::vector<std::vector<float>> frames;
  std::vector<aoc::AttributeSet> attributes;
  for (int f = 0; f < NumberOfFrames; ++f)
  {
    frames.push_back(sphere.Frame(f + phase));
    if (withArrays)
    {
      attributes.push_back(SphereArrays(sphere, f + phase));
    }
  }
  return aoctest::EncodeSequence(parameters, frames, { sphere.Mesh }, attributes);
}

/// An unstructured grid of every cell type family, waving: its intra packets carry the
/// unstructured-grid topology stream.
aoctest::EncodedSequence EncodeMixedCells(const aoc::CodecParameters& parameters)
{
  const int side = 4;
  const aoc::Topology grid = aoctest::MixedCellGrid(side);
  std::vector<std::vector<float>> frames;
  for (int f = 0; f < NumberOfFrames; ++f)
  {
    frames.push_back(aoctest::LatticeFrame(grid.NumberOfPoints, side, f));
  }
  return aoctest::EncodeSequence(parameters, frames, { grid });
}

struct Outcomes
{
  std::size_t RefusedAtOpen = 0, DamageReported = 0, PacketsRefused = 0, Intact = 0;
};

/// Opens a damaged file: either a clean CodecError, or every frame it yields is bit-identical to
/// the encoder's reconstruction (the checksums make anything else a bug).
void CheckDamagedFile(const std::string& path,
  const aoctest::EncodedSequence& encoded,
  Outcomes& outcomes,
  const std::string& what)
{
  aoc::FileReader reader;
  try
  {
    reader.Open(path);
  }
  catch (const aoc::CodecError& error)
  {
    AOC_CHECK_MSG(std::string(error.what()).find(path) != std::string::npos, error.what());
    ++outcomes.RefusedAtOpen;
    return;
  }
  AOC_CHECK_MSG(reader.NumberOfFrames() <= encoded.Packets.size(), what);
  const aoctest::DecodedFile decoded = aoctest::DecodeAll(reader);
  for (std::size_t f = 0; f < decoded.Frames.size() && f < encoded.Packets.size(); ++f)
  {
    if (decoded.Frames[f])
    {
      AOC_CHECK_MSG(*decoded.Frames[f] == encoded.Reconstructions[f],
        what + ": frame " + std::to_string(f) + " decoded to something else");
      AOC_CHECK_MSG(decoded.Topologies[f] == encoded.Topologies[f], what);
    }
  }
  outcomes.DamageReported += reader.Damage().empty() ? 0 : 1;
  outcomes.PacketsRefused += decoded.RefusedPackets > 0 ? 1 : 0;
  outcomes.Intact += reader.Damage().empty() && decoded.RefusedPackets == 0 ? 1 : 0;
}

/// Every truncation length. The record boundaries come from the intact file's index, so the check
/// holds whatever the record layout: a record is recovered once the next one starts inside the
/// file, never before it starts, and the count only grows with the length.
void SweepTruncations(const std::vector<std::uint8_t>& bytes,
  const aoctest::EncodedSequence& encoded,
  const aoctest::ScratchFolder& folder)
{
  const std::string path = folder / "truncated.aoc";
  aoc::FileReader intact;
  intact.Open(folder / "sphere.aoc");
  const std::size_t frames = intact.NumberOfFrames();
  Outcomes outcomes;
  std::size_t previousCount = 0;
  for (std::size_t length = 0; length < bytes.size(); ++length)
  {
    const std::string what = "length " + std::to_string(length);
    aoctest::WriteBytes(path, bytes.data(), length);
    CheckDamagedFile(path, encoded, outcomes, what);
    aoc::FileReader reader;
    try
    {
      reader.Open(path);
    }
    catch (const aoc::CodecError&)
    {
      AOC_CHECK_MSG(previousCount == 0 && frames > 0 && length < intact.Frame(0).Offset, what);
      continue;
    }
    std::size_t started = 0, proven = 0;
    for (std::size_t f = 0; f < frames; ++f)
    {
      started += intact.Frame(f).Offset < length ? 1 : 0;
      proven += f + 1 < frames && intact.Frame(f + 1).Offset <= length ? 1 : 0;
    }
    AOC_CHECK_MSG(length >= intact.Frame(0).Offset, what + ": a truncated header was accepted");
    const std::size_t count = reader.NumberOfFrames();
    AOC_CHECK_MSG(count >= proven && count <= started && count >= previousCount, what);
    AOC_CHECK_MSG(!reader.Damage().empty(), what);
    AOC_CHECK_MSG(aoctest::DecodeAll(reader).RefusedPackets == 0, what);
    previousCount = count;
  }
  AOC_CHECK(previousCount == frames); // a cut inside the index or trailer loses no frame
  std::cout << "truncations: " << bytes.size() << " lengths, " << outcomes.RefusedAtOpen
            << " refused at open (inside the header), " << outcomes.DamageReported
            << " recovered with damage noted\n";
}

void SweepRandomFileCorruptions(const std::vector<std::uint8_t>& bytes,
  const aoctest::EncodedSequence& encoded,
  const aoctest::ScratchFolder& folder)
{
  const std::string path = folder / "corrupt.aoc";
  std::mt19937_64 random(0xA0C0FFEE);
  Outcomes outcomes;
  for (std::size_t trial = 0; trial < RandomFileCorruptions; ++trial)
  {
    std::vector<std::uint8_t> copy = bytes;
    const auto position = [&]()
    { return std::uniform_int_distribution<std::size_t>(0, copy.size() - 1)(random); };
    const auto nonZeroByte = [&]()
    { return static_cast<std::uint8_t>(std::uniform_int_distribution<int>(1, 255)(random)); };
    std::string what;
    switch (trial % 4)
    {
      case 0: // one byte
        copy[position()] ^= nonZeroByte();
        what = "single byte";
        break;
      case 1: // a few scattered bytes
        for (int k = std::uniform_int_distribution<int>(2, 16)(random); k > 0; --k)
        {
          copy[position()] ^= nonZeroByte();
        }
        what = "scattered bytes";
        break;
      case 2: // a burst of random bytes
      {
        const std::size_t begin = position();
        const std::size_t length = std::uniform_int_distribution<std::size_t>(2, 64)(random);
        for (std::size_t i = begin; i < std::min(copy.size(), begin + length); ++i)
        {
          copy[i] = static_cast<std::uint8_t>(random());
        }
        what = "burst";
        break;
      }
      default: // a corruption and a truncation
        copy[position()] ^= nonZeroByte();
        copy.resize(position());
        what = "corrupted and truncated";
        break;
    }
    aoctest::WriteBytes(path, copy);
    CheckDamagedFile(path, encoded, outcomes, what + " #" + std::to_string(trial));
  }
  std::cout << "file corruptions: " << RandomFileCorruptions << " trials, "
            << outcomes.RefusedAtOpen << " refused at open, " << outcomes.DamageReported
            << " recovered with damage noted, " << outcomes.PacketsRefused
            << " with packets refused, " << outcomes.Intact << " unaffected\n";
  AOC_CHECK(
    outcomes.RefusedAtOpen > 0 && outcomes.DamageReported > 0 && outcomes.PacketsRefused > 0);
}

/// An .aoc file cut at its record boundaries, to be put back together in another order.
struct FileParts
{
  std::vector<std::uint8_t> Header;
  std::vector<std::vector<std::uint8_t>> Records;
  std::vector<std::uint8_t> Tail; // the keyframe index and the trailer
};

std::uint64_t LoadU64(const std::uint8_t* bytes)
{
  std::uint64_t value = 0;
  for (int i = 7; i >= 0; --i)
  {
    value = (value << 8) | bytes[i];
  }
  return value;
}

void PutU32(std::vector<std::uint8_t>& out, std::uint32_t value)
{
  for (int i = 0; i < 4; ++i)
  {
    out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
  }
}

void PutVarint(std::vector<std::uint8_t>& out, std::uint64_t value)
{
  for (; value >= 0x80; value >>= 7)
  {
    out.push_back(static_cast<std::uint8_t>(value | 0x80));
  }
  out.push_back(static_cast<std::uint8_t>(value));
}

FileParts SplitFile(const std::string& path)
{
  const std::vector<std::uint8_t> bytes = aoctest::ReadBytes(path);
  aoc::FileReader reader;
  reader.Open(path);
  FileParts parts;
  const std::uint64_t recordsEnd = LoadU64(bytes.data() + bytes.size() - 24);
  parts.Header.assign(bytes.begin(), bytes.begin() + reader.Frame(0).Offset);
  for (std::size_t f = 0; f < reader.NumberOfFrames(); ++f)
  {
    const std::uint64_t end =
      f + 1 < reader.NumberOfFrames() ? reader.Frame(f + 1).Offset : recordsEnd;
    parts.Records.emplace_back(bytes.begin() + reader.Frame(f).Offset, bytes.begin() + end);
  }
  parts.Tail.assign(bytes.begin() + recordsEnd, bytes.end());
  return parts;
}

/// A keyframe index and a trailer that agree with `records` (FORMAT.md), as a tool that
/// rearranged the records and rewrote them would write: only the records' own checks can tell.
std::vector<std::uint8_t> RebuiltTail(const std::vector<std::uint8_t>& header,
  const std::vector<std::vector<std::uint8_t>>& records)
{
  std::vector<std::uint8_t> index;
  std::vector<std::uint8_t> steps;
  std::uint64_t keyframes = 0, offset = header.size(), previousFrame = 0;
  std::uint64_t previousOffset = header.size();
  for (std::size_t f = 0; f < records.size(); ++f)
  {
    if (records[f][0] & 1) // the descriptor's intra bit
    {
      ++keyframes;
      PutVarint(steps, f - previousFrame);
      PutVarint(steps, offset - previousOffset);
      previousFrame = f;
      previousOffset = offset;
    }
    offset += records[f].size();
  }
  PutVarint(index, keyframes);
  index.insert(index.end(), steps.begin(), steps.end());
  const std::vector<std::uint8_t>& last = records.empty() ? header : records.back();
  std::vector<std::uint8_t> suffix(last.end() - 4, last.end());
  PutU32(suffix, static_cast<std::uint32_t>(records.size()));
  suffix.insert(suffix.end(), header.end() - 4, header.end());
  PutU32(index,
    aoc::Crc32(
      suffix.data(), suffix.size(), aoc::Crc32(index.data(), index.size(), aoc::Crc32("AOCK", 4))));
  std::vector<std::uint8_t> trailer;
  for (int i = 0; i < 8; ++i)
  {
    trailer.push_back(static_cast<std::uint8_t>(offset >> (8 * i)));
  }
  PutU32(trailer, static_cast<std::uint32_t>(records.size()));
  trailer.insert(trailer.end(), { 'A', 'O', 'C', 'T', 'E', 'N', 'D', '\0' });
  PutU32(trailer, aoc::Crc32(trailer.data(), trailer.size(), aoc::Crc32("AOCE", 4)));
  index.insert(index.end(), trailer.begin(), trailer.end());
  return index;
}

/// The records of `parts` rearranged, with the original keyframe index and trailer or (`rebuilt`)
/// ones that match the new order.
std::vector<std::uint8_t> Assemble(const std::vector<std::uint8_t>& header,
  const std::vector<std::vector<std::uint8_t>>& records,
  const std::vector<std::uint8_t>& originalTail,
  bool rebuilt)
{
  std::vector<std::uint8_t> bytes = header;
  for (const std::vector<std::uint8_t>& record : records)
  {
    bytes.insert(bytes.end(), record.begin(), record.end());
  }
  const std::vector<std::uint8_t> tail = rebuilt ? RebuiltTail(header, records) : originalTail;
  bytes.insert(bytes.end(), tail.begin(), tail.end());
  return bytes;
}

/// A file whose records were rearranged must say so (refused at open, damage noted or a packet
/// refused), and every frame it still yields must be exactly the original file's frame of that
/// number: never another frame's, never the other file's. Only a file cut after a record and given
/// a matching index and trailer (`wellFormed`) is a shorter file with nothing to report.
void CheckRearrangedFile(const std::string& path,
  const aoctest::EncodedSequence& encoded,
  Outcomes& outcomes,
  const std::string& what,
  bool wellFormed)
{
  aoc::FileReader reader;
  try
  {
    reader.Open(path);
  }
  catch (const aoc::CodecError&)
  {
    ++outcomes.RefusedAtOpen;
    return;
  }
  const aoctest::DecodedFile decoded = aoctest::DecodeAll(reader);
  const bool reported = !reader.Damage().empty() || decoded.RefusedPackets > 0;
  AOC_CHECK_MSG(reported != wellFormed,
    what +
      (wellFormed ? ": a well-formed file was reported damaged: " + reader.Damage()
                  : ": a rearrangement of records went unreported"));
  for (std::size_t f = 0; f < decoded.Frames.size(); ++f)
  {
    if (decoded.Frames[f])
    {
      AOC_CHECK_MSG(f < encoded.Packets.size() && *decoded.Frames[f] == encoded.Reconstructions[f],
        what + ": frame " + std::to_string(f) + " decoded to another frame's positions");
    }
  }
  outcomes.DamageReported += reader.Damage().empty() ? 0 : 1;
  outcomes.PacketsRefused += decoded.RefusedPackets > 0 ? 1 : 0;
}

/// Every swap of two records, every duplication of a record to every position, every deletion,
/// and records of `other` (same parameters, other motion) spliced in: in place of one record,
/// inserted before it, or as the rest of the file.
void SweepRecordRearrangements(const std::string& original,
  const std::string& other,
  const aoctest::EncodedSequence& encoded,
  const aoctest::ScratchFolder& folder)
{
  const FileParts parts = SplitFile(original);
  const FileParts foreign = SplitFile(other);
  const std::size_t count = parts.Records.size();
  const std::string path = folder / "rearranged.aoc";
  Outcomes outcomes;
  std::size_t cases = 0;
  const auto check = [&](const std::vector<std::uint8_t>& header,
                       const std::vector<std::vector<std::uint8_t>>& records,
                       const std::string& what)
  {
    const bool prefix = header == parts.Header && records.size() < count &&
      std::equal(records.begin(), records.end(), parts.Records.begin());
    for (bool rebuilt : { false, true })
    {
      aoctest::WriteBytes(path, Assemble(header, records, parts.Tail, rebuilt));
      CheckRearrangedFile(path,
        encoded,
        outcomes,
        what + (rebuilt ? " (index and trailer rebuilt)" : " (original index and trailer)"),
        prefix && rebuilt);
      ++cases;
    }
  };
  for (std::size_t i = 0; i < count; ++i)
  {
    for (std::size_t j = i + 1; j < count; ++j)
    {
      std::vector<std::vector<std::uint8_t>> records = parts.Records;
      std::swap(records[i], records[j]);
      check(parts.Header,
        records,
        "records " + std::to_string(i) + " and " + std::to_string(j) + " swapped");
    }
    for (std::size_t j = 0; j <= count; ++j)
    {
      std::vector<std::vector<std::uint8_t>> records = parts.Records;
      records.insert(records.begin() + static_cast<std::ptrdiff_t>(j), parts.Records[i]);
      check(parts.Header,
        records,
        "record " + std::to_string(i) + " duplicated at " + std::to_string(j));
    }
    std::vector<std::vector<std::uint8_t>> shorter = parts.Records;
    shorter.erase(shorter.begin() + static_cast<std::ptrdiff_t>(i));
    check(parts.Header, shorter, "record " + std::to_string(i) + " deleted");

    std::vector<std::vector<std::uint8_t>> replaced = parts.Records;
    replaced[i] = foreign.Records[i];
    check(parts.Header, replaced, "record " + std::to_string(i) + " from the other file");
    std::vector<std::vector<std::uint8_t>> inserted = parts.Records;
    inserted.insert(inserted.begin() + static_cast<std::ptrdiff_t>(i), foreign.Records[i]);
    check(parts.Header, inserted, "the other file's record " + std::to_string(i) + " inserted");
    std::vector<std::vector<std::uint8_t>> joined(
      parts.Records.begin(), parts.Records.begin() + static_cast<std::ptrdiff_t>(i));
    joined.insert(joined.end(),
      foreign.Records.begin() + static_cast<std::ptrdiff_t>(i),
      foreign.Records.end());
    check(parts.Header, joined, "the other file's records from " + std::to_string(i));
  }
  // The other file's header: its records are its own, so only the original's may not follow it.
  check(foreign.Header, parts.Records, "the other file's header");
  std::cout << "record rearrangements: " << cases << " files, " << outcomes.RefusedAtOpen
            << " refused at open, " << outcomes.DamageReported << " with damage noted at open, "
            << outcomes.PacketsRefused << " with packets refused\n";
}

/// Corrupts packets themselves, as if the checksum had missed it, and feeds them to the decoder.
void SweepRandomPacketCorruptions(const aoc::CodecParameters& parameters,
  const aoctest::EncodedSequence& encoded)
{
  std::mt19937_64 random(20240613);
  std::size_t refused = 0, decoded = 0, outsideBox = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (const std::vector<float>& frame : encoded.Reconstructions)
  {
    for (float value : frame)
    {
      lo = std::min(lo, double(value));
      hi = std::max(hi, double(value));
    }
  }
  const double margin = 10.0 * (hi - lo);
  for (std::size_t trial = 0; trial < RandomPacketCorruptions; ++trial)
  {
    const std::size_t frame =
      std::uniform_int_distribution<std::size_t>(0, NumberOfFrames - 1)(random);
    std::vector<std::uint8_t> packet = encoded.Packets[frame];
    const int damage = std::uniform_int_distribution<int>(0, 2)(random);
    if (damage == 0)
    {
      packet[std::uniform_int_distribution<std::size_t>(0, packet.size() - 1)(random)] ^=
        static_cast<std::uint8_t>(1u << (random() % 8));
    }
    else if (damage == 1)
    {
      for (int k = 0; k < 4; ++k)
      {
        packet[std::uniform_int_distribution<std::size_t>(0, packet.size() - 1)(random)] =
          static_cast<std::uint8_t>(random());
      }
    }
    else
    {
      packet.resize(std::uniform_int_distribution<std::size_t>(0, packet.size() - 1)(random));
    }

    aoc::FrameDecoder decoder(parameters);
    std::size_t keyframe = frame;
    while (!encoded.Intra[keyframe])
    {
      --keyframe;
    }
    for (std::size_t f = keyframe; f < frame; ++f)
    {
      decoder.Decode(encoded.Packets[f].data(), encoded.Packets[f].size());
    }
    try
    {
      const std::vector<float>& positions = decoder.Decode(packet.data(), packet.size());
      ++decoded;
      bool finite = true, inside = true;
      for (float value : positions)
      {
        finite = finite && std::isfinite(value);
        inside = inside && value >= lo - margin && value <= hi + margin;
      }
      AOC_CHECK_MSG(finite, "frame " + std::to_string(frame) + " trial " + std::to_string(trial));
      AOC_CHECK(positions.size() == 3 * decoder.CurrentTopology().NumberOfPoints);
      outsideBox += inside ? 0 : 1;
    }
    catch (const aoc::CodecError&)
    {
      ++refused;
      // A refused packet leaves the decoder on its last good frame, and the intact packet then
      // decodes as the encoder coded it.
      if (frame > keyframe)
      {
        AOC_CHECK(decoder.Reconstruction() == encoded.Reconstructions[frame - 1]);
        decoder.Decode(encoded.Packets[frame].data(), encoded.Packets[frame].size());
        AOC_CHECK(decoder.Reconstruction() == encoded.Reconstructions[frame]);
      }
    }
  }
  std::cout << "packet corruptions: " << RandomPacketCorruptions << " trials, " << refused
            << " clean errors, " << decoded << " decoded to finite coordinates (" << outsideBox
            << " of them outside 10x the sequence's bounding box)\n";
  AOC_CHECK(refused > 0);
}

} // namespace

int main()
{
  // Both modes without arrays, and the predictive mode with point, cell and field arrays.
  for (int run = 0; run <= aoc::NumberOfCodingModes; ++run)
  {
    const int mode = std::min(run, aoc::NumberOfCodingModes - 1);
    const bool withArrays = run == aoc::NumberOfCodingModes;
    const aoc::CodecParameters parameters = SweepParameters(static_cast<aoc::CodingMode>(mode));
    const aoctest::EncodedSequence encoded = EncodeSphere(parameters, withArrays);
    aoctest::ScratchFolder folder("sweep");
    const std::string original = folder / "sphere.aoc";
    aoctest::WriteSequence(original, parameters, encoded);
    const std::vector<std::uint8_t> bytes = aoctest::ReadBytes(original);
    std::cout << "mode " << mode << (withArrays ? " with arrays" : "") << ": sample file of "
              << bytes.size() << " bytes, " << NumberOfFrames << " frames\n";
    aoc::FileReader reader;
    reader.Open(original);
    const aoctest::DecodedFile decoded = aoctest::DecodeAll(reader);
    for (int f = 0; f < NumberOfFrames; ++f)
    {
      AOC_CHECK(decoded.Frames[f] && *decoded.Frames[f] == encoded.Reconstructions[f]);
    }
    SweepTruncations(bytes, encoded, folder);
    SweepRandomFileCorruptions(bytes, encoded, folder);
    const std::string other = folder / "other.aoc";
    aoctest::WriteSequence(other, parameters, EncodeSphere(parameters, withArrays, 5));
    SweepRecordRearrangements(original, other, encoded, folder);
    SweepRandomPacketCorruptions(parameters, encoded);
    SweepRandomPacketCorruptions(parameters, EncodeMixedCells(parameters));
  }
  return aoctest::Finish("TestCorruptionSweep");
}
