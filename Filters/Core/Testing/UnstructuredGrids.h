// Deterministic unstructured grids for the cell coder tests: a block of points carrying cells of
// every VTK cell type family, structured hexahedral and tetrahedral blocks, and their motion.
#ifndef AocUnstructuredGrids_h
#define AocUnstructuredGrids_h

#include "AffineOctreeCodec.h"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace aoctest
{

/// The points of an n x n x n lattice, x fastest, as the topology of an unstructured grid with
/// no cells yet.
inline aoc::Topology LatticeGrid(int n)
{
  aoc::Topology topology;
  topology.Kind = aoc::MeshKind::UnstructuredGrid;
  topology.NumberOfPoints = static_cast<std::uint64_t>(n) * n * n;
  return topology;
}

inline void AddCell(aoc::Topology& topology,
  std::uint8_t type,
  const std::vector<std::int64_t>& ids)
{
  aoc::CellArray& cells = topology.Cells;
  cells.Connectivity.insert(cells.Connectivity.end(), ids.begin(), ids.end());
  cells.Offsets.push_back(static_cast<std::int64_t>(cells.Connectivity.size()));
  topology.CellTypes.push_back(type);
}

/// A VTK_POLYHEDRON over `ids` with the faces given as lists of indices into `ids` (or, for an
/// index of -1 - p, point p itself).
inline void AddPolyhedron(aoc::Topology& topology,
  const std::vector<std::int64_t>& ids,
  std::initializer_list<std::initializer_list<std::int64_t>> faces)
{
  AddCell(topology, 42, ids);
  aoc::CellArray& streams = topology.PolyhedronFaces;
  streams.Connectivity.push_back(static_cast<std::int64_t>(faces.size()));
  for (const auto& face : faces)
  {
    streams.Connectivity.push_back(static_cast<std::int64_t>(face.size()));
    for (std::int64_t index : face)
    {
      streams.Connectivity.push_back(index >= 0 ? ids[index] : -1 - index);
    }
  }
  streams.Offsets.push_back(static_cast<std::int64_t>(streams.Connectivity.size()));
}

/// A VTK_POLYHEDRON of the six quads of a cube whose `corners` are in VTK hexahedron order.
inline void AddCubePolyhedron(aoc::Topology& topology, const std::vector<std::int64_t>& corners)
{
  AddPolyhedron(topology,
    corners,
    { { 0, 3, 2, 1 },
      { 4, 5, 6, 7 },
      { 0, 1, 5, 4 },
      { 1, 2, 6, 5 },
      { 2, 3, 7, 6 },
      { 3, 0, 4, 7 } });
}

/// The corner ids of cube (i, j, k) of a lattice of nx x ny points a layer, x fastest, in VTK
/// hexahedron order.
inline std::vector<std::int64_t> LatticeHexCorners(int nx, int ny, int i, int j, int k)
{
  const auto id = [nx, ny](int x, int y, int z)
  { return (static_cast<std::int64_t>(z) * ny + y) * nx + x; };
  return { id(i, j, k),
    id(i + 1, j, k),
    id(i + 1, j + 1, k),
    id(i, j + 1, k),
    id(i, j, k + 1),
    id(i + 1, j, k + 1),
    id(i + 1, j + 1, k + 1),
    id(i, j + 1, k + 1) };
}

/// The corner ids of lattice cube (i, j, k) of an n-lattice, in VTK hexahedron order.
inline std::vector<std::int64_t> HexCorners(int n, int i, int j, int k)
{
  return LatticeHexCorners(n, n, i, j, k);
}

/// `count` distinct lattice points from `first` on, `stride` apart (mod the lattice), standing in
/// for the mid-edge, face and interior nodes of higher-order cells.
inline std::vector<std::int64_t> LatticeRun(const aoc::Topology& topology,
  std::int64_t first,
  std::int64_t count,
  std::int64_t stride)
{
  std::vector<std::int64_t> ids;
  const auto points = static_cast<std::int64_t>(topology.NumberOfPoints);
  for (std::int64_t k = 0; k < count; ++k)
  {
    ids.push_back((first + k * stride) % points);
  }
  return ids;
}

/// Every cell type family an unstructured grid may hold, interleaved over an n-lattice (n >= 4):
/// linear 3D cells, voxels and prisms, quadratic and Lagrange cells, polyhedra with their face
/// streams (one face naming a point outside the cell), vertices, lines, polygons, strips, an
/// empty cell, in runs and alternations.
inline aoc::Topology MixedCellGrid(int n)
{
  aoc::Topology topology = LatticeGrid(n);
  int family = 0;
  for (int k = 0; k + 1 < n; ++k)
  {
    for (int j = 0; j + 1 < n; ++j)
    {
      for (int i = 0; i + 1 < n; ++i, ++family)
      {
        const std::vector<std::int64_t> h = HexCorners(n, i, j, k);
        const std::int64_t base = h[0];
        switch (family % 14)
        {
          case 0:
          case 1:
            AddCell(topology, 12, h); // hexahedron (a run of two)
            break;
          case 2:
            // Five tetrahedra of the cube.
            AddCell(topology, 10, { h[0], h[1], h[3], h[4] });
            AddCell(topology, 10, { h[1], h[2], h[3], h[6] });
            AddCell(topology, 10, { h[1], h[4], h[5], h[6] });
            AddCell(topology, 10, { h[3], h[4], h[6], h[7] });
            AddCell(topology, 10, { h[1], h[3], h[4], h[6] });
            break;
          case 3:
            AddCell(topology, 13, { h[0], h[1], h[3], h[4], h[5], h[7] }); // wedge
            AddCell(topology, 14, { h[1], h[2], h[6], h[5], h[3] });       // pyramid
            AddCell(topology, 13, { h[1], h[2], h[3], h[5], h[6], h[7] });
            AddCell(topology, 14, { h[4], h[5], h[6], h[7], h[3] });
            break;
          case 4:
            AddCell(topology, 11, { h[0], h[1], h[3], h[2], h[4], h[5], h[7], h[6] }); // voxel
            AddCell(topology, 15, LatticeRun(topology, base, 10, 3)); // pentagonal prism
            AddCell(topology, 16, LatticeRun(topology, base, 12, 5)); // hexagonal prism
            break;
          case 5:
            AddCell(topology, 24, LatticeRun(topology, base, 10, 1)); // quadratic tetra
            AddCell(topology, 25, LatticeRun(topology, base, 20, 1)); // quadratic hexahedron
            AddCell(topology, 26, LatticeRun(topology, base, 15, 2)); // quadratic wedge
            AddCell(topology, 27, LatticeRun(topology, base, 13, 1)); // quadratic pyramid
            break;
          case 6:
            AddCell(topology, 29, LatticeRun(topology, base, 27, 1)); // triquadratic hex
            AddCell(topology, 33, LatticeRun(topology, base, 24, 1));
            AddCell(topology, 32, LatticeRun(topology, base, 18, 1));
            AddCell(topology, 31, LatticeRun(topology, base, 12, 1));
            AddCell(topology, 37, LatticeRun(topology, base, 19, 1)); // triquadratic pyramid
            break;
          case 7:
            AddCell(topology, 72, LatticeRun(topology, base, 27, 1)); // Lagrange hex, order 2
            AddCell(topology, 72, LatticeRun(topology, base, 64, 1)); // order 3
            AddCell(topology, 71, LatticeRun(topology, base, 10, 2)); // Lagrange tetra
            AddCell(topology, 68, LatticeRun(topology, base, 4, 1));  // Lagrange curve
            AddCell(topology, 79, LatticeRun(topology, base, 27, 1)); // Bezier hexahedron
            break;
          case 8:
            // A cube as a polyhedron, then a pyramid-like one whose apex face names a point
            // outside its own ids.
            AddCubePolyhedron(topology, h);
            AddPolyhedron(topology,
              { h[0], h[1], h[2], h[3], h[6] },
              { { 0, 3, 2, 1 }, { 0, 1, 4 }, { 1, 2, 4 }, { 2, 3, -1 - h[7] }, { 3, 0, 4 } });
            break;
          case 9:
            AddCell(topology, 1, { h[0] });                         // vertex
            AddCell(topology, 2, { h[1], h[2], h[5] });             // poly vertex
            AddCell(topology, 3, { h[0], h[1] });                   // line
            AddCell(topology, 4, { h[0], h[1], h[2], h[6], h[7] }); // poly line
            AddCell(topology, 21, { h[0], h[1], h[2] });            // quadratic edge
            AddCell(topology, 35, { h[0], h[1], h[2], h[3] });      // cubic line
            break;
          case 10:
            AddCell(topology, 5, { h[0], h[1], h[2] });                   // triangle
            AddCell(topology, 9, { h[0], h[1], h[2], h[3] });             // quad
            AddCell(topology, 8, { h[0], h[1], h[3], h[2] });             // pixel
            AddCell(topology, 7, { h[0], h[1], h[5], h[6], h[2] });       // polygon
            AddCell(topology, 6, { h[0], h[1], h[3], h[2], h[7], h[6] }); // triangle strip
            break;
          case 11:
            AddCell(topology, 22, LatticeRun(topology, base, 6, 1)); // quadratic triangle
            AddCell(topology, 23, LatticeRun(topology, base, 8, 1)); // quadratic quad
            AddCell(topology, 28, LatticeRun(topology, base, 9, 1)); // biquadratic quad
            AddCell(topology, 30, LatticeRun(topology, base, 6, 1));
            AddCell(topology, 34, LatticeRun(topology, base, 7, 1));
            AddCell(topology, 36, LatticeRun(topology, base, 8, 1)); // quadratic polygon
            break;
          case 12:
            AddCell(topology, 0, {});                                 // empty cell
            AddCell(topology, 41, LatticeRun(topology, base, 9, 1));  // convex point set
            AddCell(topology, 70, LatticeRun(topology, base, 16, 1)); // Lagrange quadrilateral
            AddCell(topology, 69, LatticeRun(topology, base, 10, 1)); // Lagrange triangle
            break;
          default:
            // Hexahedra alternating with tetrahedra.
            AddCell(topology, 12, h);
            AddCell(topology, 10, { h[0], h[1], h[3], h[4] });
            AddCell(topology, 12, h);
            AddCell(topology, 10, { h[1], h[2], h[3], h[6] });
            break;
        }
      }
    }
  }
  return topology;
}

/// An nx x ny x nz block of hexahedra over its lattice of points, x fastest, as simulation codes
/// number them.
inline aoc::Topology HexBlock(int nx, int ny, int nz)
{
  aoc::Topology topology;
  topology.Kind = aoc::MeshKind::UnstructuredGrid;
  topology.NumberOfPoints = static_cast<std::uint64_t>(nx + 1) * (ny + 1) * (nz + 1);
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        AddCell(topology, 12, LatticeHexCorners(nx + 1, ny + 1, i, j, k));
      }
    }
  }
  return topology;
}

/// Frame f of points of a lattice-like topology: point p at its lattice place (x fastest over a
/// side of `side` points), bent and waved more as f grows.
inline std::vector<float> LatticeFrame(std::uint64_t numberOfPoints, int side, int f)
{
  std::vector<float> positions(3 * numberOfPoints);
  const double t = 0.08 * f;
  for (std::uint64_t p = 0; p < numberOfPoints; ++p)
  {
    const double x = static_cast<double>(p % side) / side;
    const double y = static_cast<double>((p / side) % side) / side;
    const double z = static_cast<double>(p / (static_cast<std::uint64_t>(side) * side)) / side;
    positions[3 * p] = static_cast<float>(x + 0.05 * std::sin(3.0 * y + t));
    positions[3 * p + 1] = static_cast<float>(y + 0.04 * std::sin(2.0 * z + 2.0 * t));
    positions[3 * p + 2] = static_cast<float>(z + 0.1 * t * x * x);
  }
  return positions;
}

} // namespace aoctest

#endif
