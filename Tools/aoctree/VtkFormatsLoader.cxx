// The tool's side of the VTK formats module: finding and loading aoctree-vtk.so beside the tool
// (AOCTREE_VTK_MODULE_PATH, relative to the executable's folder, as installed and as built), and
// the MeshSequence.h functions that call into it.
#include "VtkFormats.h"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

namespace aoctree
{
namespace
{
std::string ModulePath()
{
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  return (executable.parent_path() / AOCTREE_VTK_MODULE_PATH).lexically_normal().string();
}

struct LoadedModule
{
  const VtkFormats* Formats = nullptr;
  std::string Failure;
};

LoadedModule Load()
{
  LoadedModule loaded;
  const std::string path = ModulePath();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle)
  {
    const char* reason = dlerror();
    loaded.Failure = path + ", which cannot be loaded: " + (reason ? reason : "unknown reason");
    return loaded;
  }
  using Entry = const VtkFormats* (*)();
  const auto entry =
    reinterpret_cast<Entry>(dlsym(handle, AOCTREE_STRINGIFY(AOCTREE_VTK_FORMATS_ENTRY)));
  if (!entry)
  {
    loaded.Failure = path + ", which has no " AOCTREE_STRINGIFY(AOCTREE_VTK_FORMATS_ENTRY) +
      std::string(" (a module of another aoctree build)");
    return loaded;
  }
  loaded.Formats = entry();
  return loaded;
}
} // namespace

const VtkFormats& LoadVtkFormats(const std::string& path)
{
  static const LoadedModule loaded = Load();
  if (!loaded.Formats)
  {
    throw std::runtime_error(path + ": reading or writing VTK formats needs " + loaded.Failure);
  }
  return *loaded.Formats;
}

std::unique_ptr<FrameSource> OpenVtkSource(const std::string& input, const SourceOptions& options)
{
  return LoadVtkFormats(input).OpenSource(input, options);
}

std::unique_ptr<FrameSource> OpenPvdPart(const std::string& path,
  const std::string& part,
  const SourceOptions& options)
{
  return LoadVtkFormats(path).OpenPvdPart(path, part, options);
}

std::vector<PvdEntry> ReadPvd(const std::string& path)
{
  return LoadVtkFormats(path).ReadPvd(path);
}

std::unique_ptr<FrameSink> CreatePvdSink(const std::string& path,
  std::size_t numberOfFrames,
  const SinkOptions& options)
{
  return LoadVtkFormats(path).CreatePvdSink(path, numberOfFrames, options);
}

} // namespace aoctree
