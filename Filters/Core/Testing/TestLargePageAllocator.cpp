// The connectivity coder's edge tables: large ones fill in huge pages (a page fault per 2 MiB,
// not per 4 KiB) where the system offers transparent huge pages, small ones come from the free
// store; both keep their elements' alignment and contents through growth.
#include "AocTestSupport.h"
#include "LargePageAllocator.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include <sys/resource.h>

namespace
{

/// Page faults this process has taken without reading from disk.
long MinorFaults()
{
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

/// Whether the kernel hands huge pages to mappings that ask for them ("always" or "madvise").
bool OffersHugePages()
{
  std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(setting, modes);
  return modes.find("[always]") != std::string::npos ||
    modes.find("[madvise]") != std::string::npos;
}

struct alignas(64) Line
{
  std::uint32_t Words[16];
};

void TestFillsInHugePages()
{
  if (!OffersHugePages())
  {
    std::printf("TestFillsInHugePages skipped: the kernel offers no transparent huge pages\n");
    return;
  }
  // 16 MiB written front to back: 4,096 faults in 4 KiB pages, 8 in huge pages (allow for a
  // few refused, e.g. when no 2 MiB of free memory is contiguous).
  constexpr std::size_t count = std::size_t{ 4 } << 20;
  aoc::LargePageVector<std::uint32_t> table;
  table.reserve(count);
  const long before = MinorFaults();
  for (std::size_t i = 0; i < count; ++i)
  {
    table.push_back(static_cast<std::uint32_t>(i));
  }
  const long faults = MinorFaults() - before;
  AOC_CHECK_MSG(faults < 1024,
    "filling 16 MiB took " + std::to_string(faults) + " page faults (4,096 in 4 KiB pages)");
  AOC_CHECK(table[count - 1] == count - 1 && table[12345] == 12345);
}

void TestAlignmentAndGrowth()
{
  // From the free store to a mapping of its own as it grows, aligned throughout.
  aoc::LargePageVector<Line> lines;
  for (std::uint32_t i = 0; i < 100000; ++i)
  {
    Line& line = lines.emplace_back();
    line.Words[0] = i;
    AOC_CHECK(reinterpret_cast<std::uintptr_t>(lines.data()) % alignof(Line) == 0);
  }
  bool intact = true;
  for (std::uint32_t i = 0; i < lines.size(); ++i)
  {
    intact = intact && lines[i].Words[0] == i;
  }
  AOC_CHECK(intact && lines.size() == 100000);
  aoc::LargePageVector<Line> copy = lines;
  lines.clear();
  lines.shrink_to_fit();
  AOC_CHECK(copy.size() == 100000 && copy[99999].Words[0] == 99999 && lines.capacity() == 0);
}

} // namespace

int main()
{
  TestFillsInHugePages();
  TestAlignmentAndGrowth();
  return aoctest::Finish("TestLargePageAllocator");
}
