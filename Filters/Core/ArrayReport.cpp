#include "ArrayReport.h"

#include <algorithm>
#include <limits>

namespace aoc
{
namespace
{
double RawBytesOf(const DataArray& array)
{
  if (array.Type != ValueType::String)
  {
    return static_cast<double>(array.Values.size());
  }
  double bytes = 0.0;
  for (const std::string& text : array.Strings)
  {
    bytes += static_cast<double>(text.size() + 1); // with its terminating zero, as VTK holds it
  }
  return bytes;
}

void TakeLargest(std::vector<double>& largest, const std::vector<double>& values)
{
  largest.resize(std::max(largest.size(), values.size()), 0.0);
  for (std::size_t c = 0; c < values.size(); ++c)
  {
    largest[c] = std::max(largest[c], values[c]);
  }
}
} // namespace

ArrayReport::Row& ArrayReport::RowOf(const DataArray& array)
{
  for (Row& row : this->Rows)
  {
    if (row.Location == array.Location && row.Name == array.Name)
    {
      return row;
    }
  }
  Row row;
  row.Name = array.Name;
  row.Location = array.Location;
  this->Rows.push_back(row);
  return this->Rows.back();
}

void ArrayReport::AddFrame(const AttributeSet& arrays,
  const std::vector<ArrayStatistics>& statistics)
{
  for (std::size_t i = 0; i < arrays.Arrays.size(); ++i)
  {
    const DataArray& array = arrays.Arrays[i];
    Row& row = this->RowOf(array);
    row.Type = array.Type;
    row.Components = array.Components;
    row.Tuples = array.Tuples;
    row.RawBytes += RawBytesOf(array);
    if (i >= statistics.size())
    {
      row.BytesKnown = false;
      continue;
    }
    const ArrayStatistics& cost = statistics[i];
    row.Bytes += cost.Bytes;
    if (!cost.AbsoluteBound.empty())
    {
      row.Lossless = false;
      TakeLargest(row.Bound, cost.AbsoluteBound);
    }
    TakeLargest(row.MaxError, cost.MaxError);
    for (std::size_t c = 0; c < cost.MaxError.size(); ++c)
    {
      const double bound = c < cost.AbsoluteBound.size() ? cost.AbsoluteBound[c] : 0.0;
      const double error = cost.MaxError[c];
      const double ratio = error == 0.0 ? 0.0
        : bound > 0.0                   ? error / bound
                                        : std::numeric_limits<double>::infinity();
      row.MaxErrorOverBound = std::max(row.MaxErrorOverBound, ratio);
    }
  }
}

std::size_t ArrayReport::CodedBytes() const
{
  std::size_t bytes = 0;
  for (const Row& row : this->Rows)
  {
    bytes += row.Bytes;
  }
  return bytes;
}

double ArrayReport::RawBytes() const
{
  double bytes = 0.0;
  for (const Row& row : this->Rows)
  {
    bytes += row.RawBytes;
  }
  return bytes;
}

void ArrayReport::Write(JsonWriter& json) const
{
  json.BeginArray();
  for (const Row& row : this->Rows)
  {
    json.BeginObject();
    json.Key("name").Value(row.Name);
    json.Key("location").Value(ArrayLocationName(row.Location));
    json.Key("type").Value(ValueTypeName(row.Type));
    json.Key("components").Value(static_cast<std::size_t>(row.Components));
    json.Key("tuples").Value(static_cast<std::size_t>(row.Tuples));
    json.Key("raw_bytes").Value(row.RawBytes);
    if (row.BytesKnown)
    {
      json.Key("bytes").Value(row.Bytes);
      json.Key("ratio").Value(row.Bytes > 0 ? row.RawBytes / static_cast<double>(row.Bytes) : 0.0);
    }
    else
    {
      json.Key("bytes").Null();
      json.Key("ratio").Null();
    }
    if (row.Lossless)
    {
      json.Key("bound").Value("lossless");
    }
    else
    {
      json.Key("bound").Value(row.Bound);
    }
    if (!row.MaxError.empty())
    {
      json.Key("max_error").Value(row.MaxError);
      json.Key("max_error_over_bound").Value(row.MaxErrorOverBound);
    }
    json.EndObject();
  }
  json.EndArray();
}

} // namespace aoc
