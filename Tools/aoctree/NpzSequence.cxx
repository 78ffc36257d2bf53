// The .npz layout of the shared data: positions float32 [F,V,3] and faces int32 [T,3]. Meshes
// whose cells are not all triangles use VTK-style <kind>_offsets/<kind>_connectivity int64 arrays.
#include "MeshSequence.h"
#include "NpzArchive.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace aoctree
{
namespace
{
const char* const PositionsArray = "positions";
const char* const FacesArray = "faces";
const char* const TimesArray = "times";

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

bool AllTriangles(const aoc::Topology& topology)
{
  const aoc::CellArray& polys = topology.Polys;
  if (topology.Verts.NumberOfCells() || topology.Lines.NumberOfCells() ||
    topology.Strips.NumberOfCells() || polys.NumberOfCells() == 0)
  {
    return false;
  }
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
      for (const std::string& name : ignored)
      {
        list += (list.empty() ? "" : ", ") + name;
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
    if (positions.Descr != NpyFloat32 && positions.Descr != NpyFloat64)
    {
      throw std::runtime_error(
        path + ": 'positions' has type '" + positions.Descr + "' (expected float32 or float64)");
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
    if (!this->Times.empty() && this->Times.size() != this->Frames)
    {
      throw std::runtime_error(path + ": 'times' has " + std::to_string(this->Times.size()) +
        " values for " + std::to_string(this->Frames) + " frames");
    }
    this->DoublePrecision = positions.Descr == NpyFloat64;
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
      frame.Topology = this->Topology;
    }
    frame.Time = this->Times.empty() ? static_cast<double>(this->Next) : this->Times[this->Next];
    frame.Positions.resize(this->Vertices * 3);
    if (this->DoublePrecision)
    {
      std::vector<double> values(frame.Positions.size());
      this->Reader.Read(values.data(), values.size() * sizeof(double));
      std::copy(values.begin(), values.end(), frame.Positions.begin());
    }
    else
    {
      this->Reader.Read(frame.Positions.data(), frame.Positions.size() * sizeof(float));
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
  bool DoublePrecision = false;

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
      if (header.Shape.size() != 2 || header.Shape[1] < 3)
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
      if (kind.Cells == &aoc::Topology::Polys && this->Reader.HasArray(FacesArray))
      {
        throw std::runtime_error(path + ": both 'faces' and 'polys_offsets' are present");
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
  NpzFrameSink(const std::string& path, std::size_t numberOfFrames)
    : TargetPath(path)
    , TemporaryPath(TemporaryPathFor(path, false))
    , Frames(numberOfFrames)
    , Writer(TemporaryPath)
  {
  }

  ~NpzFrameSink() override
  {
    if (!this->Committed)
    {
      std::remove(this->TemporaryPath.c_str());
    }
  }

  void WriteFrame(double time,
    const std::vector<float>& positions,
    const aoc::Topology& topology) override
  {
    if (this->Written == 0)
    {
      this->Topology = topology;
      NpyHeader header{ NpyFloat32, { this->Frames, topology.NumberOfPoints, 3 } };
      this->Writer.BeginArray(PositionsArray, header);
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
    if (AllTriangles(this->Topology))
    {
      const std::vector<std::int64_t>& ids = this->Topology.Polys.Connectivity;
      std::vector<std::int32_t> faces(ids.begin(), ids.end());
      this->Writer.WriteArray(
        FacesArray, NpyHeader{ NpyInt32, { faces.size() / 3, 3 } }, faces.data());
    }
    else
    {
      for (const CellKind& kind : CellKinds)
      {
        const aoc::CellArray& cells = this->Topology.*kind.Cells;
        if (cells.NumberOfCells() == 0)
        {
          continue;
        }
        this->Writer.WriteArray(
          OffsetsName(kind), NpyHeader{ NpyInt64, { cells.Offsets.size() } }, cells.Offsets.data());
        this->Writer.WriteArray(ConnectivityName(kind),
          NpyHeader{ NpyInt64, { cells.Connectivity.size() } },
          cells.Connectivity.data());
      }
    }
    this->Writer.WriteArray(
      TimesArray, NpyHeader{ NpyFloat64, { this->Times.size() } }, this->Times.data());
    this->Writer.Close();
    std::error_code error;
    std::filesystem::rename(this->TemporaryPath, this->TargetPath, error);
    if (error)
    {
      throw std::runtime_error(
        this->TargetPath + ": cannot move the finished file into place: " + error.message());
    }
    this->Committed = true;
  }

private:
  std::string TargetPath, TemporaryPath;
  std::uint64_t Frames;
  NpzWriter Writer;
  aoc::Topology Topology;
  std::vector<double> Times;
  std::uint64_t Written = 0;
  bool Committed = false;
};
} // namespace

std::unique_ptr<FrameSource> OpenNpzSource(const std::string& path)
{
  return std::make_unique<NpzFrameSource>(path);
}

std::unique_ptr<FrameSink> CreateNpzSink(const std::string& path, std::size_t numberOfFrames)
{
  return std::make_unique<NpzFrameSink>(path, numberOfFrames);
}

} // namespace aoctree
