#include "NpzArchive.h"

#include <archive.h>
#include <archive_entry.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace aoctree
{
namespace
{
constexpr const char* NpySuffix = ".npy";
constexpr std::size_t ReadBlockSize = 1 << 20;
// 1980-01-01 00:00 UTC, the date NumPy gives its members: archives are reproducible.
constexpr time_t MemberTime = 315532800;

/// libarchive reports format errors as EILSEQ, misuse as EINVAL and others as -1 (its private
/// ARCHIVE_ERRNO_*); any other value is the errno of a failed system call.
bool IsFormatError(archive* handle)
{
  const int error = archive_errno(handle);
  return error <= 0 || error == EILSEQ || error == EINVAL;
}

/// libarchive's reason: the system's words for an I/O error, its own for a format error.
std::string Reason(archive* handle)
{
  if (!IsFormatError(handle))
  {
    return std::strerror(archive_errno(handle));
  }
  const char* text = archive_error_string(handle);
  return text ? text : "unknown libarchive error";
}

std::string MemberName(const std::string& array)
{
  return array + NpySuffix;
}
} // namespace

void NpzReader::ArchiveCloser::operator()(archive* handle) const
{
  archive_read_free(handle);
}

std::unique_ptr<archive, NpzReader::ArchiveCloser> NpzReader::OpenHandle() const
{
  std::unique_ptr<archive, ArchiveCloser> handle(archive_read_new());
  if (!handle)
  {
    throw std::runtime_error(this->FilePath + ": cannot allocate a libarchive reader");
  }
  // The seekable zip reader trusts the central directory, as NumPy (Python's zipfile) does.
  archive_read_support_format_zip_seekable(handle.get());
  if (archive_read_open_filename(handle.get(), this->FilePath.c_str(), ReadBlockSize) != ARCHIVE_OK)
  {
    throw std::runtime_error(this->FilePath +
      (IsFormatError(handle.get()) ? ": not a zip/.npz file (" + Reason(handle.get()) + ")"
                                   : ": cannot open: " + Reason(handle.get())));
  }
  return handle;
}

NpzReader::NpzReader(const std::string& path)
  : FilePath(path)
{
  std::unique_ptr<archive, ArchiveCloser> handle = this->OpenHandle();
  archive_entry* entry = nullptr;
  int status;
  while ((status = archive_read_next_header(handle.get(), &entry)) == ARCHIVE_OK)
  {
    const char* name = archive_entry_pathname(entry);
    this->Members.emplace_back(name ? name : "");
  }
  if (status != ARCHIVE_EOF)
  {
    throw std::runtime_error(path + ": corrupt zip directory after " +
      std::to_string(this->Members.size()) + " members: " + Reason(handle.get()));
  }
}

NpzReader::~NpzReader() = default;

std::vector<std::string> NpzReader::ArrayNames() const
{
  std::vector<std::string> names;
  for (const std::string& member : this->Members)
  {
    const std::size_t suffix = std::strlen(NpySuffix);
    const bool npy =
      member.size() > suffix && member.compare(member.size() - suffix, suffix, NpySuffix) == 0;
    names.push_back(npy ? member.substr(0, member.size() - suffix) : member);
  }
  return names;
}

bool NpzReader::HasArray(const std::string& name) const
{
  return std::find(this->Members.begin(), this->Members.end(), MemberName(name)) !=
    this->Members.end();
}

NpyHeader NpzReader::OpenArray(const std::string& name)
{
  const std::string member = MemberName(name);
  if (!this->HasArray(name))
  {
    throw std::runtime_error(this->FilePath + ": no array '" + name + "'");
  }
  this->Current = this->OpenHandle();
  archive_entry* entry = nullptr;
  int status;
  while ((status = archive_read_next_header(this->Current.get(), &entry)) == ARCHIVE_OK)
  {
    const char* entryName = archive_entry_pathname(entry);
    if (entryName && member == entryName)
    {
      break;
    }
  }
  if (status != ARCHIVE_OK)
  {
    throw std::runtime_error(
      this->FilePath + ": cannot reach member " + member + ": " + Reason(this->Current.get()));
  }
  this->CurrentMember = member;
  this->Remaining = archive_entry_size_is_set(entry)
    ? static_cast<std::uint64_t>(archive_entry_size(entry))
    : UINT64_MAX;

  const std::string where = this->FilePath + ": " + member;
  unsigned char prefix[12];
  this->ReadMember(prefix, 10, "the .npy header");
  const unsigned char version = NpyMajorVersion(prefix, where);
  if (NpyPrefixSize(version) > 10)
  {
    this->ReadMember(prefix + 10, NpyPrefixSize(version) - 10, "the .npy header");
  }
  const std::size_t textLength = NpyHeaderTextLength(prefix, version);
  if (textLength > (1u << 20))
  {
    throw std::runtime_error(
      where + ": implausible .npy header length " + std::to_string(textLength));
  }
  std::string text(textLength, '\0');
  this->ReadMember(&text[0], text.size(), "the .npy header");
  const NpyHeader header = ParseNpyHeaderText(text, where);
  if (this->Remaining != UINT64_MAX && this->Remaining != header.DataBytes())
  {
    throw std::runtime_error(where + ": member holds " + std::to_string(this->Remaining) +
      " data bytes but its header announces " + std::to_string(header.DataBytes()) +
      " (truncated or inconsistent)");
  }
  this->Remaining = header.DataBytes();
  return header;
}

void NpzReader::ReadMember(void* buffer, std::size_t size, const char* what)
{
  const std::string where = this->FilePath + ": " + this->CurrentMember;
  if (!this->Current)
  {
    throw std::runtime_error(this->FilePath + ": read with no open array");
  }
  if (size > this->Remaining)
  {
    throw std::runtime_error(where + ": read past the end of the member");
  }
  unsigned char* out = static_cast<unsigned char*>(buffer);
  for (std::size_t done = 0; done < size;)
  {
    const la_ssize_t got = archive_read_data(this->Current.get(), out + done, size - done);
    if (got < 0)
    {
      throw std::runtime_error(
        where + ": corrupt archive while reading " + what + ": " + Reason(this->Current.get()));
    }
    if (got == 0)
    {
      throw std::runtime_error(
        where + ": member ends early while reading " + what + " (truncated archive)");
    }
    done += static_cast<std::size_t>(got);
  }
  this->Remaining -= size;
}

void NpzReader::Read(void* buffer, std::size_t size)
{
  this->ReadMember(buffer, size, "the array data");
  if (this->Remaining == 0)
  {
    // One more read lets libarchive reach the end of the member and compare its CRC.
    unsigned char probe;
    const la_ssize_t got = archive_read_data(this->Current.get(), &probe, 1);
    if (got != 0)
    {
      throw std::runtime_error(this->FilePath + ": " + this->CurrentMember +
        (got < 0 ? ": corrupt archive: " + Reason(this->Current.get())
                 : std::string(": member is longer than its .npy header announces")));
    }
  }
}

template<typename Target>
std::vector<Target> NpzReader::ReadArray(const std::string& name, NpyHeader* header)
{
  const NpyHeader opened = this->OpenArray(name);
  if (header)
  {
    *header = opened;
  }
  const std::uint64_t count = opened.ElementCount();
  std::vector<unsigned char> raw(static_cast<std::size_t>(opened.DataBytes()));
  if (!raw.empty())
  {
    this->Read(raw.data(), raw.size());
  }
  std::vector<Target> values(static_cast<std::size_t>(count));
  ConvertNpyElements(
    opened, raw.data(), values.size(), values.data(), this->FilePath + ": array '" + name + "'");
  return opened.FortranOrder ? FortranToC(values, opened.Shape) : values;
}

std::vector<std::int64_t> NpzReader::ReadIntegerArray(const std::string& name, NpyHeader* header)
{
  return this->ReadArray<std::int64_t>(name, header);
}

std::vector<double> NpzReader::ReadFloatArray(const std::string& name, NpyHeader* header)
{
  return this->ReadArray<double>(name, header);
}

NpzWriter::NpzWriter(int descriptor, const std::string& path, bool compress)
  : FilePath(path)
  , Handle(archive_write_new())
{
  if (!this->Handle)
  {
    throw std::runtime_error(path + ": cannot allocate a libarchive writer");
  }
  if (archive_write_set_format_zip(this->Handle) != ARCHIVE_OK ||
    archive_write_set_options(
      this->Handle, compress ? "zip:compression=deflate" : "zip:compression=store") != ARCHIVE_OK ||
    archive_write_set_bytes_per_block(this->Handle, 0) != ARCHIVE_OK ||
    archive_write_open_fd(this->Handle, descriptor) != ARCHIVE_OK)
  {
    this->Fail("cannot start the archive");
  }
}

NpzWriter::~NpzWriter()
{
  archive_write_free(this->Handle);
}

void NpzWriter::Fail(const std::string& what) const
{
  throw std::runtime_error(this->FilePath + ": " + what +
    (this->CurrentMember.empty() ? "" : " (" + this->CurrentMember + ")") + ": " +
    Reason(this->Handle));
}

void NpzWriter::BeginArray(const std::string& name, const NpyHeader& header)
{
  if (this->InArray)
  {
    throw std::logic_error("NpzWriter: BeginArray inside an open array");
  }
  const std::string npy = NpyHeaderBytes(header);
  this->CurrentMember = MemberName(name);
  std::unique_ptr<archive_entry, void (*)(archive_entry*)> entry(
    archive_entry_new(), archive_entry_free);
  archive_entry_set_pathname(entry.get(), this->CurrentMember.c_str());
  archive_entry_set_filetype(entry.get(), AE_IFREG);
  archive_entry_set_perm(entry.get(), 0644);
  archive_entry_set_mtime(entry.get(), MemberTime, 0);
  // A known size lets libarchive use ZIP64 only for members and offsets that need it.
  archive_entry_set_size(entry.get(), static_cast<la_int64_t>(npy.size() + header.DataBytes()));
  if (archive_write_header(this->Handle, entry.get()) != ARCHIVE_OK)
  {
    this->Fail("cannot write a member header");
  }
  this->InArray = true;
  this->Remaining = npy.size() + header.DataBytes();
  this->Write(npy.data(), npy.size());
}

void NpzWriter::Write(const void* data, std::size_t size)
{
  if (!this->InArray || size > this->Remaining)
  {
    throw std::logic_error("NpzWriter: write outside an array or past its announced size");
  }
  const char* bytes = static_cast<const char*>(data);
  for (std::size_t done = 0; done < size;)
  {
    const la_ssize_t written = archive_write_data(this->Handle, bytes + done, size - done);
    if (written <= 0)
    {
      this->Fail("write failed");
    }
    done += static_cast<std::size_t>(written);
  }
  this->Remaining -= size;
}

void NpzWriter::EndArray()
{
  if (!this->InArray || this->Remaining != 0)
  {
    throw std::logic_error("NpzWriter: array closed before all its data was written");
  }
  if (archive_write_finish_entry(this->Handle) != ARCHIVE_OK)
  {
    this->Fail("write failed");
  }
  this->InArray = false;
  this->CurrentMember.clear();
}

void NpzWriter::WriteArray(const std::string& name, const NpyHeader& header, const void* data)
{
  this->BeginArray(name, header);
  this->Write(data, static_cast<std::size_t>(header.DataBytes()));
  this->EndArray();
}

void NpzWriter::Close()
{
  if (this->InArray)
  {
    throw std::logic_error("NpzWriter: closed with an open array");
  }
  if (archive_write_close(this->Handle) != ARCHIVE_OK)
  {
    this->Fail("write failed");
  }
}

} // namespace aoctree
