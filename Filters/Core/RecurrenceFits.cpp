#include "RecurrenceFits.h"

namespace aoc
{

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
  // The products with the newest frame: column 0 of the matrix, and the right-hand side, summed
  // in contiguous arrays (the matrix's column is not) so that the sums vectorize.
  double column[FieldHistory::LongestOrder] = {}, right[FieldHistory::LongestOrder] = {};
  const bool complete = past.ForEachSample(longest,
    component,
    target,
    carried.Spacing,
    squares,
    [&](double value, const double* row)
    {
      for (std::uint32_t r = 0; r < longest; ++r)
      {
        column[r] += row[r] * row[0];
        right[r] += value * row[r];
      }
    });
  if (!complete)
  {
    return false;
  }
  for (std::uint32_t r = 0; r < longest; ++r)
  {
    equations.Matrix[r][0] = column[r];
    equations.Right[r] = right[r];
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
