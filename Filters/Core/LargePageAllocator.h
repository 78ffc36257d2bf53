// An allocator for large tables that are filled densely from the front and kept whole while they
// serve (the connectivity coder's edge lists): each is one anonymous mapping that the kernel is
// asked to back with transparent huge pages, so that filling it takes a page fault per 2 MiB
// rather than per 4 KiB. Decoding a 1M-vertex mesh's connectivity faulted in its edge tables
// 4 KiB at a time, about 90,000 faults, in the kernel for a fifth of the decode's time.
// Tables written sparsely (ZeroedArray.h) keep small pages: a huge page would make resident
// what a part of the mesh never touches.
#ifndef AffineOctreeLargePageAllocator_h
#define AffineOctreeLargePageAllocator_h

#include <cstddef>
#include <vector>

namespace aoc
{

/// `bytes` aligned to `alignment` (at most a page): a mapping of its own from 2 MiB on, else
/// the free store's. Throws std::bad_alloc.
void* AllocateLargePages(std::size_t bytes, std::size_t alignment);
/// Frees what AllocateLargePages(bytes, alignment) returned (nothing for null).
void ReleaseLargePages(void* memory, std::size_t bytes, std::size_t alignment) noexcept;

template<typename T>
struct LargePageAllocator
{
  using value_type = T;

  LargePageAllocator() = default;
  template<typename U>
  LargePageAllocator(const LargePageAllocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t count)
  {
    return static_cast<T*>(AllocateLargePages(count * sizeof(T), alignof(T)));
  }
  void deallocate(T* memory, std::size_t count) noexcept
  {
    ReleaseLargePages(memory, count * sizeof(T), alignof(T));
  }

  template<typename U>
  bool operator==(const LargePageAllocator<U>&) const noexcept
  {
    return true;
  }
  template<typename U>
  bool operator!=(const LargePageAllocator<U>&) const noexcept
  {
    return false;
  }
};

template<typename T>
using LargePageVector = std::vector<T, LargePageAllocator<T>>;

} // namespace aoc

#endif
