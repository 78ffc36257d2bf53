#include "ZeroedArray.h"

#include <cstdlib>
#include <new>

#include <sys/mman.h>

namespace aoc
{

namespace
{
/// Below this a table is not worth a mapping of its own (whole pages, a system call).
constexpr std::size_t MappedBytes = std::size_t{ 1 } << 16;
}

void* AllocateZeroed(std::size_t bytes)
{
  void* memory = nullptr;
  if (bytes >= MappedBytes)
  {
    memory = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    memory = memory == MAP_FAILED ? nullptr : memory;
  }
  else
  {
    memory = std::calloc(bytes > 0 ? bytes : 1, 1);
  }
  if (!memory)
  {
    throw std::bad_alloc();
  }
  return memory;
}

void ReleaseZeroed(void* memory, std::size_t bytes)
{
  if (!memory)
  {
    return;
  }
  if (bytes >= MappedBytes)
  {
    ::munmap(memory, bytes);
  }
  else
  {
    std::free(memory);
  }
}

} // namespace aoc
