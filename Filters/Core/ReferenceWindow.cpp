#include "ReferenceWindow.h"

#include <algorithm>
#include <limits>

namespace aoc
{

void ReferenceWindow::Reset(std::size_t numberOfPoints, bool screens)
{
  this->Frames.clear();
  this->Samples.clear();
  this->Screens = screens;
  this->LastBack = 0;
  this->NumberOfPoints = numberOfPoints;
  const std::size_t frameBytes = 3 * sizeof(float) * std::max<std::size_t>(numberOfPoints, 1);
  this->FrameCapacity = std::min(ReferenceWindowBytes / frameBytes, MaximumEarlierFrames);
  this->SampleStride = std::max<std::size_t>(numberOfPoints / SampledVertices, 1);
  this->SampleValues = 3 * ((numberOfPoints + this->SampleStride - 1) / this->SampleStride);
}

std::shared_ptr<std::vector<float>> ReferenceWindow::Push(std::shared_ptr<std::vector<float>> frame,
  std::size_t currentBack,
  Sample frameSample)
{
  this->LastBack = currentBack;
  std::shared_ptr<std::vector<float>> dropped;
  if (this->FrameCapacity == 0)
  {
    return dropped;
  }
  if (this->Screens)
  {
    this->Samples.push_front(frameSample ? std::move(frameSample) : this->SampleOf(frame->data()));
  }
  this->Frames.push_front(std::move(frame));
  if (this->Frames.size() > this->FrameCapacity)
  {
    dropped = std::move(this->Frames.back());
    this->Frames.pop_back();
    if (this->Screens)
    {
      this->Samples.pop_back();
    }
  }
  return dropped;
}

std::size_t ReferenceWindow::StateBytes() const
{
  return this->Frames.size() * 3 * sizeof(float) * this->NumberOfPoints +
    this->Samples.size() * this->SampleValues * sizeof(double);
}

std::unique_ptr<double[]> ReferenceWindow::SampleOf(const float* frame) const
{
  // Not a vector: every value is written once, so none is zeroed first.
  std::unique_ptr<double[]> sample(new double[this->SampleValues]);
  for (std::size_t v = 0; v < this->SampleValues; v += 3)
  {
    const float* vertex = frame + v * this->SampleStride;
    sample[v] = vertex[0];
    sample[v + 1] = vertex[1];
    sample[v + 2] = vertex[2];
  }
  return sample;
}

double ReferenceWindow::SampledSquaredDistance(const double* positions,
  const double* frame,
  double limit) const
{
  const std::size_t values = this->SampleValues;
  double sum = 0.0;
  const auto addValues = [&](std::size_t begin, std::size_t end)
  {
    for (std::size_t v = begin; v < end; ++v)
    {
      const double d = positions[v] - frame[v];
      sum += d * d;
    }
  };
  // The limit is checked once a run of vertices rather than after each: past it the sum only
  // grows, so a later check returns a sum not below it all the same. A run of a fixed length the
  // compiler unrolls.
  constexpr std::size_t runValues = 3 * 8;
  std::size_t run = 0;
  for (; run + runValues <= values && sum < limit; run += runValues)
  {
    addValues(run, run + runValues);
  }
  if (sum < limit)
  {
    addValues(run, values);
  }
  return sum;
}

std::size_t ReferenceWindow::NearerEntry(const float* positions,
  const float* previous,
  Sample* previousSample) const
{
  if (this->Frames.empty())
  {
    return 0;
  }
  const std::unique_ptr<double[]> sampledPositions = this->SampleOf(positions);
  Sample sampledPrevious = this->SampleOf(previous);
  std::size_t best = 0;
  double bestDistance = SampledSquaredDistance(
    sampledPositions.get(), sampledPrevious.get(), std::numeric_limits<double>::infinity());
  for (std::size_t back = 1; back < this->Entries(); ++back)
  {
    const double distance =
      SampledSquaredDistance(sampledPositions.get(), this->Samples[back - 1].get(), bestDistance);
    if (distance < bestDistance)
    {
      best = back;
      bestDistance = distance;
    }
  }
  if (previousSample)
  {
    *previousSample = std::move(sampledPrevious);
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
