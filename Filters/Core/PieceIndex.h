// The piece index of a data-parallel .aoc time series: a small file that lists the pieces (one
// ordinary .aoc file each, written by the rank that held the piece) with their place in the
// composite hierarchy, as ParaView's .pvtu/.vtm list theirs. The byte layout is specified in
// Docs/FORMAT.md ("Piece index"); no VTK here.
#ifndef PieceIndex_h
#define PieceIndex_h

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aoc
{

/// The first bytes of every piece index (an ordinary .aoc file starts "AOCTREE\0").
constexpr char PieceIndexMagic[8] = { 'A', 'O', 'C', 'T', 'P', 'I', 'D', 'X' };
constexpr std::uint16_t PieceIndexMajorVersion = 6;
constexpr std::uint16_t PieceIndexMinorVersion = 0;

/// What the pieces are leaves of; the reader rebuilds the same kind of data set.
enum class PieceHierarchy : std::uint8_t
{
  /// Plain data sets split over ranks: one partition per piece (vtkPartitionedDataSet).
  Partitioned = 0,
  /// Leaves of nested blocks (vtkMultiBlockDataSet, multi-part .pvd).
  MultiBlock = 1,
  /// Partitions of named partitioned data sets (vtkPartitionedDataSetCollection).
  PartitionedCollection = 2
};

/// One step from a composite data set down to a child: the child's index and name ("" if none).
struct HierarchyLevel
{
  std::uint32_t ChildIndex = 0;
  std::string Name;
  bool operator==(const HierarchyLevel& other) const
  {
    return this->ChildIndex == other.ChildIndex && this->Name == other.Name;
  }
  bool operator<(const HierarchyLevel& other) const
  {
    return this->ChildIndex != other.ChildIndex ? this->ChildIndex < other.ChildIndex
                                                : this->Name < other.Name;
  }
};

struct PieceEntry
{
  /// The piece's .aoc file, relative to the index's folder, '/'-separated, never leaving it.
  std::string FileName;
  /// From the root down to the leaf; the last level is the leaf's own index and name.
  std::vector<HierarchyLevel> Path;
  std::uint32_t NumberOfFrames = 0;
  /// The piece file's size when the index was written: a replaced or cut piece is caught before
  /// any of it is decoded.
  std::uint64_t FileSize = 0;
};

struct PieceIndex
{
  PieceHierarchy Hierarchy = PieceHierarchy::Partitioned;
  /// The time of every frame, shared by all pieces.
  std::vector<double> TimeValues;
  std::vector<PieceEntry> Pieces;
};

/// The index's bytes. Throws CodecError if an entry cannot be stored (see ValidatePieceIndex).
std::vector<std::uint8_t> SerializePieceIndex(const PieceIndex& index);
/// Throws CodecError naming `source` and the byte offset of the first problem.
PieceIndex ParsePieceIndex(const std::uint8_t* data, std::size_t size, const std::string& source);
/// Throws CodecError naming the piece that breaks a rule: a file name that is empty, absolute or
/// leaves the index's folder, a frame count other than the index's, a path deeper than 64 levels.
void ValidatePieceIndex(const PieceIndex& index);

/// Writes the index to a temporary file beside `path` and renames it onto `path`, so readers see
/// the old index or the new one, never a part. Throws CodecError naming the path.
void WritePieceIndex(const std::string& path, const PieceIndex& index);
/// Throws CodecError naming the file (and the byte offset of a damaged field).
PieceIndex ReadPieceIndex(const std::string& path);
/// True if the file starts with PieceIndexMagic.
bool IsPieceIndexFile(const std::string& path);

/// Where piece `piece` of the index at `indexPath` lies.
std::string PieceFilePath(const std::string& indexPath, const PieceEntry& piece);
/// Throws CodecError naming the piece (number and file) if its file is missing or its size is not
/// the one the index recorded.
void CheckPieceFile(const std::string& indexPath, const PieceIndex& index, std::size_t piece);

/// The file name (relative to the index) of a rank's local leaf: "<stem>/<stem>_<rank>_<leaf>.aoc"
/// for the index "<stem>.aoc", so that every rank names its files without asking the others.
std::string PieceFileName(const std::string& indexPath, int rank, int leaf);

/// The pieces [Begin, End) that rank `rank` of `ranks` reads: contiguous shares whose sizes differ
/// by one at most; empty for the ranks past the number of pieces.
struct PieceRange
{
  std::size_t Begin = 0, End = 0;
};
PieceRange PiecesOfRank(std::size_t pieces, int rank, int ranks);

} // namespace aoc

#endif
