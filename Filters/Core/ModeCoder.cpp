#include "ModeCoder.h"

#include "PaperModeCoder.h"
#include "PredictiveModeCoder.h"

#include <string>

namespace aoc
{

void StopIfCancelled(const CancelCheck& check)
{
  if (check && check())
  {
    throw CodecCancelled("cancelled before the frame was coded");
  }
}

std::unique_ptr<ModeCoder> ModeCoder::Create(const CodecParameters& parameters)
{
  parameters.Validate();
  switch (parameters.Mode)
  {
    case CodingMode::Paper:
      return std::make_unique<PaperModeCoder>(parameters);
    case CodingMode::Predictive:
      return std::make_unique<PredictiveModeCoder>(parameters);
  }
  throw CodecError("unknown coding mode " + std::to_string(static_cast<int>(parameters.Mode)));
}

} // namespace aoc
