#include "LaggedCellIds.h"

#include <string>

namespace aoc
{

namespace
{

struct LaggedModels
{
  /// Context: whether the previous cell with a reference was a shifted copy of it.
  BitModel Shifted[2];
  SignedIntegerModel ShiftChange;
  /// Ids of the other cells: the first against the reference's first id plus the last shift (or
  /// the previous cell's first id), the others against the reference's id at their place moved
  /// as the first was (or the id before them).
  SignedIntegerModel FirstId;
  SignedIntegerModel ReferencedId;
  SignedIntegerModel NextId;
  int Context = 1;
  std::int64_t Shift = 0;
  std::int64_t PreviousFirst = 0;
};

/// The cell `lag` places before `cell` if it has as many ids (and some), else -1.
std::int64_t ReferenceOf(const CellArray& cells, std::size_t cell, int lag)
{
  const std::int64_t size = cells.Offsets[cell + 1] - cells.Offsets[cell];
  if (size == 0 || cell < static_cast<std::size_t>(lag))
  {
    return -1;
  }
  const std::size_t reference = cell - static_cast<std::size_t>(lag);
  return cells.Offsets[reference + 1] - cells.Offsets[reference] == size
    ? static_cast<std::int64_t>(reference)
    : -1;
}

/// What the id at `position` of a cell whose first id is `first` is predicted to be.
std::int64_t PredictedId(const LaggedModels& models,
  const CellArray::Value* reference,
  const CellArray::Value* cell,
  std::int64_t first,
  std::int64_t position)
{
  if (position == 0)
  {
    return reference ? reference[0] + models.Shift : models.PreviousFirst;
  }
  return reference ? reference[position] + (first - reference[0]) : cell[position - 1];
}

SignedIntegerModel& IdModel(LaggedModels& models, const CellArray::Value* reference, std::int64_t k)
{
  return k == 0 ? models.FirstId : (reference ? models.ReferencedId : models.NextId);
}

void RequirePoint(std::int64_t id, std::uint64_t numberOfPoints, std::size_t cell)
{
  if (id < 0 || static_cast<std::uint64_t>(id) >= numberOfPoints)
  {
    throw CodecError("topology stream is corrupt: cell " + std::to_string(cell) +
      " refers to point " + std::to_string(id) + " of " + std::to_string(numberOfPoints));
  }
}

} // namespace

void EncodeLaggedCellIds(RangeEncoder& coder, const CellArray& cells, int lag)
{
  LaggedModels models;
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    const std::int64_t size = cells.Offsets[c + 1] - cells.Offsets[c];
    const CellArray::Value* cell = cells.Connectivity.data() + cells.Offsets[c];
    const std::int64_t index = ReferenceOf(cells, c, lag);
    const CellArray::Value* reference =
      index >= 0 ? cells.Connectivity.data() + cells.Offsets[index] : nullptr;
    if (reference)
    {
      bool shifted = true;
      for (std::int64_t k = 1; k < size && shifted; ++k)
      {
        shifted = cell[k] - reference[k] == cell[0] - reference[0];
      }
      coder.Encode(models.Shifted[models.Context], shifted ? 1 : 0);
      models.Context = shifted ? 1 : 0;
      if (shifted)
      {
        models.ShiftChange.Encode(coder, cell[0] - reference[0] - models.Shift);
      }
      else
      {
        for (std::int64_t k = 0; k < size; ++k)
        {
          IdModel(models, reference, k)
            .Encode(coder, cell[k] - PredictedId(models, reference, cell, cell[0], k));
        }
      }
      models.Shift = cell[0] - reference[0];
    }
    else
    {
      for (std::int64_t k = 0; k < size; ++k)
      {
        IdModel(models, nullptr, k)
          .Encode(coder, cell[k] - PredictedId(models, nullptr, cell, cell[0], k));
      }
    }
    if (size > 0)
    {
      models.PreviousFirst = cell[0];
    }
  }
}

void DecodeLaggedCellIds(RangeDecoder& coder,
  CellArray& cells,
  std::uint64_t numberOfPoints,
  int lag)
{
  LaggedModels models;
  cells.Connectivity.assign(static_cast<std::size_t>(cells.Offsets.back()), 0);
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    const std::int64_t size = cells.Offsets[c + 1] - cells.Offsets[c];
    CellArray::Value* cell = cells.Connectivity.data() + cells.Offsets[c];
    const std::int64_t index = ReferenceOf(cells, c, lag);
    const CellArray::Value* reference =
      index >= 0 ? cells.Connectivity.data() + cells.Offsets[index] : nullptr;
    const bool shifted = reference && coder.Decode(models.Shifted[models.Context]) == 1;
    if (reference)
    {
      models.Context = shifted ? 1 : 0;
    }
    if (shifted)
    {
      const std::int64_t shift = models.Shift + models.ShiftChange.Decode(coder);
      for (std::int64_t k = 0; k < size; ++k)
      {
        const std::int64_t id = reference[k] + shift;
        RequirePoint(id, numberOfPoints, c);
        cell[k] = static_cast<CellArray::Value>(id);
      }
    }
    else
    {
      for (std::int64_t k = 0; k < size; ++k)
      {
        const std::int64_t predicted = PredictedId(models, reference, cell, cell[0], k);
        const std::int64_t id = predicted + IdModel(models, reference, k).Decode(coder);
        RequirePoint(id, numberOfPoints, c);
        cell[k] = static_cast<CellArray::Value>(id);
      }
    }
    if (reference)
    {
      models.Shift = cell[0] - reference[0];
    }
    if (size > 0)
    {
      models.PreviousFirst = cell[0];
    }
    if (coder.IsOverrun())
    {
      throw CodecError("topology stream is truncated in cell " + std::to_string(c));
    }
  }
}

} // namespace aoc
