// The root cube measured on threads (ComputeRootCube with a WorkerPool, which the encoder's still
// frame check uses on large frames) is the serial one bit for bit: the same edge and origin, the
// first of equal coordinates kept (a +0.0 before a -0.0 stays +0.0), wherever the extremes fall
// among the parts the threads measure.
#include "AocTestSupport.h"
#include "OctreePartition.h"
#include "WorkerPool.h"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

namespace
{

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool SameCube(const aoc::RootCube& a, const aoc::RootCube& b)
{
  return SameBits(a.Edge, b.Edge) && SameBits(a.Origin[0], b.Origin[0]) &&
    SameBits(a.Origin[1], b.Origin[1]) && SameBits(a.Origin[2], b.Origin[2]);
}

std::string Describe(const aoc::RootCube& cube)
{
  return "edge " + std::to_string(cube.Edge) + ", origin (" + std::to_string(cube.Origin[0]) +
    (std::signbit(cube.Origin[0]) ? " negative" : "") + ", " + std::to_string(cube.Origin[1]) +
    ", " + std::to_string(cube.Origin[2]) + ")";
}

/// 200,000 vertices (past the size the threads take over from) on [1, 2]^3, whose x minimum is
/// a zero at vertex `firstZero` (+0.0) and at vertex `secondZero` (-0.0), and whose z maximum
/// 5.0 is at vertex `far` (an edge of 4).
std::vector<float> Frame(std::size_t firstZero, std::size_t secondZero, std::size_t far)
{
  constexpr std::size_t vertices = 200000;
  std::vector<float> positions(3 * vertices);
  for (std::size_t i = 0; i < vertices; ++i)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      positions[3 * i + axis] = 1.0f + static_cast<float>((i * (axis + 7)) % 1000) / 1000.0f;
    }
  }
  positions[3 * firstZero] = 0.0f;
  positions[3 * secondZero] = -0.0f;
  positions[3 * far + 2] = 5.0f;
  return positions;
}

void TestThreadsMeasureTheSerialCube()
{
  const std::size_t placements[][3] = { { 10, 150000, 199999 },
    { 120000, 60000, 0 },
    { 99999, 100000, 100000 },
    { 199998, 199999, 66666 } };
  for (const auto& placement : placements)
  {
    const std::vector<float> positions = Frame(placement[0], placement[1], placement[2]);
    const std::size_t vertices = positions.size() / 3;
    const aoc::RootCube serial = aoc::ComputeRootCube(positions.data(), vertices);
    AOC_CHECK_MSG(serial.Edge == 4.0 && serial.Origin[0] == 0.0 &&
        std::signbit(serial.Origin[0]) == (placement[0] > placement[1]),
      Describe(serial));
    for (int threads : { 1, 2, 3, 8 })
    {
      aoc::WorkerPool pool(threads);
      const aoc::RootCube parallel = aoc::ComputeRootCube(positions.data(), vertices, pool);
      AOC_CHECK_MSG(SameCube(parallel, serial),
        std::to_string(threads) + " threads, zeros at " + std::to_string(placement[0]) + " and " +
          std::to_string(placement[1]) + ": " + Describe(parallel) + " instead of " +
          Describe(serial));
    }
  }
}

} // namespace

int main()
{
  TestThreadsMeasureTheSerialCube();
  return aoctest::Finish("TestRootCube");
}
