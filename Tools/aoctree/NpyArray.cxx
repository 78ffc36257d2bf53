#include "NpyArray.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace aoctree
{
namespace
{
const char NpyMagic[] = "\x93NUMPY";

template<typename Stored>
Stored LoadElement(const unsigned char* bytes, bool swap)
{
  unsigned char copy[sizeof(Stored)];
  std::memcpy(copy, bytes, sizeof(Stored));
  if (swap)
  {
    std::reverse(copy, copy + sizeof(Stored));
  }
  Stored value;
  std::memcpy(&value, copy, sizeof(Stored));
  return value;
}

template<typename Stored, typename Target>
void ConvertAs(const unsigned char* raw, std::size_t count, bool swap, Target* out)
{
  for (std::size_t i = 0; i < count; ++i)
  {
    out[i] = static_cast<Target>(LoadElement<Stored>(raw + i * sizeof(Stored), swap));
  }
}

} // namespace

template<typename Target>
void ConvertNpyElements(const NpyHeader& header,
  const void* data,
  std::size_t count,
  Target* out,
  const std::string& where)
{
  const unsigned char* raw = static_cast<const unsigned char*>(data);
  const bool swap = header.ByteOrder == '>' && header.ElementSize > 1;
  if (header.Kind == 'f' && !std::is_floating_point<Target>::value)
  {
    throw std::runtime_error(
      where + ": holds floats ('" + header.Descr() + "') where integer ids are expected");
  }
  if (!swap && header.Kind == 'f' && header.ElementSize == sizeof(Target))
  {
    std::memcpy(out, raw, count * sizeof(Target));
    return;
  }
  switch (header.Kind == 'f' ? 100 + header.ElementSize
                             : (header.Kind == 'i' ? 0 : 10) + header.ElementSize)
  {
    case 104:
      return ConvertAs<float>(raw, count, swap, out);
    case 108:
      return ConvertAs<double>(raw, count, swap, out);
    case 1:
      return ConvertAs<std::int8_t>(raw, count, swap, out);
    case 2:
      return ConvertAs<std::int16_t>(raw, count, swap, out);
    case 4:
      return ConvertAs<std::int32_t>(raw, count, swap, out);
    case 8:
      return ConvertAs<std::int64_t>(raw, count, swap, out);
    case 11:
      return ConvertAs<std::uint8_t>(raw, count, swap, out);
    case 12:
      return ConvertAs<std::uint16_t>(raw, count, swap, out);
    case 14:
      return ConvertAs<std::uint32_t>(raw, count, swap, out);
    case 18:
      return ConvertAs<std::uint64_t>(raw, count, swap, out);
    default:
      throw std::runtime_error(where + ": unsupported element type '" + header.Descr() + "'");
  }
}
std::uint64_t NpyHeader::ElementCount() const
{
  std::uint64_t count = 1;
  for (std::uint64_t extent : this->Shape)
  {
    if (extent != 0 && count > std::numeric_limits<std::uint64_t>::max() / extent)
    {
      throw std::runtime_error("array shape overflows 64 bits");
    }
    count *= extent;
  }
  return count;
}

std::uint64_t NpyHeader::DataBytes() const
{
  const std::uint64_t count = this->ElementCount();
  if (count > std::numeric_limits<std::uint64_t>::max() / 8)
  {
    throw std::runtime_error("array size overflows 64 bits");
  }
  return count * this->ElementSize;
}

std::string NpyHeader::Descr() const
{
  return std::string(1, this->ByteOrder) + this->Kind + std::to_string(this->ElementSize);
}

NpyHeader NpyHeaderOf(char kind, std::size_t elementSize, std::vector<std::uint64_t> shape)
{
  NpyHeader header;
  header.ByteOrder = elementSize > 1 ? '<' : '|';
  header.Kind = kind;
  header.ElementSize = elementSize;
  header.Shape = std::move(shape);
  return header;
}

NpyHeader NpyFloat32Header(std::vector<std::uint64_t> shape)
{
  return NpyHeaderOf('f', 4, std::move(shape));
}
NpyHeader NpyFloat64Header(std::vector<std::uint64_t> shape)
{
  return NpyHeaderOf('f', 8, std::move(shape));
}
NpyHeader NpyInt32Header(std::vector<std::uint64_t> shape)
{
  return NpyHeaderOf('i', 4, std::move(shape));
}
NpyHeader NpyInt64Header(std::vector<std::uint64_t> shape)
{
  return NpyHeaderOf('i', 8, std::move(shape));
}

NpyHeader ParseNpyHeaderText(const std::string& text, const std::string& where)
{
  auto fail = [&](const std::string& why) -> std::runtime_error
  { return std::runtime_error(where + ": " + why + " in .npy header \"" + text + "\""); };
  auto valueOf = [&](const std::string& key) -> std::size_t
  {
    std::size_t at = text.find("'" + key + "'");
    if (at == std::string::npos)
    {
      at = text.find("\"" + key + "\"");
    }
    const std::size_t colon = at == std::string::npos ? at : text.find(':', at);
    if (colon == std::string::npos)
    {
      throw fail("no '" + key + "' key");
    }
    std::size_t start = colon + 1;
    while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start])))
    {
      ++start;
    }
    return start;
  };

  NpyHeader header;
  std::size_t at = valueOf("descr");
  if (at >= text.size() || (text[at] != '\'' && text[at] != '"'))
  {
    throw fail("descr is not a plain type string (structured arrays are not supported)");
  }
  const std::size_t end = text.find(text[at], at + 1);
  if (end == std::string::npos)
  {
    throw fail("unterminated descr");
  }
  const std::string descr = text.substr(at + 1, end - at - 1);
  char* sizeEnd = nullptr;
  const long size = descr.size() >= 3 ? std::strtol(descr.c_str() + 2, &sizeEnd, 10) : 0;
  if (descr.size() < 3 || std::string("<>|=").find(descr[0]) == std::string::npos ||
    std::string("biuf").find(descr[1]) == std::string::npos || *sizeEnd != '\0' || size <= 0 ||
    size > 8)
  {
    throw fail("unsupported element type '" + descr + "'");
  }
  // '=' is native order, which on the machines this tool runs on is little-endian.
  header.ByteOrder = descr[0] == '=' ? '<' : descr[0];
  header.Kind = descr[1];
  header.ElementSize = static_cast<std::size_t>(size);

  at = valueOf("fortran_order");
  if (text.compare(at, 4, "True") == 0)
  {
    header.FortranOrder = true;
  }
  else if (text.compare(at, 5, "False") != 0)
  {
    throw fail("fortran_order is neither True nor False");
  }

  at = valueOf("shape");
  if (at >= text.size() || text[at] != '(')
  {
    throw fail("shape is not a tuple");
  }
  const std::size_t close = text.find(')', at);
  if (close == std::string::npos)
  {
    throw fail("unterminated shape");
  }
  std::size_t position = at + 1;
  while (position < close)
  {
    while (position < close &&
      (text[position] == ',' || std::isspace(static_cast<unsigned char>(text[position]))))
    {
      ++position;
    }
    if (position >= close)
    {
      break;
    }
    if (!std::isdigit(static_cast<unsigned char>(text[position])))
    {
      throw fail("shape has a non-integer extent");
    }
    char* after = nullptr;
    header.Shape.push_back(std::strtoull(text.c_str() + position, &after, 10));
    // NumPy 1.x wrote Python 2 longs as "3L".
    position = static_cast<std::size_t>(after - text.c_str());
    if (position < close && text[position] == 'L')
    {
      ++position;
    }
  }
  return header;
}

std::size_t NpyPrefixSize(unsigned char majorVersion)
{
  return majorVersion == 1 ? 10 : 12;
}

unsigned char NpyMajorVersion(const unsigned char* prefix, const std::string& where)
{
  if (std::memcmp(prefix, NpyMagic, 6) != 0)
  {
    throw std::runtime_error(where + " is not a .npy array (bad magic)");
  }
  if (prefix[6] < 1 || prefix[6] > 3)
  {
    throw std::runtime_error(
      where + ": unsupported .npy format version " + std::to_string(prefix[6]));
  }
  return prefix[6];
}

std::size_t NpyHeaderTextLength(const unsigned char* prefix, unsigned char majorVersion)
{
  std::size_t length = prefix[8] | (static_cast<std::size_t>(prefix[9]) << 8);
  if (majorVersion >= 2)
  {
    length |=
      (static_cast<std::size_t>(prefix[10]) << 16) | (static_cast<std::size_t>(prefix[11]) << 24);
  }
  return length;
}

std::string NpyHeaderBytes(const NpyHeader& header)
{
  std::string shape = "(";
  for (std::size_t i = 0; i < header.Shape.size(); ++i)
  {
    shape += std::to_string(header.Shape[i]);
    shape += (header.Shape.size() == 1 || i + 1 < header.Shape.size()) ? "," : "";
    shape += (i + 1 < header.Shape.size()) ? " " : "";
  }
  shape += ")";
  std::string text =
    "{'descr': '" + header.Descr() + "', 'fortran_order': False, 'shape': " + shape + ", }";
  // Version 1.0: magic(6) + version(2) + length(2) + text, padded to 64 bytes, '\n' last.
  const std::size_t unpadded = 10 + text.size() + 1;
  text.append((64 - unpadded % 64) % 64, ' ');
  text.push_back('\n');
  std::string bytes(NpyMagic, 6);
  bytes.push_back('\x01');
  bytes.push_back('\x00');
  bytes.push_back(static_cast<char>(text.size() & 0xff));
  bytes.push_back(static_cast<char>(text.size() >> 8));
  return bytes + text;
}

template void ConvertNpyElements(const NpyHeader&,
  const void*,
  std::size_t,
  std::int64_t*,
  const std::string&);
template void ConvertNpyElements(const NpyHeader&,
  const void*,
  std::size_t,
  double*,
  const std::string&);
template void ConvertNpyElements(const NpyHeader&,
  const void*,
  std::size_t,
  float*,
  const std::string&);

} // namespace aoctree
