// A fixed-size table that starts all zero and takes memory only where it is written. A large
// one is an anonymous mapping, whose pages the kernel hands out zeroed on first write: the
// connectivity coder keeps tables over every point of the mesh for each part of its polys, and
// a part touches only its own points' pages. (std::vector writes every element at construction;
// calloc does too once the allocator's mapping threshold has grown past the table's size.)
#ifndef AffineOctreeZeroedArray_h
#define AffineOctreeZeroedArray_h

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

#include <sys/mman.h>

namespace aoc
{

template<typename T>
class ZeroedArray
{
  static_assert(std::is_trivially_copyable<T>::value && std::is_trivially_destructible<T>::value,
    "a ZeroedArray's elements are their bytes");

public:
  explicit ZeroedArray(std::size_t size)
    : Size(size)
    , Bytes(size * sizeof(T))
    , Mapped(this->Bytes >= MappedBytes)
  {
    void* memory = nullptr;
    if (this->Mapped)
    {
      memory =
        ::mmap(nullptr, this->Bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      memory = memory == MAP_FAILED ? nullptr : memory;
    }
    else
    {
      memory = std::calloc(size > 0 ? size : 1, sizeof(T));
    }
    if (!memory)
    {
      throw std::bad_alloc();
    }
    this->Data = static_cast<T*>(memory);
  }

  ~ZeroedArray() { this->Release(); }

  ZeroedArray(const ZeroedArray&) = delete;
  ZeroedArray& operator=(const ZeroedArray&) = delete;
  ZeroedArray(ZeroedArray&& other) noexcept
    : Size(std::exchange(other.Size, 0))
    , Bytes(std::exchange(other.Bytes, 0))
    , Mapped(other.Mapped)
    , Data(std::exchange(other.Data, nullptr))
  {
  }
  ZeroedArray& operator=(ZeroedArray&& other) noexcept
  {
    if (this != &other)
    {
      this->Release();
      this->Size = std::exchange(other.Size, 0);
      this->Bytes = std::exchange(other.Bytes, 0);
      this->Mapped = other.Mapped;
      this->Data = std::exchange(other.Data, nullptr);
    }
    return *this;
  }

  std::size_t size() const { return this->Size; }
  T& operator[](std::size_t i) { return this->Data[i]; }
  const T& operator[](std::size_t i) const { return this->Data[i]; }

  /// Every element zero again (touching every page).
  void Clear() { std::memset(static_cast<void*>(this->Data), 0, this->Bytes); }

private:
  /// Below this a table is not worth a mapping of its own (whole pages, a system call).
  static constexpr std::size_t MappedBytes = std::size_t{ 1 } << 16;

  std::size_t Size;
  std::size_t Bytes;
  bool Mapped;
  T* Data = nullptr;

  void Release()
  {
    if (!this->Data)
    {
      return;
    }
    if (this->Mapped)
    {
      ::munmap(this->Data, this->Bytes);
    }
    else
    {
      std::free(this->Data);
    }
    this->Data = nullptr;
  }
};

} // namespace aoc

#endif
