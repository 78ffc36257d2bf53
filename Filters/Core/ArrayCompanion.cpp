#include "ArrayCompanion.h"

#include "FloatValues.h"
#include "MeshNeighbours.h"
#include "ModeCoder.h"

#include <cmath>

namespace aoc
{

namespace
{
/// Calls visit(cell, point) for every point id of every cell, in cell order.
template<class Visit>
void ForEachCellPoint(const Topology& topology, const Visit& visit)
{
  std::uint64_t cell = 0;
  const auto walk = [&](const CellArray& cells)
  {
    for (std::size_t c = 0; c < cells.NumberOfCells(); ++c, ++cell)
    {
      for (auto k = cells.Offsets[c]; k < cells.Offsets[c + 1]; ++k)
      {
        visit(cell, static_cast<std::uint64_t>(cells.Connectivity[static_cast<std::size_t>(k)]));
      }
    }
  };
  ForEachCellArray(topology, walk);
}
}

PointCells PointCells::Of(const Topology& topology)
{
  PointCells incidence;
  incidence.Offsets.assign(topology.NumberOfPoints + 1, 0);
  ForEachCellPoint(
    topology, [&](std::uint64_t, std::uint64_t point) { ++incidence.Offsets[point + 1]; });
  for (std::size_t i = 1; i < incidence.Offsets.size(); ++i)
  {
    incidence.Offsets[i] += incidence.Offsets[i - 1];
  }
  incidence.Cells.resize(incidence.Offsets.back());
  std::vector<std::uint64_t> next(incidence.Offsets.begin(), incidence.Offsets.end() - 1);
  ForEachCellPoint(topology,
    [&](std::uint64_t cell, std::uint64_t point)
    { incidence.Cells[next[point]++] = static_cast<std::uint32_t>(cell); });
  return incidence;
}

std::vector<double> PointCells::Means(const DataArray& cells) const
{
  const std::uint32_t components = cells.Components;
  const std::size_t points = this->Offsets.size() - 1;
  std::vector<double> means(points * components, 0.0);
  for (std::size_t point = 0; point < points; ++point)
  {
    const std::uint64_t first = this->Offsets[point], last = this->Offsets[point + 1];
    if (last == first)
    {
      continue;
    }
    for (std::uint32_t c = 0; c < components; ++c)
    {
      double sum = 0.0;
      for (std::uint64_t k = first; k < last; ++k)
      {
        sum += Finite(FloatValueAt(cells, std::size_t{ this->Cells[k] } * components + c));
      }
      means[point * components + c] = sum / static_cast<double>(last - first);
    }
  }
  return means;
}

std::size_t PointCells::Bytes() const
{
  return sizeof(*this) + ElementBytes(this->Offsets) + ElementBytes(this->Cells);
}

std::vector<double> TupleNorms(const DataArray& vectors)
{
  std::vector<double> norms(vectors.Tuples);
  WithFloatValues(vectors,
    [&](const auto& valueAt)
    {
      for (std::size_t tuple = 0; tuple < vectors.Tuples; ++tuple)
      {
        double squares = 0.0;
        for (std::uint32_t c = 0; c < vectors.Components; ++c)
        {
          const double value = Finite(valueAt(tuple * vectors.Components + c));
          squares += value * value;
        }
        norms[tuple] = std::sqrt(squares);
      }
    });
  return norms;
}

} // namespace aoc
