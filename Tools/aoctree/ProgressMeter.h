// A one-line progress report on stderr for long runs (frames done, throughput, time left), shown
// only when stderr is a terminal and the user did not ask for quiet.
#ifndef ProgressMeter_h
#define ProgressMeter_h

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

namespace aoctree
{

class ProgressMeter
{
public:
  /// `activity` names the work ("encoding"); `frames` is the number of frames it will take.
  ProgressMeter(const std::string& activity, std::size_t frames, bool quiet);
  /// Erases the line, so that what the tool prints next starts on a clean line.
  ~ProgressMeter();
  ProgressMeter(const ProgressMeter&) = delete;
  ProgressMeter& operator=(const ProgressMeter&) = delete;

  /// Counts one more frame of `vertices` vertices; redraws at most a few times a second, and
  /// always for the first and the last frame.
  void FrameDone(std::uint64_t vertices);

private:
  using Clock = std::chrono::steady_clock;
  std::string Activity;
  std::size_t Frames;
  bool Enabled;
  std::size_t Done = 0;
  double VertexFrames = 0.0;
  Clock::time_point Start;
  Clock::time_point LastDrawn;
  bool Drawn = false;
};

} // namespace aoctree

#endif
