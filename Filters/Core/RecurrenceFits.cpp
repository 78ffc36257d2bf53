#include "RecurrenceFits.h"

#include <algorithm>

namespace aoc
{

namespace
{
/// Two frames' sums in the lanes of one vector register (the GCC and Clang vector extensions, as
/// PackedVertex.h's: one SSE2 register on x86-64), each lane the scalar sum's operations.
using FramePair = double __attribute__((vector_size(16)));

/// The frames SumNewestProducts sums together, two a lane pair, each in its own pair of sums: the
/// samples are read once for the group, and the group's sums take two frames an instruction.
constexpr std::uint32_t Group = 8;

/// Column 0 of the normal equations and their right-hand side at rows [first, first + Count):
/// the products of each of those frames' samples (their `image`) with the newest frame's and with
/// the targets, summed over the samples in order.
template<std::uint32_t Count, class Value, class Image>
void SumNewestProducts(const Value* const* frames,
  std::size_t spacing,
  const std::vector<double>& values,
  const std::vector<double>& newest,
  const Image& image,
  std::uint32_t first,
  FieldHistory::NormalEquations& equations)
{
  constexpr std::uint32_t pairs = Count / 2;
  constexpr bool single = Count % 2 == 1;
  FramePair columns[pairs > 0 ? pairs : 1] = {}, rights[pairs > 0 ? pairs : 1] = {};
  double column = 0.0, right = 0.0;
  const Value* pasts[Count];
  std::copy(frames, frames + Count, pasts);
  for (std::size_t sample = 0, tuple = 0; sample < values.size(); ++sample, tuple += spacing)
  {
    const double value = values[sample], latest = newest[sample];
    for (std::uint32_t p = 0; p < pairs; ++p)
    {
      const FramePair past = { image(static_cast<double>(pasts[2 * p][tuple])),
        image(static_cast<double>(pasts[2 * p + 1][tuple])) };
      columns[p] += past * latest;
      rights[p] += value * past;
    }
    if (single)
    {
      const double past = image(static_cast<double>(pasts[Count - 1][tuple]));
      column += past * latest;
      right += value * past;
    }
  }
  for (std::uint32_t p = 0; p < pairs; ++p)
  {
    for (std::uint32_t lane = 0; lane < 2; ++lane)
    {
      equations.Matrix[first + 2 * p + lane][0] = columns[p][lane];
      equations.Right[first + 2 * p + lane] = rights[p][lane];
    }
  }
  if (single)
  {
    equations.Matrix[first + Count - 1][0] = column;
    equations.Right[first + Count - 1] = right;
  }
}
}

FieldHistory::NormalEquations RecurrenceFits::Fit(const FieldHistory& past,
  std::uint32_t longest,
  std::uint32_t component,
  const std::vector<double>& target,
  std::size_t spacing,
  bool squares)
{
  const std::size_t slot = 2 * std::size_t{ component } + (squares ? 1 : 0);
  if (this->Last.size() <= slot)
  {
    this->Last.resize(slot + 1);
  }
  Carried& carried = this->Last[slot];
  // The carried products reach the frames up to Longest back a frame ago, Longest + 1 now.
  const bool carries = carried.Serial != 0 && carried.Serial + 1 == past.Serial() &&
    carried.Tuples == target.size() && carried.Components == past.Components() &&
    carried.Spacing == spacing && carried.Equations.Complete &&
    longest <= carried.Equations.Longest + 1;
  FieldHistory::NormalEquations equations;
  if (!carries || !Shift(past, carried, longest, component, target, squares, equations))
  {
    equations = past.Fit(longest, component, target, spacing, squares);
  }
  carried.Serial = past.Serial();
  carried.Tuples = target.size();
  carried.Components = past.Components();
  carried.Spacing = spacing;
  carried.Equations = equations;
  return equations;
}

bool RecurrenceFits::Shift(const FieldHistory& past,
  const Carried& carried,
  std::uint32_t longest,
  std::uint32_t component,
  const std::vector<double>& target,
  bool squares,
  FieldHistory::NormalEquations& equations)
{
  equations = FieldHistory::NormalEquations();
  equations.Longest = longest;
  // The products with the newest frame: column 0 of the matrix, and the right-hand side. The
  // samples' targets and newest values are gathered once, then each frame's sums taken over the
  // samples in order (the same terms added in the same order as sample after sample, so the same
  // bits), without gathering a row of every kept frame at every sample.
  bool complete = true;
  past.WithFrames(longest,
    component,
    [&](const auto* frames)
    {
      const std::size_t spacing = carried.Spacing;
      std::vector<double> values, newest;
      values.reserve(target.size() / spacing + 1);
      newest.reserve(target.size() / spacing + 1);
      const auto sums = [&](const auto& image)
      {
        for (std::size_t tuple = 0; tuple < target.size(); tuple += spacing)
        {
          const double value = image(target[tuple]);
          if (!std::isfinite(value))
          {
            complete = false;
            return;
          }
          values.push_back(value);
          newest.push_back(image(static_cast<double>(frames[0][tuple])));
        }
        std::uint32_t r = 0;
        for (; r + Group <= longest; r += Group)
        {
          SumNewestProducts<Group>(frames + r, spacing, values, newest, image, r, equations);
        }
        // The rest in groups of 4, 2 and 1.
        if (r + 4 <= longest)
        {
          SumNewestProducts<4>(frames + r, spacing, values, newest, image, r, equations);
          r += 4;
        }
        if (r + 2 <= longest)
        {
          SumNewestProducts<2>(frames + r, spacing, values, newest, image, r, equations);
          r += 2;
        }
        if (r < longest)
        {
          SumNewestProducts<1>(frames + r, spacing, values, newest, image, r, equations);
        }
      };
      if (squares)
      {
        sums([](double value) { return SignedSquare(value); });
      }
      else
      {
        sums([](double value) { return value; });
      }
    });
  if (!complete)
  {
    return false;
  }
  for (std::uint32_t r = 1; r < longest; ++r)
  {
    for (std::uint32_t k = 1; k <= r; ++k)
    {
      equations.Matrix[r][k] = carried.Equations.Matrix[r - 1][k - 1];
    }
  }
  return true;
}

std::size_t RecurrenceFits::Bytes() const
{
  return sizeof(*this) + this->Last.capacity() * sizeof(Carried);
}

} // namespace aoc
