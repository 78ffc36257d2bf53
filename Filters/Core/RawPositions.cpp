#include "RawPositions.h"

#include "ByteOrder.h"

namespace aoc
{

std::vector<std::uint8_t> StoreRawPositions(const float* positions, std::size_t numberOfPoints)
{
  std::vector<std::uint8_t> bytes;
  bytes.reserve(RawPositionBytes(numberOfPoints));
  for (std::size_t i = 0; i < 3 * numberOfPoints; ++i)
  {
    PutF32(bytes, positions[i]);
  }
  return bytes;
}

void LoadRawPositions(ByteSpan payload, std::vector<float>& positions)
{
  positions.resize(payload.Size / sizeof(float));
  for (std::size_t i = 0; i < positions.size(); ++i)
  {
    positions[i] = GetF32(payload.Data + sizeof(float) * i);
  }
}

} // namespace aoc
