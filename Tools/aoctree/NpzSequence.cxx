// The .npz layout of the shared data: positions float32 [F,V,3] and faces int32 [T,3]. Cells
// other than triangles use VTK-style <kind>_offsets/<kind>_connectivity int64 arrays; 'faces' is
// always there, empty [0,3] when no polygon is a triangle. An unstructured grid has VTK's
// offsets/connectivity/types arrays instead (and polyhedron_offsets/polyhedron_faces for the face
// streams of its polyhedra). Point, cell and field arrays are NpzAttributes.h's.
//
// Input arrays may have any byte order, integer or float type and C or Fortran order; each is
// read a frame at a time (NpzFrameStream.h).
#include "MeshSequence.h"
#include "NpzArchive.h"
#include "NpzAttributes.h"
#include "NpzFrameStream.h"
#include "OutputFiles.h"
#include "SequenceFile.h"

#include <algorithm>
#include <climits>
#include <filesystem>
#include <stdexcept>
#include <utility>

namespace aoctree
{
namespace
{
const char* const PositionsArray = "positions";
const char* const FacesArray = "faces";
const char* const TimesArray = "times";
const char* const CellTypesArray = "types";
constexpr std::size_t ListedNamesLimit = 10;

struct CellKind
{
  const char* Name;
  aoc::CellArray aoc::Topology::*Cells;
};
const CellKind CellKinds[] = { { "verts", &aoc::Topology::Verts },
  { "lines", &aoc::Topology::Lines },
  { "polys", &aoc::Topology::Polys },
  { "strips", &aoc::Topology::Strips } };
/// The unstructured grid's cells: VTK's own names ("offsets", "connectivity"), and the face
/// streams of its polyhedra.
const CellKind GridCells{ "", &aoc::Topology::Cells };
const CellKind PolyhedronFaces{ "polyhedron", &aoc::Topology::PolyhedronFaces };

std::string OffsetsName(const CellKind& kind)
{
  return *kind.Name ? std::string(kind.Name) + "_offsets" : "offsets";
}
std::string ConnectivityName(const CellKind& kind)
{
  if (kind.Cells == &aoc::Topology::PolyhedronFaces)
  {
    return "polyhedron_faces";
  }
  return *kind.Name ? std::string(kind.Name) + "_connectivity" : "connectivity";
}

bool IsTopologyArray(const std::string& name)
{
  auto named = [&](const CellKind& kind)
  { return name == OffsetsName(kind) || name == ConnectivityName(kind); };
  return name == PositionsArray || name == FacesArray || name == TimesArray ||
    name == CellTypesArray || named(GridCells) || named(PolyhedronFaces) ||
    std::any_of(std::begin(CellKinds), std::end(CellKinds), named);
}

bool AllTriangles(const aoc::CellArray& polys)
{
  for (std::size_t cell = 0; cell < polys.NumberOfCells(); ++cell)
  {
    if (polys.Offsets[cell + 1] - polys.Offsets[cell] != 3)
    {
      return false;
    }
  }
  return true;
}

/// Runs a check of the codec core, naming the file in its message as this reader's own errors do.
template<typename Check>
auto InFile(const std::string& path, Check check)
{
  try
  {
    return check();
  }
  catch (const aoc::CodecError& error)
  {
    throw std::runtime_error(path + ": " + error.what());
  }
}

class NpzFrameSource : public FrameSource
{
public:
  NpzFrameSource(const std::string& path, const SourceOptions& options)
    : Reader(path)
    , Attributes(Reader, options.DroppedArrays)
  {
    std::vector<std::string> ignored;
    for (const std::string& name : this->Reader.ArrayNames())
    {
      aoc::ArrayLocation location;
      std::string arrayName;
      if (!IsTopologyArray(name) && !ParseNpzArrayKey(name, location, arrayName))
      {
        ignored.push_back(name);
      }
    }
    if (!ignored.empty())
    {
      std::string list;
      for (std::size_t i = 0; i < std::min(ignored.size(), ListedNamesLimit); ++i)
      {
        list += (list.empty() ? "" : ", ") + ignored[i];
      }
      if (ignored.size() > ListedNamesLimit)
      {
        list += " and " + std::to_string(ignored.size() - ListedNamesLimit) + " more";
      }
      Warn(path + ": arrays not encoded (not point_, cell_ or field_ arrays): " + list);
    }
    if (!this->Reader.HasArray(PositionsArray))
    {
      throw std::runtime_error(
        path + ": no 'positions' array (expected float32 [frames, vertices, 3])");
    }

    this->ReadTopology();
    this->Positions = std::make_unique<NpzFrameStream>(path, PositionsArray);
    const NpyHeader& positions = this->Positions->Header();
    if (positions.Shape.size() != 3 || positions.Shape[2] != 3)
    {
      throw std::runtime_error(path + ": 'positions' must have shape [frames, vertices, 3]");
    }
    if (!positions.IsFloat())
    {
      throw std::runtime_error(
        path + ": 'positions' has type '" + positions.Descr() + "' (expected float32 or float64)");
    }
    this->Frames = static_cast<std::size_t>(positions.Shape[0]);
    this->Vertices = positions.Shape[1];
    if (this->Frames == 0 || this->Vertices == 0)
    {
      throw std::runtime_error(path + ": empty input ('positions' has " +
        std::to_string(this->Frames) + " frames of " + std::to_string(this->Vertices) +
        " vertices)");
    }
    InFile(path,
      [&]()
      {
        aoc::RequirePointIdsBelow(static_cast<std::int64_t>(this->Topology.NumberOfPoints) - 1,
          this->Vertices,
          PositionsArray);
      });
    this->Topology.NumberOfPoints = this->Vertices;
    this->Attributes.CheckCounts(this->Frames, this->Vertices, aoc::CellCount(this->Topology));
    if (!this->Times.empty() && this->Times.size() != this->Frames)
    {
      throw std::runtime_error(path + ": 'times' has " + std::to_string(this->Times.size()) +
        " values for " + std::to_string(this->Frames) + " frames");
    }
  }

  std::size_t NumberOfFrames() const override { return this->Frames; }

  void ReadFrame(MeshFrame& frame) override
  {
    if (this->Next >= this->Frames)
    {
      throw std::runtime_error(this->Reader.Path() + ": read past the last frame");
    }
    if (this->Next == 0)
    {
      // Moved, not copied: one mesh serves every frame, and the source never reads it again.
      frame.Topology = std::make_shared<const aoc::Topology>(std::move(this->Topology));
    }
    frame.Time = this->Times.empty() ? static_cast<double>(this->Next) : this->Times[this->Next];
    frame.Positions.resize(this->Vertices * 3);
    const NpyHeader native = this->Positions->NativeHeader();
    if (native.Kind == 'f' && native.ElementSize == sizeof(float))
    {
      // float32, the common case: read in place rather than through a second frame-sized buffer
      // (12 bytes a vertex of the encoder's peak).
      this->Positions->ReadFrame(
        this->Next, reinterpret_cast<unsigned char*>(frame.Positions.data()));
    }
    else
    {
      this->Raw.resize(frame.Positions.size() * native.ElementSize);
      this->Positions->ReadFrame(this->Next, this->Raw.data());
      ConvertNpyElements(native,
        this->Raw.data(),
        frame.Positions.size(),
        frame.Positions.data(),
        this->Reader.Path() + ": 'positions'");
    }
    this->Attributes.ReadFrame(this->Next, frame.Attributes);
    ++this->Next;
  }

private:
  NpzReader Reader;
  NpzAttributeReader Attributes;
  aoc::Topology Topology;
  std::vector<double> Times;
  std::size_t Frames = 0;
  std::uint64_t Vertices = 0;
  std::size_t Next = 0;
  std::unique_ptr<NpzFrameStream> Positions;
  std::vector<unsigned char> Raw;

  /// Reads one offsets/connectivity pair if the file has it; false if it has neither.
  bool ReadCells(const CellKind& kind, aoc::CellArray& cells)
  {
    const std::string& path = this->Reader.Path();
    const bool hasOffsets = this->Reader.HasArray(OffsetsName(kind));
    if (hasOffsets != this->Reader.HasArray(ConnectivityName(kind)))
    {
      throw std::runtime_error(path + ": '" + OffsetsName(kind) + "' and '" +
        ConnectivityName(kind) + "' must come together");
    }
    if (!hasOffsets)
    {
      return false;
    }
    InFile(path,
      [&]()
      {
        cells.Offsets = aoc::NarrowCellValues(
          this->Reader.ReadIntegerArray(OffsetsName(kind)), OffsetsName(kind));
        cells.Connectivity = aoc::NarrowCellValues(
          this->Reader.ReadIntegerArray(ConnectivityName(kind)), ConnectivityName(kind));
      });
    if (cells.Offsets.empty() || cells.Offsets.front() != 0 ||
      cells.Offsets.back() != static_cast<std::int64_t>(cells.Connectivity.size()) ||
      !std::is_sorted(cells.Offsets.begin(), cells.Offsets.end()))
    {
      throw std::runtime_error(path + ": '" + OffsetsName(kind) +
        "' must rise from 0 to the length of '" + ConnectivityName(kind) + "'");
    }
    return true;
  }

  /// VTK's offsets/connectivity/types: the file is an unstructured grid.
  void ReadGridTopology(std::int64_t& largest)
  {
    const std::string& path = this->Reader.Path();
    if (!this->ReadCells(GridCells, this->Topology.Cells) || !this->Reader.HasArray(CellTypesArray))
    {
      throw std::runtime_error(path +
        ": an unstructured grid needs 'offsets', 'connectivity' and "
        "'types' together");
    }
    for (const CellKind& kind : CellKinds)
    {
      if (this->Reader.HasArray(OffsetsName(kind)))
      {
        throw std::runtime_error(path + ": '" + OffsetsName(kind) +
          "' (polygonal data) beside 'types' (an unstructured grid)");
      }
    }
    this->Topology.Kind = aoc::MeshKind::UnstructuredGrid;
    largest = InFile(path,
      [&]() { return aoc::LargestPointId(this->Topology.Cells.Connectivity, "connectivity"); });
    const std::vector<std::int64_t> types = this->Reader.ReadIntegerArray(CellTypesArray);
    if (types.size() != this->Topology.Cells.NumberOfCells())
    {
      throw std::runtime_error(path + ": 'types' has " + std::to_string(types.size()) +
        " cell types for " + std::to_string(this->Topology.Cells.NumberOfCells()) + " cells");
    }
    this->Topology.CellTypes.clear();
    for (std::int64_t type : types)
    {
      if (type < 0 || type > 255)
      {
        throw std::runtime_error(
          path + ": 'types' holds " + std::to_string(type) + ", not a VTK cell type");
      }
      this->Topology.CellTypes.push_back(static_cast<std::uint8_t>(type));
    }
    this->ReadCells(PolyhedronFaces, this->Topology.PolyhedronFaces);
  }

  // Sets Topology.NumberOfPoints to one past the largest referenced point id.
  void ReadTopology()
  {
    const std::string& path = this->Reader.Path();
    std::int64_t largest = -1;
    auto check = [&](const std::vector<aoc::CellArray::Value>& ids, const std::string& array) {
      largest = std::max(largest, InFile(path, [&]() { return aoc::LargestPointId(ids, array); }));
    };
    if (this->Reader.HasArray(FacesArray))
    {
      NpyHeader header;
      const std::vector<std::int64_t> faces = this->Reader.ReadIntegerArray(FacesArray, &header);
      if (header.Shape.size() != 2 || (header.Shape[1] < 3 && header.Shape[0] > 0))
      {
        throw std::runtime_error(
          path + ": 'faces' must have shape [triangles, 3] (or [polygons, n])");
      }
      this->Topology.Polys = InFile(path,
        [&]()
        {
          return aoc::UniformCells(
            aoc::NarrowCellValues(faces, FacesArray), static_cast<std::size_t>(header.Shape[1]));
        });
      check(this->Topology.Polys.Connectivity, FacesArray);
    }
    if (this->Reader.HasArray(CellTypesArray) || this->Reader.HasArray(OffsetsName(GridCells)))
    {
      if (this->Topology.Polys.NumberOfCells() > 0)
      {
        throw std::runtime_error(
          path + ": 'faces' holds triangles beside the cells of an unstructured grid ('types')");
      }
      this->Topology.Polys = aoc::CellArray();
      this->ReadGridTopology(largest);
    }
    for (const CellKind& kind : CellKinds)
    {
      if (kind.Cells == &aoc::Topology::Polys && this->Topology.Polys.NumberOfCells() > 0 &&
        this->Reader.HasArray(OffsetsName(kind)))
      {
        throw std::runtime_error(
          path + ": both 'faces' and 'polys_offsets' hold polygons (one of them must be empty)");
      }
      aoc::CellArray& cells = this->Topology.*kind.Cells;
      if (this->ReadCells(kind, cells))
      {
        check(cells.Connectivity, ConnectivityName(kind));
      }
    }
    this->Topology.NumberOfPoints = static_cast<std::uint64_t>(largest + 1);
    if (this->Reader.HasArray(TimesArray))
    {
      this->Times = this->Reader.ReadFloatArray(TimesArray);
    }
  }
};

class NpzFrameSink : public FrameSink
{
public:
  NpzFrameSink(const std::string& path, std::size_t numberOfFrames, const SinkOptions& options)
    : TargetPath(path)
    , Frames(numberOfFrames)
    , Temporary(path, TemporaryOutput::Kind::File)
    , Writer(Temporary.Descriptor(), path, options.Compress)
    , Attributes(path)
  {
  }

  void WriteFrame(double time,
    const std::vector<float>& positions,
    const std::shared_ptr<const aoc::Topology>& shared,
    const aoc::AttributeSet& attributes) override
  {
    const aoc::Topology& topology = *shared;
    if (this->Written == 0)
    {
      this->Shared = shared;
      this->Writer.BeginArray(
        PositionsArray, NpyFloat32Header({ this->Frames, topology.NumberOfPoints, 3 }));
    }
    else if (shared != this->Shared && topology != *this->Shared)
    {
      throw std::runtime_error(this->TargetPath + ": frame " + std::to_string(this->Written) +
        " has " +
        (topology.NumberOfPoints != this->Shared->NumberOfPoints
            ? std::to_string(topology.NumberOfPoints) + " vertices instead of " +
              std::to_string(this->Shared->NumberOfPoints)
            : std::string("a different connectivity")) +
        ": .npz holds one mesh for all frames, decode to .pvd instead");
    }
    if (this->Written == this->Frames)
    {
      throw std::runtime_error(this->TargetPath + ": more frames than announced");
    }
    this->Writer.Write(positions.data(), positions.size() * sizeof(float));
    this->Attributes.WriteFrame(static_cast<std::size_t>(this->Written), attributes);
    this->Times.push_back(time);
    ++this->Written;
  }

  void Commit() override
  {
    if (this->Written != this->Frames)
    {
      throw std::runtime_error(this->TargetPath + ": " + std::to_string(this->Written) + " of " +
        std::to_string(this->Frames) + " frames written");
    }
    this->Writer.EndArray();
    this->WriteConnectivity();
    this->Attributes.WriteMembers(this->Writer, this->Frames);
    this->Writer.WriteArray(
      TimesArray, NpyFloat64Header({ this->Times.size() }), this->Times.data());
    this->Writer.Close();
    this->Temporary.MoveOnto(this->TargetPath);
  }

private:
  std::string TargetPath;
  std::uint64_t Frames;
  TemporaryOutput Temporary;
  NpzWriter Writer;
  NpzAttributeWriter Attributes;
  /// The first frame's mesh, which every frame has (held, not copied).
  std::shared_ptr<const aoc::Topology> Shared = std::make_shared<const aoc::Topology>();
  std::vector<double> Times;
  std::uint64_t Written = 0;

  // The files keep VTK's 64-bit ids (vtkIdType), whatever the core holds them in.
  void WriteCells(const CellKind& kind, const aoc::CellArray& cells)
  {
    const std::vector<std::int64_t> offsets(cells.Offsets.begin(), cells.Offsets.end());
    this->Writer.WriteArray(OffsetsName(kind), NpyInt64Header({ offsets.size() }), offsets.data());
    const std::vector<std::int64_t> ids(cells.Connectivity.begin(), cells.Connectivity.end());
    this->Writer.WriteArray(ConnectivityName(kind), NpyInt64Header({ ids.size() }), ids.data());
  }

  void WriteGridConnectivity()
  {
    this->WriteCells(GridCells, this->Shared->Cells);
    const std::vector<std::uint8_t>& types = this->Shared->CellTypes;
    this->Writer.WriteArray(CellTypesArray, NpyHeaderOf('u', 1, { types.size() }), types.data());
    if (this->Shared->PolyhedronFaces.NumberOfCells() > 0)
    {
      this->WriteCells(PolyhedronFaces, this->Shared->PolyhedronFaces);
    }
  }

  // 'faces' holds the polygons when they are all triangles, and is empty [0,3] otherwise, so
  // that readers of the documented layout always find it; everything else goes to VTK-style
  // arrays.
  void WriteConnectivity()
  {
    const aoc::CellArray& polys = this->Shared->Polys;
    const bool triangles = AllTriangles(polys);
    const std::vector<aoc::CellArray::Value> none;
    const std::vector<aoc::CellArray::Value>& ids = triangles ? polys.Connectivity : none;
    if (this->Shared->NumberOfPoints <= static_cast<std::uint64_t>(INT32_MAX))
    {
      this->Writer.WriteArray(FacesArray, NpyInt32Header({ ids.size() / 3, 3 }), ids.data());
    }
    else
    {
      const std::vector<std::int64_t> faces(ids.begin(), ids.end());
      this->Writer.WriteArray(FacesArray, NpyInt64Header({ faces.size() / 3, 3 }), faces.data());
    }
    if (this->Shared->Kind == aoc::MeshKind::UnstructuredGrid)
    {
      this->WriteGridConnectivity();
      return;
    }
    for (const CellKind& kind : CellKinds)
    {
      const aoc::CellArray& cells = (*this->Shared).*kind.Cells;
      if (cells.NumberOfCells() > 0 && !(kind.Cells == &aoc::Topology::Polys && triangles))
      {
        this->WriteCells(kind, cells);
      }
    }
  }
};
} // namespace

std::unique_ptr<FrameSource> OpenNpzSource(const std::string& path, const SourceOptions& options)
{
  return std::make_unique<NpzFrameSource>(path, options);
}

std::unique_ptr<FrameSink> CreateNpzSink(const std::string& path,
  std::size_t numberOfFrames,
  const SinkOptions& options)
{
  RemoveStaleTemporaries(path);
  return std::make_unique<NpzFrameSink>(path, numberOfFrames, options);
}

} // namespace aoctree
