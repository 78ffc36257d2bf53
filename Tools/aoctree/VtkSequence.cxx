// Mesh sequences read through VTK IO: .pvd collections and numbered series of
// .vtp/.vtu/.vtk/.obj/.ply, converted to the codec's points, cells and arrays by the AffineOctree
// module's own conversions (the filters' and this tool's data are the same).
#include "MeshSequence.h"
#include "VtkFormats.h"
#include "VtkMessages.h"
#include "vtkAffineOctreeArrays.h"
#include "vtkAffineOctreeData.h"

#include <vtkAlgorithm.h>
#include <vtkCellData.h>
#include <vtkDataSetReader.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPolyDataReader.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <glob.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;

namespace aoctree::vtkio
{
namespace
{
bool IsMeshExtension(const std::string& extension)
{
  return extension == ".vtp" || extension == ".vtu" || extension == ".vtk" || extension == ".obj" ||
    extension == ".ply";
}

/// The legacy reader for the kinds of data set the codec takes (a legacy file of structured
/// points or a rectilinear grid has no points of its own to move).
vtkSmartPointer<vtkAlgorithm> LegacyReader(const std::string& path)
{
  vtkNew<vtkDataSetReader> probe;
  probe->SetFileName(path.c_str());
  if (probe->IsFilePolyData())
  {
    auto reader = vtkSmartPointer<vtkPolyDataReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (probe->IsFileUnstructuredGrid())
  {
    auto reader = vtkSmartPointer<vtkUnstructuredGridReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  throw std::runtime_error(path +
    ": neither polygonal data nor an unstructured grid (the codec takes vtkPolyData and "
    "vtkUnstructuredGrid meshes)");
}

vtkSmartPointer<vtkPointSet> ReadMeshFile(const std::string& path)
{
  TakeVtkError();
  std::error_code error;
  if (!fs::is_regular_file(path, error))
  {
    throw std::runtime_error(path + ": cannot open: no such file");
  }
  const std::string extension = ExtensionOf(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".vtp")
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    xml->SetFileName(path.c_str());
    reader = xml;
  }
  else if (extension == ".vtu")
  {
    auto xml = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    xml->SetFileName(path.c_str());
    reader = xml;
  }
  else if (extension == ".vtk")
  {
    reader = LegacyReader(path);
  }
  else if (extension == ".obj")
  {
    auto obj = vtkSmartPointer<vtkOBJReader>::New();
    obj->SetFileName(path.c_str());
    reader = obj;
  }
  else if (extension == ".ply")
  {
    auto ply = vtkSmartPointer<vtkPLYReader>::New();
    ply->SetFileName(path.c_str());
    reader = ply;
  }
  else
  {
    throw std::runtime_error(path + ": unsupported mesh extension '" + extension +
      "' (the codec takes .vtp, .vtu, .vtk polydata or unstructured grids, .obj, .ply, or "
      ".pvd/.npz)");
  }
  reader->Update();
  vtkPointSet* output = vtkPointSet::SafeDownCast(reader->GetOutputDataObject(0));
  ThrowIfVtkFailed(path, output != nullptr, "cannot read as a mesh");
  if (output->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error(path + ": empty mesh (no points)");
  }
  return output;
}

/// Removes the arrays named in `dropped` from every attribute of `mesh`, returning what it
/// removed ("point array 'p'").
std::vector<std::string> RemoveArrays(vtkPointSet* mesh, const std::set<std::string>& dropped)
{
  std::vector<std::string> removed;
  auto remove = [&](vtkFieldData* data, const char* where)
  {
    for (const std::string& name : dropped)
    {
      if (data && data->GetAbstractArray(name.c_str()))
      {
        data->RemoveArray(name.c_str());
        removed.push_back(std::string(where) + " '" + name + "'");
      }
    }
  };
  remove(mesh->GetPointData(), "point array");
  remove(mesh->GetCellData(), "cell array");
  remove(mesh->GetFieldData(), "field array");
  return removed;
}

class FileSeriesSource : public FrameSource
{
public:
  FileSeriesSource(std::vector<std::string> files,
    std::vector<double> times,
    const SourceOptions& options)
    : Files(std::move(files))
    , Times(std::move(times))
    , Options(options)
  {
    if (this->Files.empty())
    {
      throw std::runtime_error("empty input: no frames");
    }
  }

  std::size_t NumberOfFrames() const override { return this->Files.size(); }
  std::string FrameName(std::size_t index) const override
  {
    return "frame " + std::to_string(index) + " (" + this->Files.at(index) + ")";
  }

  void ReadFrame(MeshFrame& frame) override
  {
    const std::string& path = this->Files.at(this->Next);
    vtkSmartPointer<vtkPointSet> mesh = ReadMeshFile(path);
    for (const std::string& name : RemoveArrays(mesh, this->Options.DroppedArrays))
    {
      if (this->Dropped.insert(name).second)
      {
        Warn(path + ": " + name + " is dropped (--drop-array)");
      }
    }
    try
    {
      std::vector<float> converted;
      const float* points = vtkAffineOctreeData::PointCoordinates(mesh, converted);
      frame.Positions.assign(points, points + 3 * mesh->GetNumberOfPoints());
      frame.Topology =
        std::make_shared<const aoc::Topology>(vtkAffineOctreeData::ExtractTopology(mesh));
      frame.Attributes = vtkAffineOctreeArrays::ExtractAttributes(mesh, nullptr, nullptr, nullptr);
    }
    catch (const aoc::CodecError& error)
    {
      throw std::runtime_error(
        path + ": " + error.what() + " (--drop-array NAME encodes without the array NAME)");
    }
    frame.Time = this->Times.empty() ? static_cast<double>(this->Next) : this->Times[this->Next];
    ++this->Next;
  }

private:
  std::vector<std::string> Files;
  std::vector<double> Times;
  SourceOptions Options;
  std::set<std::string> Dropped;
  std::size_t Next = 0;
};

} // namespace

std::vector<PvdEntry> ReadPvd(const std::string& path)
{
  std::error_code error;
  if (!fs::is_regular_file(path, error))
  {
    throw std::runtime_error(path + ": cannot open: no such file");
  }
  TakeVtkError();
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  const int parsed = parser->Parse();
  ThrowIfVtkFailed(path, parsed != 0, "not a valid .pvd (XML parse failed)");
  vtkXMLDataElement* root = parser->GetRootElement();
  const char* type = root ? root->GetAttribute("type") : nullptr;
  vtkXMLDataElement* collection = root ? root->FindNestedElementWithName("Collection") : nullptr;
  if (!root || std::string(root->GetName()) != "VTKFile" || !type ||
    std::string(type) != "Collection" || !collection)
  {
    throw std::runtime_error(path + ": not a .pvd collection (no VTKFile type=\"Collection\")");
  }
  std::vector<PvdEntry> entries;
  const fs::path folder = fs::path(path).parent_path();
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* dataSet = collection->GetNestedElement(i);
    if (std::string(dataSet->GetName()) != "DataSet")
    {
      continue;
    }
    const char* file = dataSet->GetAttribute("file");
    if (!file)
    {
      throw std::runtime_error(path + ": DataSet " + std::to_string(i) + " has no file attribute");
    }
    const char* part = dataSet->GetAttribute("part");
    double time = static_cast<double>(entries.size());
    dataSet->GetScalarAttribute("timestep", time);
    const fs::path relative(file);
    entries.push_back({ time,
      relative.is_absolute() ? relative.string() : (folder / relative).string(),
      part ? part : "0" });
  }
  if (entries.empty())
  {
    throw std::runtime_error(path + ": empty input: the collection lists no data sets");
  }
  return entries;
}

namespace
{

/// The series of one part of a .pvd collection, in time order.
std::unique_ptr<FrameSource> OpenPvd(const std::string& path,
  const std::string* part,
  const SourceOptions& options)
{
  std::vector<PvdEntry> entries = ReadPvd(path);
  const bool multiPart = std::any_of(entries.begin(),
    entries.end(),
    [&](const PvdEntry& entry) { return entry.Part != entries.front().Part; });
  if (!part && multiPart)
  {
    throw std::runtime_error(path + ": a multi-part collection is one mesh series per part " +
      "(encode it to a piece index)");
  }
  std::stable_sort(entries.begin(),
    entries.end(),
    [](const PvdEntry& a, const PvdEntry& b) { return a.Time < b.Time; });
  std::vector<std::string> files;
  std::vector<double> times;
  for (const PvdEntry& entry : entries)
  {
    if (!part || entry.Part == *part)
    {
      files.push_back(entry.File);
      times.push_back(entry.Time);
    }
  }
  if (files.empty())
  {
    throw std::runtime_error(path + ": no data set of part " + (part ? *part : "0"));
  }
  return std::make_unique<FileSeriesSource>(std::move(files), std::move(times), options);
}

/// Orders numbered files by the last number in their names ("mesh_10" after "mesh_9").
std::vector<std::string> SortNumbered(std::vector<std::string> files, const std::string& input)
{
  static const std::regex lastNumber("([0-9]+)[^0-9]*$");
  std::vector<std::pair<unsigned long long, std::string>> numbered;
  for (const std::string& file : files)
  {
    const std::string name = fs::path(file).filename().string();
    std::smatch match;
    if (!std::regex_search(name, match, lastNumber))
    {
      throw std::runtime_error(input + ": " + name + " has no frame number in its name");
    }
    numbered.emplace_back(std::stoull(match[1].str()), file);
  }
  std::sort(numbered.begin(), numbered.end());
  std::vector<std::string> sorted;
  std::string extension;
  for (const auto& entry : numbered)
  {
    if (!sorted.empty() && ExtensionOf(entry.second) != extension)
    {
      throw std::runtime_error(
        input + ": mixes " + extension + " and " + ExtensionOf(entry.second) + " files");
    }
    extension = ExtensionOf(entry.second);
    sorted.push_back(entry.second);
  }
  return sorted;
}

std::vector<std::string> ExpandPattern(const std::string& pattern)
{
  // A printf pattern with one integer conversion ("mesh_%04d.vtp"); numbering may start at 0 or 1.
  std::vector<std::string> files;
  char name[4096];
  auto format = [&](long index)
  {
    std::snprintf(name, sizeof(name), pattern.c_str(), index);
    return std::string(name);
  };
  std::error_code error;
  int first = 0;
  while (first <= 1 && !fs::exists(format(first), error))
  {
    ++first;
  }
  for (int index = first; fs::exists(format(index), error); ++index)
  {
    files.push_back(format(index));
  }
  return files;
}
} // namespace

std::unique_ptr<FrameSource> OpenPvdPart(const std::string& path,
  const std::string& part,
  const SourceOptions& options)
{
  return OpenPvd(path, &part, options);
}

std::unique_ptr<FrameSource> OpenVtkSource(const std::string& input, const SourceOptions& options)
{
  const std::string extension = ExtensionOf(input);
  if (extension == ".pvd")
  {
    return OpenPvd(input, nullptr, options);
  }
  std::vector<std::string> files;
  std::error_code error;
  if (input.find('%') != std::string::npos)
  {
    if (std::count(input.begin(), input.end(), '%') != 1 ||
      !std::regex_search(input, std::regex("%0?[0-9]*d")))
    {
      throw std::runtime_error(
        input + ": a series pattern needs exactly one %d conversion (e.g. mesh_%04d.vtp)");
    }
    files = ExpandPattern(input);
    if (files.empty())
    {
      throw std::runtime_error(
        input + ": no file matches the pattern (tried numbering from 0 and 1)");
    }
  }
  else if (fs::is_directory(input, error))
  {
    for (const fs::directory_entry& entry : fs::directory_iterator(input, error))
    {
      if (entry.is_regular_file() && IsMeshExtension(ExtensionOf(entry.path().string())))
      {
        files.push_back(entry.path().string());
      }
    }
    if (files.empty())
    {
      throw std::runtime_error(
        input + ": empty input: the folder holds no .vtp/.vtu/.vtk/.obj/.ply files");
    }
    files = SortNumbered(files, input);
  }
  else if (input.find_first_of("*?[") != std::string::npos)
  {
    glob_t matches{};
    if (glob(input.c_str(), 0, nullptr, &matches) == 0)
    {
      files.assign(matches.gl_pathv, matches.gl_pathv + matches.gl_pathc);
    }
    globfree(&matches);
    if (files.empty())
    {
      throw std::runtime_error(input + ": no file matches the pattern");
    }
    files = SortNumbered(files, input);
  }
  else if (!fs::exists(input, error))
  {
    throw std::runtime_error(input + ": cannot open: no such file or directory");
  }
  else if (IsMeshExtension(extension))
  {
    files.push_back(input);
  }
  else
  {
    throw std::runtime_error(input + ": unsupported input extension '" + extension +
      "' (use .npz, .pvd, a numbered series of .vtp/.vtu/.vtk/.obj/.ply, or a folder of them)");
  }
  return std::make_unique<FileSeriesSource>(std::move(files), std::vector<double>{}, options);
}

} // namespace aoctree::vtkio
