// Streaming access to NumPy .npz archives (zip files of .npy arrays) through libarchive, so that
// a sequence of any length is read or written one frame at a time. libarchive reads stored and
// deflated members, ZIP64 and data descriptors, and checks every member's CRC; it writes ZIP64
// records exactly when the archive needs them.
#ifndef NpzArchive_h
#define NpzArchive_h

#include "NpyArray.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct archive;

namespace aoctree
{

/// Reads the arrays of a .npz one at a time. Memory use is libarchive's read and inflate buffers.
class NpzReader
{
public:
  explicit NpzReader(const std::string& path);
  ~NpzReader();
  NpzReader(const NpzReader&) = delete;
  NpzReader& operator=(const NpzReader&) = delete;

  /// Array names, without the ".npy" suffix, in archive order.
  std::vector<std::string> ArrayNames() const;
  bool HasArray(const std::string& name) const;

  /// Positions the reader at the start of the named array's data (again, if it was open before)
  /// and returns its header.
  NpyHeader OpenArray(const std::string& name);
  /// Reads exactly `size` bytes of the open array's data; throws if the member ends early or is
  /// corrupt. The member's CRC is checked when the last byte has been read.
  void Read(void* buffer, std::size_t size);

  /// Reads a whole (small) array converted to the requested element type, in C order.
  std::vector<std::int64_t> ReadIntegerArray(const std::string& name, NpyHeader* header = nullptr);
  std::vector<double> ReadFloatArray(const std::string& name, NpyHeader* header = nullptr);

  const std::string& Path() const { return this->FilePath; }

private:
  struct ArchiveCloser
  {
    void operator()(archive* handle) const;
  };
  std::string FilePath;
  std::vector<std::string> Members;
  std::unique_ptr<archive, ArchiveCloser> Current;
  std::string CurrentMember;
  std::uint64_t Remaining = 0;

  std::unique_ptr<archive, ArchiveCloser> OpenHandle() const;
  void ReadMember(void* buffer, std::size_t size, const char* what);
  template<typename Target>
  std::vector<Target> ReadArray(const std::string& name, NpyHeader* header);
};

/// Writes a .npz to an open file descriptor, streaming each array's data; members are stored
/// (numpy.savez) or deflated (numpy.savez_compressed).
class NpzWriter
{
public:
  /// `path` names the file in messages; the caller owns `descriptor` and its name.
  NpzWriter(int descriptor, const std::string& path, bool compress);
  ~NpzWriter();
  NpzWriter(const NpzWriter&) = delete;
  NpzWriter& operator=(const NpzWriter&) = delete;

  void BeginArray(const std::string& name, const NpyHeader& header);
  void Write(const void* data, std::size_t size);
  void EndArray();
  /// Convenience for small arrays written in one go.
  void WriteArray(const std::string& name, const NpyHeader& header, const void* data);
  /// Writes the central directory; throws on any I/O failure with its reason.
  void Close();

private:
  std::string FilePath;
  archive* Handle = nullptr;
  std::string CurrentMember;
  std::uint64_t Remaining = 0;
  bool InArray = false;
  [[noreturn]] void Fail(const std::string& what) const;
};

} // namespace aoctree

#endif
