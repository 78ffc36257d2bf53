#include "MeshNeighbours.h"

#include <algorithm>
#include <array>

namespace aoc
{

namespace
{
using Edge = std::pair<std::uint32_t, std::uint32_t>;

void AddEdge(std::vector<Edge>& edges, std::int64_t a, std::int64_t b)
{
  if (a == b)
  {
    return;
  }
  // Stored at the higher id, which is decoded after the lower one.
  edges.emplace_back(
    static_cast<std::uint32_t>(std::max(a, b)), static_cast<std::uint32_t>(std::min(a, b)));
}

void AddRings(std::vector<Edge>& edges, const CellArray& cells, bool closed)
{
  for (std::size_t cell = 0; cell < cells.NumberOfCells(); ++cell)
  {
    const std::int64_t begin = cells.Offsets[cell], end = cells.Offsets[cell + 1];
    for (std::int64_t i = begin + 1; i < end; ++i)
    {
      AddEdge(edges, cells.Connectivity[i - 1], cells.Connectivity[i]);
    }
    if (closed && end - begin > 2)
    {
      AddEdge(edges, cells.Connectivity[end - 1], cells.Connectivity[begin]);
    }
  }
}

void AddStrips(std::vector<Edge>& edges, const CellArray& strips)
{
  AddRings(edges, strips, false);
  for (std::size_t cell = 0; cell < strips.NumberOfCells(); ++cell)
  {
    for (std::int64_t i = strips.Offsets[cell] + 2; i < strips.Offsets[cell + 1]; ++i)
    {
      AddEdge(edges, strips.Connectivity[i - 2], strips.Connectivity[i]);
    }
  }
}

void AddVolumeCells(std::vector<Edge>& edges, const CellArray& cells)
{
  constexpr std::int64_t CompleteUpTo = 8;
  for (std::size_t cell = 0; cell < cells.NumberOfCells(); ++cell)
  {
    const std::int64_t begin = cells.Offsets[cell], end = cells.Offsets[cell + 1];
    if (end - begin > CompleteUpTo)
    {
      continue;
    }
    for (std::int64_t i = begin; i < end; ++i)
    {
      for (std::int64_t j = begin; j < i; ++j)
      {
        AddEdge(edges, cells.Connectivity[i], cells.Connectivity[j]);
      }
    }
  }
  CellArray large;
  for (std::size_t cell = 0; cell < cells.NumberOfCells(); ++cell)
  {
    const std::int64_t begin = cells.Offsets[cell], end = cells.Offsets[cell + 1];
    if (end - begin > CompleteUpTo)
    {
      large.Connectivity.insert(large.Connectivity.end(),
        cells.Connectivity.begin() + begin,
        cells.Connectivity.begin() + end);
      large.Offsets.push_back(static_cast<CellArray::Value>(large.Connectivity.size()));
    }
  }
  AddRings(edges, large, true);
}

/// The parallelograms of the triangles among `polys`, in rows by point.
void AddParallelograms(MeshNeighbours& neighbours, const CellArray& polys)
{
  // (edge low, edge high, opposite corner) of every triangle edge, grouped by edge.
  std::vector<std::array<std::uint32_t, 3>> corners;
  for (std::size_t cell = 0; cell < polys.NumberOfCells(); ++cell)
  {
    const std::int64_t begin = polys.Offsets[cell];
    if (polys.Offsets[cell + 1] - begin != 3)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const auto u = static_cast<std::uint32_t>(polys.Connectivity[begin + k]);
      const auto v = static_cast<std::uint32_t>(polys.Connectivity[begin + (k + 1) % 3]);
      const auto w = static_cast<std::uint32_t>(polys.Connectivity[begin + (k + 2) % 3]);
      corners.push_back({ std::min(u, v), std::max(u, v), w });
    }
  }
  std::sort(corners.begin(), corners.end());
  std::vector<std::array<std::uint32_t, 4>> rows; // point, a, b, c
  for (std::size_t first = 0; first < corners.size();)
  {
    std::size_t last = first;
    while (last < corners.size() && corners[last][0] == corners[first][0] &&
      corners[last][1] == corners[first][1])
    {
      ++last;
    }
    const std::uint32_t a = corners[first][0], b = corners[first][1];
    for (std::size_t i = first; i < last; ++i)
    {
      for (std::size_t j = first; j < last; ++j)
      {
        const std::uint32_t point = corners[i][2], c = corners[j][2];
        if (i != j && c != point && b < point && c < point)
        {
          rows.push_back({ point, a, b, c });
        }
      }
    }
    first = last;
  }
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  neighbours.ParallelogramOffsets.assign(neighbours.Offsets.size(), 0);
  for (const auto& row : rows)
  {
    ++neighbours.ParallelogramOffsets[row[0] + 1];
    neighbours.Parallelograms.insert(neighbours.Parallelograms.end(), row.begin() + 1, row.end());
  }
  for (std::size_t i = 1; i < neighbours.ParallelogramOffsets.size(); ++i)
  {
    neighbours.ParallelogramOffsets[i] += neighbours.ParallelogramOffsets[i - 1];
  }
}
}

MeshNeighbours MeshNeighbours::OfPoints(const Topology& topology)
{
  std::vector<Edge> edges;
  if (topology.Kind == MeshKind::UnstructuredGrid)
  {
    AddVolumeCells(edges, topology.Cells);
  }
  else
  {
    AddRings(edges, topology.Lines, false);
    AddRings(edges, topology.Polys, true);
    AddStrips(edges, topology.Strips);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  MeshNeighbours neighbours;
  neighbours.Offsets.assign(topology.NumberOfPoints + 1, 0);
  neighbours.Ids.reserve(edges.size());
  for (const Edge& edge : edges)
  {
    ++neighbours.Offsets[edge.first + 1];
    neighbours.Ids.push_back(edge.second);
  }
  for (std::size_t i = 1; i < neighbours.Offsets.size(); ++i)
  {
    neighbours.Offsets[i] += neighbours.Offsets[i - 1];
  }
  if (topology.Kind == MeshKind::PolyData)
  {
    AddParallelograms(neighbours, topology.Polys);
  }
  return neighbours;
}

MeshNeighbours MeshNeighbours::Chain(std::uint64_t tuples)
{
  MeshNeighbours neighbours;
  neighbours.Offsets.resize(tuples + 1);
  neighbours.Ids.resize(tuples > 0 ? tuples - 1 : 0);
  for (std::uint64_t i = 0; i < tuples; ++i)
  {
    neighbours.Offsets[i + 1] = static_cast<std::uint32_t>(i);
    if (i > 0)
    {
      neighbours.Ids[i - 1] = static_cast<std::uint32_t>(i - 1);
    }
  }
  return neighbours;
}

std::size_t MeshNeighbours::Bytes() const
{
  return (this->Offsets.size() + this->Ids.size() + this->ParallelogramOffsets.size() +
           this->Parallelograms.size()) *
    sizeof(std::uint32_t);
}

std::uint64_t NumberOfCells(const Topology& topology)
{
  if (topology.Kind == MeshKind::UnstructuredGrid)
  {
    return topology.Cells.NumberOfCells();
  }
  return topology.Verts.NumberOfCells() + topology.Lines.NumberOfCells() +
    topology.Polys.NumberOfCells() + topology.Strips.NumberOfCells();
}

} // namespace aoc
