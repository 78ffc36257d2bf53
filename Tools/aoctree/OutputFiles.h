// Where decoded outputs are written before they are complete: temporaries beside the target,
// created with the permissions an ordinary file write gets under the user's umask, removed on
// every failure the process sees (exceptions, SIGINT, SIGTERM, SIGHUP), and removed by the next
// run when a killed process (SIGKILL, a crash) could not.
//
// A temporary is named "<target>.part-<pid>.<host>-XXXXXX". It is stale when <host> is this
// machine and no process <pid> exists on it; temporaries of other machines (shared file
// systems) and of live processes are left alone.
#ifndef OutputFiles_h
#define OutputFiles_h

#include <cstddef>
#include <streambuf>
#include <string>
#include <vector>

namespace aoctree
{

class TemporaryOutput
{
public:
  enum class Kind
  {
    File,
    Folder
  };
  /// Creates the temporary for `target` (a file opened for writing, or an empty folder).
  TemporaryOutput(const std::string& target, Kind kind);
  /// Removes the temporary (and a folder's contents) unless it was moved into place.
  ~TemporaryOutput();
  TemporaryOutput(const TemporaryOutput&) = delete;
  TemporaryOutput& operator=(const TemporaryOutput&) = delete;

  const std::string& Path() const { return this->TemporaryPath; }
  /// The open descriptor of a File temporary (-1 once closed).
  int Descriptor() const { return this->FileDescriptor; }
  /// Closes a File temporary, reporting the reason of a failed close.
  void Close();
  /// Renames the (closed) temporary onto `target`, which it replaces.
  void MoveOnto(const std::string& target);

private:
  std::string TemporaryPath;
  Kind Type;
  int FileDescriptor = -1;
  int Slot = -1;
  bool Moved = false;
};

/// Removes the stale temporaries of `target` (see above), warning for each one.
void RemoveStaleTemporaries(const std::string& target);

/// Writes all `size` bytes to `descriptor`; throws "<path>: cannot write: <the system's reason>"
/// ("No space left on device") on failure.
void WriteAll(int descriptor, const void* data, std::size_t size, const std::string& path);

/// Writes a new file `path` (permissions from the umask) holding `size` bytes; throws as WriteAll.
void WriteNewFile(const std::string& path, const void* data, std::size_t size);

/// A seekable std::streambuf onto a new file (permissions from the umask) that keeps the system's
/// reason for the first failed write, for libraries that write through a std::ostream.
class NewFileBuffer : public std::streambuf
{
public:
  /// Creates `path`; throws with the system's reason if it cannot.
  explicit NewFileBuffer(const std::string& path);
  ~NewFileBuffer() override;
  NewFileBuffer(const NewFileBuffer&) = delete;
  NewFileBuffer& operator=(const NewFileBuffer&) = delete;

  /// Flushes and closes; throws "<path>: cannot write: <reason>" if anything failed.
  void Finish();
  /// The errno of the first failure, 0 if none.
  int Failure() const { return this->Error; }

protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* data, std::streamsize size) override;
  int sync() override;
  pos_type seekoff(off_type offset,
    std::ios_base::seekdir direction,
    std::ios_base::openmode) override;
  pos_type seekpos(pos_type position, std::ios_base::openmode) override;

private:
  std::string Path;
  int Descriptor = -1;
  int Error = 0;
  std::vector<char> Buffer;
  bool Flush();
  bool Put(const char* data, std::size_t size);
};

/// True once a termination signal is being handled: stop creating files.
bool OutputAbandoned();

} // namespace aoctree

#endif
