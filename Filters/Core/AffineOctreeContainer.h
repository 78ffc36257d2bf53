// The .aoc file container: header, checksummed frame records (packet, intra bit, time), trailer.
// The byte layout is specified in Docs/FORMAT.md; any change to it bumps the format version.
#ifndef AffineOctreeContainer_h
#define AffineOctreeContainer_h

#include "AffineOctreeCodec.h"

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace aoc
{

constexpr std::uint16_t FormatMajorVersion = 10;
constexpr std::uint16_t FormatMinorVersion = 0;

struct FrameRecord
{
  double Time = 0.0;
  std::uint64_t Offset = 0; // byte offset of the packet record in the file
  std::uint32_t Size = 0;   // payload bytes stored: the packet without its kind byte
  bool Intra = false;
};

/// Streams packets to `<path>.part-XXXX` in the target folder and renames it onto `path` only on
/// Commit(), so a failed or killed write never leaves a partial file or harms an existing one.
class FileWriter
{
public:
  FileWriter() = default;
  ~FileWriter(); // aborts (removes the temporary file) unless committed
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;

  /// Throws CodecError if the temporary file cannot be created (names the path and errno text).
  void Open(const std::string& path, const CodecParameters& parameters);
  /// `packet` is a FrameEncoder packet whose kind byte agrees with `intra` (else CodecError).
  void WriteFrame(double time, const std::vector<std::uint8_t>& packet, bool intra);
  /// Writes the trailer, flushes, and renames onto the target. Throws CodecError on failure.
  void Commit();
  void Abort();
  std::uint64_t BytesWritten() const { return this->Position; }

private:
  std::string TargetPath, TemporaryPath;
  std::FILE* File = nullptr;
  std::uint64_t Position = 0;
  std::vector<FrameRecord> Frames;
  /// The header until the first record (whose CRC it holds) or Commit() writes it.
  std::vector<std::uint8_t> PendingHeader;
  /// The header's CRC, which every check value covers, and the check value written last, which
  /// the next one is chained over.
  std::uint32_t FileCheck = 0, LastCheck = 0;
  void WriteHeader(std::uint32_t firstRecordCrc);
  void Write(const void* data, std::size_t size);
};

/// Random access to a .aoc file. Open() validates the header and the trailer and walks the record
/// headers; a damaged or missing trailer or record header falls back to a forward scan that
/// recovers every intact frame before the damage.
class FileReader
{
public:
  FileReader() = default;
  ~FileReader();
  FileReader(const FileReader&) = delete;
  FileReader& operator=(const FileReader&) = delete;

  /// Throws CodecError naming the file and the byte offset of the problem (bad magic, newer major
  /// version — naming both versions —, corrupt header). A damaged tail is not an error here: see
  /// Damage().
  void Open(const std::string& path);
  const CodecParameters& Parameters() const { return this->Params; }
  std::uint16_t MajorVersion() const { return this->Major; }
  std::uint16_t MinorVersion() const { return this->Minor; }
  std::size_t NumberOfFrames() const { return this->Frames.size(); }
  const FrameRecord& Frame(std::size_t index) const { return this->Frames.at(index); }
  std::vector<double> TimeValues() const;
  /// The nearest intra frame at or before `frame`.
  std::size_t KeyframeAtOrBefore(std::size_t frame) const;
  /// Reads and checksums one packet (kind byte restored, as FrameEncoder made it); throws
  /// CodecError naming the frame and its byte offset.
  std::vector<std::uint8_t> ReadPacket(std::size_t frame);
  /// Empty if the file is intact; otherwise what was wrong and where (frames after it are lost).
  const std::string& Damage() const { return this->DamageDescription; }
  std::uint64_t FileSize() const { return this->Size; }

private:
  std::string Path;
  std::FILE* File = nullptr;
  std::uint64_t Size = 0;
  std::uint16_t Major = 0, Minor = 0;
  CodecParameters Params;
  /// The header's CRC, which every check value covers.
  std::uint32_t FileCheck = 0;
  std::vector<FrameRecord> Frames;
  std::string DamageDescription;
};

/// CRC-32 (IEEE 802.3, reflected, as zlib's crc32).
std::uint32_t Crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

} // namespace aoc

#endif
