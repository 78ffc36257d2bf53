// The field encoder's passes over every value of a frame (FieldCoder::Observe, AllowedBounds,
// LargestErrors; TupleNorms, the companion of a magnitude), on float32 and float64 arrays of
// several components with non-finite values: each component's figures are its own values' alone,
// and non-finite values count for nothing.
#include "AocTestSupport.h"
#include "ArrayCompanion.h"
#include "FieldCoder.h"
#include "FieldTestSupport.h"

#include <limits>
#include <string>
#include <vector>

namespace
{
using aoc::ArrayLocation;
using aoc::ValueType;

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Inf = std::numeric_limits<double>::infinity();

template<class T>
aoc::DataArray Array(ValueType type, std::uint32_t components, const std::vector<double>& values)
{
  return aoctest::MakeArray(
    "a", ArrayLocation::Point, type, components, std::vector<T>(values.begin(), values.end()));
}

template<class T>
void TestPasses(ValueType type, const std::string& label)
{
  // Three components, four tuples.
  const std::vector<double> frame0 = { 1, -2, NaN, 4, Inf, 0.5, -3, 6, 2, 2, -1, -Inf };
  const aoc::DataArray input = Array<T>(type, 3, frame0);
  aoc::FieldCoder coder;
  coder.Observe(input);
  const aoc::ArrayBound half{ aoc::ArrayBound::Kind::Relative, 0.5 };
  const std::vector<double> first = coder.AllowedBounds(input, half);
  AOC_CHECK_MSG((first == std::vector<double>{ 3.5, 4.0, 0.75 }), label);

  // The range grows with a later frame's values (component 0 to 10, component 2 down to -1).
  const std::vector<double> frame1 = { 10, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0 };
  coder.Observe(Array<T>(type, 3, frame1));
  const std::vector<double> second = coder.AllowedBounds(input, half);
  AOC_CHECK_MSG((second == std::vector<double>{ 6.5, 4.0, 1.5 }), label);

  std::vector<double> rebuilt = frame0;
  rebuilt[6] = -2.5;   // component 0: 0.5
  rebuilt[10] = -1.25; // component 1: 0.25
  rebuilt[2] = 7;      // component 2: against a NaN, not counted
  rebuilt[8] = 2.125;  // component 2: 0.125
  const std::vector<double> largest =
    aoc::FieldCoder::LargestErrors(input, Array<T>(type, 3, rebuilt));
  AOC_CHECK_MSG((largest == std::vector<double>{ 0.5, 0.25, 0.125 }), label);

  // Two components: a non-finite value counts as 0.
  const std::vector<double> vectors = { 3, 4, NaN, 2, Inf, -Inf, 5, -12 };
  const std::vector<double> norms = aoc::TupleNorms(Array<T>(type, 2, vectors));
  AOC_CHECK_MSG((norms == std::vector<double>{ 5, 2, 0, 13 }), label);
}
}

int main()
{
  TestPasses<float>(ValueType::Float32, "float32");
  TestPasses<double>(ValueType::Float64, "float64");
  return aoctest::Finish("TestFieldValuePasses");
}
