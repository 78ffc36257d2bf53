#include "ReferenceWindow.h"

#include <algorithm>
#include <limits>

namespace aoc
{

void ReferenceWindow::Reset(std::size_t numberOfPoints)
{
  this->Frames.clear();
  this->LastBack = 0;
  this->NumberOfPoints = numberOfPoints;
  const std::size_t frameBytes = 3 * sizeof(float) * std::max<std::size_t>(numberOfPoints, 1);
  this->FrameCapacity = std::min(ReferenceWindowBytes / frameBytes, MaximumEarlierFrames);
}

std::shared_ptr<std::vector<float>> ReferenceWindow::Push(std::shared_ptr<std::vector<float>> frame,
  std::size_t currentBack)
{
  this->LastBack = currentBack;
  std::shared_ptr<std::vector<float>> dropped;
  if (this->FrameCapacity == 0)
  {
    return dropped;
  }
  this->Frames.push_front(std::move(frame));
  if (this->Frames.size() > this->FrameCapacity)
  {
    dropped = std::move(this->Frames.back());
    this->Frames.pop_back();
  }
  return dropped;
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

std::size_t ReferenceWindow::NearerEntry(const float* positions, const float* previous) const
{
  if (this->Frames.empty())
  {
    return 0;
  }
  std::size_t best = 0;
  double bestDistance =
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

bool ReferenceWindow::KeepsLongTerm(std::size_t back,
  std::size_t longTermBytes,
  std::size_t previousBytes) const
{
  return previousBytes >= this->PreviousBytesYielding(back, longTermBytes);
}

std::size_t ReferenceWindow::PreviousBytesYielding(std::size_t back,
  std::size_t longTermBytes) const
{
  if (back == this->LastBack)
  {
    // longTermBytes < previousBytes + ReferenceChangeMargin.
    return longTermBytes < ReferenceChangeMargin ? 0 : longTermBytes - ReferenceChangeMargin + 1;
  }
  if (this->LastBack == 0)
  {
    // longTermBytes + ReferenceChangeMargin < previousBytes.
    return longTermBytes + ReferenceChangeMargin + 1;
  }
  // longTermBytes < previousBytes.
  return longTermBytes + 1;
}

} // namespace aoc
