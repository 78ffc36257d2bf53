#include "FieldHistory.h"

#include <algorithm>
#include <cmath>

namespace aoc
{

void FieldHistory::Reset(std::size_t tuples, std::uint32_t components, bool single)
{
  this->Tuples_ = tuples;
  this->Components_ = components;
  this->Serial_ += 2;
  this->SinglePrecision = single;
  this->Kept.clear();
  auto zeros = std::make_shared<FrameValues>();
  if (single)
  {
    zeros->Single.assign(this->Values(), 0.0f);
  }
  else
  {
    zeros->Double.assign(this->Values(), 0.0);
  }
  this->Zeros = std::move(zeros);
}

void FieldHistory::Push(const std::vector<double>& frame)
{
  this->PushValues([&](std::size_t i) { return frame[i]; });
}

void FieldHistory::Push(Frame frame)
{
  ++this->Serial_;
  if (this->Kept.size() == LongestOrder)
  {
    this->Kept.pop_back();
  }
  this->Kept.insert(this->Kept.begin(), std::move(frame));
}

void FieldHistory::Repeat()
{
  this->Push(this->Kept.empty() ? this->Zeros : this->Kept.front());
}

FieldHistory::NormalEquations FieldHistory::Fit(std::uint32_t longest,
  std::uint32_t component,
  const std::vector<double>& target,
  std::size_t spacing,
  bool squares) const
{
  NormalEquations equations;
  equations.Longest = longest;
  equations.Complete = this->ForEachSample(longest,
    component,
    target,
    spacing,
    squares,
    [&](double value, const double* row)
    {
      for (std::uint32_t r = 0; r < longest; ++r)
      {
        for (std::uint32_t k = 0; k <= r; ++k)
        {
          equations.Matrix[r][k] += row[r] * row[k];
        }
        equations.Right[r] += value * row[r];
      }
    });
  return equations;
}

bool FieldHistory::NormalEquations::Solve(std::uint32_t order, float* weights) const
{
  // Cholesky, written out rather than left to a linear-algebra library: the weights decide the
  // bytes, which must not depend on the library version or its vector code (the command-line
  // tool and the pip package, built against different Eigens, write the same file). A small
  // ridge keeps a history without variety (a field at rest) positive definite.
  double trace = 0.0;
  for (std::uint32_t r = 0; r < order; ++r)
  {
    trace += this->Matrix[r][r];
  }
  const double ridge = 1e-9 * trace + 1e-300;
  double factor[LongestOrder][LongestOrder] = {};
  for (std::uint32_t r = 0; r < order; ++r)
  {
    for (std::uint32_t k = 0; k <= r; ++k)
    {
      double sum = this->Matrix[r][k] + (r == k ? ridge : 0.0);
      for (std::uint32_t m = 0; m < k; ++m)
      {
        sum -= factor[r][m] * factor[k][m];
      }
      if (r == k)
      {
        if (!(sum > 0.0))
        {
          return false;
        }
        factor[r][r] = std::sqrt(sum);
      }
      else
      {
        factor[r][k] = sum / factor[k][k];
      }
    }
  }
  double solution[LongestOrder];
  for (std::uint32_t r = 0; r < order; ++r)
  {
    double sum = this->Right[r];
    for (std::uint32_t m = 0; m < r; ++m)
    {
      sum -= factor[r][m] * solution[m];
    }
    solution[r] = sum / factor[r][r];
  }
  for (std::uint32_t r = order; r-- > 0;)
  {
    double sum = solution[r];
    for (std::uint32_t m = r + 1; m < order; ++m)
    {
      sum -= factor[m][r] * solution[m];
    }
    solution[r] = sum / factor[r][r];
  }
  for (std::uint32_t k = 0; k < order; ++k)
  {
    if (!std::isfinite(solution[k]) || std::fabs(solution[k]) > 1e6)
    {
      return false;
    }
    weights[k] = static_cast<float>(solution[k]);
  }
  return true;
}

std::size_t FieldHistory::Bytes() const
{
  // A repeated frame is held once.
  std::vector<const FrameValues*> frames{ this->Zeros.get() };
  for (const Frame& frame : this->Kept)
  {
    frames.push_back(frame.get());
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  std::size_t bytes = sizeof(*this) + this->Kept.capacity() * sizeof(Frame);
  for (const FrameValues* frame : frames)
  {
    bytes += frame ? sizeof(*frame) + frame->Single.capacity() * sizeof(float) +
        frame->Double.capacity() * sizeof(double)
                   : 0;
  }
  return bytes;
}

} // namespace aoc
