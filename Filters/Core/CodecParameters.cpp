// Validation of the user-facing inputs the codec accepts: parameters and topologies.
#include "AffineOctreeCodec.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace aoc
{

const char* CodingModeName(CodingMode mode)
{
  switch (mode)
  {
    case CodingMode::Paper:
      return "paper";
    case CodingMode::Predictive:
      return "predictive";
  }
  return "unknown";
}

void CodecParameters::Validate() const
{
  if (this->MaximumError == Lossless)
  {
    if (this->Mode == CodingMode::Paper)
    {
      throw CodecError("MaximumError 0 (lossless) needs the predictive mode; the paper mode "
                       "quantizes its affine maps and is lossy by construction");
    }
  }
  else if (!(this->MaximumError >= MinimumMaximumError &&
             this->MaximumError <= MaximumMaximumError))
  {
    throw CodecError("MaximumError " + std::to_string(this->MaximumError) + " is outside [" +
      std::to_string(MinimumMaximumError) + ", " + std::to_string(MaximumMaximumError) +
      "] (or 0 for lossless)");
  }
  if (this->QuantizationBits < MinimumQuantizationBits ||
    this->QuantizationBits > MaximumQuantizationBits)
  {
    throw CodecError("QuantizationBits " + std::to_string(this->QuantizationBits) +
      " is outside [" + std::to_string(MinimumQuantizationBits) + ", " +
      std::to_string(MaximumQuantizationBits) + "]");
  }
  if (this->KeyframeInterval < 0)
  {
    throw CodecError("KeyframeInterval " + std::to_string(this->KeyframeInterval) +
      " is negative (0 means only the first frame is intra coded)");
  }
  if (static_cast<int>(this->Mode) < 0 || static_cast<int>(this->Mode) >= NumberOfCodingModes)
  {
    throw CodecError("unknown coding mode " + std::to_string(static_cast<int>(this->Mode)));
  }
  this->Fields.Validate();
}

namespace
{
void ValidateCellArray(const CellArray& cells, std::uint64_t numberOfPoints, const char* kind)
{
  if (cells.Offsets.empty() || cells.Offsets.front() != 0)
  {
    throw CodecError(std::string(kind) + " offsets must start with 0");
  }
  for (std::size_t i = 1; i < cells.Offsets.size(); ++i)
  {
    if (cells.Offsets[i] < cells.Offsets[i - 1])
    {
      throw CodecError(std::string(kind) + " offsets decrease at cell " + std::to_string(i - 1));
    }
  }
  if (static_cast<std::uint64_t>(cells.Offsets.back()) != cells.Connectivity.size())
  {
    throw CodecError(std::string(kind) + " offsets end at " + std::to_string(cells.Offsets.back()) +
      " but the connectivity holds " + std::to_string(cells.Connectivity.size()) + " ids");
  }
  for (std::size_t i = 0; i < cells.Connectivity.size(); ++i)
  {
    const std::int64_t id = cells.Connectivity[i];
    if (id < 0 || static_cast<std::uint64_t>(id) >= numberOfPoints)
    {
      throw CodecError(std::string(kind) + " connectivity entry " + std::to_string(i) +
        " is point " + std::to_string(id) + ", outside [0, " + std::to_string(numberOfPoints) +
        ")");
    }
  }
}
}

void Topology::Validate() const
{
  ValidateCellArray(this->Verts, this->NumberOfPoints, "verts");
  ValidateCellArray(this->Lines, this->NumberOfPoints, "lines");
  ValidateCellArray(this->Polys, this->NumberOfPoints, "polys");
  ValidateCellArray(this->Strips, this->NumberOfPoints, "strips");
}

CellArray UniformCells(std::vector<std::int64_t> connectivity, std::size_t corners)
{
  CellArray cells;
  cells.Offsets.resize(connectivity.size() / corners + 1);
  for (std::size_t cell = 0; cell < cells.Offsets.size(); ++cell)
  {
    cells.Offsets[cell] = static_cast<std::int64_t>(cell * corners);
  }
  cells.Connectivity = std::move(connectivity);
  return cells;
}

std::int64_t LargestPointId(const std::vector<std::int64_t>& ids, const std::string& array)
{
  std::int64_t largest = -1;
  for (std::int64_t id : ids)
  {
    if (id < 0)
    {
      throw CodecError("'" + array + "' holds a negative vertex id " + std::to_string(id));
    }
    largest = std::max(largest, id);
  }
  return largest;
}

void RequirePointIdsBelow(std::int64_t largestPointId,
  std::uint64_t numberOfPoints,
  const std::string& positionsArray)
{
  if (largestPointId >= 0 && static_cast<std::uint64_t>(largestPointId) >= numberOfPoints)
  {
    throw CodecError("inconsistent vertex count: the connectivity references vertex " +
      std::to_string(largestPointId) + " but '" + positionsArray + "' has " +
      std::to_string(numberOfPoints) + " vertices per frame");
  }
}

} // namespace aoc
