#include "NpzAttributes.h"
#include "MeshSequence.h"
#include "NumpyTypes.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace aoctree
{
namespace
{
struct LocationPrefix
{
  aoc::ArrayLocation Location;
  const char* Prefix;
};
const LocationPrefix LocationPrefixes[] = { { aoc::ArrayLocation::Point, "point_" },
  { aoc::ArrayLocation::Cell, "cell_" },
  { aoc::ArrayLocation::Field, "field_" } };

std::string DropHint(const std::string& name)
{
  return " (pass --drop-array " + name + " to encode without it)";
}

std::uint64_t ValueCount(const aoc::DataArray& array)
{
  return array.Tuples * array.Components;
}
} // namespace

std::string NpzArrayKey(aoc::ArrayLocation location, const std::string& name)
{
  for (const LocationPrefix& prefix : LocationPrefixes)
  {
    if (prefix.Location == location)
    {
      return prefix.Prefix + name;
    }
  }
  throw std::logic_error("no .npz prefix for this array location");
}

bool ParseNpzArrayKey(const std::string& key, aoc::ArrayLocation& location, std::string& name)
{
  for (const LocationPrefix& prefix : LocationPrefixes)
  {
    const std::size_t length = std::strlen(prefix.Prefix);
    if (key.size() > length && key.compare(0, length, prefix.Prefix) == 0)
    {
      location = prefix.Location;
      name = key.substr(length);
      return true;
    }
  }
  return false;
}

NpzAttributeReader::NpzAttributeReader(NpzReader& reader, const std::set<std::string>& dropped)
  : Path(reader.Path())
{
  for (const std::string& key : reader.ArrayNames())
  {
    Member member;
    aoc::DataArray& layout = member.Layout;
    if (!ParseNpzArrayKey(key, layout.Location, layout.Name))
    {
      continue;
    }
    if (dropped.count(layout.Name) || dropped.count(key))
    {
      this->Dropped.push_back(key);
      continue;
    }
    try
    {
      member.Stream = std::make_unique<NpzFrameStream>(this->Path, key);
    }
    catch (const std::runtime_error& error)
    {
      throw std::runtime_error(std::string(error.what()) + DropHint(layout.Name));
    }
    const NpyHeader& header = member.Stream->Header();
    const aoc::NumpyType* match = aoc::FindNumpyType(header.Kind, header.ElementSize);
    if (!match)
    {
      throw std::runtime_error(this->Path + ": array '" + key + "' has type '" + header.Descr() +
        "', which the codec cannot take" + DropHint(layout.Name));
    }
    if (header.Shape.size() != 2 && header.Shape.size() != 3)
    {
      throw std::runtime_error(this->Path + ": array '" + key +
        "' must have shape [frames, tuples] or [frames, tuples, components]");
    }
    layout.Type = match->Type;
    // SourceType stays 0 (no front-end type): the file is then the same bytes as the Python
    // package writes for the same arrays, and a .pvd gets VTK's default class for the type.
    layout.Tuples = header.Shape[1];
    layout.Components = header.Shape.size() == 3 ? static_cast<std::uint32_t>(header.Shape[2]) : 1;
    if (layout.Components == 0)
    {
      throw std::runtime_error(this->Path + ": array '" + key + "' has no components");
    }
    member.Key = key;
    this->Arrays.push_back(std::move(member));
  }
  for (const std::string& key : this->Dropped)
  {
    Warn(this->Path + ": array '" + key + "' is dropped (--drop-array)");
  }
}

void NpzAttributeReader::CheckCounts(std::size_t frames,
  std::uint64_t points,
  std::uint64_t cells) const
{
  for (const Member& member : this->Arrays)
  {
    const aoc::DataArray& layout = member.Layout;
    if (member.Stream->NumberOfFrames() != frames)
    {
      throw std::runtime_error(this->Path + ": array '" + member.Key + "' has " +
        std::to_string(member.Stream->NumberOfFrames()) + " frames, 'positions' " +
        std::to_string(frames));
    }
    const bool point = layout.Location == aoc::ArrayLocation::Point;
    if (layout.Location != aoc::ArrayLocation::Field && layout.Tuples != (point ? points : cells))
    {
      throw std::runtime_error(this->Path + ": array '" + member.Key + "' has " +
        std::to_string(layout.Tuples) + " tuples a frame for " +
        std::to_string(point ? points : cells) + (point ? " points" : " cells"));
    }
  }
}

void NpzAttributeReader::ReadFrame(std::size_t f, aoc::AttributeSet& attributes)
{
  attributes.Arrays.resize(this->Arrays.size());
  for (std::size_t i = 0; i < this->Arrays.size(); ++i)
  {
    Member& member = this->Arrays[i];
    aoc::DataArray& array = attributes.Arrays[i];
    std::vector<std::uint8_t> values = std::move(array.Values);
    array = member.Layout;
    values.resize(static_cast<std::size_t>(
      member.Stream->FrameElements() * member.Stream->Header().ElementSize));
    member.Stream->ReadFrame(f, values.data());
    array.Values = std::move(values);
  }
}

NpzAttributeWriter::NpzAttributeWriter(std::string path)
  : Path(std::move(path))
{
}

NpzAttributeWriter::~NpzAttributeWriter()
{
  for (Spool& spool : this->Spools)
  {
    std::fclose(spool.File);
  }
}

void NpzAttributeWriter::WriteFrame(std::size_t f, const aoc::AttributeSet& attributes)
{
  if (f == 0)
  {
    for (const aoc::DataArray& array : attributes.Arrays)
    {
      if (!aoc::FindNumpyType(array.Type))
      {
        throw std::runtime_error(this->Path + ": " + aoc::ValueTypeName(array.Type) + " array '" +
          array.Name + "' cannot be stored in .npz; decode to .pvd instead");
      }
      Spool spool{ array, std::tmpfile() };
      spool.Layout.Values.clear();
      if (!spool.File)
      {
        throw std::runtime_error(
          this->Path + ": cannot create a temporary file: " + std::strerror(errno));
      }
      this->Spools.push_back(std::move(spool));
    }
  }
  for (std::size_t i = 0; i < std::max(this->Spools.size(), attributes.Arrays.size()); ++i)
  {
    const bool same = i < this->Spools.size() && i < attributes.Arrays.size() &&
      attributes.Arrays[i].SameLayout(this->Spools[i].Layout) &&
      attributes.Arrays[i].Tuples == this->Spools[i].Layout.Tuples;
    if (!same)
    {
      const aoc::DataArray& changed =
        i < attributes.Arrays.size() ? attributes.Arrays[i] : this->Spools[i].Layout;
      throw std::runtime_error(this->Path + ": frame " + std::to_string(f) + ": array '" +
        changed.Name +
        "' differs from frame 0's: .npz holds one array layout for all frames, decode to .pvd "
        "instead");
    }
    const std::vector<std::uint8_t>& values = attributes.Arrays[i].Values;
    if (std::fwrite(values.data(), 1, values.size(), this->Spools[i].File) != values.size())
    {
      throw std::runtime_error(
        this->Path + ": cannot write a temporary file: " + std::strerror(errno));
    }
  }
}

void NpzAttributeWriter::WriteMembers(NpzWriter& writer, std::uint64_t frames)
{
  std::vector<unsigned char> buffer(1 << 20);
  for (Spool& spool : this->Spools)
  {
    const aoc::DataArray& layout = spool.Layout;
    const aoc::NumpyType* match = aoc::FindNumpyType(layout.Type);
    std::vector<std::uint64_t> shape{ frames, layout.Tuples };
    if (layout.Components != 1)
    {
      shape.push_back(layout.Components);
    }
    writer.BeginArray(
      NpzArrayKey(layout.Location, layout.Name), NpyHeaderOf(match->Kind, match->Size, shape));
    std::rewind(spool.File);
    std::uint64_t remaining = frames * ValueCount(layout) * match->Size;
    while (remaining > 0)
    {
      const std::size_t chunk =
        static_cast<std::size_t>(std::min<std::uint64_t>(remaining, buffer.size()));
      if (std::fread(buffer.data(), 1, chunk, spool.File) != chunk)
      {
        throw std::runtime_error(this->Path + ": cannot read back a temporary file");
      }
      writer.Write(buffer.data(), chunk);
      remaining -= chunk;
    }
    writer.EndArray();
  }
}

} // namespace aoctree
