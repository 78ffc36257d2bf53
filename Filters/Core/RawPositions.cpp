#include "RawPositions.h"

#include <cstring>

namespace aoc
{

std::vector<std::uint8_t> StoreRawPositions(const float* positions, std::size_t numberOfPoints)
{
  std::vector<std::uint8_t> bytes(RawPositionBytes(numberOfPoints));
  for (std::size_t i = 0; i < 3 * numberOfPoints; ++i)
  {
    std::uint32_t bits;
    std::memcpy(&bits, positions + i, sizeof bits);
    for (int k = 0; k < 4; ++k)
    {
      bytes[4 * i + k] = static_cast<std::uint8_t>(bits >> (8 * k));
    }
  }
  return bytes;
}

void LoadRawPositions(ByteSpan payload, std::vector<float>& positions)
{
  positions.resize(payload.Size / sizeof(float));
  for (std::size_t i = 0; i < positions.size(); ++i)
  {
    std::uint32_t bits = 0;
    for (int k = 0; k < 4; ++k)
    {
      bits |= static_cast<std::uint32_t>(payload.Data[4 * i + k]) << (8 * k);
    }
    std::memcpy(&positions[i], &bits, sizeof bits);
  }
}

} // namespace aoc
