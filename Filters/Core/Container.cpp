// The .aoc container (Docs/FORMAT.md): every field is written and read byte by byte in
// little-endian order, so the format does not depend on the compiler's struct layout or the host's
// byte order.
#include "AffineOctreeContainer.h"
#include "ByteOrder.h"
#include "PacketLayout.h"
#include "RecordChain.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace aoc
{
namespace
{

constexpr char FileMagic[8] = { 'A', 'O', 'C', 'T', 'R', 'E', 'E', '\0' };
constexpr char TrailerMagic[8] = { 'A', 'O', 'C', 'T', 'E', 'N', 'D', '\0' };

// Header: magic[8] major:u16 minor:u16 headerSize:u32 ME:f64 bits:u32 keyframeInterval:u32
// mode:u8 reserved[3] firstRecordCrc:u32 (at byte 36) crc:u32. A later minor version may grow
// it; the CRC is always its last field. firstRecordCrc (the CRC-32 of record 0's bytes before its
// check value) makes the header, and so the chain of checks that starts from it, differ between
// files of the same parameters, which binds every record to its file without a random identifier.
constexpr std::size_t HeaderSize = 44;
constexpr std::size_t MaximumHeaderSize = 1 << 16;
constexpr std::size_t VersionPrefixSize = 16; // magic, major, minor, header size
// Record: varint descriptor (payload size << 2 | explicit time << 1 | intra), the time as f64 when
// it is explicit, the payload, check:u32, the CRC-32 of everything before it chained over the
// check value before the record (RecordChain.h). No tag: the check is what tells a record from
// damage, and every byte saved here is paid once per frame.
constexpr std::size_t MaximumRecordHeaderSize = 10 + 8;
constexpr std::size_t ChecksumSize = CheckValueSize;
// Keyframe index, right after the records: varint count, then per keyframe the varint frame and
// byte-offset differences from the previous keyframe (the first from frame 0 and offset H),
// check:u32 (tagged, chained over the last record's check value, so that the index vouches for
// the last record too).
constexpr std::size_t KeyframeIndexMinimumSize = 1 + ChecksumSize;
// Trailer: keyframeIndexOffset:u64 frameCount:u32 magic[8] crc:u32, the last bytes of the file.
constexpr std::size_t TrailerSize = 24;

constexpr std::uint64_t IntraBit = 0x1;
constexpr std::uint64_t ExplicitTimeBit = 0x2;
constexpr int DescriptorFlagBits = 2;

void PutU8(std::vector<std::uint8_t>& out, std::uint8_t value)
{
  out.push_back(value);
}

void PutBytes(std::vector<std::uint8_t>& out, const char* bytes, std::size_t size)
{
  out.insert(out.end(), bytes, bytes + size);
}

void PutCrc(std::vector<std::uint8_t>& out)
{
  PutU32(out, Crc32(out.data(), out.size()));
}

// The keyframe index and the trailer are checksummed as if their bytes followed a 4-byte tag that
// is not stored. A record's checksum starts from nothing, so neither can pass for a record when a
// scan meets it, even when its first bytes happen to read as a descriptor of the right length.
constexpr char KeyframeIndexCrcTag[4] = { 'A', 'O', 'C', 'K' };
constexpr char TrailerCrcTag[4] = { 'A', 'O', 'C', 'E' };

std::uint32_t TaggedCrc(const char (&tag)[4], const std::uint8_t* data, std::size_t size)
{
  return Crc32(data, size, Crc32(tag, sizeof(tag)));
}

void PutTaggedCrc(const char (&tag)[4], std::vector<std::uint8_t>& out)
{
  PutU32(out, TaggedCrc(tag, out.data(), out.size()));
}

bool HasTag(const std::uint8_t* bytes, const char* tag, std::size_t size)
{
  return std::memcmp(bytes, tag, size) == 0;
}

std::string ErrnoText(int error)
{
  return std::strerror(error);
}

std::string Quoted(const std::string& path)
{
  return "'" + path + "'";
}

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

/// Reads a varint from bytes[position, size); false if it runs off the end or overflows.
bool GetVarint(const std::uint8_t* bytes,
  std::size_t size,
  std::size_t& position,
  std::uint64_t& value)
{
  value = 0;
  for (int shift = 0; shift < 64 && position < size; shift += 7)
  {
    const std::uint8_t byte = bytes[position++];
    value |= static_cast<std::uint64_t>(byte & 0x7F) << shift;
    if ((byte & 0x80) == 0)
    {
      return true;
    }
  }
  return false;
}

/// The time `frame` is assumed to have unless its record stores one: the linear continuation of
/// the two frames before it (frame 1: one after frame 0), so regular time steps cost nothing.
double PredictedTime(const std::vector<FrameRecord>& records, std::size_t frame)
{
  if (frame == 0)
  {
    return std::numeric_limits<double>::quiet_NaN(); // frame 0 always stores its time
  }
  if (frame == 1)
  {
    return records[0].Time + 1.0;
  }
  return 2.0 * records[frame - 1].Time - records[frame - 2].Time;
}

std::size_t VarintSize(std::uint64_t value)
{
  std::size_t size = 1;
  while (value >= 0x80)
  {
    value >>= 7;
    ++size;
  }
  return size;
}

std::uint64_t Descriptor(const FrameRecord& record, bool explicitTime)
{
  return (std::uint64_t{ record.Size } << DescriptorFlagBits) |
    (explicitTime ? ExplicitTimeBit : 0) | (record.Intra ? IntraBit : 0);
}

/// A record's fields as read from its header.
struct RecordFields
{
  std::uint32_t PayloadSize = 0;
  bool Intra = false;
  bool ExplicitTime = false;
  double Time = 0.0;
  std::size_t HeaderSize = 0; // bytes before the payload
  std::uint64_t TotalSize() const { return this->HeaderSize + this->PayloadSize + ChecksumSize; }
};

bool ParseDescriptor(std::uint64_t descriptor, RecordFields& fields)
{
  const std::uint64_t size = descriptor >> DescriptorFlagBits;
  if (size > std::numeric_limits<std::uint32_t>::max())
  {
    return false;
  }
  fields.PayloadSize = static_cast<std::uint32_t>(size);
  fields.Intra = (descriptor & IntraBit) != 0;
  fields.ExplicitTime = (descriptor & ExplicitTimeBit) != 0;
  return true;
}

/// What the header of record `frame` holds, given the records before it.
RecordFields ExpectedFields(const std::vector<FrameRecord>& records, std::size_t frame)
{
  const FrameRecord& record = records[frame];
  RecordFields fields;
  fields.PayloadSize = record.Size;
  fields.Intra = record.Intra;
  fields.ExplicitTime = !SameBits(record.Time, PredictedTime(records, frame));
  fields.Time = record.Time;
  fields.HeaderSize =
    VarintSize(Descriptor(record, fields.ExplicitTime)) + (fields.ExplicitTime ? 8 : 0);
  return fields;
}

std::vector<std::uint8_t> RecordHeader(const FrameRecord& record, bool explicitTime)
{
  std::vector<std::uint8_t> header;
  header.reserve(MaximumRecordHeaderSize);
  AppendVarint(header, Descriptor(record, explicitTime));
  if (explicitTime)
  {
    PutF64(header, record.Time);
  }
  return header;
}

/// Parses the record header in bytes[0, available); false if it is not a well-formed one.
/// `predictedTime` is the time of a record that stores none.
bool ParseRecordHeader(const std::uint8_t* bytes,
  std::size_t available,
  double predictedTime,
  RecordFields& fields)
{
  std::size_t position = 0;
  std::uint64_t descriptor = 0;
  if (!GetVarint(bytes, available, position, descriptor) || !ParseDescriptor(descriptor, fields))
  {
    return false;
  }
  fields.Time = predictedTime;
  if (fields.ExplicitTime)
  {
    if (available - position < 8)
    {
      return false;
    }
    fields.Time = GetF64(bytes + position);
    position += 8;
  }
  fields.HeaderSize = position;
  return true;
}

struct Keyframe
{
  std::uint64_t Frame = 0;
  std::uint64_t Offset = 0;
};

/// `lastCheck` is the check value stored just before the index (the last record's, or the
/// header's in a file without records), `file` the header's CRC.
std::vector<std::uint8_t> KeyframeIndex(const std::vector<FrameRecord>& frames,
  std::uint64_t first,
  std::uint32_t lastCheck,
  std::uint32_t file)
{
  std::vector<std::uint8_t> index;
  std::vector<Keyframe> keyframes;
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    if (frames[i].Intra)
    {
      keyframes.push_back({ i, frames[i].Offset });
    }
  }
  AppendVarint(index, keyframes.size());
  Keyframe previous{ 0, first };
  for (const Keyframe& keyframe : keyframes)
  {
    AppendVarint(index, keyframe.Frame - previous.Frame);
    AppendVarint(index, keyframe.Offset - previous.Offset);
    previous = keyframe;
  }
  PutU32(index,
    ChainedCheck(
      TaggedCrc(KeyframeIndexCrcTag, index.data(), index.size()), lastCheck, frames.size(), file));
  return index;
}

/// Parses a whole keyframe index of a file of `frames` frames whose header's CRC is `file`, read
/// with the check value before it (which its own is chained over) first; false unless its check
/// value matches and no byte is left over.
bool ParseKeyframeIndex(const std::vector<std::uint8_t>& chainedIndex,
  std::uint64_t first,
  std::uint64_t frames,
  std::uint32_t file,
  std::vector<Keyframe>& keyframes)
{
  keyframes.clear();
  if (chainedIndex.size() < CheckValueSize + KeyframeIndexMinimumSize)
  {
    return false;
  }
  const std::uint8_t* index = chainedIndex.data() + CheckValueSize;
  const std::size_t checked = chainedIndex.size() - CheckValueSize - ChecksumSize;
  std::size_t position = 0;
  std::uint64_t count = 0;
  // Every keyframe takes at least two bytes, which bounds the allocation below.
  if (ChainedCheck(TaggedCrc(KeyframeIndexCrcTag, index, checked),
        GetU32(chainedIndex.data()),
        frames,
        file) != GetU32(index + checked) ||
    !GetVarint(index, checked, position, count) || count > (checked - position) / 2)
  {
    return false;
  }
  Keyframe current{ 0, first };
  for (std::uint64_t k = 0; k < count; ++k)
  {
    std::uint64_t frameStep = 0, offsetStep = 0;
    if (!GetVarint(index, checked, position, frameStep) ||
      !GetVarint(index, checked, position, offsetStep) || (k > 0 && frameStep == 0) ||
      (k > 0 && offsetStep == 0))
    {
      return false;
    }
    current.Frame += frameStep;
    current.Offset += offsetStep;
    keyframes.push_back(current);
  }
  return position == checked;
}

std::string RandomSuffix()
{
  std::random_device entropy;
  std::ostringstream suffix;
  suffix << ::getpid() << '-' << std::hex << entropy() << entropy();
  return suffix.str();
}

std::string FolderOf(const std::string& path)
{
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  return folder.empty() ? std::string(".") : folder.string();
}

// Makes a finished rename durable; a failure here cannot undo the rename, so it is not reported.
void SyncFolder(const std::string& folder)
{
  const int descriptor = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (descriptor >= 0)
  {
    ::fsync(descriptor);
    ::close(descriptor);
  }
}

std::string ProcessFileDescriptorPath(int descriptor)
{
  return "/proc/self/fd/" + std::to_string(descriptor);
}

} // namespace

// ---------------------------------------------------------------------------------------------
// FileWriter

FileWriter::~FileWriter()
{
  this->Abort();
}

void FileWriter::Open(const std::string& path, const CodecParameters& parameters)
{
  if (this->File)
  {
    throw CodecError("FileWriter: already writing " + Quoted(this->TargetPath) +
      "; commit or abort it before opening " + Quoted(path));
  }
  parameters.Validate(); // also guarantees the casts to unsigned header fields below

  // Preferred: an unnamed file (O_TMPFILE) that only gets a name at Commit(), so even a killed
  // process leaves nothing behind. Where the file system lacks it, a uniquely named `.part` file.
  const std::string folder = FolderOf(path);
  int descriptor = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (descriptor >= 0 && ::access(ProcessFileDescriptorPath(descriptor).c_str(), F_OK) != 0)
  {
    ::close(descriptor); // linking it at Commit() needs /proc
    descriptor = -1;
  }
  std::string temporaryPath;
  for (int attempt = 0; descriptor < 0 && attempt < 16; ++attempt)
  {
    temporaryPath = path + ".part-" + RandomSuffix();
    descriptor = ::open(temporaryPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (descriptor < 0 && errno != EEXIST)
    {
      break;
    }
  }
  if (descriptor < 0)
  {
    throw CodecError(
      "cannot create temporary file " + Quoted(temporaryPath) + ": " + ErrnoText(errno));
  }
  this->File = ::fdopen(descriptor, "wb");
  if (!this->File)
  {
    const int error = errno;
    ::close(descriptor);
    if (!temporaryPath.empty())
    {
      std::remove(temporaryPath.c_str());
    }
    throw CodecError("cannot open a stream on " + Quoted(temporaryPath) + ": " + ErrnoText(error));
  }
  this->TargetPath = path;
  this->TemporaryPath = temporaryPath;
  this->Position = 0;
  this->Frames.clear();

  // Written with the first record, whose CRC it holds.
  std::vector<std::uint8_t>& header = this->PendingHeader;
  header.clear();
  header.reserve(HeaderSize);
  PutBytes(header, FileMagic, sizeof(FileMagic));
  PutU16(header, FormatMajorVersion);
  PutU16(header, FormatMinorVersion);
  PutU32(header, static_cast<std::uint32_t>(HeaderSize));
  PutF64(header, parameters.MaximumError);
  PutU32(header, static_cast<std::uint32_t>(parameters.QuantizationBits));
  PutU32(header, static_cast<std::uint32_t>(parameters.KeyframeInterval));
  PutU8(header, static_cast<std::uint8_t>(parameters.Mode));
  PutU8(header, 0);
  PutU16(header, 0);
}

void FileWriter::WriteHeader(std::uint32_t firstRecordCrc)
{
  std::vector<std::uint8_t> header = std::move(this->PendingHeader);
  this->PendingHeader.clear();
  PutU32(header, firstRecordCrc);
  PutCrc(header);
  this->Write(header.data(), header.size());
  this->FileCheck = GetU32(header.data() + header.size() - ChecksumSize);
  this->LastCheck = this->FileCheck;
}

void FileWriter::WriteFrame(double time, const std::vector<std::uint8_t>& packet, bool intra)
{
  if (!this->File)
  {
    throw CodecError("FileWriter: WriteFrame called with no open file");
  }
  const std::size_t frame = this->Frames.size();
  if (frame == 0 && !intra)
  {
    throw CodecError("FileWriter: the first frame of " + Quoted(this->TargetPath) +
      " must be intra coded (nothing precedes it)");
  }
  if (!std::isfinite(time))
  {
    throw CodecError("FileWriter: frame " + std::to_string(frame) + " has a non-finite time value");
  }
  if (packet.empty() || packet[0] != PacketKindByte(intra))
  {
    throw CodecError("FileWriter: frame " + std::to_string(frame) + " is not " +
      (intra ? "an intra" : "a predicted") + " codec packet (its first byte must be the kind '" +
      static_cast<char>(PacketKindByte(intra)) + "')");
  }
  // The kind byte repeats the record's intra bit, so only the rest of the packet is stored.
  const std::size_t payloadSize = packet.size() - 1;
  if (payloadSize > std::numeric_limits<std::uint32_t>::max() ||
    frame >= std::numeric_limits<std::uint32_t>::max())
  {
    throw CodecError("FileWriter: frame " + std::to_string(frame) +
      " exceeds the format's limits (" + std::to_string(packet.size()) + " bytes)");
  }
  FrameRecord record;
  record.Time = time;
  record.Size = static_cast<std::uint32_t>(payloadSize);
  record.Intra = intra;
  const bool explicitTime = !SameBits(time, PredictedTime(this->Frames, this->Frames.size()));
  const std::vector<std::uint8_t> header = RecordHeader(record, explicitTime);
  const std::uint32_t ownCrc =
    Crc32(packet.data() + 1, payloadSize, Crc32(header.data(), header.size()));
  if (frame == 0)
  {
    this->WriteHeader(ownCrc);
  }
  record.Offset = this->Position;
  std::vector<std::uint8_t> check;
  PutU32(check, ChainedCheck(ownCrc, this->LastCheck, frame, this->FileCheck));
  this->Write(header.data(), header.size());
  this->Write(packet.data() + 1, payloadSize);
  this->Write(check.data(), check.size());
  this->LastCheck = GetU32(check.data());
  this->Frames.push_back(record);
}

void FileWriter::Commit()
{
  if (!this->File)
  {
    throw CodecError("FileWriter: Commit called with no open file");
  }
  if (this->Frames.empty())
  {
    this->WriteHeader(0);
  }
  const std::uint64_t keyframeIndexOffset = this->Position;
  const std::vector<std::uint8_t> keyframeIndex =
    KeyframeIndex(this->Frames, HeaderSize, this->LastCheck, this->FileCheck);
  this->Write(keyframeIndex.data(), keyframeIndex.size());
  std::vector<std::uint8_t> trailer;
  trailer.reserve(TrailerSize);
  PutU64(trailer, keyframeIndexOffset);
  PutU32(trailer, static_cast<std::uint32_t>(this->Frames.size()));
  PutBytes(trailer, TrailerMagic, sizeof(TrailerMagic));
  PutTaggedCrc(TrailerCrcTag, trailer);
  this->Write(trailer.data(), trailer.size());

  auto fail = [this](const std::string& what, int error)
  {
    const std::string message = "cannot write " + Quoted(this->TargetPath) + " (" + what +
      "): " + ErrnoText(error) + "; the previous file, if any, is untouched";
    this->Abort();
    throw CodecError(message);
  };
  if (std::fflush(this->File) != 0)
  {
    fail("flushing", errno);
  }
  const int descriptor = ::fileno(this->File);
  if (::fsync(descriptor) != 0)
  {
    fail("syncing to disk", errno);
  }
  if (this->TemporaryPath.empty())
  {
    // The unnamed file gets its `.part` name only now, complete, and is renamed at once.
    std::string candidate;
    int result = -1;
    for (int attempt = 0; result != 0 && attempt < 16; ++attempt)
    {
      candidate = this->TargetPath + ".part-" + RandomSuffix();
      result = ::linkat(AT_FDCWD,
        ProcessFileDescriptorPath(descriptor).c_str(),
        AT_FDCWD,
        candidate.c_str(),
        AT_SYMLINK_FOLLOW);
      if (result != 0 && errno != EEXIST)
      {
        break;
      }
    }
    if (result != 0)
    {
      fail("naming the temporary file " + Quoted(candidate), errno);
    }
    this->TemporaryPath = candidate;
  }
  const int closed = std::fclose(this->File);
  this->File = nullptr;
  if (closed != 0)
  {
    fail("closing " + Quoted(this->TemporaryPath), errno);
  }
  if (std::rename(this->TemporaryPath.c_str(), this->TargetPath.c_str()) != 0)
  {
    fail("renaming " + Quoted(this->TemporaryPath) + " onto it", errno);
  }
  SyncFolder(FolderOf(this->TargetPath));
  this->TemporaryPath.clear();
  this->TargetPath.clear();
  this->Frames.clear();
}

void FileWriter::Abort()
{
  if (this->File)
  {
    std::fclose(this->File);
    this->File = nullptr;
  }
  if (!this->TemporaryPath.empty())
  {
    std::remove(this->TemporaryPath.c_str());
    this->TemporaryPath.clear();
  }
  this->TargetPath.clear();
  this->Frames.clear();
  this->PendingHeader.clear();
  this->Position = 0;
}

void FileWriter::Write(const void* data, std::size_t size)
{
  if (size > 0 && std::fwrite(data, 1, size, this->File) != size)
  {
    const std::string message = "cannot write " + Quoted(this->TargetPath) + " at byte " +
      std::to_string(this->Position) + ": " + ErrnoText(errno) +
      "; the previous file, if any, is untouched";
    this->Abort();
    throw CodecError(message);
  }
  this->Position += size;
}

// ---------------------------------------------------------------------------------------------
// FileReader

namespace
{

/// Bounded reads: every request is checked against the size found at Open(), so a corrupt size
/// field can neither read past the end nor allocate more than the file holds.
class BoundedFile
{
public:
  BoundedFile(std::FILE* file, std::uint64_t size)
    : File(file)
    , Size(size)
  {
  }

  bool Contains(std::uint64_t offset, std::uint64_t size) const
  {
    return offset <= this->Size && size <= this->Size - offset;
  }

  bool Read(std::uint64_t offset, std::size_t size, std::uint8_t* out) const
  {
    if (!this->Contains(offset, size) ||
      offset > static_cast<std::uint64_t>(std::numeric_limits<off_t>::max()))
    {
      return false;
    }
    return ::fseeko(this->File, static_cast<off_t>(offset), SEEK_SET) == 0 &&
      std::fread(out, 1, size, this->File) == size;
  }

  bool Read(std::uint64_t offset, std::size_t size, std::vector<std::uint8_t>& out) const
  {
    if (!this->Contains(offset, size))
    {
      return false;
    }
    out.resize(size);
    return this->Read(offset, size, out.data());
  }

private:
  std::FILE* File;
  std::uint64_t Size;
};

/// Runs `action` when the scope is left by an exception, so a failed Open() leaves no half-state.
template<typename Action>
class OnFailure
{
public:
  explicit OnFailure(Action action)
    : Run(std::move(action))
  {
  }
  ~OnFailure()
  {
    if (std::uncaught_exceptions() > this->Exceptions)
    {
      this->Run();
    }
  }
  OnFailure(const OnFailure&) = delete;
  OnFailure& operator=(const OnFailure&) = delete;

private:
  Action Run;
  int Exceptions = std::uncaught_exceptions();
};

std::string FramesText(std::size_t count)
{
  return std::to_string(count) + (count == 1 ? " frame" : " frames");
}

/// What a damage message says of the frames before the damaged one.
std::string IntactBefore(std::size_t count)
{
  return count == 0 ? std::string("no frame precedes it")
    : count == 1    ? std::string("the frame before it is intact")
                    : "the " + std::to_string(count) + " frames before it are intact";
}

std::string VersionText(std::uint16_t major, std::uint16_t minor)
{
  return std::to_string(major) + "." + std::to_string(minor);
}

/// Reads and parses the record header at `position`, no further than `end`; false if it is not a
/// well-formed one. `predictedTime` is the time of a record that stores none.
bool ReadRecordHeader(const BoundedFile& file,
  std::uint64_t position,
  std::uint64_t end,
  double predictedTime,
  RecordFields& fields)
{
  std::uint8_t head[MaximumRecordHeaderSize];
  const std::size_t available =
    static_cast<std::size_t>(std::min<std::uint64_t>(end - position, MaximumRecordHeaderSize));
  return file.Read(position, available, head) &&
    ParseRecordHeader(head, available, predictedTime, fields);
}

FrameRecord RecordAt(const RecordFields& fields, std::uint64_t offset)
{
  FrameRecord record;
  record.Time = fields.Time;
  record.Offset = offset;
  record.Size = fields.PayloadSize;
  record.Intra = fields.Intra;
  return record;
}

} // namespace

FileReader::~FileReader()
{
  if (this->File)
  {
    std::fclose(this->File);
  }
}

void FileReader::Open(const std::string& path)
{
  if (this->File)
  {
    std::fclose(this->File);
    this->File = nullptr;
  }
  this->Path = path;
  this->Size = 0;
  this->Major = this->Minor = 0;
  this->Params = CodecParameters();
  this->Frames.clear();
  this->DamageDescription.clear();

  const OnFailure closeOnFailure(
    [this]()
    {
      if (this->File)
      {
        std::fclose(this->File);
        this->File = nullptr;
      }
      this->Frames.clear();
    });
  const std::string where = Quoted(path);
  this->File = std::fopen(path.c_str(), "rb");
  if (!this->File)
  {
    throw CodecError("cannot open " + where + ": " + ErrnoText(errno));
  }
  struct stat status;
  if (::fstat(::fileno(this->File), &status) != 0)
  {
    throw CodecError("cannot inspect " + where + ": " + ErrnoText(errno));
  }
  if (!S_ISREG(status.st_mode))
  {
    throw CodecError(where + " is not a regular file");
  }
  this->Size = static_cast<std::uint64_t>(status.st_size);
  const BoundedFile file(this->File, this->Size);

  // The version comes before anything else: a newer major version may lay out the rest differently.
  std::uint8_t prefix[VersionPrefixSize];
  if (!file.Read(0, sizeof(FileMagic), prefix) || !HasTag(prefix, FileMagic, sizeof(FileMagic)))
  {
    throw CodecError(where + " is not an AffineOctree file (no \"AOCTREE\" magic at byte 0)");
  }
  if (!file.Read(0, VersionPrefixSize, prefix))
  {
    throw CodecError(
      where + ": truncated header (the file has only " + std::to_string(this->Size) + " bytes)");
  }
  this->Major = GetU16(prefix + 8);
  this->Minor = GetU16(prefix + 10);
  // Formats 1 and 2 were never released outside development builds; their layouts are not read.
  if (this->Major != FormatMajorVersion)
  {
    throw CodecError(where + " uses file format version " + VersionText(this->Major, this->Minor) +
      ", which this reader (format version " + VersionText(FormatMajorVersion, FormatMinorVersion) +
      ") cannot read" +
      (this->Major > FormatMajorVersion ? "; a newer AffineOctree is needed"
                                        : "; re-encode it from the original data"));
  }
  const std::uint32_t headerSize = GetU32(prefix + 12);
  if (headerSize < HeaderSize || headerSize > MaximumHeaderSize)
  {
    throw CodecError(where + ": corrupt header (header size " + std::to_string(headerSize) +
      " at byte 12 is impossible)");
  }
  std::vector<std::uint8_t> header;
  if (!file.Read(0, headerSize, header))
  {
    throw CodecError(where + ": truncated header (" + std::to_string(headerSize) +
      " bytes expected, the file has " + std::to_string(this->Size) + ")");
  }
  const std::uint32_t storedCrc = GetU32(header.data() + headerSize - 4);
  this->FileCheck = storedCrc;
  if (Crc32(header.data(), headerSize - 4) != storedCrc)
  {
    throw CodecError(where + ": corrupt header (checksum mismatch at byte " +
      std::to_string(headerSize - 4) + ")");
  }
  this->Params.MaximumError = GetF64(header.data() + 16);
  const std::uint32_t bits = GetU32(header.data() + 24);
  const std::uint32_t keyframeInterval = GetU32(header.data() + 28);
  const std::uint8_t mode = header[32];
  if (bits > static_cast<std::uint32_t>(std::numeric_limits<int>::max()) ||
    keyframeInterval > static_cast<std::uint32_t>(std::numeric_limits<int>::max()))
  {
    throw CodecError(where + ": corrupt header (quantization bits " + std::to_string(bits) +
      ", keyframe interval " + std::to_string(keyframeInterval) + ")");
  }
  this->Params.QuantizationBits = static_cast<int>(bits);
  this->Params.KeyframeInterval = static_cast<int>(keyframeInterval);
  this->Params.Mode = static_cast<CodingMode>(mode);
  try
  {
    this->Params.Validate();
  }
  catch (const CodecError& error)
  {
    throw CodecError(where + ": invalid codec parameters in the header: " + error.what());
  }

  // The trailer gives the frame count and where the records end, the keyframe index there where
  // the keyframes are; the record headers, walked from the first, give each frame's offset, size,
  // intra bit and time without reading any payload, and must agree with the keyframe index. Any
  // inconsistency sends us to the forward scan instead. An intact trailer still tells the scan
  // where the records end, even if a record header or the keyframe index is damaged.
  std::uint64_t trailerRecordsEnd = std::numeric_limits<std::uint64_t>::max();
  const auto walkProblem = [&]() -> std::string
  {
    if (this->Size < headerSize + TrailerSize)
    {
      return "no trailer (the file ends at byte " + std::to_string(this->Size) + ")";
    }
    const std::uint64_t trailerOffset = this->Size - TrailerSize;
    std::uint8_t trailer[TrailerSize];
    if (!file.Read(trailerOffset, TrailerSize, trailer) ||
      !HasTag(trailer + 12, TrailerMagic, sizeof(TrailerMagic)))
    {
      return "no trailer magic at byte " + std::to_string(trailerOffset + 12);
    }
    if (TaggedCrc(TrailerCrcTag, trailer, TrailerSize - 4) != GetU32(trailer + TrailerSize - 4))
    {
      return "trailer checksum mismatch at byte " + std::to_string(trailerOffset);
    }
    const std::uint64_t recordsEnd = GetU64(trailer);
    const std::uint32_t count = GetU32(trailer + 8);
    if (recordsEnd < headerSize || recordsEnd > trailerOffset ||
      trailerOffset - recordsEnd < KeyframeIndexMinimumSize)
    {
      return "the trailer's keyframe index offset " + std::to_string(recordsEnd) +
        " does not fit the file";
    }
    trailerRecordsEnd = recordsEnd;
    std::vector<std::uint8_t> index;
    std::vector<Keyframe> keyframes;
    if (!file.Read(recordsEnd - CheckValueSize,
          static_cast<std::size_t>(trailerOffset - recordsEnd + CheckValueSize),
          index) ||
      !ParseKeyframeIndex(index, headerSize, count, this->FileCheck, keyframes))
    {
      return "the keyframe index at byte " + std::to_string(recordsEnd) +
        " does not check (damaged, or the records before it changed)";
    }
    // Every record takes at least 5 bytes, which bounds the allocation below.
    if (count > (recordsEnd - headerSize) / (1 + ChecksumSize))
    {
      return "the trailer's frame count " + std::to_string(count) + " cannot fit the file";
    }
    std::vector<FrameRecord> frames;
    frames.reserve(count);
    std::uint64_t position = headerSize;
    std::size_t listed = 0;
    for (std::uint32_t i = 0; i < count; ++i)
    {
      RecordFields fields;
      const std::string frame =
        "frame " + std::to_string(i) + " at byte " + std::to_string(position);
      if (!ReadRecordHeader(file, position, recordsEnd, PredictedTime(frames, i), fields) ||
        fields.TotalSize() > recordsEnd - position || !std::isfinite(fields.Time) ||
        (i == 0 && !fields.Intra))
      {
        return "the record header of " + frame + " is unreadable or inconsistent";
      }
      const bool indexed = listed < keyframes.size() && keyframes[listed].Frame == i;
      if (fields.Intra != indexed || (indexed && keyframes[listed].Offset != position))
      {
        return "the record header of " + frame + " disagrees with the keyframe index";
      }
      listed += indexed ? 1 : 0;
      frames.push_back(RecordAt(fields, position));
      position += fields.TotalSize();
    }
    if (position != recordsEnd || listed != keyframes.size())
    {
      return "the " + std::to_string(count) + " records end at byte " + std::to_string(position) +
        ", not where the keyframe index begins (byte " + std::to_string(recordsEnd) + ")";
    }
    this->Frames = std::move(frames);
    return std::string();
  }();
  if (walkProblem.empty())
  {
    return;
  }

  // Forward scan: keep every intact record (its check value matches at its place), in order, up
  // to the first one that is not.
  std::uint64_t position = headerSize;
  std::vector<RecordPlace> places;
  std::vector<std::uint8_t> record;
  for (;;)
  {
    const std::size_t frame = this->Frames.size();
    const std::uint64_t left = this->Size - position;
    RecordFields fields;
    std::string stop;
    if (left == 0)
    {
      stop = "the file ends here, with no trailer";
    }
    else if (!ReadRecordHeader(
               file, position, this->Size, PredictedTime(this->Frames, frame), fields))
    {
      stop = "truncated or malformed record header";
    }
    else if (fields.TotalSize() > left)
    {
      stop = "truncated record (" + std::to_string(fields.PayloadSize) +
        " payload bytes announced, " + std::to_string(left - fields.HeaderSize) + " left)";
    }
    else if (!file.Read(position - CheckValueSize,
               static_cast<std::size_t>(fields.TotalSize() + CheckValueSize),
               record))
    {
      stop = "read error";
    }
    else
    {
      const ChainedRecord chained(record.data(), record.size(), frame, this->FileCheck);
      const RecordPlace* home = chained.Checks() ? nullptr : chained.PlaceWhereItChecks(places);
      if (home)
      {
        // Put here by a copy or a move: that, not the trailer or the index it displaced, is the
        // damage to report.
        this->DamageDescription = where + ": frame " + std::to_string(frame) + " at byte " +
          std::to_string(position) + " holds " + chained.Failure(home) + "; " +
          IntactBefore(frame) + ", any later frames are lost";
        return;
      }
      if (!chained.Checks())
      {
        stop = chained.Failure(nullptr);
      }
      else if (!std::isfinite(fields.Time) || (frame == 0 && !fields.Intra))
      {
        stop = "inconsistent record header";
      }
      else
      {
        places.push_back({ frame, position, chained.Preceding() });
        this->Frames.push_back(RecordAt(fields, position));
        position += fields.TotalSize();
        continue;
      }
    }
    if (position == trailerRecordsEnd)
    {
      this->DamageDescription = where + ": the keyframe index at byte " + std::to_string(position) +
        " or the trailer disagrees with the records (" + walkProblem +
        "); a forward scan recovered all " + FramesText(frame);
      return;
    }
    std::vector<std::uint8_t> rest;
    std::vector<Keyframe> keyframes;
    // The index holds at most two 10-byte varints a frame, which bounds what is read here.
    if (left > TrailerSize && left - TrailerSize <= KeyframeIndexMinimumSize + 10 + 20 * frame &&
      file.Read(position - CheckValueSize,
        static_cast<std::size_t>(left - TrailerSize + CheckValueSize),
        rest) &&
      ParseKeyframeIndex(rest, headerSize, frame, this->FileCheck, keyframes))
    {
      // An intact keyframe index follows the last record: only the trailer is damaged.
      this->DamageDescription = where + ": the records end at byte " + std::to_string(position) +
        " with an intact keyframe index, but the trailer is damaged (" + walkProblem +
        "); a forward scan recovered all " + FramesText(frame);
      return;
    }
    this->DamageDescription = where + ": frame " + std::to_string(frame) + " at byte " +
      std::to_string(position) + ": " + stop + "; " + IntactBefore(frame) +
      ", any later frames are lost (" + walkProblem + ")";
    return;
  }
}

std::vector<double> FileReader::TimeValues() const
{
  std::vector<double> times;
  times.reserve(this->Frames.size());
  for (const FrameRecord& record : this->Frames)
  {
    times.push_back(record.Time);
  }
  return times;
}

std::size_t FileReader::KeyframeAtOrBefore(std::size_t frame) const
{
  if (frame >= this->Frames.size())
  {
    throw CodecError(Quoted(this->Path) + ": frame " + std::to_string(frame) +
      " is out of range (the file has " + std::to_string(this->Frames.size()) + " frames)");
  }
  // Frame 0 is intra in every file Open() accepts, so the search always ends.
  while (!this->Frames[frame].Intra)
  {
    --frame;
  }
  return frame;
}

std::vector<std::uint8_t> FileReader::ReadPacket(std::size_t frame)
{
  if (!this->File)
  {
    throw CodecError("FileReader: ReadPacket called with no open file");
  }
  if (frame >= this->Frames.size())
  {
    throw CodecError(Quoted(this->Path) + ": frame " + std::to_string(frame) +
      " is out of range (the file has " + std::to_string(this->Frames.size()) + " frames)");
  }
  const FrameRecord& expected = this->Frames[frame];
  const auto fail = [&](const std::string& what)
  {
    return CodecError(Quoted(this->Path) + ": frame " + std::to_string(frame) + " at byte " +
      std::to_string(expected.Offset) + ": " + what);
  };
  const BoundedFile file(this->File, this->Size);
  const RecordFields expectedFields = ExpectedFields(this->Frames, frame);
  const std::size_t recordSize = static_cast<std::size_t>(expectedFields.TotalSize());
  // With the check value before it, which its own is chained over.
  std::vector<std::uint8_t> chainedRecord;
  if (!file.Read(expected.Offset - CheckValueSize, recordSize + CheckValueSize, chainedRecord))
  {
    throw fail("cannot read its " + std::to_string(recordSize) + " bytes (the file has " +
      std::to_string(this->Size) + ")");
  }
  const std::uint8_t* record = chainedRecord.data() + CheckValueSize;
  RecordFields fields;
  if (!ParseRecordHeader(record, recordSize, PredictedTime(this->Frames, frame), fields) ||
    fields.HeaderSize != expectedFields.HeaderSize || fields.PayloadSize != expected.Size ||
    fields.Intra != expected.Intra || !SameBits(fields.Time, expected.Time))
  {
    throw fail("the record header disagrees with the one read when the file was opened");
  }
  const ChainedRecord chained(chainedRecord.data(), chainedRecord.size(), frame, this->FileCheck);
  if (!chained.Checks())
  {
    // Only now, on the error path, every other place is read, to tell a record that belongs
    // elsewhere in this file from a damaged one.
    std::vector<RecordPlace> places;
    for (std::size_t other = 0; other < this->Frames.size(); ++other)
    {
      std::uint8_t preceding[CheckValueSize];
      const std::uint64_t offset = this->Frames[other].Offset;
      if (other != frame && file.Read(offset - CheckValueSize, CheckValueSize, preceding))
      {
        places.push_back({ other, offset, GetU32(preceding) });
      }
    }
    throw fail(chained.Failure(chained.PlaceWhereItChecks(places)));
  }
  std::vector<std::uint8_t> packet(1 + fields.PayloadSize);
  packet[0] = PacketKindByte(expected.Intra);
  std::copy_n(record + fields.HeaderSize, fields.PayloadSize, packet.begin() + 1);
  return packet;
}

} // namespace aoc
