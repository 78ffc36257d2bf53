// What each point, cell and field array of a sequence cost and how close it came to its bound,
// summed over the frames: the per-array rows of `aoctree info`, of the encoder's statistics and
// of the Python package's info(), made in one place so that they never disagree.
#ifndef AffineOctreeArrayReport_h
#define AffineOctreeArrayReport_h

#include "DataArrays.h"
#include "JsonWriter.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aoc
{

class ArrayReport
{
public:
  /// Adds one frame: its arrays and what each cost (FrameStatistics::Arrays, in the same order;
  /// an empty or shorter list leaves the bytes of the arrays it misses unknown). Arrays are told
  /// apart by location and name, so a layout change mid-sequence keeps one row per array.
  void AddFrame(const AttributeSet& arrays, const std::vector<ArrayStatistics>& statistics);
  /// Coded bytes of every array over every frame.
  std::size_t CodedBytes() const;
  /// Bytes of every array's values over every frame, as the front ends hold them.
  double RawBytes() const;
  /// Writes a JSON list with one object per array, in the order the arrays first appeared:
  /// name, location, type, components, tuples, raw_bytes, bytes (null if unknown), ratio,
  /// bound ("lossless" or the largest absolute bound per component), and, when the encoder
  /// measured them, max_error per component and max_error_over_bound (worst over frames and
  /// components).
  void Write(JsonWriter& json) const;

private:
  struct Row
  {
    std::string Name;
    ArrayLocation Location = ArrayLocation::Point;
    ValueType Type = ValueType::Float32;
    std::uint32_t Components = 1;
    std::uint64_t Tuples = 0;
    double RawBytes = 0.0;
    std::size_t Bytes = 0;
    bool BytesKnown = true;
    bool Lossless = true;
    std::vector<double> Bound;
    std::vector<double> MaxError;
    double MaxErrorOverBound = 0.0;
  };
  std::vector<Row> Rows;
  Row& RowOf(const DataArray& array);
};

} // namespace aoc

#endif
