// Fixed-width little-endian fields, as the file format stores every integer and float (whatever
// the byte order of the machine). The getters read fields whose extent the caller has checked.
#ifndef AffineOctreeByteOrder_h
#define AffineOctreeByteOrder_h

#include <cstdint>
#include <cstring>
#include <vector>

namespace aoc
{

inline void PutU16(std::vector<std::uint8_t>& out, std::uint16_t value)
{
  for (int shift = 0; shift < 16; shift += 8)
  {
    out.push_back(static_cast<std::uint8_t>(value >> shift));
  }
}

inline void PutU32(std::vector<std::uint8_t>& out, std::uint32_t value)
{
  for (int shift = 0; shift < 32; shift += 8)
  {
    out.push_back(static_cast<std::uint8_t>(value >> shift));
  }
}

inline void PutU64(std::vector<std::uint8_t>& out, std::uint64_t value)
{
  for (int shift = 0; shift < 64; shift += 8)
  {
    out.push_back(static_cast<std::uint8_t>(value >> shift));
  }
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

inline std::uint16_t GetU16(const std::uint8_t* bytes)
{
  return static_cast<std::uint16_t>(bytes[0] | (bytes[1] << 8));
}

inline std::uint32_t GetU32(const std::uint8_t* bytes)
{
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i)
  {
    value = (value << 8) | bytes[i];
  }
  return value;
}

inline std::uint64_t GetU64(const std::uint8_t* bytes)
{
  std::uint64_t value = 0;
  for (int i = 7; i >= 0; --i)
  {
    value = (value << 8) | bytes[i];
  }
  return value;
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
