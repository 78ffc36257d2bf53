// Scratch buffers that the tasks of a WorkerPool loop borrow for the length of a task: as many
// exist as tasks have ever run at once (at most the pool's threads), not one a task, and they are
// kept from one loop to the next, so a buffer sized once is not allocated and faulted in again.
// A pool does not tell a task which thread runs it, hence a free list rather than one buffer a
// thread.
#ifndef AffineOctreeBufferLending_h
#define AffineOctreeBufferLending_h

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

namespace aoc
{

template<class Buffer>
class BufferLending
{
public:
  /// A borrowed buffer, given back when the loan ends.
  class Loan
  {
  public:
    Loan(BufferLending& lender, std::unique_ptr<Buffer> buffer)
      : Lender(lender)
      , Borrowed(std::move(buffer))
    {
    }
    ~Loan() { this->Lender.GiveBack(std::move(this->Borrowed)); }
    Loan(const Loan&) = delete;
    Loan& operator=(const Loan&) = delete;

    Buffer& operator*() const { return *this->Borrowed; }

  private:
    BufferLending& Lender;
    std::unique_ptr<Buffer> Borrowed;
  };

  /// A free buffer as the last task left it, or a new empty one if every buffer is lent.
  Loan Borrow()
  {
    std::unique_ptr<Buffer> buffer;
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      if (this->Free.empty())
      {
        // Room for every buffer to come back: giving one back (in a destructor) never allocates.
        this->Free.reserve(++this->Created);
      }
      else
      {
        buffer = std::move(this->Free.back());
        this->Free.pop_back();
      }
    }
    return Loan(*this, buffer ? std::move(buffer) : std::make_unique<Buffer>());
  }

private:
  void GiveBack(std::unique_ptr<Buffer> buffer)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Free.push_back(std::move(buffer));
  }

  std::mutex Mutex;
  std::vector<std::unique_ptr<Buffer>> Free;
  std::size_t Created = 0;
};

} // namespace aoc

#endif
