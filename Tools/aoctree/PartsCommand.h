// Multi-part .pvd collections (the parts a parallel run wrote, several DataSets a time step with
// `part=`) in the command-line tool: one piece file per part and a piece index listing them
// (Docs/FORMAT.md, "Piece index"), which ParaView's piece reader opens as the multiblock its .pvd
// reader gives.
#ifndef PartsCommand_h
#define PartsCommand_h

#include <functional>
#include <string>
#include <vector>

namespace aoctree
{

/// Encodes part `part` of the input into `pieceFile` (an ordinary .aoc).
using PartEncoder = std::function<void(const std::string& part, const std::string& pieceFile)>;

/// Encodes every part of INPUT through `encode` into `<stem>/<stem>_0_<k>.aoc` beside OUTPUT,
/// then writes the piece index OUTPUT (the parts as blocks [k][0], as ParaView's .pvd reader nests
/// them). Throws std::runtime_error if the parts do not share their time steps.
void EncodeParts(const std::string& input,
  const std::vector<std::string>& parts,
  const std::string& output,
  const PartEncoder& encode);

/// --stats-json FILE for one part: FILE with "_part<part>" before its extension.
std::string PartStatsPath(const std::string& statsJson, const std::string& part);

/// What `aoctree info` says of a piece index: its pieces, their frames, files and sizes.
std::string DescribePieceIndex(const std::string& path);

} // namespace aoctree

#endif
