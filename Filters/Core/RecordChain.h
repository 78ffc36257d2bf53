// How the .aoc container binds each record to its place and its file (Docs/FORMAT.md, "Chained
// checks"): a record's check value is the CRC-32 of its own bytes continued over the check value
// stored just before it, its frame number and the header's CRC (which holds record 0's CRC, so
// that it differs between files even of the same parameters). A record therefore checks only as
// that frame of that file, right after the block it was written after: a record moved,
// duplicated, dropped or spliced in from another file fails where it lands, every record after a
// removal or insertion fails as well, and checking stays one record at a time.
#ifndef AffineOctreeRecordChain_h
#define AffineOctreeRecordChain_h

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aoc
{

/// Size of every check value.
constexpr std::size_t CheckValueSize = 4;

/// The check value of a block whose own bytes have the CRC-32 `ownCrc`, stored after the check
/// value `preceding` in the file whose header's CRC is `file`; `ordinal` is its frame number for
/// a record, the number of frames for the keyframe index.
std::uint32_t ChainedCheck(std::uint32_t ownCrc,
  std::uint32_t preceding,
  std::uint64_t ordinal,
  std::uint32_t file);

/// Where a record may belong: frame `Frame`, whose record starts at `Offset` after the check value
/// `Preceding`.
struct RecordPlace
{
  std::size_t Frame = 0;
  std::uint64_t Offset = 0;
  std::uint32_t Preceding = 0;
};

/// A record as read with the check value before it: [check value before][record][its check value].
class ChainedRecord
{
public:
  /// `size` covers both check values; `frame` is the frame it was read as, `file` the header's CRC
  /// of the file it was read from.
  ChainedRecord(const std::uint8_t* bytes, std::size_t size, std::size_t frame, std::uint32_t file);
  /// The check value stored before it.
  std::uint32_t Preceding() const { return this->Before; }
  bool Checks() const { return this->Expected == this->Stored; }
  /// The first of `places` where it would check, or null: a record found there is out of place.
  const RecordPlace* PlaceWhereItChecks(const std::vector<RecordPlace>& places) const;
  /// Why it does not check where it was read, naming `home` (from PlaceWhereItChecks) if any.
  std::string Failure(const RecordPlace* home) const;

private:
  std::uint32_t OwnCrc = 0, Before = 0, File = 0, Expected = 0, Stored = 0;
};

} // namespace aoc

#endif
