#include "NumpyAttributes.h"
#include "AffineOctreeCodec.h"
#include "NumpyTypes.h"

#include <cstring>
#include <stdexcept>

namespace py = pybind11;

namespace affineoctree
{
namespace
{
aoc::ArrayLocation LocationNamed(const std::string& name)
{
  for (aoc::ArrayLocation location :
    { aoc::ArrayLocation::Point, aoc::ArrayLocation::Cell, aoc::ArrayLocation::Field })
  {
    if (name == aoc::ArrayLocationName(location))
    {
      return location;
    }
  }
  throw py::value_error("_core: '" + name + "' is not an array location");
}

const char* DictionaryOf(aoc::ArrayLocation location)
{
  return location == aoc::ArrayLocation::Point ? "point_data"
    : location == aoc::ArrayLocation::Cell     ? "cell_data"
                                               : "field_data";
}
} // namespace

NumpyAttributeSource::NumpyAttributeSource(const py::list& arrays, std::size_t frames)
{
  for (const py::handle& entry : arrays)
  {
    const py::tuple item = entry.cast<py::tuple>();
    Source source;
    source.Layout.Name = item[0].cast<std::string>();
    source.Layout.Location = LocationNamed(item[1].cast<std::string>());
    source.Keep = item[2].cast<py::array>();
    const py::array& array = source.Keep;
    const aoc::NumpyType* type =
      aoc::FindNumpyType(array.dtype().kind(), static_cast<std::size_t>(array.itemsize()));
    if (!type || (array.ndim() != 2 && array.ndim() != 3) ||
      static_cast<std::size_t>(array.shape(0)) != frames || !(array.flags() & py::array::c_style))
    {
      throw py::value_error("_core: array '" + source.Layout.Name +
        "' is not a C-ordered [frames, tuples(, components)] array of a supported type (use "
        "affineoctree.save)");
    }
    source.Layout.Type = type->Type;
    source.Layout.Tuples = static_cast<std::uint64_t>(array.shape(1));
    source.Layout.Components = array.ndim() == 3 ? static_cast<std::uint32_t>(array.shape(2)) : 1;
    source.Data = static_cast<const std::uint8_t*>(array.data());
    source.FrameBytes = static_cast<std::size_t>(array.nbytes()) / frames;
    this->Arrays.push_back(std::move(source));
  }
}

void NumpyAttributeSource::FrameAttributes(std::size_t f, aoc::AttributeSet& attributes) const
{
  attributes.Arrays.resize(this->Arrays.size());
  for (std::size_t i = 0; i < this->Arrays.size(); ++i)
  {
    const Source& source = this->Arrays[i];
    aoc::DataArray& array = attributes.Arrays[i];
    std::vector<std::uint8_t> values = std::move(array.Values);
    array = source.Layout;
    const std::uint8_t* first = source.Data + f * source.FrameBytes;
    values.assign(first, first + source.FrameBytes);
    array.Values = std::move(values);
  }
}

void NumpyAttributeSink::AddFrame(std::size_t f,
  const aoc::AttributeSet& attributes,
  const std::string& path)
{
  if (f == 0)
  {
    for (const aoc::DataArray& array : attributes.Arrays)
    {
      if (!aoc::FindNumpyType(array.Type))
      {
        throw aoc::CodecError(path + ": " + aoc::ValueTypeName(array.Type) + " array '" +
          array.Name + "' has no numpy form that affineoctree.load returns");
      }
      Gathered gathered{ array, {} };
      gathered.Layout.Values.clear();
      gathered.Layout.Strings.clear();
      this->Arrays.push_back(std::move(gathered));
    }
  }
  if (attributes.Arrays.size() != this->Arrays.size())
  {
    throw aoc::CodecError(path + ": frame " + std::to_string(f) + " has " +
      std::to_string(attributes.Arrays.size()) + " arrays, frame 0 " +
      std::to_string(this->Arrays.size()) + ": affineoctree.load returns one set for all frames");
  }
  for (std::size_t i = 0; i < this->Arrays.size(); ++i)
  {
    const aoc::DataArray& array = attributes.Arrays[i];
    Gathered& gathered = this->Arrays[i];
    if (!array.SameLayout(gathered.Layout) || array.Tuples != gathered.Layout.Tuples)
    {
      throw aoc::CodecError(path + ": frame " + std::to_string(f) + ": array '" + array.Name +
        "' differs from frame 0's: affineoctree.load returns one layout for all frames");
    }
    gathered.Values.insert(gathered.Values.end(), array.Values.begin(), array.Values.end());
  }
}

py::dict NumpyAttributeSink::Result(std::size_t frames)
{
  py::dict result;
  for (aoc::ArrayLocation location :
    { aoc::ArrayLocation::Point, aoc::ArrayLocation::Cell, aoc::ArrayLocation::Field })
  {
    result[DictionaryOf(location)] = py::dict();
  }
  for (Gathered& gathered : this->Arrays)
  {
    const aoc::DataArray& layout = gathered.Layout;
    const aoc::NumpyType* type = aoc::FindNumpyType(layout.Type);
    std::vector<py::ssize_t> shape{ static_cast<py::ssize_t>(frames),
      static_cast<py::ssize_t>(layout.Tuples) };
    if (layout.Components != 1)
    {
      shape.push_back(static_cast<py::ssize_t>(layout.Components));
    }
    const std::string dtype =
      std::string(type->Size > 1 ? "<" : "|") + type->Kind + std::to_string(type->Size);
    py::array array(py::dtype(dtype), shape);
    std::memcpy(array.mutable_data(), gathered.Values.data(), gathered.Values.size());
    std::vector<std::uint8_t>().swap(gathered.Values);
    result[DictionaryOf(layout.Location)][py::str(layout.Name)] = array;
  }
  return result;
}

} // namespace affineoctree
