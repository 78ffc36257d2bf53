// .pvd output: a collection file plus a folder of .vtp files (.vtu for unstructured grids), one
// per frame, written by a pool of threads while the decoder produces the next frames.
//
// Writer settings: appended raw binary, no compressor, 32-bit cell arrays while the ids fit.
// Measured on a 1M-vertex, 2M-triangle frame (Debian's VTK 9.2): raw 0.45 s and 44 MB, zlib
// 0.8 s and 39 MB, LZ4 3.0 to 6.6 s and 17 MB. The .vtp series is the uncompressed working
// form; the .aoc is the compressed one. Every VTK/ParaView version reads raw appended data.
#include "MeshSequence.h"
#include "OutputFiles.h"
#include "VtkFormats.h"
#include "VtkMessages.h"
#include "vtkAffineOctreeArrays.h"
#include "vtkAffineOctreeData.h"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationDoubleVectorKey.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <limits>
#include <mutex>
#include <ostream>
#include <stdexcept>
#include <thread>

namespace fs = std::filesystem;

namespace aoctree::vtkio
{
namespace
{
template<typename IdArray>
vtkSmartPointer<vtkCellArray> MakeCellsAs(const aoc::CellArray& cells)
{
  vtkNew<IdArray> offsets;
  vtkNew<IdArray> connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(cells.Offsets.size()));
  std::copy(cells.Offsets.begin(), cells.Offsets.end(), offsets->GetPointer(0));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(cells.Connectivity.size()));
  std::copy(cells.Connectivity.begin(), cells.Connectivity.end(), connectivity->GetPointer(0));
  auto array = vtkSmartPointer<vtkCellArray>::New();
  array->SetData(offsets, connectivity);
  return array;
}

/// vtkPolyData that knows its cell types from the topology. VTK's XML writer asks for them at
/// every frame, and the generic answer visits every cell: 60% of the writing time of a
/// 2M-triangle frame.
class KnownCellTypesPolyData : public vtkPolyData
{
public:
  static KnownCellTypesPolyData* New();
  vtkTypeMacro(KnownCellTypesPolyData, vtkPolyData);
  void GetCellTypes(vtkCellTypes* types) override
  {
    types->Reset();
    for (unsigned char type : this->CellTypes)
    {
      types->InsertNextType(type);
    }
  }
  /// The distinct VTK cell types of the cells set, as vtkPolyData would classify them.
  std::vector<unsigned char> CellTypes;

protected:
  KnownCellTypesPolyData() = default;
  ~KnownCellTypesPolyData() override = default;
};
vtkStandardNewMacro(KnownCellTypesPolyData);

/// Adds the types vtkPolyData gives cells of `cells`' sizes: `single` for size `singleSize` (and
/// `quad` for size 4, polygons only), `general` for the others.
void AddCellTypes(const aoc::CellArray& cells,
  std::int64_t singleSize,
  unsigned char single,
  unsigned char quad,
  unsigned char general,
  std::vector<unsigned char>& types)
{
  for (std::size_t cell = 0; cell < cells.NumberOfCells(); ++cell)
  {
    const std::int64_t size = cells.Offsets[cell + 1] - cells.Offsets[cell];
    const unsigned char type = size == singleSize ? single : (size == 4 ? quad : general);
    if (std::find(types.begin(), types.end(), type) == types.end())
    {
      types.push_back(type);
    }
  }
}

/// A writer thread's mesh: the cells of one topology, kept while frames share it (VTK then builds
/// its cell lookup once, not per frame), and the points and arrays of the frame being written.
struct FrameMesh
{
  // Held, so that its address cannot be reused by the next topology while it is cached.
  std::shared_ptr<const aoc::Topology> Source;
  vtkNew<KnownCellTypesPolyData> Surface;
  vtkSmartPointer<vtkPointSet> Grid;

  vtkPointSet* Mesh() const
  {
    return this->Source && this->Source->Kind == aoc::MeshKind::UnstructuredGrid
      ? static_cast<vtkPointSet*>(this->Grid)
      : static_cast<vtkPointSet*>(this->Surface);
  }

  void SetTopology(const std::shared_ptr<const aoc::Topology>& source)
  {
    if (this->Source == source)
    {
      return;
    }
    this->Source = source;
    if (source->Kind == aoc::MeshKind::UnstructuredGrid)
    {
      this->Grid = vtkAffineOctreeData::NewMesh(source->Kind);
      vtkAffineOctreeData::AssignTopology(*source, this->Grid);
      return;
    }
    const aoc::Topology& topology = *source;
    const std::uint64_t largest = std::max<std::uint64_t>({ topology.NumberOfPoints,
      topology.Verts.Connectivity.size(),
      topology.Lines.Connectivity.size(),
      topology.Polys.Connectivity.size(),
      topology.Strips.Connectivity.size() });
    // Ids and offsets that fit in 32 bits halve the size of the connectivity on disk.
    const bool narrow = largest <= static_cast<std::uint64_t>(std::numeric_limits<int>::max());
    auto make = narrow ? MakeCellsAs<vtkTypeInt32Array> : MakeCellsAs<vtkTypeInt64Array>;
    this->Surface->Initialize();
    this->Surface->SetVerts(make(topology.Verts));
    this->Surface->SetLines(make(topology.Lines));
    this->Surface->SetPolys(make(topology.Polys));
    this->Surface->SetStrips(make(topology.Strips));
    std::vector<unsigned char>& types = this->Surface->CellTypes;
    types.clear();
    AddCellTypes(topology.Verts, 1, VTK_VERTEX, VTK_POLY_VERTEX, VTK_POLY_VERTEX, types);
    AddCellTypes(topology.Lines, 2, VTK_LINE, VTK_POLY_LINE, VTK_POLY_LINE, types);
    AddCellTypes(topology.Polys, 3, VTK_TRIANGLE, VTK_QUAD, VTK_POLYGON, types);
    AddCellTypes(
      topology.Strips, -1, VTK_TRIANGLE_STRIP, VTK_TRIANGLE_STRIP, VTK_TRIANGLE_STRIP, types);
  }
};

/// One frame as it waits for a writer thread: its own copy of the points and arrays, a shared
/// topology.
struct FrameJob
{
  std::size_t Index = 0;
  std::string Path;
  std::vector<float> Positions;
  std::shared_ptr<const aoc::Topology> Topology;
  aoc::AttributeSet Attributes;
};

/// VTK's XML writer onto a stream of this tool's, so that a failed write reports the system's
/// reason (errno) rather than a fragment of VTK's message.
template<typename Writer>
class StreamingWriter : public Writer
{
public:
  static StreamingWriter* New()
  {
    auto* writer = new StreamingWriter;
    writer->InitializeObjectBase();
    return writer;
  }
  /// For the next Write() only: VTK forgets the stream when it is done.
  void SetOutputStream(std::ostream* stream) { this->Stream = stream; }

protected:
  StreamingWriter() = default;
  ~StreamingWriter() override = default;
};

/// Stores the range of the points' lengths where VTK's writer looks for it (its RangeMin and
/// RangeMax attributes): VTK's own computation took 25% of the writing time. The writer also
/// records the key in the file (an InformationKey element readers restore): same values.
void CacheNormRange(vtkFloatArray* coordinates)
{
  const float* values = coordinates->GetPointer(0);
  double range[2] = { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };
  for (vtkIdType tuple = 0; tuple < coordinates->GetNumberOfTuples(); ++tuple)
  {
    const double x = values[3 * tuple], y = values[3 * tuple + 1], z = values[3 * tuple + 2];
    const double squared = x * x + y * y + z * z;
    range[0] = std::min(range[0], squared);
    range[1] = std::max(range[1], squared);
  }
  range[0] = std::sqrt(range[0]);
  range[1] = std::sqrt(range[1]);
  coordinates->GetInformation()->Set(vtkDataArray::L2_NORM_RANGE(), range, 2);
}

template<typename Writer>
vtkSmartPointer<vtkXMLWriter> MakeWriter(std::ostream& stream)
{
  auto writer = vtkSmartPointer<StreamingWriter<Writer>>::New();
  writer->SetOutputStream(&stream);
  return writer;
}

void WriteMeshFile(FrameJob& job, FrameMesh& mesh)
{
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  // The job owns the points until the writer is done: no copy.
  coordinates->SetArray(job.Positions.data(), static_cast<vtkIdType>(job.Positions.size()), 1);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  mesh.SetTopology(job.Topology);
  vtkPointSet* data = mesh.Mesh();
  data->SetPoints(points);
  data->GetFieldData()->Initialize();
  vtkAffineOctreeArrays::AssignAttributes(job.Attributes, data);
  CacheNormRange(coordinates);

  NewFileBuffer file(job.Path);
  std::ostream stream(&file);
  vtkSmartPointer<vtkXMLWriter> writer = job.Topology->Kind == aoc::MeshKind::UnstructuredGrid
    ? MakeWriter<vtkXMLUnstructuredGridWriter>(stream)
    : MakeWriter<vtkXMLPolyDataWriter>(stream);
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToNone();
  writer->SetHeaderTypeToUInt64();
  const bool written = writer->Write() == 1;
  if (file.Failure())
  {
    TakeVtkError(); // VTK's account of the same failure
    file.Finish();  // throws with the system's reason
  }
  data->SetPoints(nullptr); // the points die with the job
  ThrowIfVtkFailed(job.Path, written, "cannot write");
  file.Finish();
}

class PvdFrameSink : public FrameSink
{
public:
  PvdFrameSink(const std::string& path, std::size_t numberOfFrames, const SinkOptions& options)
    : TargetPath(path)
    , Folder(fs::path(path).replace_extension())
    , Stem(fs::path(path).stem().string())
  {
    CaptureVtkMessages();
    this->TemporaryFolder =
      std::make_unique<TemporaryOutput>(this->Folder.string(), TemporaryOutput::Kind::Folder);
    this->Entries.reserve(numberOfFrames);
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const unsigned writers =
      options.Threads > 0 ? static_cast<unsigned>(options.Threads) : hardware;
    // A single writer runs inline; more overlap the writing with the decoding of later frames.
    if (writers > 1 && numberOfFrames > 1)
    {
      this->Capacity = std::min(writers, 8u);
      for (unsigned i = 0; i < this->Capacity; ++i)
      {
        this->Writers.emplace_back([this] { this->WriteJobs(); });
      }
    }
  }

  ~PvdFrameSink() override { this->StopWriters("abandoned"); }

  void WriteFrame(double time,
    const std::vector<float>& positions,
    const std::shared_ptr<const aoc::Topology>& shared,
    const aoc::AttributeSet& attributes) override
  {
    // The writers' meshes are built once per topology (MeshCache), so an equal one passed anew
    // keeps the one held.
    if (!this->Topology || (this->Topology != shared && *this->Topology != *shared))
    {
      this->Topology = shared;
    }
    const aoc::Topology& topology = *this->Topology;
    char name[64];
    std::snprintf(name,
      sizeof(name),
      topology.Kind == aoc::MeshKind::UnstructuredGrid ? "_%06zu.vtu" : "_%06zu.vtp",
      this->Entries.size());
    const std::string file = this->Stem + name;
    FrameJob job{ this->Entries.size(),
      (fs::path(this->TemporaryFolder->Path()) / file).string(),
      positions,
      this->Topology,
      attributes };
    this->Entries.emplace_back(time, file);
    if (this->Writers.empty())
    {
      WriteMeshFile(job, this->InlineMesh);
      return;
    }
    std::unique_lock<std::mutex> lock(this->Guard);
    this->Changed.wait(
      lock, [this] { return this->Queue.size() < this->Capacity || !this->FirstError.empty(); });
    if (!this->FirstError.empty())
    {
      throw std::runtime_error(this->FirstError);
    }
    this->Queue.push_back(std::move(job));
    this->Changed.notify_all();
  }

  void Commit() override
  {
    this->StopWriters("");
    if (!this->FirstError.empty())
    {
      throw std::runtime_error(this->FirstError);
    }
    std::vector<PvdEntry> entries;
    for (const auto& entry : this->Entries)
    {
      entries.push_back(
        { entry.first, this->Folder.filename().string() + "/" + entry.second, "0" });
    }
    const std::string collection = PvdCollectionText(entries);
    TemporaryOutput temporaryCollection(this->TargetPath, TemporaryOutput::Kind::File);
    WriteAll(temporaryCollection.Descriptor(),
      collection.data(),
      collection.size(),
      temporaryCollection.Path());
    temporaryCollection.Close();
    std::error_code error;
    fs::remove_all(this->Folder, error);
    this->TemporaryFolder->MoveOnto(this->Folder.string());
    temporaryCollection.MoveOnto(this->TargetPath);
  }

private:
  std::string TargetPath;
  fs::path Folder;
  std::string Stem;
  std::unique_ptr<TemporaryOutput> TemporaryFolder;
  std::vector<std::pair<double, std::string>> Entries;
  std::shared_ptr<const aoc::Topology> Topology;
  FrameMesh InlineMesh;

  std::mutex Guard;
  std::condition_variable Changed;
  std::deque<FrameJob> Queue;
  std::size_t Capacity = 0;
  bool Stopping = false;
  std::string FirstError;
  std::vector<std::thread> Writers;

  void WriteJobs()
  {
    FrameMesh mesh;
    std::unique_lock<std::mutex> lock(this->Guard);
    for (;;)
    {
      this->Changed.wait(lock, [this] { return !this->Queue.empty() || this->Stopping; });
      if (this->Queue.empty())
      {
        return;
      }
      FrameJob job = std::move(this->Queue.front());
      this->Queue.pop_front();
      this->Changed.notify_all();
      if (!this->FirstError.empty() || OutputAbandoned())
      {
        continue; // the output is lost anyway: drain the queue
      }
      lock.unlock();
      std::string error;
      try
      {
        WriteMeshFile(job, mesh);
      }
      catch (const std::exception& failure)
      {
        error = this->TargetPath + ": frame " + std::to_string(job.Index) + ": " + failure.what();
      }
      lock.lock();
      if (!error.empty() && this->FirstError.empty())
      {
        this->FirstError = error;
        this->Changed.notify_all();
      }
    }
  }

  /// Lets the writers finish the queue (or drop it, with a `reason`) and joins them.
  void StopWriters(const std::string& reason)
  {
    {
      std::lock_guard<std::mutex> lock(this->Guard);
      this->Stopping = true;
      if (!reason.empty() && this->FirstError.empty())
      {
        this->FirstError = reason;
      }
      this->Changed.notify_all();
    }
    for (std::thread& writer : this->Writers)
    {
      writer.join();
    }
    this->Writers.clear();
  }
};
} // namespace

std::unique_ptr<FrameSink> CreatePvdSink(const std::string& path,
  std::size_t numberOfFrames,
  const SinkOptions& options)
{
  RemoveStaleTemporaries(path);
  RemoveStaleTemporaries(fs::path(path).replace_extension().string());
  return std::make_unique<PvdFrameSink>(path, numberOfFrames, options);
}

} // namespace aoctree::vtkio
