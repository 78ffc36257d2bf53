// The piece index of data-parallel files: exact header bytes, a lossless round trip, every damage
// found with its byte offset, unsafe entries refused, piece files checked, shares of the ranks.
#include "AffineOctreeContainer.h"
#include "AocTestSupport.h"
#include "PieceIndex.h"

#include <cstring>
#include <set>

namespace
{

aoc::PieceIndex SampleIndex()
{
  aoc::PieceIndex index;
  index.Hierarchy = aoc::PieceHierarchy::MultiBlock;
  index.TimeValues = { 0.0, 0.5, 1.25 };
  index.Pieces = {
    { "run/run_0_0.aoc", { { 0, "wing" }, { 2, "left" } }, 3, 1234 },
    { "run/run_1_0.aoc", { { 1, "" } }, 3, 99 },
    { "run/run_1_1.aoc", {}, 3, 0 },
  };
  return index;
}

void TestRoundTripAndLayout()
{
  const aoc::PieceIndex index = SampleIndex();
  const std::vector<std::uint8_t> bytes = aoc::SerializePieceIndex(index);
  AOC_CHECK(std::memcmp(bytes.data(), "AOCTPIDX", 8) == 0);
  // major 6, minor 0, hierarchy 1, reserved, 3 frames, 3 pieces
  const std::vector<std::uint8_t> header = { 6, 0, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0, 3, 0, 0, 0 };
  AOC_CHECK(std::equal(header.begin(), header.end(), bytes.begin() + 8));
  const aoc::PieceIndex back = aoc::ParsePieceIndex(bytes.data(), bytes.size(), "sample");
  AOC_CHECK(back.Hierarchy == index.Hierarchy);
  AOC_CHECK(back.TimeValues == index.TimeValues);
  AOC_CHECK(back.Pieces.size() == 3);
  for (std::size_t piece = 0; piece < back.Pieces.size() && piece < 3; ++piece)
  {
    AOC_CHECK(back.Pieces[piece].FileName == index.Pieces[piece].FileName);
    AOC_CHECK(back.Pieces[piece].Path == index.Pieces[piece].Path);
    AOC_CHECK(back.Pieces[piece].NumberOfFrames == 3);
    AOC_CHECK(back.Pieces[piece].FileSize == index.Pieces[piece].FileSize);
  }
  AOC_CHECK(aoc::SerializePieceIndex(back) == bytes);
}

void TestEveryDamageIsFound()
{
  const std::vector<std::uint8_t> bytes = aoc::SerializePieceIndex(SampleIndex());
  for (std::size_t at = 0; at < bytes.size(); ++at)
  {
    std::vector<std::uint8_t> damaged = bytes;
    damaged[at] ^= 0x20;
    const std::string message =
      AOC_CHECK_THROWS(aoc::ParsePieceIndex(damaged.data(), damaged.size(), "damaged.aoc"),
        "piece index damaged.aoc: ",
        "at byte offset ");
    if (at >= 12)
    {
      AOC_CHECK_MSG(message.find("checksum mismatch (the file is damaged) at byte offset " +
                      std::to_string(bytes.size() - 4)) != std::string::npos,
        message);
    }
  }
  for (std::size_t size = 0; size < bytes.size(); ++size)
  {
    AOC_CHECK_THROWS(
      aoc::ParsePieceIndex(bytes.data(), size, "short.aoc"), "piece index short.aoc: ");
  }
  AOC_CHECK_THROWS(aoc::ParsePieceIndex(bytes.data(), 3, "short.aoc"),
    "piece index short.aoc: not a piece index (no \"AOCTPIDX\" magic) at byte offset 0");
  std::vector<std::uint8_t> newer = bytes;
  newer[8] = 7;
  AOC_CHECK_THROWS(aoc::ParsePieceIndex(newer.data(), newer.size(), "newer.aoc"),
    "piece index newer.aoc: version 7.0 (this reader reads 6.x) at byte offset 8");
}

/// `bytes` with field `at` (little-endian, `width` bytes) set to `value` and the CRC made valid
/// again: damage the checksum cannot catch, as a broken writer would make it.
std::vector<std::uint8_t> Resealed(std::vector<std::uint8_t> bytes,
  std::size_t at,
  std::uint64_t value,
  int width)
{
  for (int i = 0; i < width; ++i)
  {
    bytes[at + i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
  const std::uint32_t crc = aoc::Crc32(bytes.data(), bytes.size() - 4);
  for (int i = 0; i < 4; ++i)
  {
    bytes[bytes.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  }
  return bytes;
}

void TestSealedNonsenseIsRefused()
{
  const std::vector<std::uint8_t> bytes = aoc::SerializePieceIndex(SampleIndex());
  const std::size_t firstPiece = 24 + 3 * 8; // fixed fields, then 3 time values
  const auto parse = [](const std::vector<std::uint8_t>& input)
  { aoc::ParsePieceIndex(input.data(), input.size(), "sealed.aoc"); };
  AOC_CHECK_THROWS(parse(Resealed(bytes, 12, 3, 1)),
    "piece index sealed.aoc: unknown hierarchy kind 3 at byte offset 12");
  AOC_CHECK_THROWS(parse(Resealed(bytes, 16, 0xFFFFFFFFu, 4)),
    "piece index sealed.aoc: the frame count 4294967295 exceeds the file at byte offset 16");
  AOC_CHECK_THROWS(parse(Resealed(bytes, 20, 1u << 30, 4)),
    "piece index sealed.aoc: the piece count 1073741824 exceeds the file at byte offset 20");
  AOC_CHECK_THROWS(parse(Resealed(bytes, firstPiece, 1u << 20, 4)),
    "piece index sealed.aoc: piece 0's file name declares 1048576 bytes at byte offset " +
      std::to_string(firstPiece));
  AOC_CHECK_THROWS(parse(Resealed(bytes, firstPiece, 200, 4)),
    "piece index sealed.aoc: truncated in piece 0's file name at byte offset " +
      std::to_string(firstPiece + 4));
  const std::size_t depthAt = firstPiece + 4 + std::string("run/run_0_0.aoc").size() + 4 + 8;
  AOC_CHECK_THROWS(parse(Resealed(bytes, depthAt, 65, 4)), "piece 0's path depth");
  AOC_CHECK_THROWS(parse(Resealed(bytes, 20, 2, 4)),
    "piece index sealed.aoc: ",
    "bytes after the last piece at byte offset ");
  AOC_CHECK_THROWS(parse(Resealed(bytes, firstPiece + 4 + 15, 2, 4)),
    "piece index sealed.aoc: piece 0 (\"run/run_0_0.aoc\") has 2 frames, the index 3");
}

void TestUnsafeEntriesAreRefused()
{
  for (const char* name : { "", "/etc/passwd", "../outside.aoc", "run/../../x.aoc" })
  {
    aoc::PieceIndex index = SampleIndex();
    index.Pieces[1].FileName = name;
    AOC_CHECK_THROWS(aoc::SerializePieceIndex(index),
      "piece 1 (\"" + std::string(name) +
        "\"): a piece file name must be a relative path inside the index's folder");
  }
  aoc::PieceIndex index = SampleIndex();
  index.Pieces[2].NumberOfFrames = 2;
  AOC_CHECK_THROWS(
    aoc::SerializePieceIndex(index), "piece 2 (\"run/run_1_1.aoc\") has 2 frames, the index 3");
}

void TestFilesOnDisk()
{
  aoctest::ScratchFolder folder("pieceindex");
  const std::string indexPath = folder / "run.aoc";
  AOC_CHECK(aoc::PieceFileName(indexPath, 1, 0) == "run/run_1_0.aoc");
  std::filesystem::create_directories(folder.Path() / "run");
  aoc::PieceIndex index = SampleIndex();
  index.Pieces[0].FileName = "run/run_0_0.aoc";
  index.Pieces[0].FileSize = 5;
  aoctest::WriteBytes(folder / "run/run_0_0.aoc", std::vector<std::uint8_t>(5, 1));
  aoctest::WriteBytes(folder / "run/run_1_0.aoc", std::vector<std::uint8_t>(98, 1));
  aoc::WritePieceIndex(indexPath, index);
  AOC_CHECK(aoc::IsPieceIndexFile(indexPath));
  AOC_CHECK(!aoc::IsPieceIndexFile(folder / "run/run_0_0.aoc"));
  AOC_CHECK(folder.Entries().size() == 2); // the index and the piece folder: no temporary left
  const aoc::PieceIndex back = aoc::ReadPieceIndex(indexPath);
  AOC_CHECK(aoc::PieceFilePath(indexPath, back.Pieces[1]) == folder / "run/run_1_0.aoc");
  aoc::CheckPieceFile(indexPath, back, 0);
  AOC_CHECK_THROWS(aoc::CheckPieceFile(indexPath, back, 1),
    indexPath + ": piece 1 (\"run/run_1_0.aoc\") has 98 bytes, the index recorded 99");
  AOC_CHECK_THROWS(aoc::CheckPieceFile(indexPath, back, 2),
    indexPath + ": piece 2 (\"run/run_1_1.aoc\") cannot be read: ");
  AOC_CHECK_THROWS(aoc::ReadPieceIndex(folder / "none.aoc"), "cannot open the piece index ");
}

void TestSharesOfRanks()
{
  for (std::size_t pieces : { 1, 2, 5, 7, 12 })
  {
    for (int ranks = 1; ranks <= 9; ++ranks)
    {
      std::set<std::size_t> seen;
      std::size_t next = 0, smallest = pieces, largest = 0;
      for (int rank = 0; rank < ranks; ++rank)
      {
        const aoc::PieceRange range = aoc::PiecesOfRank(pieces, rank, ranks);
        const std::size_t size = range.End - range.Begin;
        if (size != 0)
        {
          AOC_CHECK_MSG(range.Begin == next, "shares are contiguous and in rank order");
          next = range.End;
        }
        if (static_cast<std::size_t>(rank) < pieces)
        {
          smallest = std::min(smallest, size);
        }
        else
        {
          AOC_CHECK_MSG(size == 0, "ranks past the number of pieces read nothing");
        }
        largest = std::max(largest, size);
        for (std::size_t piece = range.Begin; piece < range.End; ++piece)
        {
          AOC_CHECK(seen.insert(piece).second);
        }
      }
      AOC_CHECK_MSG(seen.size() == pieces && next == pieces,
        std::to_string(pieces) + " pieces on " + std::to_string(ranks) + " ranks");
      AOC_CHECK(largest - smallest <= 1);
    }
  }
}

} // namespace

int main()
{
  TestRoundTripAndLayout();
  TestEveryDamageIsFound();
  TestSealedNonsenseIsRefused();
  TestUnsafeEntriesAreRefused();
  TestFilesOnDisk();
  TestSharesOfRanks();
  return aoctest::Finish("TestPieceIndex");
}
