// A small persistent pool of std::threads for data-parallel loops inside one frame. Frames are
// short (tens of microseconds on small meshes), so a call never waits for an idle worker to wake
// up or check in: it waits only for its own tasks, which the calling thread takes too, and idle
// workers spin (with a CPU pause) for a moment before they sleep.
#ifndef AffineOctreeWorkerPool_h
#define AffineOctreeWorkerPool_h

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>
#if defined(__x86_64__) || defined(__i386__) || defined(_M_X64) || defined(_M_IX86)
#include <immintrin.h>
#endif

namespace aoc
{

class WorkerPool
{
public:
  /// `threads` <= 0 means one per hardware thread; the calling thread counts as one of them.
  explicit WorkerPool(int threads)
    : Threads(threads > 0 ? threads : HardwareThreads())
  {
  }

  ~WorkerPool()
  {
    this->Stopping.store(true);
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
    }
    this->Wake.notify_all();
    for (std::thread& worker : this->Workers)
    {
      worker.join();
    }
  }

  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int Size() const { return this->Threads; }

  /// Calls task(i) once for every i in [0, count), on up to Size() threads including the caller,
  /// and returns when all calls are done. The first exception a call throws is rethrown here.
  void ForEach(std::size_t count, const std::function<void(std::size_t)>& task)
  {
    if (count <= 1 || this->Threads == 1)
    {
      for (std::size_t i = 0; i < count; ++i)
      {
        task(i);
      }
      return;
    }
    const std::size_t helpers = std::min<std::size_t>(count, this->Threads) - 1;
    const unsigned previous = this->Generation.load();
    while (this->Workers.size() < helpers)
    {
      // A worker created for this call joins it: it waits for a generation after `previous`.
      this->Workers.emplace_back([this, previous] { this->Work(previous); });
    }
    // An odd generation closes the previous call; a worker that joined it late may still be
    // reading its fields, so wait for it to leave before rewriting them (the worker checks the
    // generation again after announcing itself, so one of the two sees the other).
    this->Generation.fetch_add(1);
    for (unsigned spins = 0; this->Inside.load() != 0; ++spins)
    {
      Backoff(spins);
    }
    this->Task = &task;
    this->Count = count;
    this->Failure = nullptr;
    this->Next.store(0);
    this->Done.store(0);
    this->Generation.fetch_add(1);
    if (this->Sleepers.load() != 0)
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Wake.notify_all();
    }
    this->RunTasks();
    for (unsigned spins = 0; this->Done.load() != count; ++spins)
    {
      Backoff(spins);
    }
    if (this->Failure)
    {
      std::rethrow_exception(this->Failure);
    }
  }

private:
  /// How long an idle worker spins before it sleeps: longer than the gaps between the loops of
  /// one frame, short enough not to hold a core between frames of an interactive session.
  static constexpr std::chrono::microseconds SpinDuration{ 500 };
  /// About 20 to 50 microseconds of pauses, longer than most waits inside a frame.
  static constexpr unsigned SpinsBeforeYield = 400;

  int Threads;
  std::vector<std::thread> Workers;
  std::mutex Mutex;
  std::condition_variable Wake;
  /// Even: a call is published (or none yet); odd: the caller is setting the next call up.
  std::atomic<unsigned> Generation{ 0 };
  /// Workers currently reading the fields of a call.
  std::atomic<int> Inside{ 0 };
  std::atomic<int> Sleepers{ 0 };
  std::atomic<bool> Stopping{ false };
  std::atomic<std::size_t> Next{ 0 };
  std::atomic<std::size_t> Done{ 0 };
  const std::function<void(std::size_t)>* Task = nullptr;
  std::size_t Count = 0;
  std::exception_ptr Failure;

  static int HardwareThreads()
  {
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }

  /// One step of a wait loop: a CPU pause at first, then yields, so that a thread the waiter
  /// waits for gets the core when both share one (another process busy on the other cores).
  static void Backoff(unsigned spins)
  {
#if defined(__x86_64__) || defined(__i386__) || defined(_M_X64) || defined(_M_IX86)
    if (spins < SpinsBeforeYield)
    {
      _mm_pause();
      return;
    }
#endif
    std::this_thread::yield();
  }

  void RunTasks()
  {
    for (std::size_t i = this->Next.fetch_add(1); i < this->Count; i = this->Next.fetch_add(1))
    {
      try
      {
        (*this->Task)(i);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
        if (!this->Failure)
        {
          this->Failure = std::current_exception();
        }
      }
      this->Done.fetch_add(1);
    }
  }

  static bool IsPublishedAfter(unsigned generation, unsigned seen)
  {
    return generation != seen && (generation & 1u) == 0;
  }

  /// Waits for a call published after `seen` (or for the pool to stop) and returns its generation.
  unsigned WaitForCall(unsigned seen)
  {
    // With more threads than cores a spinning worker only delays the ones with work.
    if (this->Threads <= HardwareThreads())
    {
      const auto start = std::chrono::steady_clock::now();
      for (unsigned spins = 1;; ++spins)
      {
        const unsigned generation = this->Generation.load();
        if (IsPublishedAfter(generation, seen) || this->Stopping.load())
        {
          return generation;
        }
        Backoff(spins);
        if (spins % 256 == 0 && std::chrono::steady_clock::now() - start > SpinDuration)
        {
          break;
        }
      }
    }
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Sleepers.fetch_add(1);
    unsigned generation = seen;
    this->Wake.wait(lock,
      [&]
      {
        generation = this->Generation.load();
        return IsPublishedAfter(generation, seen) || this->Stopping.load();
      });
    this->Sleepers.fetch_sub(1);
    return generation;
  }

  void Work(unsigned seen)
  {
    for (;;)
    {
      const unsigned generation = this->WaitForCall(seen);
      if (this->Stopping.load())
      {
        return;
      }
      this->Inside.fetch_add(1);
      if (this->Generation.load() == generation)
      {
        this->RunTasks();
      }
      this->Inside.fetch_sub(1);
      seen = generation;
    }
  }
};

/// Passes over the vertices from this size on are split over the pool's threads: handing a pass to
/// them costs microseconds, a pass a few nanoseconds a vertex.
constexpr std::size_t SplitPassVertices = 1u << 16;

/// task(begin, end) on contiguous parts of [0, count), one part a thread (a single part below
/// SplitPassVertices), and their results in the parts' order, so that a caller combining them in
/// that order gets what one pass over [0, count) gives.
template<class Result, class Task>
std::vector<Result> ResultsOfParts(WorkerPool& pool, std::size_t count, const Task& task)
{
  const std::size_t parts = count < SplitPassVertices ? 1 : static_cast<std::size_t>(pool.Size());
  std::vector<Result> results(parts);
  pool.ForEach(parts,
    [&](std::size_t part)
    { results[part] = task(part * count / parts, (part + 1) * count / parts); });
  return results;
}

} // namespace aoc

#endif
