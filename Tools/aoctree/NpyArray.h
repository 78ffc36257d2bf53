// The .npy array header (NumPy's format 1.0 to 3.0) and the element conversions the tool needs:
// every byte order, C and Fortran order, booleans, integers and floats of every size NumPy writes
// except float16.
#ifndef NpyArray_h
#define NpyArray_h

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aoctree
{

struct NpyHeader
{
  /// '<' little-endian, '>' big-endian, '|' single byte (no order).
  char ByteOrder = '<';
  /// 'b' boolean, 'i' signed, 'u' unsigned integer, 'f' floating point.
  char Kind = 'f';
  std::size_t ElementSize = 4;
  /// Column-major data: the first index varies fastest.
  bool FortranOrder = false;
  std::vector<std::uint64_t> Shape;

  std::uint64_t ElementCount() const;
  std::uint64_t DataBytes() const;
  /// The NumPy type string, e.g. "<f4".
  std::string Descr() const;
  bool IsFloat() const { return this->Kind == 'f'; }
};

NpyHeader NpyFloat32Header(std::vector<std::uint64_t> shape);
NpyHeader NpyFloat64Header(std::vector<std::uint64_t> shape);
NpyHeader NpyInt32Header(std::vector<std::uint64_t> shape);
NpyHeader NpyInt64Header(std::vector<std::uint64_t> shape);
/// Any kind ('b', 'i', 'u', 'f') and size, little-endian ('|' for single bytes).
NpyHeader NpyHeaderOf(char kind, std::size_t elementSize, std::vector<std::uint64_t> shape);

/// Parses the header dictionary "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }".
/// Throws std::runtime_error, prefixed by `where`, for structured or unsupported types.
NpyHeader ParseNpyHeaderText(const std::string& text, const std::string& where);

/// Length of the fixed prefix (magic, version, header length) of a .npy of that major version.
std::size_t NpyPrefixSize(unsigned char majorVersion);
/// Validates the 8 first bytes (magic and version) and returns the major version.
unsigned char NpyMajorVersion(const unsigned char* prefix, const std::string& where);
/// The header length stored after the magic and version of a .npy of that major version.
std::size_t NpyHeaderTextLength(const unsigned char* prefix, unsigned char majorVersion);

/// The whole header of a C-ordered array as NumPy writes it (version 1.0, padded to 64 bytes).
std::string NpyHeaderBytes(const NpyHeader& header);

/// Converts `count` elements stored as `header` describes into `out` (std::int64_t, float or
/// double). Floats are refused for integer targets (ids must not be rounded); throws
/// std::runtime_error naming `where`.
template<typename Target>
void ConvertNpyElements(const NpyHeader& header,
  const void* raw,
  std::size_t count,
  Target* out,
  const std::string& where);

/// The C-order (row-major) copy of a Fortran-ordered array's elements.
template<typename T>
std::vector<T> FortranToC(const std::vector<T>& values, const std::vector<std::uint64_t>& shape)
{
  std::vector<T> result(values.size());
  std::vector<std::uint64_t> index(shape.size(), 0);
  for (std::size_t fortran = 0; fortran < values.size(); ++fortran)
  {
    std::uint64_t c = 0;
    for (std::size_t axis = 0; axis < shape.size(); ++axis)
    {
      c = c * shape[axis] + index[axis];
    }
    result[c] = values[fortran];
    for (std::size_t axis = 0; axis < shape.size() && ++index[axis] == shape[axis]; ++axis)
    {
      index[axis] = 0;
    }
  }
  return result;
}

} // namespace aoctree

#endif
