#include "ReferenceWindow.h"

#include <algorithm>
#include <limits>

namespace aoc
{

void ReferenceWindow::Reset(std::size_t numberOfPoints)
{
  this->Frames.clear();
  this->NumberOfPoints = numberOfPoints;
  const std::size_t frameBytes = 3 * sizeof(float) * std::max<std::size_t>(numberOfPoints, 1);
  this->FrameCapacity = std::min(ReferenceWindowBytes / frameBytes, MaximumEarlierFrames);
}

void ReferenceWindow::Push(std::shared_ptr<const std::vector<float>> frame)
{
  if (this->FrameCapacity == 0)
  {
    return;
  }
  this->Frames.push_front(std::move(frame));
  if (this->Frames.size() > this->FrameCapacity)
  {
    this->Frames.pop_back();
  }
}

std::size_t ReferenceWindow::StateBytes() const
{
  return this->Frames.size() * 3 * sizeof(float) * this->NumberOfPoints;
}

double ReferenceWindow::SampledSquaredDistance(const float* positions,
  const float* frame,
  double limit) const
{
  const std::size_t stride = std::max<std::size_t>(this->NumberOfPoints / SampledVertices, 1);
  double sum = 0.0;
  for (std::size_t i = 0; i < this->NumberOfPoints; i += stride)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const double d = static_cast<double>(positions[3 * i + axis]) - frame[3 * i + axis];
      sum += d * d;
    }
    if (sum >= limit)
    {
      break;
    }
  }
  return sum;
}

std::size_t ReferenceWindow::ClearlyCloserEntry(const float* positions,
  const float* previous,
  double fraction) const
{
  if (this->Frames.empty())
  {
    return 0;
  }
  std::size_t best = 0;
  double bestDistance = fraction *
    this->SampledSquaredDistance(positions, previous, std::numeric_limits<double>::infinity());
  for (std::size_t back = 1; back < this->Entries(); ++back)
  {
    const double distance =
      this->SampledSquaredDistance(positions, this->Earlier(back).data(), bestDistance);
    if (distance < bestDistance)
    {
      best = back;
      bestDistance = distance;
    }
  }
  return best;
}

} // namespace aoc
