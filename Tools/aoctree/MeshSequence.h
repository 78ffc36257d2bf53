// Sequences of meshes read or written one frame at a time: .npz arrays, .pvd collections and
// numbered series of VTK-readable files. Nothing here holds more than one frame.
#ifndef MeshSequence_h
#define MeshSequence_h

#include "AffineOctreeCodec.h"

#include <cstddef>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace aoctree
{

struct MeshFrame
{
  double Time = 0.0;
  /// NumberOfPoints x,y,z triples.
  std::vector<float> Positions;
  /// Shared with the encoder, which keeps the current topology: never changed in place (a source
  /// whose connectivity changes gives the frame a new one).
  std::shared_ptr<const aoc::Topology> Topology = std::make_shared<const aoc::Topology>();
  /// The point, cell and field arrays of the frame, in the order of the input.
  aoc::AttributeSet Attributes;
};

struct SourceOptions
{
  /// Names of arrays to leave out (with a warning) rather than fail on.
  std::set<std::string> DroppedArrays;
};

class FrameSource
{
public:
  virtual ~FrameSource() = default;
  virtual std::size_t NumberOfFrames() const = 0;
  /// Fills `frame` with the next frame; `frame` is reused between calls, so a source whose
  /// connectivity never changes may leave the topology as the previous call set it.
  virtual void ReadFrame(MeshFrame& frame) = 0;
  /// What to call frame `index` in messages (its file name, for series).
  virtual std::string FrameName(std::size_t index) const;
};

/// Chooses the reader from INPUT: a .npz, a .pvd, a printf pattern ("mesh_%04d.vtp"), a folder
/// or a quoted glob of numbered .vtp/.vtu/.vtk/.obj/.ply files. Throws std::runtime_error saying
/// why INPUT cannot be read, or naming an array of a type the codec cannot take.
std::unique_ptr<FrameSource> OpenFrameSource(const std::string& input,
  const SourceOptions& options);

/// The distinct `part` attributes of a .pvd collection's data sets, in order of appearance (a
/// data set without one is part "0"); empty if INPUT is not a .pvd. A multi-part collection (the
/// parts a parallel run wrote) holds one mesh series per part.
std::vector<std::string> PvdParts(const std::string& input);
/// One DataSet of a .pvd collection; a data set without a `part` attribute is part "0".
struct PvdEntry
{
  double Time;
  std::string File;
  std::string Part;
};
/// Every DataSet of a .pvd collection in the order listed, with file paths resolved against its
/// folder. Throws std::runtime_error if PATH is not a .pvd collection or lists no data set.
std::vector<PvdEntry> ReadPvd(const std::string& path);
/// The text of a .pvd collection listing `entries` (their File as written, relative to it).
std::string PvdCollectionText(const std::vector<PvdEntry>& entries);
/// The series of one part of a .pvd collection.
std::unique_ptr<FrameSource> OpenPvdPart(const std::string& path,
  const std::string& part,
  const SourceOptions& options);

/// Writes a sequence to temporaries (OutputFiles.h) and moves them onto the target only in
/// Commit(); a sink destroyed without Commit() removes everything it wrote.
class FrameSink
{
public:
  virtual ~FrameSink() = default;
  /// `topology` is kept rather than copied: it must not change once passed (a new connectivity
  /// comes as a new one, as FrameDecoder::SharedTopology gives it).
  virtual void WriteFrame(double time,
    const std::vector<float>& positions,
    const std::shared_ptr<const aoc::Topology>& topology,
    const aoc::AttributeSet& attributes) = 0;
  virtual void Commit() = 0;
};

struct SinkOptions
{
  /// Threads writing .vtp files, 0 = all hardware threads (CodecParameters::Threads' meaning).
  int Threads = 0;
  /// Deflated .npz members (numpy.savez_compressed) instead of stored ones (numpy.savez).
  bool Compress = false;
};

/// OUTPUT ending in .npz (positions [F,V,3], faces [T,3] (empty [0,3] when the mesh has no
/// triangles), VTK-style arrays for the other cells, point_/cell_/field_<name> arrays, times [F])
/// or .pvd (a sibling folder of .vtp files, or .vtu for unstructured grids). `numberOfFrames` is
/// the number of frames that will be written.
std::unique_ptr<FrameSink> CreateFrameSink(const std::string& output,
  std::size_t numberOfFrames,
  const SinkOptions& options);

/// The paths that writing OUTPUT creates or replaces (the .pvd's folder too).
std::vector<std::string> OutputPaths(const std::string& output);

/// Lower-cased extension including the dot ("" if none).
std::string ExtensionOf(const std::string& path);

/// Prints "aoctree: warning: <message>" on stderr.
void Warn(const std::string& message);

// The formats behind the two factories. The VTK ones (OpenVtkSource, CreatePvdSink, and
// ReadPvd, OpenPvdPart above) load the VTK formats module (VtkFormats.h) on their first call.
std::unique_ptr<FrameSource> OpenNpzSource(const std::string& path, const SourceOptions& options);
std::unique_ptr<FrameSource> OpenVtkSource(const std::string& input, const SourceOptions& options);
std::unique_ptr<FrameSink> CreateNpzSink(const std::string& path,
  std::size_t numberOfFrames,
  const SinkOptions& options);
std::unique_ptr<FrameSink> CreatePvdSink(const std::string& path,
  std::size_t numberOfFrames,
  const SinkOptions& options);

} // namespace aoctree

#endif
