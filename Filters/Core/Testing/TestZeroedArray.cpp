// The connectivity coder's per-point tables: all zero at first, resident only where written (a
// part of a split mesh touches only its own points' pages), moved without copying.
#include "AocTestSupport.h"
#include "ZeroedArray.h"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <utility>

#include <unistd.h>

namespace
{

/// This process's resident bytes (/proc/self/statm's second field, in pages).
std::size_t ResidentBytes()
{
  std::ifstream statm("/proc/self/statm");
  std::size_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

void TestResidentOnlyWhereWritten()
{
  // 64 MiB of which one 64th is written (as a part of eight touches about its eighth): about
  // 1 MiB more resident, where a std::vector would make all 64 MiB resident at construction.
  constexpr std::size_t elements = std::size_t{ 16 } << 20;
  const std::size_t before = ResidentBytes();
  aoc::ZeroedArray<std::uint32_t> table(elements);
  AOC_CHECK(table.size() == elements);
  for (std::size_t i = 0; i < elements / 64; ++i)
  {
    table[i] = static_cast<std::uint32_t>(i + 1);
  }
  const std::size_t grown = ResidentBytes() - before;
  AOC_CHECK_MSG(grown < (std::size_t{ 4 } << 20),
    "writing 1 MiB of a 64 MiB table made " + std::to_string(grown) + " bytes resident");
  AOC_CHECK(table[elements / 64 - 1] == elements / 64 && table[elements / 64] == 0 &&
    table[elements - 1] == 0);

  aoc::ZeroedArray<std::uint32_t> moved(std::move(table));
  AOC_CHECK(moved.size() == elements && moved[5] == 6 && table.size() == 0);
  moved.Clear();
  AOC_CHECK(moved[5] == 0 && moved[elements - 1] == 0);
}

void TestSmallTables()
{
  // Below a mapping's worth, and empty.
  aoc::ZeroedArray<std::int8_t> small(100);
  bool allZero = true;
  for (std::size_t i = 0; i < small.size(); ++i)
  {
    allZero = allZero && small[i] == 0;
  }
  AOC_CHECK(allZero);
  small[99] = -1;
  aoc::ZeroedArray<std::int8_t> empty(0);
  AOC_CHECK(empty.size() == 0);
  empty = std::move(small);
  AOC_CHECK(empty.size() == 100 && empty[99] == -1);
}

} // namespace

int main()
{
  TestResidentOnlyWhereWritten();
  TestSmallTables();
  return aoctest::Finish("TestZeroedArray");
}
