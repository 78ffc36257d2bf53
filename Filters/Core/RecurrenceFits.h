// The normal equations of FieldHistory::Fit carried from one frame to the next. A frame later,
// the product of the frames k and m back is the product of the frames k-1 and m-1 back a frame
// earlier, over the same samples: only the products with the newest frame are summed again (16
// of the 136 at order 16), each the same sum in the same order, so the weights and the bytes are
// those of a full fit.
#ifndef AffineOctreeRecurrenceFits_h
#define AffineOctreeRecurrenceFits_h

#include "FieldHistory.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoc
{

class RecurrenceFits
{
public:
  /// FieldHistory::Fit of `past` with the same arguments, from the equations this object gave
  /// for the same component and `squares` a frame before when it can.
  FieldHistory::NormalEquations Fit(const FieldHistory& past,
    std::uint32_t longest,
    std::uint32_t component,
    const std::vector<double>& target,
    std::size_t spacing,
    bool squares);

  std::size_t Bytes() const;

private:
  /// The last equations of one component and `squares`, and what they were summed over.
  struct Carried
  {
    /// FieldHistory::Serial() of the history fitted (0: none).
    std::uint64_t Serial = 0;
    std::size_t Tuples = 0;
    std::uint32_t Components = 0;
    std::size_t Spacing = 0;
    FieldHistory::NormalEquations Equations;
  };
  /// At 2 x component + squares.
  std::vector<Carried> Last;

  /// The equations of `carried` a frame on, the newest frame's products summed afresh; false
  /// when a target value is not finite (the samples are not those carried).
  static bool Shift(const FieldHistory& past,
    const Carried& carried,
    std::uint32_t longest,
    std::uint32_t component,
    const std::vector<double>& target,
    bool squares,
    FieldHistory::NormalEquations& equations);
};

} // namespace aoc

#endif
