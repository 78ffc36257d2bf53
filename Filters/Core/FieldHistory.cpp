#include "FieldHistory.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace aoc
{

void FieldHistory::Reset(std::size_t values)
{
  this->Values_ = values;
  this->Kept.clear();
  this->Zeros = std::make_shared<const std::vector<double>>(values, 0.0);
}

const std::vector<double>& FieldHistory::Before(std::uint32_t back) const
{
  static const std::vector<double> none;
  const Frame& frame = back < this->Kept.size() ? this->Kept[back] : this->Zeros;
  return frame ? *frame : none;
}

void FieldHistory::Push(std::vector<double>&& frame)
{
  this->Push(std::make_shared<const std::vector<double>>(std::move(frame)));
}

void FieldHistory::Push(Frame frame)
{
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
  std::uint32_t components,
  const std::vector<double>& target,
  std::size_t spacing,
  bool squares) const
{
  NormalEquations equations;
  equations.Longest = longest;
  const double* frames[LongestOrder];
  for (std::uint32_t k = 0; k < longest; ++k)
  {
    frames[k] = this->Before(k).data();
  }
  for (std::size_t tuple = 0; tuple < target.size(); tuple += spacing)
  {
    const std::size_t i = tuple * components + component;
    const double value = squares ? SignedSquare(target[tuple]) : target[tuple];
    if (!std::isfinite(value))
    {
      continue;
    }
    double row[LongestOrder];
    for (std::uint32_t r = 0; r < longest; ++r)
    {
      row[r] = squares ? SignedSquare(frames[r][i]) : frames[r][i];
      for (std::uint32_t k = 0; k <= r; ++k)
      {
        equations.Matrix[r][k] += row[r] * row[k];
      }
      equations.Right[r] += value * row[r];
    }
  }
  return equations;
}

bool FieldHistory::NormalEquations::Solve(std::uint32_t order, float* weights) const
{
  // A small ridge keeps a history without variety (a field at rest) solvable.
  Eigen::MatrixXd matrix(order, order);
  Eigen::VectorXd right(order);
  double trace = 0.0;
  for (std::uint32_t r = 0; r < order; ++r)
  {
    for (std::uint32_t k = 0; k <= r; ++k)
    {
      matrix(r, k) = matrix(k, r) = this->Matrix[r][k];
    }
    right[r] = this->Right[r];
    trace += this->Matrix[r][r];
  }
  matrix.diagonal().array() += 1e-9 * trace + 1e-300;
  const Eigen::VectorXd solution = matrix.ldlt().solve(right);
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
  std::vector<const std::vector<double>*> frames{ this->Zeros.get() };
  for (const Frame& frame : this->Kept)
  {
    frames.push_back(frame.get());
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  std::size_t bytes = sizeof(*this) + this->Kept.capacity() * sizeof(Frame);
  for (const std::vector<double>* frame : frames)
  {
    bytes += frame ? sizeof(*frame) + frame->capacity() * sizeof(double) : 0;
  }
  return bytes;
}

} // namespace aoc
