#include "ExactArrayCoder.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace aoc
{

namespace
{
bool IsSigned(ValueType type)
{
  return type == ValueType::Int8 || type == ValueType::Int16 || type == ValueType::Int32 ||
    type == ValueType::Int64;
}

/// Value `index` of an integer or bit array, extended to 64 bits as its type says.
std::int64_t IntegerAt(const DataArray& array, std::size_t index)
{
  const std::size_t bytes = ValueBytes(array.Type);
  std::uint64_t bits = 0;
  std::memcpy(&bits, array.Values.data() + bytes * index, bytes);
  if (IsSigned(array.Type) && bytes < 8 && (bits >> (8 * bytes - 1)) != 0)
  {
    bits |= ~std::uint64_t{ 0 } << (8 * bytes);
  }
  return static_cast<std::int64_t>(bits);
}

void SetInteger(DataArray& array, std::size_t index, std::int64_t value)
{
  const auto bits = static_cast<std::uint64_t>(value);
  std::memcpy(array.Values.data() + ValueBytes(array.Type) * index, &bits, ValueBytes(array.Type));
}

/// `value` wrapped into the signed range of the type's width (residuals of any width fit).
std::int64_t Wrapped(ValueType type, std::uint64_t value)
{
  const std::size_t bytes = ValueBytes(type);
  if (bytes == 8)
  {
    return static_cast<std::int64_t>(value);
  }
  const int unused = 64 - 8 * static_cast<int>(bytes);
  return static_cast<std::int64_t>(value << unused) >> unused;
}

/// The value a residual rebuilds, normalized as IntegerAt reads it back.
std::int64_t Rebuilt(ValueType type, std::int64_t prediction, std::int64_t residual)
{
  const std::uint64_t sum =
    static_cast<std::uint64_t>(prediction) + static_cast<std::uint64_t>(residual);
  const std::size_t bytes = ValueBytes(type);
  if (bytes == 8 || IsSigned(type))
  {
    return Wrapped(type, sum);
  }
  return static_cast<std::int64_t>(sum & ((std::uint64_t{ 1 } << (8 * bytes)) - 1));
}

std::uint64_t Magnitude(std::int64_t residual)
{
  return residual < 0 ? 0 - static_cast<std::uint64_t>(residual)
                      : static_cast<std::uint64_t>(residual);
}
}

std::int64_t ExactArrayCoder::Predict(Predictor predictor,
  const std::vector<std::int64_t>& current,
  std::size_t index,
  std::uint32_t components) const
{
  const bool hasBefore = index >= components;
  switch (predictor)
  {
    case None:
      return 0;
    case TupleBefore:
      return hasBefore ? current[index - components] : 0;
    case LastFrame:
      return this->Last[index];
    case LastFrameMoved:
      return hasBefore ? static_cast<std::int64_t>(static_cast<std::uint64_t>(this->Last[index]) +
                           static_cast<std::uint64_t>(current[index - components]) -
                           static_cast<std::uint64_t>(this->Last[index - components]))
                       : this->Last[index];
  }
  return 0;
}

void ExactArrayCoder::Encode(RangeEncoder& coder, const DataArray& input)
{
  if (input.Type == ValueType::String)
  {
    this->EncodeStrings(coder, input);
    return;
  }
  const std::uint32_t components = input.Components;
  const std::size_t values = input.Tuples * components;
  std::vector<std::int64_t> current(values);
  for (std::size_t i = 0; i < values; ++i)
  {
    current[i] = IntegerAt(input, i);
  }
  const bool temporal = this->HasLast && this->Last.size() == values;
  std::vector<std::int64_t> residuals(values);
  for (std::uint32_t c = 0; c < components; ++c)
  {
    Predictor best = None;
    double bestCost = std::numeric_limits<double>::infinity();
    for (const Predictor predictor : { None, TupleBefore, LastFrame, LastFrameMoved })
    {
      if (!temporal && (predictor == LastFrame || predictor == LastFrameMoved))
      {
        continue;
      }
      double cost = 0.0;
      for (std::size_t i = c; i < values; i += components)
      {
        const std::int64_t residual = Wrapped(input.Type,
          static_cast<std::uint64_t>(current[i]) -
            static_cast<std::uint64_t>(this->Predict(predictor, current, i, components)));
        cost += std::log2(1.0 + static_cast<double>(Magnitude(residual)));
      }
      if (cost < bestCost)
      {
        bestCost = cost;
        best = predictor;
      }
    }
    this->PredictorModel.Encode(coder, best);
    std::int64_t before = 0;
    for (std::size_t i = c; i < values; i += components)
    {
      const std::int64_t residual = Wrapped(input.Type,
        static_cast<std::uint64_t>(current[i]) -
          static_cast<std::uint64_t>(this->Predict(best, current, i, components)));
      ResidualEvidence evidence;
      if (i >= components)
      {
        evidence.Add(before);
      }
      this->Models.EncodeWide(coder, residual, evidence);
      before = residual;
    }
  }
  this->Last = std::move(current);
  this->HasLast = true;
}

void ExactArrayCoder::Decode(RangeDecoder& coder,
  DataArray& reconstruction,
  std::uint64_t maximumSymbols)
{
  if (reconstruction.Type == ValueType::String)
  {
    this->DecodeStrings(coder, reconstruction, maximumSymbols);
    return;
  }
  const std::uint32_t components = reconstruction.Components;
  const std::size_t values = reconstruction.Tuples * components;
  std::vector<std::int64_t> current(values);
  const bool temporal = this->HasLast && this->Last.size() == values;
  for (std::uint32_t c = 0; c < components; ++c)
  {
    const auto predictor = static_cast<Predictor>(this->PredictorModel.Decode(coder));
    if (!temporal && (predictor == LastFrame || predictor == LastFrameMoved))
    {
      throw CodecError("array '" + reconstruction.Name + "' is predicted from a frame before it " +
        "that it does not have");
    }
    std::int64_t before = 0;
    for (std::size_t i = c; i < values; i += components)
    {
      ResidualEvidence evidence;
      if (i >= components)
      {
        evidence.Add(before);
      }
      const std::int64_t residual = this->Models.DecodeWide(coder, evidence);
      current[i] =
        Rebuilt(reconstruction.Type, this->Predict(predictor, current, i, components), residual);
      SetInteger(reconstruction, i, current[i]);
      before = residual;
    }
  }
  if (reconstruction.Type == ValueType::Bit)
  {
    for (std::size_t i = 0; i < values; ++i)
    {
      if (current[i] > 1)
      {
        throw CodecError("bit array '" + reconstruction.Name + "' decodes to " +
          std::to_string(current[i]) + " at value " + std::to_string(i));
      }
    }
  }
  this->Last = std::move(current);
  this->HasLast = true;
}

void ExactArrayCoder::EncodeStrings(RangeEncoder& coder, const DataArray& input)
{
  const bool temporal = this->HasLast && this->LastStrings.size() == input.Strings.size();
  for (std::size_t i = 0; i < input.Strings.size(); ++i)
  {
    const std::string& value = input.Strings[i];
    if (temporal)
    {
      const bool same = value == this->LastStrings[i];
      coder.Encode(this->SameString, same ? 1 : 0);
      if (same)
      {
        continue;
      }
    }
    this->StringLength.Encode(coder, value.size());
    for (const char character : value)
    {
      this->StringByte.Encode(coder, static_cast<std::uint8_t>(character));
    }
  }
  this->LastStrings = input.Strings;
  this->HasLast = true;
}

void ExactArrayCoder::DecodeStrings(RangeDecoder& coder,
  DataArray& reconstruction,
  std::uint64_t maximumSymbols)
{
  const bool temporal = this->HasLast && this->LastStrings.size() == reconstruction.Strings.size();
  for (std::size_t i = 0; i < reconstruction.Strings.size(); ++i)
  {
    if (temporal && coder.Decode(this->SameString) == 1)
    {
      reconstruction.Strings[i] = this->LastStrings[i];
      continue;
    }
    const std::uint64_t length = this->StringLength.Decode(coder);
    if (length > maximumSymbols)
    {
      throw CodecError("string " + std::to_string(i) + " of array '" + reconstruction.Name +
        "' declares " + std::to_string(length) + " bytes, more than its stream can hold");
    }
    std::string value(length, '\0');
    for (char& character : value)
    {
      character = static_cast<char>(this->StringByte.Decode(coder));
    }
    reconstruction.Strings[i] = std::move(value);
  }
  this->LastStrings = reconstruction.Strings;
  this->HasLast = true;
}

std::size_t ExactArrayCoder::StateBytes() const
{
  std::size_t bytes = sizeof(*this) + this->Last.size() * sizeof(std::int64_t);
  for (const std::string& value : this->LastStrings)
  {
    bytes += sizeof(value) + value.capacity();
  }
  return bytes;
}

} // namespace aoc
