#include "NpzFrameStream.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace aoctree
{
namespace
{
constexpr std::uint64_t FortranBlockBytes = std::uint64_t(256) << 20;
constexpr std::size_t FortranChunkElements = std::size_t(1) << 18;

void ToNativeOrder(const NpyHeader& header, unsigned char* data, std::uint64_t count)
{
  if (header.ByteOrder != '>' || header.ElementSize < 2)
  {
    return;
  }
  for (std::uint64_t i = 0; i < count; ++i)
  {
    std::reverse(data + i * header.ElementSize, data + (i + 1) * header.ElementSize);
  }
}
} // namespace

NpzFrameStream::NpzFrameStream(const std::string& path, const std::string& name)
  : Reader(path)
  , Name(name)
{
  this->Stored = this->Reader.OpenArray(name);
  if (this->Stored.Shape.empty())
  {
    throw std::runtime_error(path + ": '" + name + "' has no frame axis (it is a scalar)");
  }
  this->Elements = 1;
  for (std::size_t axis = 1; axis < this->Stored.Shape.size(); ++axis)
  {
    this->Elements *= this->Stored.Shape[axis];
  }
}

NpyHeader NpzFrameStream::NativeHeader() const
{
  NpyHeader header = this->Stored;
  header.ByteOrder = header.ElementSize > 1 ? '<' : '|';
  header.FortranOrder = false;
  return header;
}

void NpzFrameStream::ReadFrame(std::size_t f, unsigned char* out)
{
  if (f >= this->NumberOfFrames())
  {
    throw std::runtime_error(
      this->Reader.Path() + ": '" + this->Name + "' has no frame " + std::to_string(f));
  }
  const std::size_t frameBytes =
    static_cast<std::size_t>(this->Elements * this->Stored.ElementSize);
  if (this->Stored.FortranOrder && this->Stored.Shape.size() > 1)
  {
    if (f < this->BlockStart || f >= this->BlockStart + this->BlockFrames)
    {
      this->GatherFortranBlock(f);
    }
    std::memcpy(out, this->Block.data() + (f - this->BlockStart) * frameBytes, frameBytes);
    return;
  }
  if (f != this->Next)
  {
    this->Reader.OpenArray(this->Name);
    for (this->Next = 0; this->Next < f; ++this->Next)
    {
      this->Reader.Read(out, frameBytes);
    }
  }
  this->Reader.Read(out, frameBytes);
  ToNativeOrder(this->Stored, out, this->Elements);
  ++this->Next;
}

// Element (f, i1, i2, ...) of a Fortran-ordered [F, N1, N2, ...] array sits at
// f + F * (i1 + N1 * (i2 + ...)): the frame index varies fastest.
void NpzFrameStream::GatherFortranBlock(std::size_t start)
{
  const std::size_t size = this->Stored.ElementSize;
  const std::uint64_t frames = this->NumberOfFrames();
  const std::uint64_t frameBytes = std::max<std::uint64_t>(1, this->Elements * size);
  this->BlockStart = start;
  this->BlockFrames = static_cast<std::size_t>(std::min<std::uint64_t>(
    frames - start, std::max<std::uint64_t>(1, FortranBlockBytes / frameBytes)));
  this->Block.assign(static_cast<std::size_t>(this->BlockFrames * this->Elements * size), 0);

  // The C-order offset (in elements, within a frame) of the trailing index, kept up to date as
  // the Fortran walk carries from one axis to the next.
  const std::size_t axes = this->Stored.Shape.size() - 1;
  std::vector<std::uint64_t> index(axes, 0), stride(axes, 1);
  for (std::size_t axis = axes; axis-- > 1;)
  {
    stride[axis - 1] = stride[axis] * this->Stored.Shape[axis + 1];
  }
  std::uint64_t offset = 0, f = 0;

  this->Reader.OpenArray(this->Name);
  const std::uint64_t total = this->Stored.ElementCount();
  std::vector<unsigned char> raw;
  for (std::uint64_t at = 0; at < total;)
  {
    const std::size_t count =
      static_cast<std::size_t>(std::min<std::uint64_t>(FortranChunkElements, total - at));
    raw.resize(count * size);
    this->Reader.Read(raw.data(), raw.size());
    for (std::size_t i = 0; i < count; ++i)
    {
      if (f >= start && f < start + this->BlockFrames)
      {
        std::memcpy(this->Block.data() + ((f - start) * this->Elements + offset) * size,
          &raw[i * size],
          size);
      }
      if (++f == frames)
      {
        f = 0;
        for (std::size_t axis = 0; axis < axes; ++axis)
        {
          offset += stride[axis];
          if (++index[axis] < this->Stored.Shape[axis + 1])
          {
            break;
          }
          offset -= stride[axis] * index[axis];
          index[axis] = 0;
        }
      }
    }
    at += count;
  }
  ToNativeOrder(this->Stored, this->Block.data(), this->BlockFrames * this->Elements);
  this->Next = 0;
}

} // namespace aoctree
