#include "RecordChain.h"

#include "AffineOctreeContainer.h"

#include <sstream>

namespace aoc
{
namespace
{

std::uint32_t LoadCheckValue(const std::uint8_t* bytes)
{
  return std::uint32_t(bytes[0]) | (std::uint32_t(bytes[1]) << 8) |
    (std::uint32_t(bytes[2]) << 16) | (std::uint32_t(bytes[3]) << 24);
}

} // namespace

std::uint32_t ChainedCheck(std::uint32_t ownCrc,
  std::uint32_t preceding,
  std::uint64_t ordinal,
  std::uint32_t file)
{
  const std::uint32_t fields[3] = { preceding, static_cast<std::uint32_t>(ordinal), file };
  std::uint8_t suffix[sizeof(fields)];
  for (std::size_t i = 0; i < sizeof(suffix); ++i)
  {
    suffix[i] = static_cast<std::uint8_t>(fields[i / 4] >> (8 * (i % 4)));
  }
  return Crc32(suffix, sizeof(suffix), ownCrc);
}

ChainedRecord::ChainedRecord(const std::uint8_t* bytes,
  std::size_t size,
  std::size_t frame,
  std::uint32_t file)
  : File(file)
{
  const std::size_t ownSize = size - 2 * CheckValueSize;
  this->Before = LoadCheckValue(bytes);
  this->OwnCrc = Crc32(bytes + CheckValueSize, ownSize);
  this->Expected = ChainedCheck(this->OwnCrc, this->Before, frame, file);
  this->Stored = LoadCheckValue(bytes + CheckValueSize + ownSize);
}

const RecordPlace* ChainedRecord::PlaceWhereItChecks(const std::vector<RecordPlace>& places) const
{
  for (const RecordPlace& place : places)
  {
    if (ChainedCheck(this->OwnCrc, place.Preceding, place.Frame, this->File) == this->Stored)
    {
      return &place;
    }
  }
  return nullptr;
}

std::string ChainedRecord::Failure(const RecordPlace* home) const
{
  if (home)
  {
    return "a record out of place: it checks only as frame " + std::to_string(home->Frame) +
      " (at byte " + std::to_string(home->Offset) +
      "), so records were duplicated, reordered or removed";
  }
  std::ostringstream text;
  text << "checksum mismatch (stored 0x" << std::hex << this->Stored << ", computed 0x"
       << this->Expected
       << "): damaged bytes, or a record out of place (records removed, inserted or reordered, "
          "or one from another file)";
  return text.str();
}

} // namespace aoc
