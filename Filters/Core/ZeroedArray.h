// A fixed-size table that starts all zero and takes memory only where it is written. A large
// one is an anonymous mapping, whose pages the kernel hands out zeroed on first write: the
// connectivity coder keeps tables over every point of the mesh for each part of its polys, and
// a part touches only its own points' pages. (std::vector writes every element at construction;
// calloc does too once the allocator's mapping threshold has grown past the table's size.)
#ifndef AffineOctreeZeroedArray_h
#define AffineOctreeZeroedArray_h

#include <cstddef>
#include <cstring>
#include <type_traits>
#include <utility>

namespace aoc
{

/// `bytes` of zeroes (at least one byte's worth of memory); throws std::bad_alloc.
void* AllocateZeroed(std::size_t bytes);
/// Frees what AllocateZeroed(bytes) returned (nothing for null).
void ReleaseZeroed(void* memory, std::size_t bytes);

template<typename T>
class ZeroedArray
{
  static_assert(std::is_trivially_copyable<T>::value && std::is_trivially_destructible<T>::value,
    "a ZeroedArray's elements are their bytes");

public:
  explicit ZeroedArray(std::size_t size)
    : Size(size)
    , Bytes(size * sizeof(T))
    , Data(static_cast<T*>(AllocateZeroed(this->Bytes)))
  {
  }

  ~ZeroedArray() { this->Release(); }

  ZeroedArray(const ZeroedArray&) = delete;
  ZeroedArray& operator=(const ZeroedArray&) = delete;
  ZeroedArray(ZeroedArray&& other) noexcept
    : Size(std::exchange(other.Size, 0))
    , Bytes(std::exchange(other.Bytes, 0))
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
  std::size_t Size;
  std::size_t Bytes;
  T* Data = nullptr;

  void Release()
  {
    ReleaseZeroed(this->Data, this->Bytes);
    this->Data = nullptr;
  }
};

} // namespace aoc

#endif
