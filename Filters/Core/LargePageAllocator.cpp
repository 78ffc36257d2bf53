#include "LargePageAllocator.h"

#include <new>

#include <sys/mman.h>

namespace aoc
{

namespace
{
/// A transparent huge page (x86-64, AArch64 with 4 KiB pages): smaller tables gain nothing from
/// a mapping of their own.
constexpr std::size_t HugePageBytes = std::size_t{ 2 } << 20;

/// Whole huge pages: a mapping of such a length is placed on a huge-page boundary by the kernel.
std::size_t MappedLength(std::size_t bytes)
{
  return (bytes + HugePageBytes - 1) / HugePageBytes * HugePageBytes;
}
}

void* AllocateLargePages(std::size_t bytes, std::size_t alignment)
{
  if (bytes < HugePageBytes)
  {
    return ::operator new(bytes, std::align_val_t(alignment));
  }
  const std::size_t length = MappedLength(bytes);
  if (length < bytes)
  {
    throw std::bad_alloc();
  }
  void* memory =
    ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED)
  {
    throw std::bad_alloc();
  }
#ifdef MADV_HUGEPAGE
  // Advice only: where the system has no transparent huge pages the mapping keeps small ones.
  ::madvise(memory, length, MADV_HUGEPAGE);
#endif
  return memory;
}

void ReleaseLargePages(void* memory, std::size_t bytes, std::size_t alignment) noexcept
{
  if (!memory)
  {
    return;
  }
  if (bytes < HugePageBytes)
  {
    ::operator delete(memory, std::align_val_t(alignment));
    return;
  }
  ::munmap(memory, MappedLength(bytes));
}

} // namespace aoc
