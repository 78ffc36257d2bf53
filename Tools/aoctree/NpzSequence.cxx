// The .npz layout of the shared data: positions float32 [F,V,3] and faces int32 [T,3]. Cells
// other than triangles use VTK-style <kind>_offsets/<kind>_connectivity int64 arrays; 'faces' is
// always there, empty [0,3] when no polygon is a triangle.
//
// Input arrays may have any byte order, integer or float type and C or Fortran order. Positions
// in C order are read one frame at a time; in Fortran order a frame is spread over the whole
// array, so frames are gathered in blocks of up to FortranBlockBytes, one pass per block.
#include "MeshSequence.h"
#include "NpzArchive.h"
#include "OutputFiles.h"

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
constexpr std::uint64_t FortranBlockBytes = std::uint64_t(256) << 20;
constexpr std::size_t FortranChunkElements = std::size_t(1) << 18;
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

std::string OffsetsName(const CellKind& kind)
{
  return std::string(kind.Name) + "_offsets";
}
std::string ConnectivityName(const CellKind& kind)
{
  return std::string(kind.Name) + "_connectivity";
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
  explicit NpzFrameSource(const std::string& path)
    : Reader(path)
  {
    std::vector<std::string> ignored;
    for (const std::string& name : this->Reader.ArrayNames())
    {
      if (name != PositionsArray && name != FacesArray && name != TimesArray &&
        std::none_of(std::begin(CellKinds),
          std::end(CellKinds),
          [&](const CellKind& kind)
          { return name == OffsetsName(kind) || name == ConnectivityName(kind); }))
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
      Warn(path + ": arrays not encoded (only positions and connectivity are): " + list);
    }
    if (!this->Reader.HasArray(PositionsArray))
    {
      throw std::runtime_error(
        path + ": no 'positions' array (expected float32 [frames, vertices, 3])");
    }

    this->ReadTopology();
    const NpyHeader positions = this->Reader.OpenArray(PositionsArray);
    if (positions.Shape.size() != 3 || positions.Shape[2] != 3)
    {
      throw std::runtime_error(path + ": 'positions' must have shape [frames, vertices, 3]");
    }
    if (!positions.IsFloat())
    {
      throw std::runtime_error(
        path + ": 'positions' has type '" + positions.Descr() + "' (expected float32 or float64)");
    }
    this->Positions = positions;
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
      frame.Topology = std::move(this->Topology);
    }
    frame.Time = this->Times.empty() ? static_cast<double>(this->Next) : this->Times[this->Next];
    frame.Positions.resize(this->Vertices * 3);
    if (this->Positions.FortranOrder)
    {
      this->ReadFortranFrame(this->Next, frame.Positions);
    }
    else
    {
      this->Raw.resize(frame.Positions.size() * this->Positions.ElementSize);
      this->Reader.Read(this->Raw.data(), this->Raw.size());
      ConvertNpyElements(this->Positions,
        this->Raw.data(),
        frame.Positions.size(),
        frame.Positions.data(),
        this->Reader.Path() + ": 'positions'");
    }
    ++this->Next;
  }

private:
  NpzReader Reader;
  aoc::Topology Topology;
  std::vector<double> Times;
  std::size_t Frames = 0;
  std::uint64_t Vertices = 0;
  std::size_t Next = 0;
  NpyHeader Positions;
  std::vector<unsigned char> Raw;
  std::vector<float> Block; // Fortran order: frames [BlockStart, BlockStart + BlockFrames)
  std::size_t BlockStart = 0, BlockFrames = 0;

  void ReadFortranFrame(std::size_t f, std::vector<float>& positions)
  {
    if (f < this->BlockStart || f >= this->BlockStart + this->BlockFrames)
    {
      this->GatherFortranBlock(f);
    }
    const std::size_t values = static_cast<std::size_t>(this->Vertices) * 3;
    const auto first =
      this->Block.begin() + static_cast<std::ptrdiff_t>((f - this->BlockStart) * values);
    std::copy(first, first + static_cast<std::ptrdiff_t>(values), positions.begin());
  }

  // Element (f, v, c) of a Fortran-ordered [F,V,3] array sits at f + F * (v + V * c).
  void GatherFortranBlock(std::size_t start)
  {
    const std::uint64_t frameBytes = this->Vertices * 3 * sizeof(float);
    this->BlockStart = start;
    this->BlockFrames = static_cast<std::size_t>(std::min<std::uint64_t>(
      this->Frames - start, std::max<std::uint64_t>(1, FortranBlockBytes / frameBytes)));
    this->Block.assign(this->BlockFrames * this->Vertices * 3, 0.0f);
    this->Reader.OpenArray(PositionsArray);
    const std::uint64_t total = this->Positions.ElementCount();
    std::vector<float> values;
    std::uint64_t f = 0, v = 0, c = 0;
    for (std::uint64_t at = 0; at < total;)
    {
      const std::size_t count =
        static_cast<std::size_t>(std::min<std::uint64_t>(FortranChunkElements, total - at));
      this->Raw.resize(count * this->Positions.ElementSize);
      values.resize(count);
      this->Reader.Read(this->Raw.data(), this->Raw.size());
      ConvertNpyElements(this->Positions,
        this->Raw.data(),
        count,
        values.data(),
        this->Reader.Path() + ": 'positions'");
      for (std::size_t i = 0; i < count; ++i)
      {
        if (f >= start && f < start + this->BlockFrames)
        {
          this->Block[((f - start) * this->Vertices + v) * 3 + c] = values[i];
        }
        if (++f == this->Frames)
        {
          f = 0;
          if (++v == this->Vertices)
          {
            v = 0;
            ++c;
          }
        }
      }
      at += count;
    }
  }

  // Reads connectivity and times before positions, since the stream then stays on positions.
  // Sets Topology.NumberOfPoints to one past the largest referenced point id.
  void ReadTopology()
  {
    const std::string& path = this->Reader.Path();
    std::int64_t largest = -1;
    auto check = [&](const std::vector<std::int64_t>& ids, const std::string& array) {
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
      check(faces, FacesArray);
      this->Topology.Polys = aoc::UniformCells(faces, static_cast<std::size_t>(header.Shape[1]));
    }
    for (const CellKind& kind : CellKinds)
    {
      const bool hasOffsets = this->Reader.HasArray(OffsetsName(kind));
      if (hasOffsets != this->Reader.HasArray(ConnectivityName(kind)))
      {
        throw std::runtime_error(path + ": '" + OffsetsName(kind) + "' and '" +
          ConnectivityName(kind) + "' must come together");
      }
      if (!hasOffsets)
      {
        continue;
      }
      if (kind.Cells == &aoc::Topology::Polys && this->Topology.Polys.NumberOfCells() > 0)
      {
        throw std::runtime_error(
          path + ": both 'faces' and 'polys_offsets' hold polygons (one of them must be empty)");
      }
      aoc::CellArray& cells = this->Topology.*kind.Cells;
      cells.Offsets = this->Reader.ReadIntegerArray(OffsetsName(kind));
      cells.Connectivity = this->Reader.ReadIntegerArray(ConnectivityName(kind));
      check(cells.Connectivity, ConnectivityName(kind));
      if (cells.Offsets.empty() || cells.Offsets.front() != 0 ||
        cells.Offsets.back() != static_cast<std::int64_t>(cells.Connectivity.size()) ||
        !std::is_sorted(cells.Offsets.begin(), cells.Offsets.end()))
      {
        throw std::runtime_error(path + ": '" + OffsetsName(kind) +
          "' must rise from 0 to the length of '" + ConnectivityName(kind) + "'");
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
  {
  }

  void WriteFrame(double time,
    const std::vector<float>& positions,
    const aoc::Topology& topology) override
  {
    if (this->Written == 0)
    {
      this->Topology = topology;
      this->Writer.BeginArray(
        PositionsArray, NpyFloat32Header({ this->Frames, topology.NumberOfPoints, 3 }));
    }
    else if (topology != this->Topology)
    {
      throw std::runtime_error(this->TargetPath + ": frame " + std::to_string(this->Written) +
        " has " +
        (topology.NumberOfPoints != this->Topology.NumberOfPoints
            ? std::to_string(topology.NumberOfPoints) + " vertices instead of " +
              std::to_string(this->Topology.NumberOfPoints)
            : std::string("a different connectivity")) +
        ": .npz holds one mesh for all frames, decode to .pvd instead");
    }
    if (this->Written == this->Frames)
    {
      throw std::runtime_error(this->TargetPath + ": more frames than announced");
    }
    this->Writer.Write(positions.data(), positions.size() * sizeof(float));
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
  aoc::Topology Topology;
  std::vector<double> Times;
  std::uint64_t Written = 0;

  // 'faces' holds the polygons when they are all triangles, and is empty [0,3] otherwise, so
  // that readers of the documented layout always find it; everything else goes to VTK-style
  // arrays.
  void WriteConnectivity()
  {
    const aoc::CellArray& polys = this->Topology.Polys;
    const bool triangles = AllTriangles(polys);
    const std::vector<std::int64_t> none;
    const std::vector<std::int64_t>& ids = triangles ? polys.Connectivity : none;
    if (this->Topology.NumberOfPoints <= static_cast<std::uint64_t>(INT32_MAX))
    {
      const std::vector<std::int32_t> faces(ids.begin(), ids.end());
      this->Writer.WriteArray(FacesArray, NpyInt32Header({ faces.size() / 3, 3 }), faces.data());
    }
    else
    {
      this->Writer.WriteArray(FacesArray, NpyInt64Header({ ids.size() / 3, 3 }), ids.data());
    }
    for (const CellKind& kind : CellKinds)
    {
      const aoc::CellArray& cells = this->Topology.*kind.Cells;
      if (cells.NumberOfCells() == 0 || (kind.Cells == &aoc::Topology::Polys && triangles))
      {
        continue;
      }
      this->Writer.WriteArray(
        OffsetsName(kind), NpyInt64Header({ cells.Offsets.size() }), cells.Offsets.data());
      this->Writer.WriteArray(ConnectivityName(kind),
        NpyInt64Header({ cells.Connectivity.size() }),
        cells.Connectivity.data());
    }
  }
};
} // namespace

std::unique_ptr<FrameSource> OpenNpzSource(const std::string& path)
{
  return std::make_unique<NpzFrameSource>(path);
}

std::unique_ptr<FrameSink> CreateNpzSink(const std::string& path,
  std::size_t numberOfFrames,
  const SinkOptions& options)
{
  RemoveStaleTemporaries(path);
  return std::make_unique<NpzFrameSink>(path, numberOfFrames, options);
}

} // namespace aoctree
