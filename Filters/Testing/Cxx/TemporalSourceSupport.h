// What the tests' temporal sources share: TemporalTestSource reports the times of their frames
// and produces the frame a request asks for.
#ifndef TemporalSourceSupport_h
#define TemporalSourceSupport_h

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <cstddef>
#include <vector>

namespace TemporalSourceSupport
{
/// The time of every frame of a source with GetNumberOfFrames() and TimeOf(frame).
template<class Source>
std::vector<double> TimesOf(Source& source)
{
  std::vector<double> times;
  for (int f = 0; f < source.GetNumberOfFrames(); ++f)
  {
    times.push_back(source.TimeOf(f));
  }
  return times;
}

/// Sets TIME_STEPS and TIME_RANGE of `info` to `times` (one per frame, increasing).
inline void ReportTimes(vtkInformation* info, const std::vector<double>& times)
{
  info->Set(
    vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
}

/// The frame whose time is nearest the UPDATE_TIME_STEP of `info`; frame 0 without one.
inline int RequestedFrame(vtkInformation* info, const std::vector<double>& times)
{
  if (!info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    return 0;
  }
  const double time = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  std::size_t nearest = 0;
  for (std::size_t f = 1; f < times.size(); ++f)
  {
    if (std::abs(times[f] - time) < std::abs(times[nearest] - time))
    {
      nearest = f;
    }
  }
  return static_cast<int>(nearest);
}
}

/// Base of the tests' temporal sources; `Base` is the algorithm class of their output type
/// (vtkPolyDataAlgorithm, ...).
template<class Base>
class TemporalTestSource : public Base
{
public:
  virtual int GetNumberOfFrames() = 0;
  virtual double TimeOf(int frame) const = 0;

protected:
  TemporalTestSource() { this->SetNumberOfInputPorts(0); }
  /// Fills `output` with `frame`; false (with an error) if the frame fails.
  virtual bool ProduceFrame(int frame, vtkDataObject* output) = 0;

  int RequestInformation(vtkInformation*,
    vtkInformationVector**,
    vtkInformationVector* outputVector) override
  {
    TemporalSourceSupport::ReportTimes(
      outputVector->GetInformationObject(0), TemporalSourceSupport::TimesOf(*this));
    return 1;
  }

  int RequestData(vtkInformation*,
    vtkInformationVector**,
    vtkInformationVector* outputVector) override
  {
    vtkInformation* info = outputVector->GetInformationObject(0);
    const int frame =
      TemporalSourceSupport::RequestedFrame(info, TemporalSourceSupport::TimesOf(*this));
    vtkDataObject* output = vtkDataObject::GetData(info);
    if (!this->ProduceFrame(frame, output))
    {
      return 0;
    }
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), this->TimeOf(frame));
    return 1;
  }
};

#endif
