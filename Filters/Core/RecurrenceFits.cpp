#include "RecurrenceFits.h"

#include <algorithm>

namespace aoc
{

namespace
{
/// The frames SumNewestProducts sums together, each in its own pair of sums: the samples are
/// read once for the group, and the group's sums vectorize across its frames.
constexpr std::uint32_t Group = 4;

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
  double column[Count] = {}, right[Count] = {};
  const Value* pasts[Count];
  std::copy(frames, frames + Count, pasts);
  for (std::size_t sample = 0, tuple = 0; sample < values.size(); ++sample, tuple += spacing)
  {
    const double value = values[sample], latest = newest[sample];
    for (std::uint32_t j = 0; j < Count; ++j)
    {
      const double past = image(static_cast<double>(pasts[j][tuple]));
      column[j] += past * latest;
      right[j] += value * past;
    }
  }
  for (std::uint32_t j = 0; j < Count; ++j)
  {
    equations.Matrix[first + j][0] = column[j];
    equations.Right[first + j] = right[j];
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
        for (; r < longest; ++r)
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
