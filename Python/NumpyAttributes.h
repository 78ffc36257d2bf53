// The point, cell and field arrays of a sequence as numpy sees them: one [frames, tuples] or
// [frames, tuples, components] array per name, cut into the codec core's per-frame DataArrays for
// the encoder, and gathered back from the decoder's.
#ifndef NumpyAttributes_h
#define NumpyAttributes_h

#include "DataArrays.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

namespace affineoctree
{

/// Arrays taken from Python (checked by affineoctree/_codec.py: C-contiguous, native byte order,
/// a supported dtype, `frames` frames). Holds references to them, so that FrameAttributes can
/// run without the interpreter lock.
class NumpyAttributeSource
{
public:
  /// `arrays`: (name, location: "point" | "cell" | "field", array) tuples.
  NumpyAttributeSource(const pybind11::list& arrays, std::size_t frames);
  /// Frame `f` of every array, in the order given. Needs no interpreter lock.
  void FrameAttributes(std::size_t f, aoc::AttributeSet& attributes) const;
  bool Empty() const { return this->Arrays.empty(); }

private:
  struct Source
  {
    aoc::DataArray Layout;
    const std::uint8_t* Data = nullptr;
    std::size_t FrameBytes = 0;
    pybind11::array Keep;
  };
  std::vector<Source> Arrays;
};

/// Collects the decoder's arrays frame after frame; Result() gives the dicts load() returns.
class NumpyAttributeSink
{
public:
  /// Needs no interpreter lock. Throws aoc::CodecError naming `path` and the frame if the arrays
  /// differ from frame 0's (numpy holds one layout for all frames) or are strings.
  void AddFrame(std::size_t f, const aoc::AttributeSet& attributes, const std::string& path);
  /// {"point_data": {...}, "cell_data": {...}, "field_data": {...}}, arrays [F, N] or [F, N, C].
  pybind11::dict Result(std::size_t frames);

private:
  struct Gathered
  {
    aoc::DataArray Layout;
    std::vector<std::uint8_t> Values;
  };
  std::vector<Gathered> Arrays;
};

} // namespace affineoctree

#endif
