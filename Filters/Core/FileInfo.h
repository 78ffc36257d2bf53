// The description of an .aoc file that `aoctree info` prints and `affineoctree.info()` returns:
// one report, made in one place, so the two never disagree.
#ifndef FileInfo_h
#define FileInfo_h

#include <string>
#include <vector>

namespace aoc
{

/// Decodes every frame of the intact file `path` (OpenIntactFile) with `threads` threads and
/// returns the report as a JSON object. Throws CodecError as DecodeFile does.
std::string DescribeFile(const std::string& path, int threads);

/// The middle value (the mean of the two middle ones for an even count); 0 when empty.
double Median(std::vector<double> values);

} // namespace aoc

#endif
