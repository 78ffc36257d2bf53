#include "PartsCommand.h"

#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"
#include "MeshSequence.h"
#include "OutputFiles.h"
#include "PieceIndex.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace aoctree
{

void EncodeParts(const std::string& input,
  const std::vector<std::string>& parts,
  const std::string& output,
  const PartEncoder& encode)
{
  aoc::PieceIndex index;
  index.Hierarchy = aoc::PieceHierarchy::MultiBlock;
  for (std::size_t part = 0; part < parts.size(); ++part)
  {
    aoc::PieceEntry entry;
    entry.FileName = aoc::PieceFileName(output, 0, static_cast<int>(part));
    entry.Path = { { static_cast<std::uint32_t>(part), "" }, { 0, "" } };
    const std::string file = aoc::PieceFilePath(output, entry);
    fs::create_directories(fs::path(file).parent_path());
    std::printf("part %s: ", parts[part].c_str());
    encode(parts[part], file);

    aoc::FileReader reader;
    reader.Open(file);
    const std::vector<double> times = reader.TimeValues();
    if (part == 0)
    {
      index.TimeValues = times;
    }
    else if (times != index.TimeValues)
    {
      throw std::runtime_error(input + ": part " + parts[part] +
        " has other time steps than part " + parts[0] + " (the parts of a collection share them)");
    }
    entry.NumberOfFrames = static_cast<std::uint32_t>(times.size());
    entry.FileSize = reader.FileSize();
    index.Pieces.push_back(entry);
  }
  aoc::WritePieceIndex(output, index);
  std::printf("wrote the piece index %s: %zu parts, one piece file each in %s/\n",
    output.c_str(),
    parts.size(),
    (fs::path(output).parent_path() / fs::path(output).stem()).string().c_str());
}

void DecodePieces(const std::string& input, const std::string& output, const PieceDecoder& decode)
{
  const aoc::PieceIndex index = aoc::ReadPieceIndex(input);
  const fs::path folder = fs::path(output).parent_path();
  const std::string stem = fs::path(output).stem().string();
  std::vector<PvdEntry> collection;
  for (std::size_t piece = 0; piece < index.Pieces.size(); ++piece)
  {
    aoc::CheckPieceFile(input, index, piece);
    const fs::path pieceOutput = folder / stem / (stem + "_" + std::to_string(piece) + ".pvd");
    fs::create_directories(pieceOutput.parent_path());
    std::printf("piece %zu: ", piece);
    decode(piece, aoc::PieceFilePath(input, index.Pieces[piece]), pieceOutput.string());
    for (PvdEntry entry : ReadPvd(pieceOutput.string()))
    {
      entry.File = fs::path(entry.File).lexically_relative(folder.empty() ? "." : folder).string();
      entry.Part = std::to_string(piece);
      collection.push_back(entry);
    }
  }
  std::stable_sort(collection.begin(),
    collection.end(),
    [](const PvdEntry& a, const PvdEntry& b) { return a.Time < b.Time; });
  const std::string text = PvdCollectionText(collection);
  TemporaryOutput temporary(output, TemporaryOutput::Kind::File);
  WriteAll(temporary.Descriptor(), text.data(), text.size(), temporary.Path());
  temporary.Close();
  temporary.MoveOnto(output);
  std::printf("wrote %s: %zu pieces as parts, their frames in %s/\n",
    output.c_str(),
    index.Pieces.size(),
    (folder / stem).string().c_str());
}

std::string PartStatsPath(const std::string& statsJson, const std::string& part)
{
  const fs::path path(statsJson);
  return (path.parent_path() / (path.stem().string() + "_part" + part + path.extension().string()))
    .string();
}

std::string DescribePieceIndex(const std::string& path)
{
  const aoc::PieceIndex index = aoc::ReadPieceIndex(path);
  static const char* const hierarchies[] = {
    "partitioned data set", "multiblock", "partitioned data set collection"
  };
  std::ostringstream text;
  text << path << ": piece index, format " << aoc::PieceIndexMajorVersion << "."
       << aoc::PieceIndexMinorVersion << ", " << index.Pieces.size() << " pieces of a "
       << hierarchies[static_cast<int>(index.Hierarchy)] << ", " << index.TimeValues.size()
       << " frames";
  for (std::size_t piece = 0; piece < index.Pieces.size(); ++piece)
  {
    const aoc::PieceEntry& entry = index.Pieces[piece];
    text << "\n  piece " << piece << ": " << entry.FileName << ", " << entry.FileSize << " bytes";
    try
    {
      aoc::CheckPieceFile(path, index, piece);
    }
    catch (const aoc::CodecError& error)
    {
      text << " (" << error.what() << ")";
    }
  }
  return text.str();
}

} // namespace aoctree
