// The predicted frames' code magnitudes: every value comes back exactly as set, the ones past 16
// bits too, in every block; a table whose values all fit 16 bits holds 2 bytes a value.
#include "AocTestSupport.h"
#include "CodeMagnitudeTable.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace
{

// Three blocks of 3000 values, as three blocks of 1000 vertices start in a predicted frame.
const std::vector<std::size_t> BlockFirst{ 0, 3000, 6000 };
constexpr std::size_t Values = 9000;

std::size_t BlockOf(std::size_t index)
{
  return index / 3000;
}

void TestNarrowValues()
{
  aoc::CodeMagnitudeTable table;
  table.Reset(Values, BlockFirst);
  AOC_CHECK(table.Get(0, 0) == 0 && table.Get(2, Values - 1) == 0);
  for (std::size_t i = 0; i < Values; ++i)
  {
    table.Set(BlockOf(i), i, static_cast<std::uint32_t>(i % 65535));
  }
  bool same = true;
  for (std::size_t i = 0; i < Values; ++i)
  {
    same = same && table.Get(BlockOf(i), i) == i % 65535;
  }
  AOC_CHECK(same);
  AOC_CHECK_MSG(table.Bytes() == Values * sizeof(std::uint16_t),
    "a table of 16-bit values holds " + std::to_string(table.Bytes()) + " bytes");
}

void TestWideValues()
{
  aoc::CodeMagnitudeTable table;
  table.Reset(Values, BlockFirst);
  const std::uint32_t largest = std::numeric_limits<std::uint32_t>::max();
  // Block 1 alone reaches past 16 bits: the escape value itself, one above, and the largest.
  table.Set(1, 3000, aoc::CodeMagnitudeTable::Escape);
  table.Set(1, 4321, aoc::CodeMagnitudeTable::Escape + 1u);
  table.Set(1, 5999, largest);
  table.Set(1, 3001, 7);
  table.Set(0, 2999, 65534);
  AOC_CHECK(table.Get(1, 3000) == aoc::CodeMagnitudeTable::Escape);
  AOC_CHECK(table.Get(1, 4321) == aoc::CodeMagnitudeTable::Escape + 1u);
  AOC_CHECK(table.Get(1, 5999) == largest);
  AOC_CHECK(table.Get(1, 3001) == 7 && table.Get(0, 2999) == 65534 && table.Get(2, 6000) == 0);
  // Only block 1 keeps wide values, one per value of the block.
  AOC_CHECK(table.Bytes() == Values * sizeof(std::uint16_t) + 3000 * sizeof(std::uint32_t));
  // A small value set over a wide one reads back small.
  table.Set(1, 4321, 3);
  AOC_CHECK(table.Get(1, 4321) == 3);

  table.ZeroBlock(1);
  AOC_CHECK(table.Get(1, 3000) == 0 && table.Get(1, 5999) == 0 && table.Get(0, 2999) == 65534);
}

void TestSwapAndResize()
{
  aoc::CodeMagnitudeTable current, last;
  current.Resize(Values, BlockFirst);
  last.Reset(Values, BlockFirst);
  current.ZeroBlock(0);
  current.ZeroBlock(1);
  current.ZeroBlock(2);
  current.Set(2, 8000, 100000);
  current.swap(last);
  AOC_CHECK(last.Get(2, 8000) == 100000 && current.Get(2, 8000) == 0);
  // Resized to other blocks, a table drops the wide values sized to the old ones.
  last.Reset(600, { 0, 300 });
  AOC_CHECK(last.Bytes() == 600 * sizeof(std::uint16_t) && last.Get(1, 599) == 0);
  last.Set(1, 599, 70000);
  AOC_CHECK(last.Get(1, 599) == 70000 && last.Get(0, 0) == 0);
}

} // namespace

int main()
{
  TestNarrowValues();
  TestWideValues();
  TestSwapAndResize();
  return aoctest::Finish("TestCodeMagnitudeTable");
}
