// The arrays a simulation writes beside its points (point, cell and field data), as the codec core
// sees them: plain typed values with their name, layout and attribute roles, and the bound each
// floating-point array is coded under. Front ends (VTK, the command-line tool, Python) convert
// their own arrays to these and back; the core knows nothing of their array classes.
#ifndef AffineOctreeDataArrays_h
#define AffineOctreeDataArrays_h

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace aoc
{

/// How the values of an array are stored. Integers, bits and strings are always lossless;
/// Float32 and Float64 are coded under their ArrayBound.
enum class ValueType : std::uint8_t
{
  Int8 = 0,
  UInt8 = 1,
  Int16 = 2,
  UInt16 = 3,
  Int32 = 4,
  UInt32 = 5,
  Int64 = 6,
  UInt64 = 7,
  Float32 = 8,
  Float64 = 9,
  /// One byte (0 or 1) a value in DataArray::Values.
  Bit = 10,
  /// Values in DataArray::Strings, one string a value.
  String = 11,
};
constexpr int NumberOfValueTypes = 12;
/// Bytes a value of `type` takes in DataArray::Values (0 for String).
std::size_t ValueBytes(ValueType type);
bool IsFloatingPoint(ValueType type);
/// "int8", ..., "float64", "bit", "string", for messages and reports.
const char* ValueTypeName(ValueType type);

/// What an array is attached to.
enum class ArrayLocation : std::uint8_t
{
  /// One tuple a point.
  Point = 0,
  /// One tuple a cell.
  Cell = 1,
  /// Any number of tuples (vtkFieldData of the data set).
  Field = 2,
};
const char* ArrayLocationName(ArrayLocation location);

/// Bit flags: which active attribute of its point or cell data the array is (VTK's
/// vtkDataSetAttributes::AttributeTypes, each as 1 << type).
namespace ArrayRole
{
constexpr std::uint32_t Scalars = 1u << 0;
constexpr std::uint32_t Vectors = 1u << 1;
constexpr std::uint32_t Normals = 1u << 2;
constexpr std::uint32_t TCoords = 1u << 3;
constexpr std::uint32_t Tensors = 1u << 4;
constexpr std::uint32_t GlobalIds = 1u << 5;
constexpr std::uint32_t PedigreeIds = 1u << 6;
constexpr std::uint32_t EdgeFlag = 1u << 7;
constexpr std::uint32_t Tangents = 1u << 8;
constexpr std::uint32_t RationalWeights = 1u << 9;
constexpr std::uint32_t HigherOrderDegrees = 1u << 10;
}

/// One array of one frame. Values are native (little-endian) values, tuple after tuple, every
/// component of a tuple together: Tuples x Components of them.
struct DataArray
{
  std::string Name;
  ArrayLocation Location = ArrayLocation::Point;
  ValueType Type = ValueType::Float32;
  /// The front end's own type code (VTK's data type id, e.g. VTK_CHAR vs VTK_SIGNED_CHAR, or
  /// VTK_ID_TYPE vs VTK_LONG_LONG), stored and given back untouched so the same class is rebuilt.
  int SourceType = 0;
  std::uint32_t Components = 1;
  std::uint64_t Tuples = 0;
  /// Empty, or one name per component.
  std::vector<std::string> ComponentNames;
  /// ArrayRole flags.
  std::uint32_t Roles = 0;
  std::vector<std::uint8_t> Values;
  std::vector<std::string> Strings;

  /// Equal in every respect, values bit for bit (NaN payloads included).
  bool operator==(const DataArray& other) const;
  bool operator!=(const DataArray& other) const { return !(*this == other); }
  /// Same name, location, types, components, component names and roles; values not compared.
  bool SameLayout(const DataArray& other) const;
};

/// Every array of one frame, in the order the front end gives them (the decoder gives them back in
/// the same order).
struct AttributeSet
{
  std::vector<DataArray> Arrays;
  bool operator==(const AttributeSet& other) const { return this->Arrays == other.Arrays; }
  bool operator!=(const AttributeSet& other) const { return !(*this == other); }
  /// Throws CodecError naming the array if its sizes disagree with its type, components and
  /// tuples, or if a point (cell) array does not have `points` (`cells`) tuples.
  void Validate(std::uint64_t points, std::uint64_t cells) const;
};

/// Empty if `next` holds the same arrays as `previous`, in the same order and layout
/// (DataArray::SameLayout); otherwise what changed, for a warning ("point array 'p' added").
std::string DescribeLayoutChange(const AttributeSet& previous, const AttributeSet& next);

/// The bound a floating-point array is coded under.
struct ArrayBound
{
  enum class Kind : std::uint8_t
  {
    /// Value x the range of each component over the frames coded so far (frame 0 up to the
    /// current one), per component: the first frame alone may have a zero range.
    Relative = 0,
    /// Value, in the array's own units, for every component.
    Absolute = 1,
    /// Every value bit for bit.
    Lossless = 2,
  };
  Kind Type = Kind::Relative;
  double Value = 1e-3;
};

/// How the encoder codes arrays; not stored in the stream (the bounds it used are).
struct FieldSettings
{
  /// The relative bound of every floating-point array without an override.
  double FieldError = 1e-3;
  /// Per array name (point, cell or field array of that name).
  std::map<std::string, ArrayBound> Overrides;
  /// Throws CodecError naming a negative, NaN or out-of-range bound.
  void Validate() const;
  /// The bound of the array named `name`.
  ArrayBound BoundOf(const std::string& name) const;
};

/// What one array cost in one frame (FrameStatistics::Arrays, in AttributeSet order).
struct ArrayStatistics
{
  std::size_t Bytes = 0;
  /// The absolute bound the array was coded under in this frame, per component (empty for
  /// lossless arrays).
  std::vector<double> AbsoluteBound;
  /// Largest |decoded - input| over the array's values in this frame, per component (encoder only).
  std::vector<double> MaxError;
};

} // namespace aoc

#endif
