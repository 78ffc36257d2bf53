// Validation of the user-facing inputs the codec accepts: parameters and topologies.
#include "AffineOctreeCodec.h"

#include "CellTypeTable.h"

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
void ValidateOffsets(const CellArray& cells, const char* kind)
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
}

void ValidateCellArray(const CellArray& cells, std::uint64_t numberOfPoints, const char* kind)
{
  ValidateOffsets(cells, kind);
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

bool IsEmpty(const CellArray& cells)
{
  return cells.Offsets.size() == 1 && cells.Offsets.front() == 0 && cells.Connectivity.empty();
}

std::string CellLabel(std::size_t cell, std::uint8_t type)
{
  return "cell " + std::to_string(cell) + " (" + CellTypeLabel(type) + ")";
}

bool IsPoint(std::int64_t id, std::uint64_t numberOfPoints)
{
  return id >= 0 && static_cast<std::uint64_t>(id) < numberOfPoints;
}

std::string OutsidePoints(std::int64_t id, std::uint64_t numberOfPoints)
{
  return "point " + std::to_string(id) + ", outside [0, " + std::to_string(numberOfPoints) + ")";
}

/// A polyhedron's face stream: its number of faces, then per face its number of ids and the ids,
/// filling the entry exactly.
void ValidateFaceStream(const CellArray::Value* stream,
  std::int64_t length,
  std::uint64_t numberOfPoints,
  std::size_t cell)
{
  if (length < 1 || stream[0] < 0)
  {
    throw CodecError(
      CellLabel(cell, PolyhedronCellType) + " has a face stream without a face count");
  }
  std::int64_t position = 1;
  for (std::int64_t face = 0; face < stream[0]; ++face)
  {
    if (position >= length || stream[position] < 0 || stream[position] > length - position - 1)
    {
      throw CodecError(CellLabel(cell, PolyhedronCellType) + " face " + std::to_string(face) +
        " runs past the end of its face stream");
    }
    const std::int64_t end = position + 1 + stream[position];
    for (++position; position < end; ++position)
    {
      if (!IsPoint(stream[position], numberOfPoints))
      {
        throw CodecError(CellLabel(cell, PolyhedronCellType) + " face " + std::to_string(face) +
          " refers to " + OutsidePoints(stream[position], numberOfPoints));
      }
    }
  }
  if (position != length)
  {
    throw CodecError(CellLabel(cell, PolyhedronCellType) + " face stream holds " +
      std::to_string(length - position) + " ids after its " + std::to_string(stream[0]) + " faces");
  }
}

void ValidateUnstructuredCells(const Topology& topology)
{
  if (!IsEmpty(topology.Verts) || !IsEmpty(topology.Lines) || !IsEmpty(topology.Polys) ||
    !IsEmpty(topology.Strips))
  {
    throw CodecError("an unstructured grid holds its cells in Cells; its verts, lines, polys and "
                     "strips must be empty");
  }
  const CellArray& cells = topology.Cells;
  ValidateOffsets(cells, "cells");
  if (topology.CellTypes.size() != cells.NumberOfCells())
  {
    throw CodecError("an unstructured grid of " + std::to_string(cells.NumberOfCells()) +
      " cells has " + std::to_string(topology.CellTypes.size()) + " cell types");
  }
  std::size_t polyhedra = 0;
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    const std::uint8_t type = topology.CellTypes[c];
    const CellTypeInfo* info = FindCellType(type);
    if (!info)
    {
      throw CodecError("cell " + std::to_string(c) + " has type " + std::to_string(type) +
        ", which is not a VTK cell type");
    }
    const std::int64_t size = cells.Offsets[c + 1] - cells.Offsets[c];
    if (info->Points >= 0 && size != info->Points)
    {
      throw CodecError(CellLabel(c, type) + " has " + std::to_string(size) +
        " point ids; that type has " + std::to_string(info->Points));
    }
    for (std::int64_t i = cells.Offsets[c]; i < cells.Offsets[c + 1]; ++i)
    {
      if (!IsPoint(cells.Connectivity[i], topology.NumberOfPoints))
      {
        throw CodecError(CellLabel(c, type) + " refers to " +
          OutsidePoints(cells.Connectivity[i], topology.NumberOfPoints));
      }
    }
    if (type == PolyhedronCellType)
    {
      const CellArray& faces = topology.PolyhedronFaces;
      if (polyhedra >= faces.NumberOfCells())
      {
        throw CodecError(CellLabel(c, type) + " has no face stream (PolyhedronFaces holds " +
          std::to_string(faces.NumberOfCells()) + ")");
      }
      const std::int64_t begin = faces.Offsets[polyhedra];
      ValidateFaceStream(faces.Connectivity.data() + begin,
        faces.Offsets[polyhedra + 1] - begin,
        topology.NumberOfPoints,
        c);
      ++polyhedra;
    }
  }
  if (polyhedra != topology.PolyhedronFaces.NumberOfCells())
  {
    throw CodecError("PolyhedronFaces holds " +
      std::to_string(topology.PolyhedronFaces.NumberOfCells()) + " face streams for " +
      std::to_string(polyhedra) + " polyhedron cells");
  }
}
}

void Topology::Validate() const
{
  if (this->Kind == MeshKind::UnstructuredGrid)
  {
    ValidateOffsets(this->PolyhedronFaces, "polyhedron faces");
    ValidateUnstructuredCells(*this);
    return;
  }
  if (this->Kind != MeshKind::PolyData)
  {
    throw CodecError("unknown mesh kind " + std::to_string(static_cast<int>(this->Kind)));
  }
  if (!IsEmpty(this->Cells) || !this->CellTypes.empty() || !IsEmpty(this->PolyhedronFaces))
  {
    throw CodecError("polygonal data holds its cells in verts, lines, polys and strips; its "
                     "unstructured-grid cells must be empty");
  }
  ValidateCellArray(this->Verts, this->NumberOfPoints, "verts");
  ValidateCellArray(this->Lines, this->NumberOfPoints, "lines");
  ValidateCellArray(this->Polys, this->NumberOfPoints, "polys");
  ValidateCellArray(this->Strips, this->NumberOfPoints, "strips");
}

CellArray::Value NarrowCellValue(std::int64_t value, const char* subject)
{
  if (value > CellArray::MaximumValue || value < -CellArray::MaximumValue - 1)
  {
    throw CodecError(std::string(subject) + " holds " + std::to_string(value) +
      ", beyond the 2^31 - 1 points and connectivity entries a mesh may have");
  }
  return static_cast<CellArray::Value>(value);
}

std::vector<CellArray::Value> NarrowCellValues(const std::vector<std::int64_t>& values,
  const std::string& array)
{
  const std::string subject = "'" + array + "'";
  std::vector<CellArray::Value> narrowed(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    narrowed[i] = NarrowCellValue(values[i], subject.c_str());
  }
  return narrowed;
}

CellArray UniformCells(std::vector<CellArray::Value> connectivity, std::size_t corners)
{
  if (connectivity.size() > static_cast<std::uint64_t>(CellArray::MaximumValue))
  {
    throw CodecError("the faces hold " + std::to_string(connectivity.size()) +
      " point ids, beyond the 2^31 - 1 connectivity entries a mesh may have");
  }
  CellArray cells;
  cells.Offsets.resize(connectivity.size() / corners + 1);
  for (std::size_t cell = 0; cell < cells.Offsets.size(); ++cell)
  {
    cells.Offsets[cell] = static_cast<CellArray::Value>(cell * corners);
  }
  cells.Connectivity = std::move(connectivity);
  return cells;
}

std::int64_t LargestPointId(const std::vector<CellArray::Value>& ids, const std::string& array)
{
  std::int64_t largest = -1;
  for (const std::int64_t id : ids)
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
