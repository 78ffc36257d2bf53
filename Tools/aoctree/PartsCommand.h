// Multi-part .pvd collections (the parts a parallel run wrote, several DataSets a time step with
// `part=`) in the command-line tool: one piece file per part and a piece index listing them
// (Docs/FORMAT.md, "Piece index"), which ParaView's piece reader opens as the multiblock its .pvd
// reader gives.
#ifndef PartsCommand_h
#define PartsCommand_h

#include <cstddef>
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

/// Decodes piece `piece`'s file into a single-part .pvd.
using PieceDecoder = std::function<
  void(std::size_t piece, const std::string& pieceFile, const std::string& pieceOutput)>;

/// Decodes every piece of the piece index INPUT through `decode` into `<stem>/<stem>_<k>.pvd`
/// beside OUTPUT (a .pvd), then writes OUTPUT: a multi-part collection, piece k's frames as part
/// k, which ParaView's .pvd reader opens as a multiblock of one block a piece. Throws
/// aoc::CodecError naming the piece if a piece file is missing or not the one the index recorded.
void DecodePieces(const std::string& input, const std::string& output, const PieceDecoder& decode);

/// --stats-json FILE for one part: FILE with "_part<part>" before its extension.
std::string PartStatsPath(const std::string& statsJson, const std::string& part);

/// What `aoctree info` says of a piece index: its pieces, their frames, files and sizes.
std::string DescribePieceIndex(const std::string& path);

} // namespace aoctree

#endif
