// RecurrenceFits (the encoder's normal equations carried from frame to frame) against
// FieldHistory::Fit summed afresh: the same bits in every entry, every frame, for float and
// double histories, one and three components, plain and SignedSquare fits, across what breaks
// the carry (a frame whose target has a NaN, a repeated frame, a frame not fitted, a Reset) and
// the orders growing from 3 to 16 as the frames come; and the history giving back each
// component's pushed values in tuple order.
#include "AocTestSupport.h"
#include "FieldHistory.h"
#include "RecurrenceFits.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace
{
constexpr std::uint32_t Orders[] = { 3, 4, 6, 8, 12, 16 };
constexpr std::size_t Tuples = 1000;
constexpr std::size_t Spacing = 4;

/// Two damped modes of a different amplitude at each tuple, shifted by `component`: positive
/// values, so that the squares' fit sees what a stress looks like.
double Value(std::size_t frame, std::size_t tuple, std::uint32_t component)
{
  const double t = static_cast<double>(frame);
  const double x = static_cast<double>(tuple) / Tuples;
  return 2.0 + std::sin(3.0 * x + component) * std::exp(-0.02 * t) * std::cos(0.7 * t) +
    0.3 * std::cos(5.0 * x) * std::sin(1.9 * t + component);
}

bool SameBits(const aoc::FieldHistory::NormalEquations& a,
  const aoc::FieldHistory::NormalEquations& b)
{
  return a.Longest == b.Longest && a.Complete == b.Complete &&
    std::memcmp(a.Matrix, b.Matrix, sizeof(a.Matrix)) == 0 &&
    std::memcmp(a.Right, b.Right, sizeof(a.Right)) == 0;
}

void TestCarriedEqualsFresh(bool single, std::uint32_t components)
{
  const std::string label =
    std::string(single ? "float" : "double") + " x" + std::to_string(components);
  aoc::FieldHistory history;
  aoc::RecurrenceFits fits;
  history.Reset(Tuples, components, single);
  std::size_t compared = 0;
  for (std::size_t frame = 0; frame < 60; ++frame)
  {
    if (frame == 40)
    {
      history.Reset(Tuples, components, single);
    }
    std::uint32_t longest = 0;
    for (const std::uint32_t order : Orders)
    {
      longest = order <= history.Frames() ? order : longest;
    }
    std::vector<double> values(Tuples * components);
    for (std::uint32_t c = 0; c < components; ++c)
    {
      std::vector<double> target(Tuples);
      for (std::size_t tuple = 0; tuple < Tuples; ++tuple)
      {
        target[tuple] = Value(frame, tuple, c);
        if (single)
        {
          target[tuple] = static_cast<float>(target[tuple]);
        }
        values[tuple * components + c] = target[tuple];
      }
      if (frame == 20 && c == 0)
      {
        target[8] = std::numeric_limits<double>::quiet_NaN();
      }
      if (longest == 0 || frame == 30)
      {
        continue;
      }
      for (const bool squares : { false, true })
      {
        const auto fresh = history.Fit(longest, c, target, Spacing, squares);
        const auto carried = fits.Fit(history, longest, c, target, Spacing, squares);
        AOC_CHECK_MSG(SameBits(fresh, carried),
          label + " frame " + std::to_string(frame) + " component " + std::to_string(c) +
            (squares ? " squares" : " plain") + ": the carried equations differ");
        ++compared;
      }
    }
    if (frame == 25)
    {
      history.Repeat();
    }
    else
    {
      history.Push(values);
      // The history keeps each component apart: its values come back in tuple order.
      for (std::uint32_t c = 0; c < components; ++c)
      {
        std::size_t misplaced = 0;
        history.WithFrames(1,
          c,
          [&](const auto* frames)
          {
            for (std::size_t tuple = 0; tuple < Tuples; ++tuple)
            {
              misplaced += static_cast<double>(frames[0][tuple]) != values[tuple * components + c];
            }
          });
        AOC_CHECK_MSG(misplaced == 0,
          label + " frame " + std::to_string(frame) + " component " + std::to_string(c) +
            ": the kept values are not the pushed ones");
      }
    }
  }
  AOC_CHECK_MSG(compared > 100 * components, label + ": too few fits compared");
}
}

int main()
{
  for (const bool single : { true, false })
  {
    for (const std::uint32_t components : { 1u, 3u })
    {
      TestCarriedEqualsFresh(single, components);
    }
  }
  return aoctest::Finish("TestRecurrenceFits");
}
