// The magnitudes of a predicted frame's correction codes, per vertex and axis, which the next
// corrections take as evidence of their size (ResidualEvidence). They are summed exactly, so every
// value must come back as it was set; yet outside lossless coding nearly all are small. Each is
// held in 16 bits, and a vertex block whose magnitudes reach Escape keeps the full 32 bits of its
// values beside them, allocated by that block on its first such value: 6 bytes a vertex instead
// of 12 (two tables live, this frame's and the previous one's: 12 bytes a vertex of either side's
// predicted frames). Blocks are coded on threads of their own, so each one writes only its own
// values and its own wide array.
#ifndef AffineOctreeCodeMagnitudeTable_h
#define AffineOctreeCodeMagnitudeTable_h

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace aoc
{

class CodeMagnitudeTable
{
public:
  /// The narrow value that says "look in the block's wide array".
  static constexpr std::uint16_t Escape = 0xFFFF;

  /// Sizes the table for `values` magnitudes in the blocks that start at `blockFirstValues`
  /// (ascending, the first 0), every value zero.
  void Reset(std::size_t values, std::vector<std::size_t> blockFirstValues)
  {
    this->Narrow.assign(values, 0);
    this->Resize(values, std::move(blockFirstValues));
  }

  /// As Reset, but the values are left as they were (each block sets all of its own, or zeroes
  /// them, before reading any): no pass over the table when the sizes do not change.
  void Resize(std::size_t values, std::vector<std::size_t> blockFirstValues)
  {
    if (values != this->Narrow.size() || blockFirstValues != this->BlockFirst)
    {
      // Wide arrays are sized to their block.
      this->Wide.assign(blockFirstValues.size(), {});
    }
    this->Narrow.resize(values);
    this->BlockFirst = std::move(blockFirstValues);
  }

  /// Every value of block `block` zero.
  void ZeroBlock(std::size_t block)
  {
    std::fill(this->Narrow.begin() + static_cast<std::ptrdiff_t>(this->BlockFirst[block]),
      this->Narrow.begin() + static_cast<std::ptrdiff_t>(this->End(block)),
      std::uint16_t{ 0 });
  }

  void Set(std::size_t block, std::size_t index, std::uint32_t magnitude)
  {
    if (magnitude < Escape)
    {
      this->Narrow[index] = static_cast<std::uint16_t>(magnitude);
      return;
    }
    std::vector<std::uint32_t>& wide = this->Wide[block];
    if (wide.empty())
    {
      wide.resize(this->End(block) - this->BlockFirst[block]);
    }
    this->Narrow[index] = Escape;
    wide[index - this->BlockFirst[block]] = magnitude;
  }

  /// Value `index`, which lies in block `block`.
  std::uint32_t Get(std::size_t block, std::size_t index) const
  {
    const std::uint16_t narrow = this->Narrow[index];
    return narrow != Escape ? narrow : this->Wide[block][index - this->BlockFirst[block]];
  }

  std::size_t Bytes() const
  {
    std::size_t bytes = this->Narrow.size() * sizeof(std::uint16_t);
    for (const std::vector<std::uint32_t>& wide : this->Wide)
    {
      bytes += wide.size() * sizeof(std::uint32_t);
    }
    return bytes;
  }

  void swap(CodeMagnitudeTable& other) noexcept
  {
    this->Narrow.swap(other.Narrow);
    this->Wide.swap(other.Wide);
    this->BlockFirst.swap(other.BlockFirst);
  }

private:
  std::vector<std::uint16_t> Narrow;
  /// Per block: empty, or one value per value of the block (read only where Narrow says Escape).
  std::vector<std::vector<std::uint32_t>> Wide;
  std::vector<std::size_t> BlockFirst;

  std::size_t End(std::size_t block) const
  {
    return block + 1 < this->BlockFirst.size() ? this->BlockFirst[block + 1] : this->Narrow.size();
  }
};

} // namespace aoc

#endif
