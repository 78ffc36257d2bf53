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

void ReferenceWindow::SampledSquaredDistances(const double* positions,
  const double* const* frames,
  double limit,
  double* distances) const
{
  const std::size_t values = this->SampleValues;
  double sums[ScreenLanes] = {};
  const auto addValues = [&](std::size_t begin, std::size_t end)
  {
    for (std::size_t v = begin; v < end; ++v)
    {
      const double position = positions[v];
      for (std::size_t lane = 0; lane < ScreenLanes; ++lane)
      {
        const double d = position - frames[lane][v];
        sums[lane] += d * d;
      }
    }
  };
  const auto anyBelowLimit = [&]()
  {
    for (std::size_t lane = 0; lane < ScreenLanes; ++lane)
    {
      if (sums[lane] < limit)
      {
        return true;
      }
    }
    return false;
  };
  // The limit is checked once a run of vertices rather than after each: past it a sum only grows,
  // so a later check finds it not below the limit all the same. A run of a fixed length the
  // compiler unrolls.
  constexpr std::size_t runValues = 3 * 8;
  std::size_t run = 0;
  for (; run + runValues <= values && anyBelowLimit(); run += runValues)
  {
    addValues(run, run + runValues);
  }
  if (anyBelowLimit())
  {
    addValues(run, values);
  }
  std::copy(sums, sums + ScreenLanes, distances);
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
  // Entry `back`'s sample, the previous frame's first.
  const auto sampleOf = [&](std::size_t back)
  { return back == 0 ? sampledPrevious.get() : this->Samples[back - 1].get(); };
  std::size_t best = 0;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t first = 0; first < this->Entries(); first += ScreenLanes)
  {
    const std::size_t count = std::min(ScreenLanes, this->Entries() - first);
    const double* frames[ScreenLanes];
    double distances[ScreenLanes];
    // Lanes past the last entry measure the first entry again, and are not read.
    for (std::size_t lane = 0; lane < ScreenLanes; ++lane)
    {
      frames[lane] = sampleOf(lane < count ? first + lane : first);
    }
    // Under the limit of the lanes' first entry, looser than the nearer entries before it in
    // the lanes would set one by one: a sum it stops is not below that limit, so not below the
    // nearest distance when its entry's turn comes, and every other sum is whole.
    SampledSquaredDistances(sampledPositions.get(), frames, bestDistance, distances);
    for (std::size_t lane = 0; lane < count; ++lane)
    {
      if (distances[lane] < bestDistance)
      {
        best = first + lane;
        bestDistance = distances[lane];
      }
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
