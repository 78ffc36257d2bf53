// The point, cell and field arrays of a .npz sequence: point_<name> / cell_<name> /
// field_<name> members of shape [frames, tuples] or [frames, tuples, components], read and
// written a frame at a time as the codec core's DataArrays.
#ifndef NpzAttributes_h
#define NpzAttributes_h

#include "DataArrays.h"
#include "NpzArchive.h"
#include "NpzFrameStream.h"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace aoctree
{

/// "point_" + name, "cell_" + name or "field_" + name.
std::string NpzArrayKey(aoc::ArrayLocation location, const std::string& name);
/// True (setting `location` and `name`) if `key` is an array key as NpzArrayKey makes them.
bool ParseNpzArrayKey(const std::string& key, aoc::ArrayLocation& location, std::string& name);

/// Reads every array key of a .npz but those named in `dropped`, frame by frame.
class NpzAttributeReader
{
public:
  /// Throws std::runtime_error naming the key of an array whose type the codec cannot take (pass
  /// its name to `dropped`), or whose shape is not [frames, ...].
  NpzAttributeReader(NpzReader& reader, const std::set<std::string>& dropped);

  /// Checks the frame and tuple counts against the mesh's; throws naming the key.
  void CheckCounts(std::size_t frames, std::uint64_t points, std::uint64_t cells) const;
  /// Fills `attributes` with frame `f` of every array (reusing its buffers).
  void ReadFrame(std::size_t f, aoc::AttributeSet& attributes);
  bool Empty() const { return this->Arrays.empty(); }
  /// Names of the dropped arrays that the file holds.
  const std::vector<std::string>& DroppedKeys() const { return this->Dropped; }

private:
  struct Member
  {
    std::string Key;
    aoc::DataArray Layout; // no values
    std::unique_ptr<NpzFrameStream> Stream;
  };
  std::string Path;
  std::vector<Member> Arrays;
  std::vector<std::string> Dropped;
};

/// Collects the arrays of each frame in temporary files (the .npz holds each array as one
/// member, after all frames are known) and writes them into the archive at the end.
class NpzAttributeWriter
{
public:
  explicit NpzAttributeWriter(std::string path);
  ~NpzAttributeWriter();
  NpzAttributeWriter(const NpzAttributeWriter&) = delete;
  NpzAttributeWriter& operator=(const NpzAttributeWriter&) = delete;

  /// Frame `f` of every array; the first frame sets the layout, later frames must keep it.
  /// Throws std::runtime_error for arrays .npz cannot hold (strings, changing layouts).
  void WriteFrame(std::size_t f, const aoc::AttributeSet& attributes);
  /// Writes one member per array, of shape [frames, tuples(, components)].
  void WriteMembers(NpzWriter& writer, std::uint64_t frames);

private:
  struct Spool
  {
    aoc::DataArray Layout;
    std::FILE* File = nullptr;
  };
  std::string Path;
  std::vector<Spool> Spools;
};

} // namespace aoctree

#endif
