#include "ProgressMeter.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace aoctree
{
namespace
{
constexpr double RedrawSeconds = 0.2;

std::string Duration(double seconds)
{
  const long whole = std::lround(seconds);
  char text[32];
  if (whole < 60)
  {
    std::snprintf(text, sizeof(text), "%ld s", whole);
  }
  else
  {
    std::snprintf(text, sizeof(text), "%ld:%02ld min", whole / 60, whole % 60);
  }
  return text;
}
} // namespace

ProgressMeter::ProgressMeter(const std::string& activity, std::size_t frames, bool quiet)
  : Activity(activity)
  , Frames(frames)
  , Enabled(!quiet && ::isatty(STDERR_FILENO) == 1)
  , Start(Clock::now())
  , LastDrawn(Start)
{
}

ProgressMeter::~ProgressMeter()
{
  if (this->Drawn)
  {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
  }
}

void ProgressMeter::FrameDone(std::uint64_t vertices)
{
  ++this->Done;
  this->VertexFrames += static_cast<double>(vertices);
  if (!this->Enabled)
  {
    return;
  }
  const Clock::time_point now = Clock::now();
  const bool last = this->Done >= this->Frames;
  if (this->Drawn && !last &&
    std::chrono::duration<double>(now - this->LastDrawn).count() < RedrawSeconds)
  {
    return;
  }
  const double elapsed = std::chrono::duration<double>(now - this->Start).count();
  const double rate = elapsed > 0 ? this->VertexFrames / elapsed / 1e6 : 0.0;
  const double left = elapsed / static_cast<double>(this->Done) *
    static_cast<double>(this->Frames > this->Done ? this->Frames - this->Done : 0);
  std::fprintf(stderr,
    "\r\033[K%s: %zu/%zu frame%s (%.0f%%), %.2f M vertex-frames/s, %s left",
    this->Activity.c_str(),
    this->Done,
    this->Frames,
    this->Frames == 1 ? "" : "s",
    100.0 * static_cast<double>(this->Done) / static_cast<double>(this->Frames ? this->Frames : 1),
    rate,
    Duration(left).c_str());
  std::fflush(stderr);
  this->LastDrawn = now;
  this->Drawn = true;
}

} // namespace aoctree
