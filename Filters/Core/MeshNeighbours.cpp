#include "MeshNeighbours.h"

#include <algorithm>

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
      large.Offsets.push_back(static_cast<std::int64_t>(large.Connectivity.size()));
    }
  }
  AddRings(edges, large, true);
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
  return (this->Offsets.size() + this->Ids.size()) * sizeof(std::uint32_t);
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
