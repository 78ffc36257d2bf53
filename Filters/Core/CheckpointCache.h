// Copies of a coder's state at frames already coded, so that going back in time restarts from the
// nearest copy instead of the last intra frame (a ParaView user scrubs the time slider).
//
// The cache holds at most a memory budget. Its spacing (a checkpoint every `spacing` frames, at
// the frames that are multiples of it) is chosen when the first state is offered, from the budget,
// the state's size and the length of the sequence: spacing = ceil(frames x state bytes / budget),
// so a full pass fills the budget at most. If states grow past that (a larger mesh after a
// topology change), the spacing doubles and every other checkpoint goes. A request for frame t then
// costs at most spacing - 1 frames after the checkpoint at or before it.
#ifndef AffineOctreeCheckpointCache_h
#define AffineOctreeCheckpointCache_h

#include <cstddef>
#include <map>
#include <utility>

namespace aoc
{

template<class State>
class CheckpointCache
{
public:
  /// Empties the cache and sets its budget (0: keep no checkpoint) and the sequence length.
  void Configure(std::size_t budgetBytes, int numberOfFrames)
  {
    this->Clear();
    this->BudgetBytes = budgetBytes;
    this->NumberOfFrames = numberOfFrames > 0 ? numberOfFrames : 1;
  }

  void Clear()
  {
    this->Checkpoints.clear();
    this->StoredBytes = 0;
    this->Spacing = 0;
  }

  /// True if the state after `frame`, of `stateBytes` bytes, should be stored (then call Store).
  bool Wants(int frame, std::size_t stateBytes)
  {
    if (this->BudgetBytes == 0 || stateBytes == 0 || stateBytes > this->BudgetBytes)
    {
      return false;
    }
    if (this->Spacing == 0)
    {
      const std::size_t total = stateBytes * static_cast<std::size_t>(this->NumberOfFrames);
      this->Spacing = static_cast<int>((total + this->BudgetBytes - 1) / this->BudgetBytes);
    }
    if (frame % this->Spacing != 0 || this->Checkpoints.count(frame))
    {
      return false;
    }
    while (this->StoredBytes + stateBytes > this->BudgetBytes)
    {
      this->Thin();
      if (frame % this->Spacing != 0)
      {
        return false;
      }
    }
    return true;
  }

  void Store(int frame, State state, std::size_t stateBytes)
  {
    auto stored = this->Checkpoints.find(frame);
    if (stored != this->Checkpoints.end())
    {
      this->StoredBytes -= stored->second.Bytes;
      this->Checkpoints.erase(stored);
    }
    this->StoredBytes += stateBytes;
    this->Checkpoints.emplace(frame, Entry{ std::move(state), stateBytes });
  }

  /// The checkpoint at the latest frame at or before `frame` (its frame in `checkpointFrame`), or
  /// null if there is none.
  const State* AtOrBefore(int frame, int& checkpointFrame) const
  {
    auto after = this->Checkpoints.upper_bound(frame);
    if (after == this->Checkpoints.begin())
    {
      return nullptr;
    }
    --after;
    checkpointFrame = after->first;
    return &after->second.Value;
  }

  /// Frames between checkpoints; 0 until the first state was offered.
  int GetSpacing() const { return this->Spacing; }
  std::size_t GetStoredBytes() const { return this->StoredBytes; }
  std::size_t GetNumberOfCheckpoints() const { return this->Checkpoints.size(); }

private:
  struct Entry
  {
    State Value;
    std::size_t Bytes = 0;
  };

  /// Doubles the spacing and drops the checkpoints that are no longer at a multiple of it.
  void Thin()
  {
    this->Spacing *= 2;
    for (auto i = this->Checkpoints.begin(); i != this->Checkpoints.end();)
    {
      if (i->first % this->Spacing != 0)
      {
        this->StoredBytes -= i->second.Bytes;
        i = this->Checkpoints.erase(i);
      }
      else
      {
        ++i;
      }
    }
  }

  std::map<int, Entry> Checkpoints;
  std::size_t BudgetBytes = 0;
  std::size_t StoredBytes = 0;
  int NumberOfFrames = 1;
  int Spacing = 0;
};

} // namespace aoc

#endif
