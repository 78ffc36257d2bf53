// One [frames, ...] array of a .npz read a frame at a time, in C order and native byte order,
// whatever order the file stores it in. Each stream has its own archive handle, so several
// arrays of one file are read side by side without re-inflating one another's members.
#ifndef NpzFrameStream_h
#define NpzFrameStream_h

#include "NpzArchive.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aoctree
{

class NpzFrameStream
{
public:
  /// Opens array `name` of `path`; throws std::runtime_error if it has no frame axis.
  NpzFrameStream(const std::string& path, const std::string& name);

  /// As stored; its byte order is the file's, the frames this class returns are native.
  const NpyHeader& Header() const { return this->Stored; }
  std::size_t NumberOfFrames() const { return static_cast<std::size_t>(this->Stored.Shape[0]); }
  /// Elements of one frame (the product of the extents after the first).
  std::uint64_t FrameElements() const { return this->Elements; }
  /// Header() with native (little-endian) byte order: the layout of ReadFrame's bytes.
  NpyHeader NativeHeader() const;

  /// Copies frame `f` (FrameElements() x ElementSize bytes) into `out`. Frames read in order cost
  /// one pass over the member in C order; in Fortran order, one pass per block of frames.
  void ReadFrame(std::size_t f, unsigned char* out);

private:
  NpzReader Reader;
  std::string Name;
  NpyHeader Stored;
  std::uint64_t Elements = 0;
  std::size_t Next = 0;             // C order: the frame the member is positioned at
  std::vector<unsigned char> Block; // Fortran order: frames [BlockStart, BlockStart + BlockFrames)
  std::size_t BlockStart = 0, BlockFrames = 0;

  void GatherFortranBlock(std::size_t start);
};

} // namespace aoctree

#endif
