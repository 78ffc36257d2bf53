#include "MeshSequence.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace aoctree
{

std::string FrameSource::FrameName(std::size_t index) const
{
  return "frame " + std::to_string(index);
}

std::string ExtensionOf(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(),
    extension.end(),
    extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

void Warn(const std::string& message)
{
  std::fprintf(stderr, "aoctree: warning: %s\n", message.c_str());
}

std::unique_ptr<FrameSource> OpenFrameSource(const std::string& input, const SourceOptions& options)
{
  if (ExtensionOf(input) == ".npz")
  {
    return OpenNpzSource(input, options);
  }
  return OpenVtkSource(input, options);
}

std::unique_ptr<FrameSink> CreateFrameSink(const std::string& output,
  std::size_t numberOfFrames,
  const SinkOptions& options)
{
  const std::string extension = ExtensionOf(output);
  if (extension == ".npz")
  {
    return CreateNpzSink(output, numberOfFrames, options);
  }
  if (extension == ".pvd")
  {
    return CreatePvdSink(output, numberOfFrames, options);
  }
  throw std::runtime_error(
    output + ": unsupported output extension '" + extension + "' (use .pvd or .npz)");
}

std::vector<std::string> OutputPaths(const std::string& output)
{
  std::vector<std::string> paths{ output };
  if (ExtensionOf(output) == ".pvd")
  {
    paths.push_back(std::filesystem::path(output).replace_extension().string());
  }
  return paths;
}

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

std::string PvdCollectionText(const std::vector<PvdEntry>& entries)
{
  std::string collection = "<?xml version=\"1.0\"?>\n"
                           "<VTKFile type=\"Collection\" version=\"0.1\" "
                           "byte_order=\"LittleEndian\">\n  <Collection>\n";
  char time[64];
  for (const PvdEntry& entry : entries)
  {
    std::snprintf(time, sizeof(time), "%.17g", entry.Time);
    collection += std::string("    <DataSet timestep=\"") + time + "\" part=\"" + entry.Part +
      "\" file=\"" + entry.File + "\"/>\n";
  }
  return collection + "  </Collection>\n</VTKFile>\n";
}

} // namespace aoctree
