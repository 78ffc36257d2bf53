#include "CellEdges.h"

#include <array>
#include <vector>

namespace aoc
{

namespace
{

// Corner edges in VTK's order; the quadratic cells number their mid-edge points in this order.
const std::vector<std::uint8_t> LineEdges = { 0, 1 };
const std::vector<std::uint8_t> TriangleEdges = { 0, 1, 1, 2, 2, 0 };
const std::vector<std::uint8_t> QuadEdges = { 0, 1, 1, 2, 2, 3, 3, 0 };
const std::vector<std::uint8_t> PixelEdges = { 0, 1, 1, 3, 3, 2, 2, 0 };
const std::vector<std::uint8_t> TetraEdges = { 0, 1, 1, 2, 2, 0, 0, 3, 1, 3, 2, 3 };
const std::vector<std::uint8_t>
  HexahedronEdges = { 0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7 };
const std::vector<std::uint8_t>
  VoxelEdges = { 0, 1, 1, 3, 3, 2, 2, 0, 4, 5, 5, 7, 7, 6, 6, 4, 0, 4, 1, 5, 2, 6, 3, 7 };
const std::vector<std::uint8_t>
  WedgeEdges = { 0, 1, 1, 2, 2, 0, 3, 4, 4, 5, 5, 3, 0, 3, 1, 4, 2, 5 };
const std::vector<std::uint8_t> PyramidEdges = { 0, 1, 1, 2, 2, 3, 3, 0, 0, 4, 1, 4, 2, 4, 3, 4 };

/// Two rings of `sides` points and the edges joining them (pentagonal and hexagonal prisms).
std::vector<std::uint8_t> PrismEdges(int sides)
{
  std::vector<std::uint8_t> ends;
  for (int ring = 0; ring < 2; ++ring)
  {
    for (int k = 0; k < sides; ++k)
    {
      ends.push_back(static_cast<std::uint8_t>(ring * sides + k));
      ends.push_back(static_cast<std::uint8_t>(ring * sides + (k + 1) % sides));
    }
  }
  for (int k = 0; k < sides; ++k)
  {
    ends.push_back(static_cast<std::uint8_t>(k));
    ends.push_back(static_cast<std::uint8_t>(sides + k));
  }
  return ends;
}

/// Each corner edge split at its mid-edge point, which the quadratic cell numbers from
/// `firstMidpoint` in the order of `corners`.
std::vector<std::uint8_t> SplitEdges(const std::vector<std::uint8_t>& corners, int firstMidpoint)
{
  std::vector<std::uint8_t> ends;
  for (std::size_t e = 0; e < corners.size() / 2; ++e)
  {
    const auto midpoint = static_cast<std::uint8_t>(firstMidpoint + e);
    for (std::uint8_t end : { corners[2 * e], midpoint, midpoint, corners[2 * e + 1] })
    {
      ends.push_back(end);
    }
  }
  return ends;
}

struct EdgeIndex
{
  std::array<CellEdgeTable, 256> Types;
  std::vector<std::vector<std::uint8_t>> Tables;

  EdgeIndex()
  {
    this->Tables.reserve(32);
    for (std::uint8_t type : { 0, 1, 2 })
    {
      this->Types[type].Rule = EdgeRule::None;
    }
    this->Types[7].Rule = EdgeRule::Loop;
    this->Types[36].Rule = EdgeRule::Loop;
    this->Types[6].Rule = EdgeRule::Strip;
    this->Types[PolyhedronCellType].Rule = EdgeRule::Faces;
    this->Set(3, LineEdges);
    this->Set(5, TriangleEdges);
    this->Set(8, PixelEdges);
    this->Set(9, QuadEdges);
    this->Set(10, TetraEdges);
    this->Set(11, VoxelEdges);
    this->Set(12, HexahedronEdges);
    this->Set(13, WedgeEdges);
    this->Set(14, PyramidEdges);
    this->Set(15, PrismEdges(5));
    this->Set(16, PrismEdges(6));
    this->Set(21, SplitEdges(LineEdges, 2));
    this->Set(22, SplitEdges(TriangleEdges, 3));
    this->Set(34, SplitEdges(TriangleEdges, 3));
    this->Set(23, SplitEdges(QuadEdges, 4));
    this->Set(28, SplitEdges(QuadEdges, 4));
    this->Set(24, SplitEdges(TetraEdges, 4));
    this->Set(25, SplitEdges(HexahedronEdges, 8));
    this->Set(29, SplitEdges(HexahedronEdges, 8));
    this->Set(33, SplitEdges(HexahedronEdges, 8));
    this->Set(26, SplitEdges(WedgeEdges, 6));
    this->Set(32, SplitEdges(WedgeEdges, 6));
    this->Set(27, SplitEdges(PyramidEdges, 5));
    this->Set(37, SplitEdges(PyramidEdges, 5));
    // Quadratic-linear quad: mid-edge points 4 on 0-1 and 5 on 2-3.
    this->Set(30, { 0, 4, 4, 1, 1, 2, 2, 5, 5, 3, 3, 0 });
    // Quadratic-linear wedge: mid-edge points on the triangles' edges only.
    this->Set(31,
      { 0,
        6,
        6,
        1,
        1,
        7,
        7,
        2,
        2,
        8,
        8,
        0,
        3,
        9,
        9,
        4,
        4,
        10,
        10,
        5,
        5,
        11,
        11,
        3,
        0,
        3,
        1,
        4,
        2,
        5 });
    this->Set(35, { 0, 2, 2, 3, 3, 1 }); // cubic line: ends first, then the inner points
  }

  void Set(std::uint8_t type, std::vector<std::uint8_t> ends)
  {
    this->Tables.push_back(std::move(ends));
    CellEdgeTable& table = this->Types[type];
    table.Rule = EdgeRule::Table;
    table.Ends = this->Tables.back().data();
    table.Count = static_cast<int>(this->Tables.back().size() / 2);
  }
};

const EdgeIndex Index;

}

const CellEdgeTable& EdgesOfCellType(std::uint8_t type)
{
  return Index.Types[type];
}

} // namespace aoc
