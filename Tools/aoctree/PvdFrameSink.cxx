// .pvd output: a collection file plus a folder of .vtp files, one per frame, written by a pool of
// threads while the decoder produces the next frames.
//
// Writer settings: appended raw binary, no compressor, 32-bit cell arrays while the ids fit.
// Measured on a 1M-vertex, 2M-triangle frame (Debian's VTK 9.2): raw 0.45 s and 44 MB, zlib
// 0.8 s and 39 MB, LZ4 3.0 to 6.6 s and 17 MB. The .vtp series is the uncompressed working
// form; the .aoc is the compressed one. Every VTK/ParaView version reads raw appended data.
#include "MeshSequence.h"
#include "OutputFiles.h"
#include "VtkMessages.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace fs = std::filesystem;

namespace aoctree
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

/// The VTK cell arrays of one topology, kept by a writer thread while frames share it.
struct CellArrays
{
  // Held, so that its address cannot be reused by the next topology while it is cached.
  std::shared_ptr<const aoc::Topology> Source;
  vtkSmartPointer<vtkCellArray> Verts, Lines, Polys, Strips;

  void Update(const std::shared_ptr<const aoc::Topology>& source)
  {
    if (this->Source == source)
    {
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
    this->Verts = make(topology.Verts);
    this->Lines = make(topology.Lines);
    this->Polys = make(topology.Polys);
    this->Strips = make(topology.Strips);
    this->Source = source;
  }
};

/// One frame as it waits for a writer thread: its own copy of the points, a shared topology.
struct FrameJob
{
  std::size_t Index = 0;
  std::string Path;
  std::vector<float> Positions;
  std::shared_ptr<const aoc::Topology> Topology;
};

void WriteVtp(FrameJob& job, CellArrays& cells)
{
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  // The job owns the points until the writer is done: no copy.
  coordinates->SetArray(job.Positions.data(), static_cast<vtkIdType>(job.Positions.size()), 1);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  cells.Update(job.Topology);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetVerts(cells.Verts);
  mesh->SetLines(cells.Lines);
  mesh->SetPolys(cells.Polys);
  mesh->SetStrips(cells.Strips);

  // VTK writes into memory and this tool writes the file, so that a failed write reports the
  // system's reason rather than a fragment of VTK's message.
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->WriteToOutputStringOn();
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToNone();
  writer->SetHeaderTypeToUInt64();
  ThrowIfVtkFailed(job.Path, writer->Write() == 1, "cannot convert the frame to .vtp");
  const std::string bytes = writer->GetOutputString();
  WriteNewFile(job.Path, bytes.data(), bytes.size());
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
    const aoc::Topology& topology) override
  {
    if (!this->Topology || *this->Topology != topology)
    {
      this->Topology = std::make_shared<const aoc::Topology>(topology);
    }
    char name[64];
    std::snprintf(name, sizeof(name), "_%06zu.vtp", this->Entries.size());
    const std::string file = this->Stem + name;
    FrameJob job{ this->Entries.size(),
      (fs::path(this->TemporaryFolder->Path()) / file).string(),
      positions,
      this->Topology };
    this->Entries.emplace_back(time, file);
    if (this->Writers.empty())
    {
      WriteVtp(job, this->InlineCells);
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
    std::string collection = "<?xml version=\"1.0\"?>\n"
                             "<VTKFile type=\"Collection\" version=\"0.1\" "
                             "byte_order=\"LittleEndian\">\n  <Collection>\n";
    char time[64];
    for (const auto& entry : this->Entries)
    {
      std::snprintf(time, sizeof(time), "%.17g", entry.first);
      collection += std::string("    <DataSet timestep=\"") + time + "\" part=\"0\" file=\"" +
        this->Folder.filename().string() + "/" + entry.second + "\"/>\n";
    }
    collection += "  </Collection>\n</VTKFile>\n";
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
  CellArrays InlineCells;

  std::mutex Guard;
  std::condition_variable Changed;
  std::deque<FrameJob> Queue;
  std::size_t Capacity = 0;
  bool Stopping = false;
  std::string FirstError;
  std::vector<std::thread> Writers;

  void WriteJobs()
  {
    CellArrays cells;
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
        WriteVtp(job, cells);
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

} // namespace aoctree
