// The piece index (Docs/FORMAT.md, "Piece index"): every field little-endian, byte by byte, and
// one CRC-32 over the whole file, the last four bytes.
#include "PieceIndex.h"

#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"
#include "ByteOrder.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

namespace aoc
{
namespace
{

constexpr std::size_t MaximumPathDepth = 64;
constexpr std::size_t MaximumStringSize = 1 << 16;
constexpr std::size_t ChecksumSize = 4;

class ByteSink
{
public:
  std::vector<std::uint8_t> Bytes;
  void Unsigned(std::uint64_t value, int bytes) { PutUnsigned(this->Bytes, value, bytes); }
  void Double(double value) { PutF64(this->Bytes, value); }
  void Text(const std::string& text)
  {
    this->Unsigned(text.size(), 4);
    this->Bytes.insert(this->Bytes.end(), text.begin(), text.end());
  }
};

/// Reads fields in order; every read names what it reads, so a short file says where and what.
class ByteSource
{
public:
  ByteSource(const std::uint8_t* data, std::size_t size, const std::string& source)
    : Data(data)
    , Size(size)
    , Source(source)
  {
  }
  std::size_t Offset = 0;

  [[noreturn]] void Fail(const std::string& what, std::size_t offset) const
  {
    throw CodecError(
      "piece index " + this->Source + ": " + what + " at byte offset " + std::to_string(offset));
  }
  const std::uint8_t* Take(std::size_t bytes, const std::string& what)
  {
    if (this->Size - this->Offset < bytes)
    {
      this->Fail("truncated in " + what, this->Offset);
    }
    const std::uint8_t* start = this->Data + this->Offset;
    this->Offset += bytes;
    return start;
  }
  std::uint64_t Unsigned(int bytes, const std::string& what)
  {
    return GetUnsigned(this->Take(bytes, what), bytes);
  }
  double Double(const std::string& what) { return GetF64(this->Take(8, what)); }
  std::string Text(const std::string& what)
  {
    const std::size_t at = this->Offset;
    const std::uint64_t size = this->Unsigned(4, what);
    if (size > MaximumStringSize)
    {
      this->Fail(what + " declares " + std::to_string(size) + " bytes", at);
    }
    const std::uint8_t* start = this->Take(static_cast<std::size_t>(size), what);
    return std::string(reinterpret_cast<const char*>(start), static_cast<std::size_t>(size));
  }
  /// A count of items of at least `itemBytes` each that must fit in what is left.
  std::size_t Count(int bytes, std::size_t itemBytes, const std::string& what)
  {
    const std::size_t at = this->Offset;
    const std::uint64_t count = this->Unsigned(bytes, what);
    if (count > (this->Size - this->Offset) / itemBytes)
    {
      this->Fail(what + " " + std::to_string(count) + " exceeds the file", at);
    }
    return static_cast<std::size_t>(count);
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::string Source;
};

std::string PieceName(std::size_t piece, const PieceEntry& entry)
{
  return "piece " + std::to_string(piece) + " (\"" + entry.FileName + "\")";
}

std::string RandomSuffix()
{
  std::random_device entropy;
  std::ostringstream suffix;
  suffix << std::hex << entropy() << entropy();
  return suffix.str();
}

} // namespace

void ValidatePieceIndex(const PieceIndex& index)
{
  if (index.Hierarchy > PieceHierarchy::PartitionedCollection)
  {
    throw CodecError(
      "piece index: unknown hierarchy kind " + std::to_string(static_cast<int>(index.Hierarchy)));
  }
  for (std::size_t piece = 0; piece < index.Pieces.size(); ++piece)
  {
    const PieceEntry& entry = index.Pieces[piece];
    const std::filesystem::path name(entry.FileName);
    bool leaves = name.empty() || name.is_absolute() || entry.FileName.size() > MaximumStringSize;
    for (const auto& part : name)
    {
      leaves = leaves || part == "..";
    }
    if (leaves)
    {
      throw CodecError(PieceName(piece, entry) +
        ": a piece file name must be a relative path inside the index's folder");
    }
    if (entry.NumberOfFrames != index.TimeValues.size())
    {
      throw CodecError(PieceName(piece, entry) + " has " + std::to_string(entry.NumberOfFrames) +
        " frames, the index " + std::to_string(index.TimeValues.size()));
    }
    if (entry.Path.size() > MaximumPathDepth)
    {
      throw CodecError(PieceName(piece, entry) + ": its block path has " +
        std::to_string(entry.Path.size()) + " levels, more than " +
        std::to_string(MaximumPathDepth));
    }
    for (const HierarchyLevel& level : entry.Path)
    {
      if (level.Name.size() > MaximumStringSize)
      {
        throw CodecError(PieceName(piece, entry) + ": a block name is longer than " +
          std::to_string(MaximumStringSize) + " bytes");
      }
    }
  }
}

std::vector<std::uint8_t> SerializePieceIndex(const PieceIndex& index)
{
  ValidatePieceIndex(index);
  ByteSink out;
  out.Bytes.assign(PieceIndexMagic, PieceIndexMagic + sizeof(PieceIndexMagic));
  out.Unsigned(PieceIndexMajorVersion, 2);
  out.Unsigned(PieceIndexMinorVersion, 2);
  out.Unsigned(static_cast<std::uint8_t>(index.Hierarchy), 1);
  out.Unsigned(0, 3);
  out.Unsigned(index.TimeValues.size(), 4);
  out.Unsigned(index.Pieces.size(), 4);
  for (double time : index.TimeValues)
  {
    out.Double(time);
  }
  for (const PieceEntry& entry : index.Pieces)
  {
    out.Text(entry.FileName);
    out.Unsigned(entry.NumberOfFrames, 4);
    out.Unsigned(entry.FileSize, 8);
    out.Unsigned(entry.Path.size(), 4);
    for (const HierarchyLevel& level : entry.Path)
    {
      out.Unsigned(level.ChildIndex, 4);
      out.Text(level.Name);
    }
  }
  out.Unsigned(Crc32(out.Bytes.data(), out.Bytes.size()), 4);
  return out.Bytes;
}

PieceIndex ParsePieceIndex(const std::uint8_t* data, std::size_t size, const std::string& source)
{
  ByteSource in(data, size, source);
  if (size < sizeof(PieceIndexMagic) ||
    std::memcmp(data, PieceIndexMagic, sizeof(PieceIndexMagic)) != 0)
  {
    in.Fail("not a piece index (no \"AOCTPIDX\" magic)", 0);
  }
  in.Offset = sizeof(PieceIndexMagic);
  const std::size_t versionAt = in.Offset;
  const auto major = static_cast<std::uint16_t>(in.Unsigned(2, "the major version"));
  const auto minor = static_cast<std::uint16_t>(in.Unsigned(2, "the minor version"));
  if (major != PieceIndexMajorVersion)
  {
    in.Fail("version " + std::to_string(major) + "." + std::to_string(minor) +
        " (this reader reads " + std::to_string(PieceIndexMajorVersion) + ".x)",
      versionAt);
  }
  if (size < in.Offset + ChecksumSize)
  {
    in.Fail("truncated before its checksum", size);
  }
  const std::size_t crcAt = size - ChecksumSize;
  ByteSource crcField(data + crcAt, ChecksumSize, source);
  if (crcField.Unsigned(4, "the checksum") != Crc32(data, crcAt))
  {
    in.Fail("checksum mismatch (the file is damaged)", crcAt);
  }
  // The checksum vouches for the bytes; the checks below catch a writer that broke the rules.
  ByteSource body(data, crcAt, source);
  body.Offset = in.Offset;
  PieceIndex index;
  const std::size_t hierarchyAt = body.Offset;
  const auto hierarchy = body.Unsigned(1, "the hierarchy kind");
  if (hierarchy > static_cast<std::uint8_t>(PieceHierarchy::PartitionedCollection))
  {
    body.Fail("unknown hierarchy kind " + std::to_string(hierarchy), hierarchyAt);
  }
  index.Hierarchy = static_cast<PieceHierarchy>(hierarchy);
  body.Take(3, "the reserved bytes");
  const std::size_t frames = body.Count(4, 8, "the frame count");
  const std::size_t pieces = body.Count(4, 20, "the piece count");
  index.TimeValues.resize(frames);
  for (double& time : index.TimeValues)
  {
    time = body.Double("the time values");
  }
  index.Pieces.resize(pieces);
  for (std::size_t piece = 0; piece < pieces; ++piece)
  {
    const std::string what = "piece " + std::to_string(piece);
    PieceEntry& entry = index.Pieces[piece];
    entry.FileName = body.Text(what + "'s file name");
    entry.NumberOfFrames = static_cast<std::uint32_t>(body.Unsigned(4, what + "'s frame count"));
    entry.FileSize = body.Unsigned(8, what + "'s file size");
    const std::size_t depthAt = body.Offset;
    entry.Path.resize(body.Count(4, 8, what + "'s path depth"));
    if (entry.Path.size() > MaximumPathDepth)
    {
      body.Fail(what + "'s path depth " + std::to_string(entry.Path.size()), depthAt);
    }
    for (HierarchyLevel& level : entry.Path)
    {
      level.ChildIndex = static_cast<std::uint32_t>(body.Unsigned(4, what + "'s block index"));
      level.Name = body.Text(what + "'s block name");
    }
  }
  if (body.Offset != crcAt)
  {
    body.Fail(std::to_string(crcAt - body.Offset) + " bytes after the last piece", body.Offset);
  }
  try
  {
    ValidatePieceIndex(index);
  }
  catch (const CodecError& error)
  {
    throw CodecError("piece index " + source + ": " + error.what());
  }
  return index;
}

void WritePieceIndex(const std::string& path, const PieceIndex& index)
{
  const std::vector<std::uint8_t> bytes = SerializePieceIndex(index);
  const std::string temporary = path + ".part-" + RandomSuffix();
  {
    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
    stream.write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    stream.close();
    if (!stream)
    {
      const int error = errno;
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw CodecError("cannot write the piece index " + path + ": " + std::strerror(error));
    }
  }
  std::error_code renameError;
  std::filesystem::rename(temporary, path, renameError);
  if (renameError)
  {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw CodecError("cannot write the piece index " + path + ": " + renameError.message());
  }
}

PieceIndex ReadPieceIndex(const std::string& path)
{
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
  {
    throw CodecError("cannot open the piece index " + path + ": " + std::strerror(errno));
  }
  const std::vector<std::uint8_t> bytes(
    (std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  return ParsePieceIndex(bytes.data(), bytes.size(), path);
}

bool IsPieceIndexFile(const std::string& path)
{
  std::ifstream stream(path, std::ios::binary);
  char magic[sizeof(PieceIndexMagic)] = {};
  return stream.read(magic, sizeof(magic)) &&
    std::memcmp(magic, PieceIndexMagic, sizeof(magic)) == 0;
}

std::string PieceFilePath(const std::string& indexPath, const PieceEntry& piece)
{
  return (std::filesystem::path(indexPath).parent_path() / piece.FileName).string();
}

void CheckPieceFile(const std::string& indexPath, const PieceIndex& index, std::size_t piece)
{
  const PieceEntry& entry = index.Pieces.at(piece);
  const std::string file = PieceFilePath(indexPath, entry);
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (error)
  {
    throw CodecError(
      indexPath + ": " + PieceName(piece, entry) + " cannot be read: " + error.message());
  }
  if (size != entry.FileSize)
  {
    throw CodecError(indexPath + ": " + PieceName(piece, entry) + " has " + std::to_string(size) +
      " bytes, the index recorded " + std::to_string(entry.FileSize) +
      " (replaced or damaged since the index was written)");
  }
}

std::string PieceFileName(const std::string& indexPath, int rank, int leaf)
{
  const std::string stem = std::filesystem::path(indexPath).stem().string();
  return stem + "/" + stem + "_" + std::to_string(rank) + "_" + std::to_string(leaf) + ".aoc";
}

PieceRange PiecesOfRank(std::size_t pieces, int rank, int ranks)
{
  if (ranks <= 0 || rank < 0 || rank >= ranks)
  {
    return {};
  }
  const auto r = static_cast<std::size_t>(rank);
  const auto m = static_cast<std::size_t>(ranks);
  if (m >= pieces)
  {
    return r < pieces ? PieceRange{ r, r + 1 } : PieceRange{};
  }
  return PieceRange{ r * pieces / m, (r + 1) * pieces / m };
}

} // namespace aoc
