#include "ReferenceWindow.h"

#include <algorithm>

namespace aoc
{

void ReferenceWindow::Reset(std::size_t numberOfPoints)
{
  this->Frames.clear();
  this->NumberOfPoints = numberOfPoints;
  const std::size_t frameBytes = 3 * sizeof(float) * std::max<std::size_t>(numberOfPoints, 1);
  this->FrameCapacity =
    std::clamp<std::size_t>(ReferenceWindowBytes / frameBytes, 1, MaximumReferenceFrames);
}

void ReferenceWindow::Add(const std::vector<float>& reconstruction)
{
  this->Frames.push_front(std::make_shared<const std::vector<float>>(reconstruction));
  if (this->Frames.size() > this->FrameCapacity)
  {
    this->Frames.pop_back();
  }
}

std::size_t ReferenceWindow::StateBytes() const
{
  return this->Frames.size() * 3 * sizeof(float) * this->NumberOfPoints;
}

double ReferenceWindow::SampledSquaredDistance(const float* positions, std::size_t back) const
{
  const float* frame = this->Frames[back]->data();
  const std::size_t stride = std::max<std::size_t>(this->NumberOfPoints / SampledVertices, 1);
  double sum = 0.0;
  for (std::size_t i = 0; i < this->NumberOfPoints; i += stride)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const double d = static_cast<double>(positions[3 * i + axis]) - frame[3 * i + axis];
      sum += d * d;
    }
  }
  return sum;
}

std::size_t ReferenceWindow::ClearlyCloserEntry(const float* positions, double fraction) const
{
  if (this->Frames.size() < 2)
  {
    return 0;
  }
  std::size_t best = 0;
  double bestDistance = fraction * this->SampledSquaredDistance(positions, 0);
  for (std::size_t back = 1; back < this->Frames.size(); ++back)
  {
    const double distance = this->SampledSquaredDistance(positions, back);
    if (distance < bestDistance)
    {
      best = back;
      bestDistance = distance;
    }
  }
  return best;
}

} // namespace aoc
