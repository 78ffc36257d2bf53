#include "OutputFiles.h"

#include "MeshSequence.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace aoctree
{
namespace
{
const char* const PartMarker = ".part-";

// The registry the signal handler reads: fixed storage, no allocation, lock-free flags.
constexpr int RegistrySlots = 16;
enum SlotState : int
{
  Free = 0,
  Claimed = 1,
  Live = 2
};
struct RegisteredTemporary
{
  std::atomic<int> State{ Free };
  bool Folder = false;
  char Path[PATH_MAX] = {};
};
RegisteredTemporary Registry[RegistrySlots];
std::atomic<bool> Abandoned{ false };

// Async-signal-safe removal: only open, getdents64, unlinkat, rmdir and nanosleep.
void RemoveFolderFromSignal(const char* path)
{
  for (int attempt = 0; attempt < 50; ++attempt)
  {
    const int folder = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (folder < 0)
    {
      return;
    }
    alignas(8) char buffer[4096];
    long bytes;
    while ((bytes = ::syscall(SYS_getdents64, folder, buffer, sizeof(buffer))) > 0)
    {
      for (long at = 0; at < bytes;)
      {
        // struct linux_dirent64: ino (8), off (8), reclen (2), type (1), name.
        unsigned short length;
        std::memcpy(&length, buffer + at + 16, sizeof(length));
        const char* name = buffer + at + 19;
        if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0)
        {
          ::unlinkat(folder, name, 0);
        }
        at += length;
      }
    }
    ::close(folder);
    if (::rmdir(path) == 0 || errno != ENOTEMPTY)
    {
      return;
    }
    // A writer thread created a file after the scan; it stops creating them now, so look again.
    const timespec pause{ 0, 10 * 1000 * 1000 };
    ::nanosleep(&pause, nullptr);
  }
}

void RemoveTemporariesAndReraise(int signal)
{
  const int savedErrno = errno;
  Abandoned.store(true);
  for (RegisteredTemporary& slot : Registry)
  {
    if (slot.State.load() == Live)
    {
      if (slot.Folder)
      {
        RemoveFolderFromSignal(slot.Path);
      }
      else
      {
        ::unlink(slot.Path);
      }
    }
  }
  errno = savedErrno;
  // SA_RESETHAND restored the default action: the signal ends the process once this returns.
  ::raise(signal);
}

void InstallSignalHandlers()
{
  static const bool installed = []
  {
    struct sigaction action = {};
    action.sa_handler = RemoveTemporariesAndReraise;
    sigemptyset(&action.sa_mask);
    for (int signal : { SIGINT, SIGTERM, SIGHUP })
    {
      sigaddset(&action.sa_mask, signal);
    }
    action.sa_flags = SA_RESETHAND;
    for (int signal : { SIGINT, SIGTERM, SIGHUP })
    {
      struct sigaction previous = {};
      // A signal the caller chose to ignore (nohup) stays ignored.
      if (::sigaction(signal, nullptr, &previous) == 0 && previous.sa_handler != SIG_IGN)
      {
        ::sigaction(signal, &action, nullptr);
      }
    }
    return true;
  }();
  (void)installed;
}

int Register(const std::string& path, bool folder)
{
  InstallSignalHandlers();
  if (path.size() >= PATH_MAX)
  {
    return -1;
  }
  for (int slot = 0; slot < RegistrySlots; ++slot)
  {
    int expected = Free;
    if (Registry[slot].State.compare_exchange_strong(expected, Claimed))
    {
      Registry[slot].Folder = folder;
      std::memcpy(Registry[slot].Path, path.c_str(), path.size() + 1);
      Registry[slot].State.store(Live);
      return slot;
    }
  }
  return -1; // more live temporaries than slots: still removed on failures, not on signals
}

void Unregister(int slot)
{
  if (slot >= 0)
  {
    Registry[slot].State.store(Free);
  }
}

std::string HostName()
{
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0 || name[0] == '\0')
  {
    return "localhost";
  }
  return name;
}

std::string TemporaryPrefix(const std::string& target)
{
  return target + PartMarker + std::to_string(::getpid()) + "." + HostName() + "-";
}

std::string RandomSuffix()
{
  static const char alphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device entropy;
  std::string suffix(6, 'x');
  for (char& c : suffix)
  {
    c = alphabet[entropy() % (sizeof(alphabet) - 1)];
  }
  return suffix;
}

std::string SystemReason()
{
  return std::strerror(errno);
}

/// The pid of a stale temporary named `name` (beside `targetName`), or 0 if it is not one.
long StaleOwner(const std::string& name, const std::string& targetName)
{
  const std::string prefix = targetName + PartMarker;
  if (name.compare(0, prefix.size(), prefix) != 0)
  {
    return 0;
  }
  const std::string rest = name.substr(prefix.size());
  const std::size_t dot = rest.find('.');
  const std::size_t dash = rest.rfind('-');
  if (dot == std::string::npos || dash == std::string::npos || dash < dot ||
    rest.size() - dash - 1 != 6 || rest.find_first_not_of("0123456789") != dot || dot == 0)
  {
    return 0;
  }
  const long pid = std::strtol(rest.c_str(), nullptr, 10);
  const std::string host = rest.substr(dot + 1, dash - dot - 1);
  if (host != HostName() || pid <= 0 || pid == ::getpid())
  {
    return 0;
  }
  return (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) ? pid : 0;
}
/// 0 once all bytes are written, else the errno of the failed write.
int WriteAllOrError(int descriptor, const char* bytes, std::size_t size)
{
  for (std::size_t done = 0; done < size;)
  {
    const ssize_t written = ::write(descriptor, bytes + done, size - done);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      return written < 0 ? errno : EIO;
    }
    done += static_cast<std::size_t>(written);
  }
  return 0;
}
} // namespace

TemporaryOutput::TemporaryOutput(const std::string& target, Kind kind)
  : Type(kind)
{
  const std::string prefix = TemporaryPrefix(target);
  for (int attempt = 0; attempt < 100; ++attempt)
  {
    this->TemporaryPath = prefix + RandomSuffix();
    // Mode 0666 / 0777: the kernel applies the umask, as for any new file.
    const int result = kind == Kind::File
      ? ::open(this->TemporaryPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666)
      : ::mkdir(this->TemporaryPath.c_str(), 0777);
    if (result >= 0)
    {
      this->FileDescriptor = kind == Kind::File ? result : -1;
      this->Slot = Register(this->TemporaryPath, kind == Kind::Folder);
      return;
    }
    if (errno != EEXIST)
    {
      break;
    }
  }
  throw std::runtime_error(target + ": cannot create a temporary " +
    (kind == Kind::File ? "file" : "folder") + " beside it (" + this->TemporaryPath +
    "): " + SystemReason());
}

TemporaryOutput::~TemporaryOutput()
{
  if (this->FileDescriptor >= 0)
  {
    ::close(this->FileDescriptor);
  }
  if (!this->Moved)
  {
    std::error_code ignored;
    fs::remove_all(this->TemporaryPath, ignored);
  }
  Unregister(this->Slot);
}

void TemporaryOutput::Close()
{
  if (this->FileDescriptor >= 0)
  {
    const int descriptor = this->FileDescriptor;
    this->FileDescriptor = -1;
    if (::close(descriptor) != 0)
    {
      throw std::runtime_error(this->TemporaryPath + ": cannot write: " + SystemReason());
    }
  }
}

void TemporaryOutput::MoveOnto(const std::string& target)
{
  this->Close();
  if (std::rename(this->TemporaryPath.c_str(), target.c_str()) != 0)
  {
    throw std::runtime_error(
      target + ": cannot move the finished output into place: " + SystemReason());
  }
  this->Moved = true;
  Unregister(this->Slot);
  this->Slot = -1;
}

void RemoveStaleTemporaries(const std::string& target)
{
  const fs::path targetPath(target);
  const fs::path folder = targetPath.has_parent_path() ? targetPath.parent_path() : fs::path(".");
  const std::string targetName = targetPath.filename().string();
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error))
  {
    const std::string name = entry.path().filename().string();
    if (const long pid = StaleOwner(name, targetName))
    {
      std::error_code removal;
      fs::remove_all(entry.path(), removal);
      Warn("removed " + entry.path().string() + ", left behind by process " + std::to_string(pid) +
        " which no longer runs" + (removal ? " (failed: " + removal.message() + ")" : ""));
    }
  }
}

void WriteAll(int descriptor, const void* data, std::size_t size, const std::string& path)
{
  const int error = WriteAllOrError(descriptor, static_cast<const char*>(data), size);
  if (error)
  {
    throw std::runtime_error(path + ": cannot write: " + std::strerror(error));
  }
}

void WriteNewFile(const std::string& path, const void* data, std::size_t size)
{
  const int descriptor = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (descriptor < 0)
  {
    throw std::runtime_error(path + ": cannot create: " + SystemReason());
  }
  try
  {
    WriteAll(descriptor, data, size, path);
  }
  catch (...)
  {
    ::close(descriptor);
    throw;
  }
  if (::close(descriptor) != 0)
  {
    throw std::runtime_error(path + ": cannot write: " + SystemReason());
  }
}

NewFileBuffer::NewFileBuffer(const std::string& path)
  : Path(path)
  , Buffer(std::size_t(4) << 20)
{
  this->Descriptor = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (this->Descriptor < 0)
  {
    throw std::runtime_error(path + ": cannot create: " + SystemReason());
  }
  this->setp(this->Buffer.data(), this->Buffer.data() + this->Buffer.size());
}

NewFileBuffer::~NewFileBuffer()
{
  if (this->Descriptor >= 0)
  {
    ::close(this->Descriptor);
  }
}

bool NewFileBuffer::Put(const char* data, std::size_t size)
{
  if (!this->Error)
  {
    this->Error = WriteAllOrError(this->Descriptor, data, size);
  }
  return !this->Error;
}

bool NewFileBuffer::Flush()
{
  const std::size_t pending = static_cast<std::size_t>(this->pptr() - this->pbase());
  this->setp(this->Buffer.data(), this->Buffer.data() + this->Buffer.size());
  return this->Put(this->Buffer.data(), pending);
}

NewFileBuffer::int_type NewFileBuffer::overflow(int_type c)
{
  if (!this->Flush())
  {
    return traits_type::eof();
  }
  if (!traits_type::eq_int_type(c, traits_type::eof()))
  {
    *this->pptr() = traits_type::to_char_type(c);
    this->pbump(1);
  }
  return traits_type::not_eof(c);
}

std::streamsize NewFileBuffer::xsputn(const char* data, std::streamsize size)
{
  const std::size_t count = static_cast<std::size_t>(size);
  if (count <= static_cast<std::size_t>(this->epptr() - this->pptr()))
  {
    std::memcpy(this->pptr(), data, count);
    this->pbump(static_cast<int>(count));
    return size;
  }
  // Large blocks (the appended arrays) go straight to the file, without a copy.
  return this->Flush() && this->Put(data, count) ? size : 0;
}

int NewFileBuffer::sync()
{
  return this->Flush() ? 0 : -1;
}

NewFileBuffer::pos_type NewFileBuffer::seekoff(off_type offset,
  std::ios_base::seekdir direction,
  std::ios_base::openmode)
{
  if (!this->Flush())
  {
    return pos_type(off_type(-1));
  }
  const int whence = direction == std::ios_base::beg
    ? SEEK_SET
    : (direction == std::ios_base::cur ? SEEK_CUR : SEEK_END);
  const off_t position = ::lseek(this->Descriptor, static_cast<off_t>(offset), whence);
  if (position < 0)
  {
    this->Error = errno;
    return pos_type(off_type(-1));
  }
  return pos_type(off_type(position));
}

NewFileBuffer::pos_type NewFileBuffer::seekpos(pos_type position, std::ios_base::openmode mode)
{
  return this->seekoff(off_type(position), std::ios_base::beg, mode);
}

void NewFileBuffer::Finish()
{
  this->Flush();
  const int descriptor = this->Descriptor;
  this->Descriptor = -1;
  if (::close(descriptor) != 0 && !this->Error)
  {
    this->Error = errno;
  }
  if (this->Error)
  {
    throw std::runtime_error(this->Path + ": cannot write: " + std::strerror(this->Error));
  }
}

bool OutputAbandoned()
{
  return Abandoned.load();
}

} // namespace aoctree
