// The last reconstructions of one float array (up to LongestOrder frames) and the linear
// predictors fitted over them. A vibrating field is a sum of damped modes, and m modes follow an
// order-2m linear recurrence x_f = w_1 x_f-1 + ... + w_2m x_f-2m exactly; the weights, fitted by
// least squares to the frame being coded and sent with it, follow a plate's or a beam's
// vibration where one- or two-frame extrapolation cannot. A quadratic quantity of the modes (von
// Mises stress) follows a recurrence of its squares.
#ifndef AffineOctreeFieldHistory_h
#define AffineOctreeFieldHistory_h

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace aoc
{

/// x |x|: a recurrence over these follows a quadratic quantity of the modes (a von Mises stress,
/// an energy), whose squares are again a sum of damped modes.
inline double SignedSquare(double value)
{
  return value * std::fabs(value);
}

/// The inverse of SignedSquare.
inline double SignedRoot(double value)
{
  return value < 0.0 ? -std::sqrt(-value) : std::sqrt(value);
}

class FieldHistory
{
public:
  /// The longest recurrence a frame may be predicted with (the frames kept).
  static constexpr std::uint32_t LongestOrder = 16;

  /// No frame yet, `tuples` tuples of `components` values a frame. `single`: every value pushed
  /// is a float32 (the reconstruction of a float32 array), so the frames are kept as floats,
  /// exactly and in half the memory.
  void Reset(std::size_t tuples, std::uint32_t components, bool single);
  std::size_t Values() const { return this->Tuples_ * this->Components_; }
  std::size_t Tuples() const { return this->Tuples_; }
  std::uint32_t Components() const { return this->Components_; }
  /// The frames kept (at most LongestOrder).
  std::uint32_t Frames() const { return static_cast<std::uint32_t>(this->Kept.size()); }
  /// Calls `visit(frames)` with `frames[k]` the values of `component` (one a tuple, in tuple
  /// order) in the reconstruction k frames before the current one (0: the last), k < `count`:
  /// finite values only (non-finite ones as 0), zeros before the first frame; a `const float*`
  /// or a `const double*` array as the history keeps them.
  template<class Visit>
  void WithFrames(std::uint32_t count, std::uint32_t component, const Visit& visit) const;
  /// A frame's values tuple after tuple (the components of a tuple together), float32 values
  /// when the history is single (Reset). They are kept component after component, so that a
  /// component's prediction reads them in order.
  void Push(const std::vector<double>& frame);
  /// Push of the frame whose value i (in the same order) is `valueAt(i)`.
  template<class ValueAt>
  void PushValues(const ValueAt& valueAt);
  /// The frame repeated the last one.
  void Repeat();
  /// Grows by one with every Push or Repeat, by two with a Reset: a serial one above another
  /// means one frame was pushed since (each kept frame is then one further back).
  std::uint64_t Serial() const { return this->Serial_; }

  /// Tuples [first, second) of an array.
  using TupleRange = std::pair<std::size_t, std::size_t>;
  /// The normal equations of the least-squares recurrences over the last `longest` frames (at
  /// most Frames()) predicting `target` (one value a tuple, every `spacing`-th; non-finite ones
  /// are left out) from component `component` of the kept frames, or their SignedSquare images
  /// from the target's with `squares`. Every shorter
  /// recurrence's equations are their leading part, so one pass serves every order.
  struct NormalEquations
  {
    std::uint32_t Longest = 0;
    /// No sample was left out (every target value was finite).
    bool Complete = true;
    double Matrix[LongestOrder][LongestOrder] = {};
    double Right[LongestOrder] = {};

    /// The weights of the order-`order` recurrence (order <= Longest); false when the fit is
    /// degenerate (weights not finite or beyond 1e6).
    bool Solve(std::uint32_t order, float* weights) const;
  };
  NormalEquations Fit(std::uint32_t longest,
    std::uint32_t component,
    const std::vector<double>& target,
    std::size_t spacing,
    bool squares) const;
  /// The samples Fit sums over, for a caller that sums part of them: visit(value, row) for every
  /// `spacing`-th tuple whose target value (its SignedSquare image with `squares`) is finite,
  /// `row` the values of `component` there in the last `longest` kept frames, newest first (their
  /// images likewise). Returns whether no tuple was left out.
  template<class Visit>
  bool ForEachSample(std::uint32_t longest,
    std::uint32_t component,
    const std::vector<double>& target,
    std::size_t spacing,
    bool squares,
    const Visit& visit) const;

  std::size_t Bytes() const;

  /// One frame's values, in the precision of the history, component after component.
  struct FrameValues
  {
    std::vector<float> Single;
    std::vector<double> Double;
  };

private:
  using Frame = std::shared_ptr<const FrameValues>;
  std::size_t Tuples_ = 0;
  std::uint32_t Components_ = 0;
  std::uint64_t Serial_ = 0;
  bool SinglePrecision = false;
  /// Newest first. A kept frame never changes, so copies of the history (decoders decode into a
  /// copy of their state) and repeated frames share it.
  std::vector<Frame> Kept;
  Frame Zeros = std::make_shared<const FrameValues>();

  const Frame& Before(std::uint32_t back) const
  {
    return back < this->Kept.size() ? this->Kept[back] : this->Zeros;
  }
  void Push(Frame frame);
};

template<class ValueAt>
void FieldHistory::PushValues(const ValueAt& valueAt)
{
  auto frame = std::make_shared<FrameValues>();
  const auto byComponent = [&](auto& planes)
  {
    using Value = typename std::decay_t<decltype(planes)>::value_type;
    const std::size_t tuples = this->Tuples_;
    const std::uint32_t components = this->Components_;
    planes.resize(tuples * components);
    for (std::uint32_t c = 0; c < components; ++c)
    {
      Value* plane = planes.data() + std::size_t{ c } * tuples;
      for (std::size_t tuple = 0; tuple < tuples; ++tuple)
      {
        plane[tuple] = static_cast<Value>(valueAt(tuple * components + c));
      }
    }
  };
  if (this->SinglePrecision)
  {
    byComponent(frame->Single);
  }
  else
  {
    byComponent(frame->Double);
  }
  this->Push(Frame(std::move(frame)));
}

template<class Visit>
void FieldHistory::WithFrames(std::uint32_t count,
  std::uint32_t component,
  const Visit& visit) const
{
  const std::size_t column = std::size_t{ component } * this->Tuples_;
  if (this->SinglePrecision)
  {
    const float* frames[LongestOrder];
    for (std::uint32_t k = 0; k < count; ++k)
    {
      frames[k] = this->Before(k)->Single.data() + column;
    }
    visit(frames);
  }
  else
  {
    const double* frames[LongestOrder];
    for (std::uint32_t k = 0; k < count; ++k)
    {
      frames[k] = this->Before(k)->Double.data() + column;
    }
    visit(frames);
  }
}

template<class Visit>
bool FieldHistory::ForEachSample(std::uint32_t longest,
  std::uint32_t component,
  const std::vector<double>& target,
  std::size_t spacing,
  bool squares,
  const Visit& visit) const
{
  bool complete = true;
  this->WithFrames(longest,
    component,
    [&](const auto* frames)
    {
      for (std::size_t tuple = 0; tuple < target.size(); tuple += spacing)
      {
        const double value = squares ? SignedSquare(target[tuple]) : target[tuple];
        if (!std::isfinite(value))
        {
          complete = false;
          continue;
        }
        double row[LongestOrder];
        for (std::uint32_t r = 0; r < longest; ++r)
        {
          const double past = frames[r][tuple];
          row[r] = squares ? SignedSquare(past) : past;
        }
        visit(value, static_cast<const double*>(row));
      }
    });
  return complete;
}

} // namespace aoc

#endif
