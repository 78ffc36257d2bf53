// The meshes' point ids and offsets are 32-bit (aoc::CellArray::Value): every way in refuses a
// value or a mesh they cannot hold, with a message saying which, instead of truncating it.
#include "AffineOctreeCodec.h"
#include "AocTestSupport.h"
#include "RangeCoder.h"
#include "TopologyCoder.h"
#include "TopologyParts.h"

#include <cstdint>
#include <vector>

namespace
{

void TestNarrowing()
{
  static_assert(sizeof(aoc::CellArray::Value) == 4, "a mesh's ids take 4 bytes each");
  const std::vector<std::int64_t> fitting{ 0, 7, 2147483647, -1 };
  const std::vector<aoc::CellArray::Value> narrowed = aoc::NarrowCellValues(fitting, "faces");
  AOC_CHECK(std::vector<std::int64_t>(narrowed.begin(), narrowed.end()) == fitting);
  AOC_CHECK_THROWS(aoc::NarrowCellValues({ 3, 2147483648ll }, "faces"),
    "'faces' holds 2147483648, beyond the 2^31 - 1 points and connectivity entries a mesh may "
    "have");
  AOC_CHECK_THROWS(aoc::NarrowCellValues({ -2147483649ll }, "offsets"),
    "'offsets' holds -2147483649, beyond the 2^31 - 1");
}

void TestEncoderRefusesWiderMeshes()
{
  aoc::Topology topology;
  topology.NumberOfPoints = 2147483648ull;
  aoc::EncodeTopology(topology); // ids 0 to 2^31 - 1: the widest mesh that fits
  topology.NumberOfPoints = 2147483649ull;
  AOC_CHECK_THROWS(aoc::EncodeTopology(topology),
    "meshes of more than 2^31 points are not supported (point ids are 32-bit)");
}

void TestDecoderRefusesWiderMeshes()
{
  aoc::RangeEncoder coder;
  aoc::AdaptiveGolombModel kind, header;
  kind.Encode(coder, 0);
  header.Encode(coder, 2147483649ull);
  header.Encode(coder, 0);
  const std::vector<std::uint8_t> stream = aoc::JoinTopologyStreams({ coder.Finish() });
  AOC_CHECK_THROWS(aoc::DecodeTopology({ stream.data(), stream.size() }, 4294967295ull),
    "topology stream declares 2147483649 points, more than the 2^31 a mesh may have");
}

} // namespace

int main()
{
  TestNarrowing();
  TestEncoderRefusesWiderMeshes();
  TestDecoderRefusesWiderMeshes();
  return aoctest::Finish("TestCellIdWidth");
}
