// The corruption sweep of a topology stream, shared by the polygonal-data and unstructured-grid
// coder tests.
#ifndef AocTopologyCorruption_h
#define AocTopologyCorruption_h

#include "AffineOctreeCodec.h"
#include "AocTestSupport.h"
#include "TopologyCoder.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace aoctest
{

/// Every prefix and many single-byte corruptions of `topology`'s stream either throw CodecError
/// or decode to a valid topology; never another exception, a crash or a hang.
inline void CheckCorruptionHandling(const aoc::Topology& topology, const std::string& what)
{
  const std::vector<std::uint8_t> bytes = aoc::EncodeTopology(topology);
  int refused = 0;
  for (std::size_t cut = 0; cut < bytes.size(); ++cut)
  {
    try
    {
      aoc::DecodeTopology({ bytes.data(), cut }).Validate();
    }
    catch (const aoc::CodecError&)
    {
      ++refused;
    }
  }
  AOC_CHECK_MSG(refused > 0, "no truncation of the " + what + " was refused");
  AOC_CHECK_THROWS(aoc::DecodeTopology({ bytes.data(), bytes.size() / 2 }), "topology");

  std::mt19937 random(13);
  int corruptRefused = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    std::vector<std::uint8_t> corrupt = bytes;
    corrupt[random() % corrupt.size()] ^= static_cast<std::uint8_t>(1 + random() % 255);
    try
    {
      aoc::DecodeTopology({ corrupt.data(), corrupt.size() }).Validate();
    }
    catch (const aoc::CodecError&)
    {
      ++corruptRefused;
    }
  }
  AOC_CHECK_MSG(corruptRefused > 0, "no corruption of the " + what + " was refused");
}

} // namespace aoctest

#endif
