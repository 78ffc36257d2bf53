// The description of an .aoc file that `aoctree info` prints and `affineoctree.info()` returns:
// one report, made in one place, so the two never disagree.
#ifndef FileInfo_h
#define FileInfo_h

#include "AffineOctreeCodec.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace aoc
{

/// Decodes every frame of the intact file `path` (OpenIntactFile) with `threads` threads and
/// returns the report as a JSON object; `frameDone` (if set) sees each decoded frame with the
/// number of frames in the file, for progress reports. Throws CodecError as DecodeFile does.
std::string DescribeFile(const std::string& path,
  int threads,
  const std::function<void(std::size_t frame, std::size_t frames, const FrameDecoder&)>&
    frameDone = {});

/// The middle value (the mean of the two middle ones for an even count); 0 when empty.
double Median(std::vector<double> values);

} // namespace aoc

#endif
