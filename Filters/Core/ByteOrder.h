// Fixed-width little-endian fields, as the file format stores every integer and float (whatever
// the byte order of the machine). The getters read fields whose extent the caller has checked.
#ifndef AffineOctreeByteOrder_h
#define AffineOctreeByteOrder_h

#include <cstdint>
#include <cstring>
#include <vector>

namespace aoc
{

/// The low `width` bytes of `value`, lowest first.
inline void PutUnsigned(std::vector<std::uint8_t>& out, std::uint64_t value, int width)
{
  for (int i = 0; i < width; ++i)
  {
    out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
  }
}

inline void PutU16(std::vector<std::uint8_t>& out, std::uint16_t value)
{
  PutUnsigned(out, value, 2);
}

inline void PutU32(std::vector<std::uint8_t>& out, std::uint32_t value)
{
  PutUnsigned(out, value, 4);
}

inline void PutU64(std::vector<std::uint8_t>& out, std::uint64_t value)
{
  PutUnsigned(out, value, 8);
}

inline void PutF32(std::vector<std::uint8_t>& out, float value)
{
  std::uint32_t bits;
  static_assert(sizeof(bits) == sizeof(value), "IEEE 754 binary32 expected");
  std::memcpy(&bits, &value, sizeof(bits));
  PutU32(out, bits);
}

inline void PutF64(std::vector<std::uint8_t>& out, double value)
{
  std::uint64_t bits;
  static_assert(sizeof(bits) == sizeof(value), "IEEE 754 binary64 expected");
  std::memcpy(&bits, &value, sizeof(bits));
  PutU64(out, bits);
}

/// The unsigned integer of `width` bytes, lowest first.
inline std::uint64_t GetUnsigned(const std::uint8_t* bytes, int width)
{
  std::uint64_t value = 0;
  for (int i = width - 1; i >= 0; --i)
  {
    value = (value << 8) | bytes[i];
  }
  return value;
}

inline std::uint16_t GetU16(const std::uint8_t* bytes)
{
  return static_cast<std::uint16_t>(GetUnsigned(bytes, 2));
}

inline std::uint32_t GetU32(const std::uint8_t* bytes)
{
  return static_cast<std::uint32_t>(GetUnsigned(bytes, 4));
}

inline std::uint64_t GetU64(const std::uint8_t* bytes)
{
  return GetUnsigned(bytes, 8);
}

inline float GetF32(const std::uint8_t* bytes)
{
  const std::uint32_t bits = GetU32(bytes);
  float value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

inline double GetF64(const std::uint8_t* bytes)
{
  const std::uint64_t bits = GetU64(bytes);
  double value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

} // namespace aoc

#endif
