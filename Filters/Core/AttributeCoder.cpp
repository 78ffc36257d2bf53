#include "AttributeCoder.h"

#include "PacketLayout.h"
#include "RangeCoder.h"

#include <algorithm>
#include <string>

namespace aoc
{

namespace
{
void AppendString(std::vector<std::uint8_t>& bytes, const std::string& value)
{
  AppendVarint(bytes, value.size());
  bytes.insert(bytes.end(), value.begin(), value.end());
}

void RequireAtMost(std::uint64_t value, std::uint64_t limit, const char* what, std::size_t position)
{
  if (value > limit)
  {
    throw CodecError(std::string("attribute section declares ") + std::to_string(value) + " " +
      what + " at byte " + std::to_string(position) + " (at most " + std::to_string(limit) +
      " fit)");
  }
}

std::uint64_t ReadBounded(ByteSpan bytes,
  std::size_t& position,
  std::uint64_t limit,
  const char* what)
{
  const std::uint64_t value = ReadVarint(bytes, position);
  RequireAtMost(value, limit, what, position);
  return value;
}

/// A size in bytes of what follows the size field: at most the bytes left after the field.
std::uint64_t ReadByteCount(ByteSpan bytes, std::size_t& position, const char* what)
{
  const std::uint64_t value = ReadVarint(bytes, position);
  RequireAtMost(value, bytes.Size - std::min(position, bytes.Size), what, position);
  return value;
}

std::string ReadString(ByteSpan bytes, std::size_t& position)
{
  const std::uint64_t length = ReadByteCount(bytes, position, "name bytes");
  std::string value(reinterpret_cast<const char*>(bytes.Data + position), length);
  position += length;
  return value;
}

std::uint8_t ReadByte(ByteSpan bytes, std::size_t& position)
{
  if (position >= bytes.Size)
  {
    throw CodecError("attribute section ends inside an array's schema");
  }
  return bytes.Data[position++];
}

void AppendSchema(std::vector<std::uint8_t>& bytes, const DataArray& array)
{
  AppendString(bytes, array.Name);
  bytes.push_back(static_cast<std::uint8_t>(array.Location));
  bytes.push_back(static_cast<std::uint8_t>(array.Type));
  const auto source = static_cast<std::int64_t>(array.SourceType);
  AppendVarint(bytes,
    source < 0 ? ((~static_cast<std::uint64_t>(source)) << 1) | 1u
               : static_cast<std::uint64_t>(source) << 1);
  AppendVarint(bytes, array.Components);
  AppendVarint(bytes, array.ComponentNames.size());
  for (const std::string& name : array.ComponentNames)
  {
    AppendString(bytes, name);
  }
  AppendVarint(bytes, array.Roles);
}

DataArray ReadSchema(ByteSpan bytes, std::size_t& position)
{
  DataArray array;
  array.Name = ReadString(bytes, position);
  const std::uint8_t location = ReadByte(bytes, position);
  if (location > static_cast<std::uint8_t>(ArrayLocation::Field))
  {
    throw CodecError("array '" + array.Name + "' has an unknown location " +
      std::to_string(location) + " at byte " + std::to_string(position - 1));
  }
  array.Location = static_cast<ArrayLocation>(location);
  const std::uint8_t type = ReadByte(bytes, position);
  if (type >= NumberOfValueTypes)
  {
    throw CodecError("array '" + array.Name + "' has an unknown value type " +
      std::to_string(type) + " at byte " + std::to_string(position - 1));
  }
  array.Type = static_cast<ValueType>(type);
  const std::uint64_t source = ReadBounded(bytes, position, 0xFFFFFFFFu, "source type bits");
  array.SourceType = static_cast<int>((source & 1u) != 0 ? ~static_cast<std::int64_t>(source >> 1)
                                                         : static_cast<std::int64_t>(source >> 1));
  array.Components =
    static_cast<std::uint32_t>(ReadBounded(bytes, position, 0xFFFFFFFFu, "components"));
  if (array.Components == 0)
  {
    throw CodecError("array '" + array.Name + "' has no components");
  }
  const std::uint64_t names =
    ReadBounded(bytes, position, bytes.Size - position, "component names");
  if (names != 0 && names != array.Components)
  {
    throw CodecError("array '" + array.Name + "' has " + std::to_string(names) +
      " component names for " + std::to_string(array.Components) + " components");
  }
  for (std::uint64_t i = 0; i < names; ++i)
  {
    array.ComponentNames.push_back(ReadString(bytes, position));
  }
  array.Roles = static_cast<std::uint32_t>(ReadBounded(bytes, position, 0xFFFFFFFFu, "role bits"));
  return array;
}

ArrayStatistics StatisticsOf(const DataArray& input,
  const DataArray& reconstruction,
  const FieldSettings& settings,
  std::vector<double> bounds,
  std::size_t bytes)
{
  ArrayStatistics statistics;
  statistics.Bytes = bytes;
  if (IsFloatingPoint(input.Type))
  {
    if (settings.BoundOf(input.Name).Type != ArrayBound::Kind::Lossless)
    {
      statistics.AbsoluteBound = std::move(bounds);
    }
    statistics.MaxError = FieldCoder::LargestErrors(input, reconstruction);
  }
  else
  {
    statistics.MaxError.assign(input.Components, 0.0);
  }
  return statistics;
}
}

bool AttributeCoder::SchemaDiffers(const AttributeSet& attributes) const
{
  if (attributes.Arrays.size() != this->Reconstructed.Arrays.size())
  {
    return true;
  }
  for (std::size_t i = 0; i < attributes.Arrays.size(); ++i)
  {
    if (!attributes.Arrays[i].SameLayout(this->Reconstructed.Arrays[i]))
    {
      return true;
    }
  }
  return false;
}

void AttributeCoder::Start(const AttributeSet& schema, const Topology& topology)
{
  this->Coders.clear();
  this->Reconstructed = schema;
  this->Points = topology.NumberOfPoints;
  this->Cells = NumberOfCells(topology);
  this->PointNeighbours.reset();
  this->CellNeighbours.reset();
  this->Incidence.reset();
  this->CodingOrder.clear();
  for (const bool cells : { true, false })
  {
    for (std::size_t i = 0; i < schema.Arrays.size(); ++i)
    {
      if ((schema.Arrays[i].Location == ArrayLocation::Cell) == cells)
      {
        this->CodingOrder.push_back(i);
      }
    }
  }
  // The cells of each point, which the companion means and the cell neighbours both read: made
  // once for both.
  std::shared_ptr<const PointCells> incidence;
  const auto incidenceOf = [&]()
  {
    if (!incidence)
    {
      incidence = std::make_shared<const PointCells>(PointCells::Of(topology));
    }
    return incidence;
  };
  for (std::size_t i = 0; i < schema.Arrays.size(); ++i)
  {
    if (this->CellArrayOf(i) && !this->Incidence)
    {
      this->Incidence = incidenceOf();
    }
  }
  for (const DataArray& array : schema.Arrays)
  {
    if (!IsFloatingPoint(array.Type))
    {
      this->Coders.emplace_back(ExactArrayCoder());
      continue;
    }
    this->Coders.emplace_back(FieldCoder());
    if (array.Location == ArrayLocation::Point && !this->PointNeighbours)
    {
      this->PointNeighbours =
        std::make_shared<const MeshNeighbours>(MeshNeighbours::OfPoints(topology));
    }
    if (array.Location == ArrayLocation::Cell && !this->CellNeighbours)
    {
      this->CellNeighbours =
        std::make_shared<const MeshNeighbours>(MeshNeighbours::OfCells(topology, *incidenceOf()));
      // Kept only where a companion reads it (Incidence), not beside the point neighbours.
      incidence.reset();
    }
  }
  this->Bytes.assign(schema.Arrays.size(), 0);
}

std::shared_ptr<const MeshNeighbours> AttributeCoder::NeighboursOf(const DataArray& array) const
{
  switch (array.Location)
  {
    case ArrayLocation::Point:
      return this->PointNeighbours;
    case ArrayLocation::Cell:
      return this->CellNeighbours;
    case ArrayLocation::Field:
      break;
  }
  return std::make_shared<const MeshNeighbours>(MeshNeighbours::Chain(array.Tuples));
}

const DataArray* AttributeCoder::CellArrayOf(std::size_t index) const
{
  const DataArray& array = this->Reconstructed.Arrays[index];
  if (array.Location != ArrayLocation::Point || !IsFloatingPoint(array.Type))
  {
    return nullptr;
  }
  for (const DataArray& candidate : this->Reconstructed.Arrays)
  {
    if (candidate.Location == ArrayLocation::Cell && IsFloatingPoint(candidate.Type) &&
      candidate.Name == array.Name && candidate.Components == array.Components)
    {
      return &candidate;
    }
  }
  return nullptr;
}

std::vector<double> AttributeCoder::CompanionOf(std::size_t index) const
{
  if (const DataArray* cells = this->CellArrayOf(index))
  {
    return cells->Tuples == this->Cells ? this->Incidence->Means(*cells) : std::vector<double>();
  }
  const DataArray& array = this->Reconstructed.Arrays[index];
  if (array.Components != 1)
  {
    return {};
  }
  for (std::size_t before = index; before-- > 0;)
  {
    const DataArray& candidate = this->Reconstructed.Arrays[before];
    if (IsFloatingPoint(candidate.Type) && candidate.Location == array.Location &&
      candidate.Components > 1)
    {
      return TupleNorms(candidate);
    }
  }
  return {};
}

std::size_t AttributeCoder::EncodeArray(std::size_t index,
  const DataArray& input,
  const std::vector<double>& allowed,
  std::vector<std::uint8_t>& section)
{
  const std::size_t start = section.size();
  if (input.Location == ArrayLocation::Field)
  {
    AppendVarint(section, input.Tuples);
  }
  RangeEncoder coder;
  DataArray& reconstruction = this->Reconstructed.Arrays[index];
  if (auto* field = std::get_if<FieldCoder>(&this->Coders[index]))
  {
    field->Encode(
      coder, input, allowed, *this->NeighboursOf(input), this->CompanionOf(index), reconstruction);
  }
  else
  {
    std::get<ExactArrayCoder>(this->Coders[index]).Encode(coder, input);
    reconstruction = input;
  }
  const std::vector<std::uint8_t> stream = coder.Finish();
  AppendVarint(section, stream.size());
  section.insert(section.end(), stream.begin(), stream.end());
  return section.size() - start;
}

std::vector<std::uint8_t> AttributeCoder::EncodeIntra(const AttributeSet& attributes,
  const Topology& topology,
  const FieldSettings& settings,
  std::vector<ArrayStatistics>& statistics)
{
  const AttributeCoder before = *this;
  this->Start(attributes, topology);
  statistics.clear();
  std::vector<std::uint8_t> section;
  if (attributes.Arrays.empty())
  {
    return section;
  }
  AppendVarint(section, attributes.Arrays.size());
  for (const DataArray& array : attributes.Arrays)
  {
    AppendSchema(section, array);
  }
  statistics.resize(attributes.Arrays.size());
  for (const std::size_t i : this->CodingOrder)
  {
    const DataArray& input = attributes.Arrays[i];
    std::vector<double> bounds;
    if (auto* field = std::get_if<FieldCoder>(&this->Coders[i]))
    {
      // The range of a relative bound runs from frame 0, across intra frames.
      if (i < before.Coders.size() && input.SameLayout(before.Reconstructed.Arrays[i]))
      {
        field->CarryRangeFrom(std::get<FieldCoder>(before.Coders[i]));
      }
      field->Observe(input);
      bounds = field->AllowedBounds(input, settings.BoundOf(input.Name));
    }
    const std::size_t bytes = this->EncodeArray(i, input, bounds, section);
    if (const auto* field = std::get_if<FieldCoder>(&this->Coders[i]))
    {
      bounds = field->Bounds();
    }
    statistics[i] =
      StatisticsOf(input, this->Reconstructed.Arrays[i], settings, std::move(bounds), bytes);
  }
  return section;
}

std::vector<std::uint8_t> AttributeCoder::EncodePredicted(const AttributeSet& attributes,
  const FieldSettings& settings,
  std::vector<ArrayStatistics>& statistics,
  bool& repeated)
{
  const std::size_t count = attributes.Arrays.size();
  std::vector<std::uint8_t> section((count + 7) / 8, 0);
  statistics.assign(count, ArrayStatistics());
  repeated = true;
  for (const std::size_t i : this->CodingOrder)
  {
    const DataArray& input = attributes.Arrays[i];
    std::vector<double> bounds;
    bool holds;
    auto* field = std::get_if<FieldCoder>(&this->Coders[i]);
    if (field)
    {
      field->Observe(input);
      bounds = field->AllowedBounds(input, settings.BoundOf(input.Name));
      holds = FieldCoder::Holds(input, this->Reconstructed.Arrays[i], bounds);
    }
    else
    {
      holds = input == this->Reconstructed.Arrays[i];
    }
    std::size_t bytes = 0;
    if (holds)
    {
      if (field)
      {
        field->Repeat();
      }
    }
    else
    {
      section[i / 8] |= static_cast<std::uint8_t>(1u << (i % 8));
      repeated = false;
      bytes = this->EncodeArray(i, input, bounds, section);
      if (field)
      {
        bounds = field->Bounds();
      }
    }
    statistics[i] =
      StatisticsOf(input, this->Reconstructed.Arrays[i], settings, std::move(bounds), bytes);
  }
  return section;
}

void AttributeCoder::DecodeArray(std::size_t index, ByteSpan section, std::size_t& position)
{
  const std::size_t start = position;
  DataArray& array = this->Reconstructed.Arrays[index];
  std::uint64_t tuples = array.Location == ArrayLocation::Point ? this->Points : this->Cells;
  if (array.Location == ArrayLocation::Field)
  {
    tuples = ReadVarint(section, position);
  }
  const std::uint64_t size = ReadByteCount(section, position, "stream bytes");
  // Every value costs its stream at least one modelled symbol.
  const std::uint64_t symbols = MaximumSymbols(size);
  if (tuples > symbols / array.Components)
  {
    throw CodecError("array '" + array.Name + "' declares " + std::to_string(tuples) +
      " tuples of " + std::to_string(array.Components) + " components in a stream of " +
      std::to_string(size) + " bytes at byte " + std::to_string(position));
  }
  const std::size_t values = tuples * array.Components;
  array.Tuples = tuples;
  if (array.Type == ValueType::String)
  {
    array.Strings.assign(values, std::string());
  }
  else
  {
    array.Values.assign(values * ValueBytes(array.Type), 0);
  }
  RangeDecoder coder(section.Data + position, size);
  if (auto* field = std::get_if<FieldCoder>(&this->Coders[index]))
  {
    field->Decode(
      coder, *this->NeighboursOf(array), [&] { return this->CompanionOf(index); }, array);
  }
  else
  {
    std::get<ExactArrayCoder>(this->Coders[index]).Decode(coder, array, symbols);
  }
  if (coder.IsOverrun())
  {
    throw CodecError("the stream of array '" + array.Name + "' at byte " +
      std::to_string(position) + " is truncated");
  }
  position += size;
  this->Bytes[index] = position - start;
}

void AttributeCoder::DecodeIntra(ByteSpan section, const Topology& topology)
{
  AttributeSet schema;
  std::size_t position = 0;
  if (section.Size > 0)
  {
    const std::uint64_t count = ReadBounded(section, position, section.Size, "arrays");
    for (std::uint64_t i = 0; i < count; ++i)
    {
      schema.Arrays.push_back(ReadSchema(section, position));
    }
  }
  this->Start(schema, topology);
  for (const std::size_t i : this->CodingOrder)
  {
    this->DecodeArray(i, section, position);
  }
  if (position != section.Size)
  {
    throw CodecError("attribute section has " + std::to_string(section.Size - position) +
      " bytes after its last array");
  }
}

void AttributeCoder::DecodePredicted(ByteSpan section)
{
  const std::size_t count = this->Reconstructed.Arrays.size();
  std::size_t position = (count + 7) / 8;
  if (section.Size < position)
  {
    throw CodecError("attribute section of " + std::to_string(section.Size) +
      " bytes is shorter than its flags of " + std::to_string(count) + " arrays");
  }
  for (const std::size_t i : this->CodingOrder)
  {
    this->Bytes[i] = 0;
    if ((section.Data[i / 8] >> (i % 8)) & 1u)
    {
      this->DecodeArray(i, section, position);
    }
    else if (auto* field = std::get_if<FieldCoder>(&this->Coders[i]))
    {
      field->Repeat();
    }
  }
  if (position != section.Size)
  {
    throw CodecError("attribute section has " + std::to_string(section.Size - position) +
      " bytes after its last array");
  }
}

void AttributeCoder::Repeat()
{
  for (ArrayCoder& coder : this->Coders)
  {
    if (auto* field = std::get_if<FieldCoder>(&coder))
    {
      field->Repeat();
    }
  }
  std::fill(this->Bytes.begin(), this->Bytes.end(), 0);
}

std::vector<std::vector<double>> AttributeCoder::DecodedBounds() const
{
  std::vector<std::vector<double>> bounds;
  for (const ArrayCoder& coder : this->Coders)
  {
    const FieldCoder* field = std::get_if<FieldCoder>(&coder);
    std::vector<double> bound = field ? field->Bounds() : std::vector<double>();
    if (std::all_of(bound.begin(), bound.end(), [](double value) { return value <= 0.0; }))
    {
      bound.clear();
    }
    bounds.push_back(std::move(bound));
  }
  return bounds;
}

std::size_t AttributeCoder::StateBytes() const
{
  std::size_t bytes = sizeof(*this);
  for (const ArrayCoder& coder : this->Coders)
  {
    bytes += std::visit([](const auto& arrayCoder) { return arrayCoder.StateBytes(); }, coder);
  }
  for (const DataArray& array : this->Reconstructed.Arrays)
  {
    bytes += sizeof(array) + array.Values.size();
    for (const std::string& value : array.Strings)
    {
      bytes += sizeof(value) + value.size();
    }
  }
  return bytes;
}

} // namespace aoc
