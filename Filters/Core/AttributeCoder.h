// The point, cell and field arrays of a frame: the attribute section of a packet (Docs/FORMAT.md,
// "Attribute section"). An intra frame stores the arrays' schema (names, types, components,
// roles) and codes every array; a predicted frame flags which arrays it codes, and every other
// array repeats its previous frame (an array that does not change costs one bit a frame). Each
// coded array is a range-coded stream of its own, so its bytes are known, coded by FieldCoder
// (float32, float64) or ExactArrayCoder (everything else).
#ifndef AffineOctreeAttributeCoder_h
#define AffineOctreeAttributeCoder_h

#include "AffineOctreeCodec.h"
#include "ArrayCompanion.h"
#include "ExactArrayCoder.h"
#include "FieldCoder.h"
#include "MeshNeighbours.h"
#include "ModeCoder.h"

#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

namespace aoc
{

class AttributeCoder
{
public:
  /// Whether the intra period carries arrays (its predicted packets then have the 6.0 layout).
  bool HasArrays() const { return !this->Reconstructed.Arrays.empty(); }
  /// Whether `attributes` differ from the period's arrays in number, order or layout, which
  /// takes an intra frame.
  bool SchemaDiffers(const AttributeSet& attributes) const;

  /// Starts an intra period: the section holding the schema and every array (empty without
  /// arrays). `statistics` gets one entry an array.
  std::vector<std::uint8_t> EncodeIntra(const AttributeSet& attributes,
    const Topology& topology,
    const FieldSettings& settings,
    std::vector<ArrayStatistics>& statistics);
  /// The section of a predicted frame (same schema). `repeated` tells whether every array
  /// repeats its previous frame, in which case the state is that of a still frame.
  std::vector<std::uint8_t> EncodePredicted(const AttributeSet& attributes,
    const FieldSettings& settings,
    std::vector<ArrayStatistics>& statistics,
    bool& repeated);

  /// Decoders throw CodecError on a section they cannot decode whole; callers decode into a copy
  /// to keep their state on a corrupt packet.
  void DecodeIntra(ByteSpan section, const Topology& topology);
  void DecodePredicted(ByteSpan section);
  /// A still frame: every array repeats its previous frame.
  void Repeat();
  /// The bytes each array took in the last decoded section.
  const std::vector<std::size_t>& DecodedBytes() const { return this->Bytes; }
  /// The absolute bound each float array was last coded under, per component; empty for exact
  /// arrays and for float arrays coded bit for bit (every bound 0).
  std::vector<std::vector<double>> DecodedBounds() const;

  const AttributeSet& Reconstruction() const { return this->Reconstructed; }
  std::size_t StateBytes() const;

private:
  using ArrayCoder = std::variant<FieldCoder, ExactArrayCoder>;
  std::vector<ArrayCoder> Coders;
  AttributeSet Reconstructed;
  std::shared_ptr<const MeshNeighbours> PointNeighbours, CellNeighbours;
  /// Set when a point array has a cell array of the same quantity (CompanionOf).
  std::shared_ptr<const PointCells> Incidence;
  std::uint64_t Points = 0, Cells = 0;
  std::vector<std::size_t> Bytes;
  /// The arrays' indices in the order their streams are coded: the cell arrays first (so a
  /// point array can be predicted from its cell array), then the others, each in schema order.
  std::vector<std::size_t> CodingOrder;

  void Start(const AttributeSet& schema, const Topology& topology);
  std::shared_ptr<const MeshNeighbours> NeighboursOf(const DataArray& array) const;
  /// The float cell array of the same name and components as point array `index`, or null.
  const DataArray* CellArrayOf(std::size_t index) const;
  /// This frame's companion prediction of float array `index` (FieldCoder): the means of its cell
  /// array over each point's cells (CellArrayOf), else for a one-component array the norms of the
  /// last float array before it at its location with more than one component; else empty.
  std::vector<double> CompanionOf(std::size_t index) const;
  std::size_t EncodeArray(std::size_t index,
    const DataArray& input,
    const std::vector<double>& allowed,
    std::vector<std::uint8_t>& section);
  void DecodeArray(std::size_t index, ByteSpan section, std::size_t& position);
};

} // namespace aoc

#endif
