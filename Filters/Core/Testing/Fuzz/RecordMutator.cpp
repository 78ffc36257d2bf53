// libFuzzer's custom mutator and crossover for FuzzAocFile: byte-level mutations alone almost
// never move a whole record, so for .aoc inputs half of the mutations rearrange records instead
// (swap two, duplicate one to another place, drop one), and crossover splices the records of one
// .aoc input into another (one record replaced or inserted, or the rest of the file taken from
// it). The keyframe index and trailer stay as they were: the reader must find the rearrangement
// from the records' checks. Linked into the fuzzer only (LLVMFuzzerMutate exists only there).
#include "AffineOctreeContainer.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <sys/mman.h>
#include <unistd.h>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize);

namespace
{

using Bytes = std::vector<std::uint8_t>;

/// An .aoc input cut at the record boundaries FileReader finds.
struct Parts
{
  Bytes Header;
  std::vector<Bytes> Records;
  Bytes Tail; // whatever follows the last record: keyframe index, trailer, damage
};

/// The size of the record at `offset` from its descriptor (FORMAT.md), which FileReader checked.
std::size_t RecordSize(const std::uint8_t* data, std::size_t offset)
{
  std::uint64_t descriptor = 0;
  std::size_t length = 0;
  for (int shift = 0;; shift += 7)
  {
    const std::uint8_t byte = data[offset + length++];
    descriptor |= static_cast<std::uint64_t>(byte & 0x7F) << shift;
    if ((byte & 0x80) == 0)
    {
      break;
    }
  }
  return length + ((descriptor & 2) ? 8 : 0) + (descriptor >> 2) + 4;
}

bool Split(const std::uint8_t* data, std::size_t size, Parts& parts)
{
  static const int memoryFile = ::memfd_create("aoc-fuzz-mutator", MFD_CLOEXEC);
  if (memoryFile < 0 || size < 8 || std::memcmp(data, "AOCTREE", 8) != 0 ||
    ::ftruncate(memoryFile, 0) != 0 ||
    ::pwrite(memoryFile, data, size, 0) != static_cast<ssize_t>(size))
  {
    return false;
  }
  aoc::FileReader reader;
  try
  {
    reader.Open("/proc/self/fd/" + std::to_string(memoryFile));
  }
  catch (const aoc::CodecError&)
  {
    return false;
  }
  if (reader.NumberOfFrames() == 0)
  {
    return false;
  }
  parts.Header.assign(data, data + reader.Frame(0).Offset);
  parts.Records.clear();
  std::size_t end = 0;
  for (std::size_t f = 0; f < reader.NumberOfFrames(); ++f)
  {
    const std::size_t begin = reader.Frame(f).Offset;
    end = begin + RecordSize(data, begin);
    parts.Records.emplace_back(data + begin, data + end);
  }
  parts.Tail.assign(data + end, data + size);
  return true;
}

std::size_t Store(const Parts& parts, std::uint8_t* out, std::size_t maxSize)
{
  Bytes bytes = parts.Header;
  for (const Bytes& record : parts.Records)
  {
    bytes.insert(bytes.end(), record.begin(), record.end());
  }
  bytes.insert(bytes.end(), parts.Tail.begin(), parts.Tail.end());
  if (bytes.size() > maxSize)
  {
    return 0;
  }
  std::memcpy(out, bytes.data(), bytes.size());
  return bytes.size();
}

std::size_t Pick(std::mt19937& random, std::size_t count)
{
  return std::uniform_int_distribution<std::size_t>(0, count - 1)(random);
}

/// Swaps two records, duplicates one to another place or drops one; false if it cannot.
bool Rearrange(Parts& parts, std::mt19937& random)
{
  std::vector<Bytes>& records = parts.Records;
  const std::size_t from = Pick(random, records.size());
  switch (Pick(random, 3))
  {
    case 0:
      if (records.size() < 2)
      {
        return false;
      }
      std::swap(
        records[from], records[(from + 1 + Pick(random, records.size() - 1)) % records.size()]);
      return true;
    case 1:
    {
      const Bytes copy = records[from];
      records.insert(
        records.begin() + static_cast<std::ptrdiff_t>(Pick(random, records.size() + 1)), copy);
      return true;
    }
    default:
      records.erase(records.begin() + static_cast<std::ptrdiff_t>(from));
      return true;
  }
}

/// Records of `other` into `parts`: one replaced, one inserted, or the rest of the file taken.
void Splice(Parts& parts, const Parts& other, std::mt19937& random)
{
  std::vector<Bytes>& records = parts.Records;
  const std::size_t at = Pick(random, records.size());
  const Bytes& foreign = other.Records[std::min(at, other.Records.size() - 1)];
  switch (Pick(random, 3))
  {
    case 0:
      records[at] = foreign;
      break;
    case 1:
      records.insert(records.begin() + static_cast<std::ptrdiff_t>(at), foreign);
      break;
    default:
      records.resize(at);
      records.insert(records.end(),
        other.Records.begin() + static_cast<std::ptrdiff_t>(std::min(at, other.Records.size())),
        other.Records.end());
      break;
  }
}

} // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data,
  std::size_t size,
  std::size_t maxSize,
  unsigned int seed)
{
  std::mt19937 random(seed);
  Parts parts;
  if (Pick(random, 2) == 0 && Split(data, size, parts) && Rearrange(parts, random))
  {
    const std::size_t stored = Store(parts, data, maxSize);
    if (stored > 0)
    {
      return stored;
    }
  }
  return LLVMFuzzerMutate(data, size, maxSize);
}

extern "C" std::size_t LLVMFuzzerCustomCrossOver(const std::uint8_t* data1,
  std::size_t size1,
  const std::uint8_t* data2,
  std::size_t size2,
  std::uint8_t* out,
  std::size_t maxOutSize,
  unsigned int seed)
{
  std::mt19937 random(seed);
  Parts first, second;
  if (Split(data1, size1, first) && Split(data2, size2, second))
  {
    Splice(first, second, random);
    if (const std::size_t stored = Store(first, out, maxOutSize))
    {
      return stored;
    }
  }
  // Not two .aoc files: libFuzzer's own crossover is not callable from here, so take a prefix
  // of one and the rest of the other.
  const std::size_t cut1 = size1 == 0 ? 0 : Pick(random, size1 + 1);
  const std::size_t cut2 = size2 == 0 ? 0 : Pick(random, size2 + 1);
  const std::size_t size = std::min(maxOutSize, cut1 + (size2 - cut2));
  std::memcpy(out, data1, std::min(cut1, size));
  if (size > cut1)
  {
    std::memcpy(out + cut1, data2 + cut2, size - cut1);
  }
  return size;
}
