// The VTK file formats (.pvd, .vtp, .vtu, .vtk, .obj, .ply) live in a module of their own,
// aoctree-vtk.so, which the tool loads (dlopen) only when a command names one of them: .npz and
// .aoc work maps none of VTK's libraries (about 46 MB resident). The module hands the tool a table
// of its entry points; MeshSequence.h's functions for those formats call through it.
#ifndef VtkFormats_h
#define VtkFormats_h

#include "MeshSequence.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

// The name carries the table's version: a module built from other sources than the tool is
// refused for lacking it rather than misread.
#define AOCTREE_VTK_FORMATS_ENTRY aoctree_vtk_formats_1
#define AOCTREE_STRINGIFY_NAME(name) #name
#define AOCTREE_STRINGIFY(name) AOCTREE_STRINGIFY_NAME(name)

namespace aoctree
{

struct VtkFormats
{
  std::unique_ptr<FrameSource> (
    *OpenSource)(const std::string& input, const SourceOptions& options);
  std::unique_ptr<FrameSource> (
    *OpenPvdPart)(const std::string& path, const std::string& part, const SourceOptions& options);
  std::vector<PvdEntry> (*ReadPvd)(const std::string& path);
  std::unique_ptr<FrameSink> (*CreatePvdSink)(const std::string& path,
    std::size_t numberOfFrames,
    const SinkOptions& options);
};

/// The module's implementations (VtkSequence.cxx, PvdFrameSink.cxx), in a namespace of their own:
/// the tool exports its symbols to the module, so the same names would call back into the tool.
namespace vtkio
{
std::unique_ptr<FrameSource> OpenVtkSource(const std::string& input, const SourceOptions& options);
std::unique_ptr<FrameSource> OpenPvdPart(const std::string& path,
  const std::string& part,
  const SourceOptions& options);
std::vector<PvdEntry> ReadPvd(const std::string& path);
std::unique_ptr<FrameSink> CreatePvdSink(const std::string& path,
  std::size_t numberOfFrames,
  const SinkOptions& options);
} // namespace vtkio

/// The loaded module's table (loaded on the first call, never unloaded: its sources and sinks
/// outlive any one call). Throws std::runtime_error "<path>: reading or writing VTK formats needs
/// <module>, which cannot be loaded: <reason>" naming `path`, the file that asked for it.
const VtkFormats& LoadVtkFormats(const std::string& path);

} // namespace aoctree

extern "C" const aoctree::VtkFormats* AOCTREE_VTK_FORMATS_ENTRY();

#endif
