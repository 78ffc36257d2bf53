#include "CellCoder.h"

#include "CellTypeTable.h"
#include "LaggedCellIds.h"
#include "TopologyCoder.h"

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace aoc
{

namespace
{

/// How a cell's type was coded: as the previous cell's, as the one before that among the types
/// seen (the last other type), or in full. The next type's context.
enum TypeCoding
{
  PreviousType = 0,
  SecondType = 1,
  OtherType = 2,
};

/// Types repeat in runs (a block of tetrahedra, then wedges) or alternate between two (layers of
/// a mixed mesh): the two most recent distinct types are tried first.
struct TypeModels
{
  BitModel IsPrevious[3];
  BitModel IsSecond[3];
  BitTreeModel Other{ 8 };
  /// Recent[0]: the previous cell's type; Recent[1]: the last type before it that differed.
  std::uint8_t Recent[2] = { 0, 0 };
  int Context = PreviousType;

  void Accept(std::uint8_t type, TypeCoding coding)
  {
    if (coding != PreviousType)
    {
      this->Recent[1] = this->Recent[0];
      this->Recent[0] = type;
    }
    this->Context = coding;
  }
};

void EncodeType(RangeEncoder& coder, TypeModels& models, std::uint8_t type)
{
  const int context = models.Context;
  TypeCoding coding = OtherType;
  if (type == models.Recent[0])
  {
    coding = PreviousType;
  }
  else if (type == models.Recent[1])
  {
    coding = SecondType;
  }
  coder.Encode(models.IsPrevious[context], coding == PreviousType ? 1 : 0);
  if (coding != PreviousType)
  {
    coder.Encode(models.IsSecond[context], coding == SecondType ? 1 : 0);
    if (coding == OtherType)
    {
      models.Other.Encode(coder, type);
    }
  }
  models.Accept(type, coding);
}

std::uint8_t DecodeType(RangeDecoder& coder, TypeModels& models)
{
  const int context = models.Context;
  if (coder.Decode(models.IsPrevious[context]) == 1)
  {
    const std::uint8_t type = models.Recent[0];
    models.Accept(type, PreviousType);
    return type;
  }
  if (coder.Decode(models.IsSecond[context]) == 1)
  {
    const std::uint8_t type = models.Recent[1];
    models.Accept(type, SecondType);
    return type;
  }
  const auto type = static_cast<std::uint8_t>(models.Other.Decode(coder));
  models.Accept(type, OtherType);
  return type;
}

/// Sizes of the types that leave them open, each as the difference from the last size of its
/// type (polygons of one mesh, Lagrange cells of one order, mostly repeat).
struct SizeModels
{
  std::vector<SignedIntegerModel> Difference = std::vector<SignedIntegerModel>(256);
  std::array<std::int64_t, 256> Last{};
};

/// Face streams of polyhedra: counts as differences from the previous ones, ids as indices into
/// the polyhedron's own point ids (where VTK's faces take them from), or escaped.
struct FaceModels
{
  SignedIntegerModel FaceCount;
  SignedIntegerModel FaceSize;
  /// Context: the id's position in its face (first, second, later).
  BitModel InCell[3];
  AdaptiveGolombModel FirstIndex;
  SignedIntegerModel NextIndex;
  SignedIntegerModel Outside;
  std::int64_t LastFaceCount = 0;
  std::int64_t LastFaceSize = 0;
};

int FacePositionContext(std::int64_t position)
{
  return static_cast<int>(std::min<std::int64_t>(position, 2));
}

/// The polyhedron's point ids, sorted with their first index in the cell, to look ids up by.
std::vector<std::pair<std::int64_t, std::int64_t>> IndexOfIds(const CellArray::Value* ids,
  std::int64_t size)
{
  std::vector<std::pair<std::int64_t, std::int64_t>> index(static_cast<std::size_t>(size));
  for (std::int64_t k = 0; k < size; ++k)
  {
    index[k] = { ids[k], k };
  }
  std::sort(index.begin(), index.end());
  return index;
}

void EncodeFaceStream(RangeEncoder& coder,
  FaceModels& models,
  const CellArray::Value* cellIds,
  std::int64_t cellSize,
  const CellArray::Value* stream)
{
  const auto index = IndexOfIds(cellIds, cellSize);
  const std::int64_t faces = stream[0];
  models.FaceCount.Encode(coder, faces - models.LastFaceCount);
  models.LastFaceCount = faces;
  std::int64_t position = 1;
  for (std::int64_t face = 0; face < faces; ++face)
  {
    const std::int64_t size = stream[position++];
    models.FaceSize.Encode(coder, size - models.LastFaceSize);
    models.LastFaceSize = size;
    std::int64_t previousIndex = 0;
    for (std::int64_t k = 0; k < size; ++k)
    {
      const std::int64_t id = stream[position++];
      const auto found = std::lower_bound(
        index.begin(), index.end(), std::pair<std::int64_t, std::int64_t>{ id, 0 });
      const bool inCell = found != index.end() && found->first == id;
      coder.Encode(models.InCell[FacePositionContext(k)], inCell ? 1 : 0);
      if (!inCell)
      {
        models.Outside.Encode(coder, id - (cellSize > 0 ? cellIds[0] : 0));
        continue;
      }
      if (k == 0)
      {
        models.FirstIndex.Encode(coder, static_cast<std::uint64_t>(found->second));
      }
      else
      {
        models.NextIndex.Encode(coder, found->second - previousIndex);
      }
      previousIndex = found->second;
    }
  }
}

/// What the face streams may still hold: every face and every id costs at least one symbol.
struct FaceBudget
{
  std::uint64_t Symbols = 0;

  void Spend(std::int64_t count, std::size_t cell, const char* what)
  {
    if (count < 0 || static_cast<std::uint64_t>(count) > this->Symbols)
    {
      throw CodecError("topology stream is corrupt: polyhedron cell " + std::to_string(cell) +
        " declares " + std::to_string(count) + " " + what + ", more than its size can hold");
    }
    this->Symbols -= static_cast<std::uint64_t>(count);
  }
};

void DecodeFaceStream(RangeDecoder& coder,
  FaceModels& models,
  FaceBudget& budget,
  const CellArray::Value* cellIds,
  std::int64_t cellSize,
  std::uint64_t numberOfPoints,
  std::size_t cell,
  std::vector<CellArray::Value>& stream)
{
  const std::int64_t faces = models.LastFaceCount + models.FaceCount.Decode(coder);
  budget.Spend(faces, cell, "faces");
  models.LastFaceCount = faces;
  stream.push_back(static_cast<CellArray::Value>(faces));
  for (std::int64_t face = 0; face < faces; ++face)
  {
    const std::int64_t size = models.LastFaceSize + models.FaceSize.Decode(coder);
    budget.Spend(size, cell, "face point ids");
    models.LastFaceSize = size;
    stream.push_back(static_cast<CellArray::Value>(size));
    std::int64_t previousIndex = 0;
    for (std::int64_t k = 0; k < size; ++k)
    {
      if (coder.Decode(models.InCell[FacePositionContext(k)]) == 0)
      {
        const std::int64_t id = models.Outside.Decode(coder) + (cellSize > 0 ? cellIds[0] : 0);
        if (id < 0 || static_cast<std::uint64_t>(id) >= numberOfPoints)
        {
          throw CodecError("topology stream is corrupt: polyhedron cell " + std::to_string(cell) +
            " face " + std::to_string(face) + " refers to point " + std::to_string(id) + " of " +
            std::to_string(numberOfPoints));
        }
        stream.push_back(static_cast<CellArray::Value>(id));
        continue;
      }
      const std::int64_t local = k == 0
        ? static_cast<std::int64_t>(std::min<std::uint64_t>(
            models.FirstIndex.Decode(coder), static_cast<std::uint64_t>(cellSize)))
        : previousIndex + models.NextIndex.Decode(coder);
      if (local < 0 || local >= cellSize)
      {
        throw CodecError("topology stream is corrupt: polyhedron cell " + std::to_string(cell) +
          " face " + std::to_string(face) + " names its point " + std::to_string(local) + " of " +
          std::to_string(cellSize));
      }
      stream.push_back(cellIds[local]);
      previousIndex = local;
    }
    if (coder.IsOverrun())
    {
      throw CodecError(
        "topology stream is truncated in the faces of polyhedron cell " + std::to_string(cell));
    }
  }
}

/// How the point ids of the cells are coded.
enum class IdCoding : std::uint8_t
{
  /// The adjacency coder learning each cell's consecutive ids as edges (as for polys).
  ConsecutiveEdges = 0,
  /// The adjacency coder learning the edges of each cell's type where it has a table.
  CellTypeEdges = 1,
  /// LaggedCellIds.h, against the cells a lag before.
  Lagged = 2,
};

void EncodeIds(RangeEncoder& coder,
  const CellArray& cells,
  std::uint64_t numberOfPoints,
  const std::uint8_t* cellTypes,
  IdCoding coding,
  int lag)
{
  if (coding == IdCoding::Lagged)
  {
    EncodeLaggedCellIds(coder, cells, lag);
  }
  else
  {
    EncodeCellIds(
      coder, cells, numberOfPoints, coding == IdCoding::CellTypeEdges ? cellTypes : nullptr);
  }
}

} // namespace

void EncodeUnstructuredCells(RangeEncoder& coder, const Topology& topology)
{
  const CellArray& cells = topology.Cells;
  AdaptiveGolombModel counts;
  counts.Encode(coder, cells.NumberOfCells());
  counts.Encode(coder, cells.Connectivity.size());
  TypeModels types;
  SizeModels sizes;
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    const std::uint8_t type = topology.CellTypes[c];
    EncodeType(coder, types, type);
    if (FindCellType(type)->Points < 0)
    {
      const std::int64_t size = cells.Offsets[c + 1] - cells.Offsets[c];
      sizes.Difference[type].Encode(coder, size - sizes.Last[type]);
      sizes.Last[type] = size;
    }
  }
  // Which coding suits the ids depends on how the mesh is numbered (cell-type edges give the
  // adjacency coder all of a hexahedron's neighbours; consecutive ids follow the patterns of
  // tetrahedra better; tensor grids repeat a cell a few places back): the encoder tries them all.
  const std::uint8_t* cellTypes = topology.CellTypes.data();
  const auto trial = [&](IdCoding coding, int lag)
  {
    RangeEncoder scratch;
    EncodeIds(scratch, cells, topology.NumberOfPoints, cellTypes, coding, lag);
    return scratch.Finish().size();
  };
  IdCoding best = IdCoding::ConsecutiveEdges;
  int bestLag = 1;
  std::size_t shortest = trial(best, bestLag);
  const auto consider = [&](IdCoding coding, int lag)
  {
    const std::size_t size = trial(coding, lag);
    // A decoder refuses more ids than the stream's size can hold in that coding.
    const bool decodable = coding != IdCoding::Lagged ||
      cells.Connectivity.size() <= MaximumLaggedIdsPerSymbol * MaximumSymbols(size);
    if (size < shortest && decodable)
    {
      shortest = size;
      best = coding;
      bestLag = lag;
    }
  };
  consider(IdCoding::CellTypeEdges, 1);
  for (int lag = 1; lag <= MaximumCellLag; ++lag)
  {
    consider(IdCoding::Lagged, lag);
  }
  AdaptiveGolombModel idCoding;
  idCoding.Encode(coder, static_cast<std::uint64_t>(best));
  if (best == IdCoding::Lagged)
  {
    idCoding.Encode(coder, static_cast<std::uint64_t>(bestLag - 1));
  }
  EncodeIds(coder, cells, topology.NumberOfPoints, cellTypes, best, bestLag);
  FaceModels faces;
  std::size_t polyhedron = 0;
  for (std::size_t c = 0; c < cells.NumberOfCells(); ++c)
  {
    if (topology.CellTypes[c] == PolyhedronCellType)
    {
      const CellArray& streams = topology.PolyhedronFaces;
      EncodeFaceStream(coder,
        faces,
        cells.Connectivity.data() + cells.Offsets[c],
        cells.Offsets[c + 1] - cells.Offsets[c],
        streams.Connectivity.data() + streams.Offsets[polyhedron++]);
    }
  }
}

void DecodeUnstructuredCells(RangeDecoder& coder, std::size_t streamBytes, Topology& topology)
{
  const std::uint64_t capacity = MaximumSymbols(streamBytes);
  AdaptiveGolombModel counts;
  const std::uint64_t numberOfCells = counts.Decode(coder);
  const std::uint64_t totalIds = counts.Decode(coder);
  // Every cell's type costs at least one symbol; ids at least one symbol per
  // MaximumLaggedIdsPerSymbol (one each but in lagged coding, checked again below).
  if (numberOfCells > capacity || totalIds > MaximumLaggedIdsPerSymbol * capacity ||
    coder.IsOverrun())
  {
    throw CodecError("topology stream declares " + std::to_string(numberOfCells) + " cells of " +
      std::to_string(totalIds) + " point ids, more than its size can hold");
  }
  if (totalIds > static_cast<std::uint64_t>(CellArray::MaximumValue))
  {
    throw CodecError("topology stream declares " + std::to_string(totalIds) +
      " point ids, more than the 2^31 - 1 connectivity entries a mesh may have");
  }
  CellArray& cells = topology.Cells;
  cells.Offsets.assign(1, 0);
  TypeModels types;
  SizeModels sizes;
  std::size_t polyhedra = 0;
  for (std::uint64_t c = 0; c < numberOfCells; ++c)
  {
    const std::uint8_t type = DecodeType(coder, types);
    const CellTypeInfo* info = FindCellType(type);
    if (!info)
    {
      throw CodecError("topology stream is corrupt: cell " + std::to_string(c) + " has type " +
        std::to_string(type) + ", which is not a VTK cell type");
    }
    std::int64_t size = info->Points;
    if (size < 0)
    {
      size = sizes.Last[type] + sizes.Difference[type].Decode(coder);
      sizes.Last[type] = size;
    }
    const auto used = static_cast<std::uint64_t>(cells.Offsets.back());
    if (size < 0 || static_cast<std::uint64_t>(size) > totalIds - used || coder.IsOverrun())
    {
      throw CodecError("topology stream is corrupt: cell " + std::to_string(c) + " (" +
        CellTypeLabel(type) + ") has " + std::to_string(size) + " point ids, beyond the " +
        std::to_string(totalIds) + " declared");
    }
    topology.CellTypes.push_back(type);
    cells.Offsets.push_back(cells.Offsets.back() + static_cast<CellArray::Value>(size));
    polyhedra += type == PolyhedronCellType ? 1 : 0;
  }
  if (static_cast<std::uint64_t>(cells.Offsets.back()) != totalIds)
  {
    throw CodecError("topology stream is corrupt: it declares " + std::to_string(totalIds) +
      " point ids but its cells hold " + std::to_string(cells.Offsets.back()));
  }
  AdaptiveGolombModel idCoding;
  const std::uint64_t coding = idCoding.Decode(coder);
  if (coding > static_cast<std::uint64_t>(IdCoding::Lagged))
  {
    throw CodecError(
      "topology stream is corrupt: unknown cell id coding " + std::to_string(coding));
  }
  if (coding != static_cast<std::uint64_t>(IdCoding::Lagged) && totalIds > capacity)
  {
    throw CodecError("topology stream declares " + std::to_string(totalIds) +
      " point ids, more than its size can hold");
  }
  if (coding == static_cast<std::uint64_t>(IdCoding::Lagged))
  {
    const std::uint64_t lag = idCoding.Decode(coder) + 1;
    if (lag > static_cast<std::uint64_t>(MaximumCellLag))
    {
      throw CodecError("topology stream is corrupt: cell lag " + std::to_string(lag) +
        " is beyond " + std::to_string(MaximumCellLag));
    }
    DecodeLaggedCellIds(coder, cells, topology.NumberOfPoints, static_cast<int>(lag));
  }
  else
  {
    DecodeCellIds(coder,
      cells,
      topology.NumberOfPoints,
      coding == static_cast<std::uint64_t>(IdCoding::CellTypeEdges) ? topology.CellTypes.data()
                                                                    : nullptr);
  }
  FaceModels faces;
  FaceBudget budget{ capacity };
  CellArray& streams = topology.PolyhedronFaces;
  streams.Offsets.reserve(polyhedra + 1);
  for (std::size_t c = 0; c < numberOfCells; ++c)
  {
    if (topology.CellTypes[c] == PolyhedronCellType)
    {
      DecodeFaceStream(coder,
        faces,
        budget,
        cells.Connectivity.data() + cells.Offsets[c],
        cells.Offsets[c + 1] - cells.Offsets[c],
        topology.NumberOfPoints,
        c,
        streams.Connectivity);
      streams.Offsets.push_back(static_cast<CellArray::Value>(streams.Connectivity.size()));
    }
  }
}

} // namespace aoc
