// A closed torus mesh, the shape of the benchmark's large meshes, for tests of large topologies.
#ifndef AocTorusMesh_h
#define AocTorusMesh_h

#include "AffineOctreeCodec.h"

#include <cstdint>

namespace aoctest
{

/// A closed torus of nu x nv points, two consistently oriented triangles per grid quad, the quads
/// row by row (as the benchmark's large meshes).
inline aoc::Topology TorusTopology(int nu, int nv)
{
  aoc::Topology topology;
  topology.NumberOfPoints = static_cast<std::uint64_t>(nu) * nv;
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const std::int64_t a = static_cast<std::int64_t>(i) * nv + j;
      const std::int64_t b = static_cast<std::int64_t>((i + 1) % nu) * nv + j;
      const std::int64_t c = static_cast<std::int64_t>(i) * nv + (j + 1) % nv;
      const std::int64_t d = static_cast<std::int64_t>((i + 1) % nu) * nv + (j + 1) % nv;
      for (const std::int64_t id : { a, b, d, a, d, c })
      {
        topology.Polys.Connectivity.push_back(id);
      }
      topology.Polys.Offsets.push_back(topology.Polys.Offsets.back() + 3);
      topology.Polys.Offsets.push_back(topology.Polys.Offsets.back() + 3);
    }
  }
  return topology;
}

} // namespace aoctest

#endif
