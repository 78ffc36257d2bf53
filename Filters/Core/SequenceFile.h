// Whole sequences, as the command-line tool and the Python binding both code them: which frames are
// keyframes, opening only intact files, and decoding every frame with errors that name it.
#ifndef SequenceFile_h
#define SequenceFile_h

#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace aoc
{

/// True for frame 0 and every KeyframeInterval-th frame: the frames an encoder codes intra
/// whatever their content.
bool IsScheduledKeyframe(const CodecParameters& parameters, std::size_t frame);

/// Opens `path` and refuses what cannot be decoded whole (missing, damaged or empty files): a
/// decoder fed half a sequence would silently lose frames. Throws CodecError "<path>: <reason>".
void OpenIntactFile(FileReader& reader, const std::string& path);

/// Decodes every frame in order with `threads` threads (CodecParameters::Threads); `visit` sees
/// each reconstruction. Returns the seconds spent in the decoder alone. Throws CodecError
/// "<path>: frame F (byte B): <reason>".
double DecodeFile(FileReader& reader,
  const std::string& path,
  int threads,
  const std::function<void(std::size_t, const FrameDecoder&)>& visit);

std::size_t CellCount(const Topology& topology);

} // namespace aoc

#endif
