// Mesh sequences read through VTK IO: .pvd collections and numbered series of .vtp/.vtk/.obj/.ply.
#include "MeshSequence.h"
#include "VtkMessages.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>

#include <glob.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;

namespace aoctree
{
namespace
{
bool IsMeshExtension(const std::string& extension)
{
  return extension == ".vtp" || extension == ".vtk" || extension == ".obj" || extension == ".ply";
}

vtkSmartPointer<vtkPolyData> ReadPolyDataFile(const std::string& path)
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
  else if (extension == ".vtk")
  {
    auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
    legacy->SetFileName(path.c_str());
    if (!legacy->IsFilePolyData())
    {
      throw std::runtime_error(path + ": not polygonal data (the codec takes vtkPolyData meshes)");
    }
    reader = legacy;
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
      "' (the codec takes polygonal meshes: .vtp, .vtk polydata, .obj, .ply, or .pvd/.npz)");
  }
  reader->Update();
  vtkPolyData* output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  ThrowIfVtkFailed(path, output != nullptr, "cannot read as polygonal data");
  if (output->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error(path + ": empty mesh (no points)");
  }
  return output;
}

void CopyCells(vtkCellArray* source, aoc::CellArray& target)
{
  target.Offsets.assign(1, 0);
  target.Connectivity.clear();
  if (!source)
  {
    return;
  }
  target.Offsets.reserve(source->GetNumberOfCells() + 1);
  target.Connectivity.reserve(source->GetNumberOfConnectivityIds());
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType cell = 0; cell < source->GetNumberOfCells(); ++cell)
  {
    source->GetCellAtId(cell, size, ids);
    target.Connectivity.insert(target.Connectivity.end(), ids, ids + size);
    target.Offsets.push_back(static_cast<std::int64_t>(target.Connectivity.size()));
  }
}

std::vector<std::string> ArrayNames(vtkPolyData* mesh)
{
  std::vector<std::string> names;
  auto collect = [&](vtkFieldData* data, const char* where)
  {
    for (int i = 0; data && i < data->GetNumberOfArrays(); ++i)
    {
      const char* name = data->GetArrayName(i);
      names.push_back(std::string(where) + " '" + (name ? name : "(unnamed)") + "'");
    }
  };
  collect(mesh->GetPointData(), "point array");
  collect(mesh->GetCellData(), "cell array");
  collect(mesh->GetFieldData(), "field array");
  return names;
}

class FileSeriesSource : public FrameSource
{
public:
  FileSeriesSource(std::vector<std::string> files, std::vector<double> times)
    : Files(std::move(files))
    , Times(std::move(times))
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
    vtkSmartPointer<vtkPolyData> mesh = ReadPolyDataFile(path);
    for (const std::string& name : ArrayNames(mesh))
    {
      if (this->Dropped.insert(name).second)
      {
        Warn(path + ": " + name + " is not encoded (only point coordinates are)");
      }
    }
    const vtkIdType points = mesh->GetNumberOfPoints();
    frame.Positions.resize(static_cast<std::size_t>(points) * 3);
    for (vtkIdType id = 0; id < points; ++id)
    {
      double point[3];
      mesh->GetPoint(id, point);
      std::copy(point, point + 3, frame.Positions.begin() + 3 * id);
    }
    frame.Topology.NumberOfPoints = static_cast<std::uint64_t>(points);
    CopyCells(mesh->GetVerts(), frame.Topology.Verts);
    CopyCells(mesh->GetLines(), frame.Topology.Lines);
    CopyCells(mesh->GetPolys(), frame.Topology.Polys);
    CopyCells(mesh->GetStrips(), frame.Topology.Strips);
    frame.Time = this->Times.empty() ? static_cast<double>(this->Next) : this->Times[this->Next];
    ++this->Next;
  }

private:
  std::vector<std::string> Files;
  std::vector<double> Times;
  std::set<std::string> Dropped;
  std::size_t Next = 0;
};

struct PvdEntry
{
  double Time;
  std::string File;
  std::string Part;
};

/// Every DataSet of a .pvd collection, with file paths resolved against its folder.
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

/// The series of one part of a .pvd collection, in time order.
std::unique_ptr<FrameSource> OpenPvd(const std::string& path, const std::string* part)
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
  return std::make_unique<FileSeriesSource>(std::move(files), std::move(times));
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

std::vector<std::string> PvdParts(const std::string& path)
{
  std::vector<std::string> parts;
  if (ExtensionOf(path) != ".pvd")
  {
    return parts;
  }
  for (const PvdEntry& entry : ReadPvd(path))
  {
    if (std::find(parts.begin(), parts.end(), entry.Part) == parts.end())
    {
      parts.push_back(entry.Part);
    }
  }
  return parts;
}

std::unique_ptr<FrameSource> OpenPvdPart(const std::string& path, const std::string& part)
{
  return OpenPvd(path, &part);
}

std::unique_ptr<FrameSource> OpenVtkSource(const std::string& input)
{
  const std::string extension = ExtensionOf(input);
  if (extension == ".pvd")
  {
    return OpenPvd(input, nullptr);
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
        input + ": empty input: the folder holds no .vtp/.vtk/.obj/.ply files");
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
      "' (use .npz, .pvd, a numbered series of .vtp/.vtk/.obj/.ply, or a folder of them)");
  }
  return std::make_unique<FileSeriesSource>(std::move(files), std::vector<double>{});
}

} // namespace aoctree
