// Point, cell and field arrays through FrameEncoder and FrameDecoder: every value type, layout
// and role comes back; floats within their bounds (relative, absolute, lossless) in every frame
// and component, NaN and Inf bit for bit; exact types exactly; the decoder equal to the encoder's
// reconstruction; arrays that do not change cost almost nothing; a new schema is an intra frame;
// corrupt attribute sections are CodecErrors.
#include "AocCodecTestSupport.h"
#include "AocTestSupport.h"
#include "FieldTestSupport.h"
#include "SyntheticSequences.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace
{
using aoc::ArrayLocation;
using aoc::ValueType;

constexpr int Rings = 10, Segments = 14;

std::uint64_t CellsOf(const aoc::Topology& topology)
{
  return topology.Polys.NumberOfCells();
}

template<class T>
std::vector<T> Ramp(std::size_t count, int frame, double scale, double offset)
{
  std::vector<T> values(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    values[i] = static_cast<T>(offset + scale * std::sin(0.37 * i + 0.21 * frame) + 0.5 * frame);
  }
  return values;
}

/// Frame f's arrays: every value type, point, cell and field arrays, component names, roles.
aoc::AttributeSet ArraysOf(const aoctest::SphereMesh& sphere, int f)
{
  const std::vector<float> positions = sphere.Frame(f);
  const std::size_t points = sphere.Mesh.NumberOfPoints, cells = CellsOf(sphere.Mesh);
  aoc::AttributeSet set;
  std::vector<float> velocity(3 * points);
  const std::vector<float> next = sphere.Frame(f + 1);
  for (std::size_t i = 0; i < velocity.size(); ++i)
  {
    velocity[i] = next[i] - positions[i];
  }
  aoc::DataArray vectors =
    aoctest::MakeArray("velocity", ArrayLocation::Point, ValueType::Float32, 3, velocity);
  vectors.ComponentNames = { "vx", "vy", "vz" };
  vectors.Roles = aoc::ArrayRole::Vectors;
  set.Arrays.push_back(vectors);
  // A magnitude array after its vector array (FieldCoder may predict it from the vectors' norms).
  std::vector<float> speed(points);
  for (std::size_t i = 0; i < points; ++i)
  {
    speed[i] = std::sqrt(velocity[3 * i] * velocity[3 * i] +
      velocity[3 * i + 1] * velocity[3 * i + 1] + velocity[3 * i + 2] * velocity[3 * i + 2]);
  }
  set.Arrays.push_back(
    aoctest::MakeArray("speed", ArrayLocation::Point, ValueType::Float32, 1, speed));
  aoc::DataArray pressure = aoctest::MakeArray(
    "pressure", ArrayLocation::Point, ValueType::Float64, 1, Ramp<double>(points, f, 1e5, 1e6));
  pressure.Roles = aoc::ArrayRole::Scalars;
  set.Arrays.push_back(pressure);
  set.Arrays.push_back(aoctest::MakeArray(
    "stress", ArrayLocation::Cell, ValueType::Float32, 2, Ramp<float>(2 * cells, f, 3.0, -1.0)));
  aoc::DataArray ids = aoctest::MakeArray(
    "node_id", ArrayLocation::Point, ValueType::Int64, 1, Ramp<std::int64_t>(points, 0, 0.0, 0.0));
  for (std::size_t i = 0; i < points; ++i)
  {
    const std::int64_t id = static_cast<std::int64_t>(1000 + 3 * i) - (std::int64_t{ 1 } << 40);
    std::memcpy(ids.Values.data() + 8 * i, &id, 8);
  }
  ids.Roles = aoc::ArrayRole::GlobalIds;
  set.Arrays.push_back(ids);
  set.Arrays.push_back(aoctest::MakeArray(
    "material", ArrayLocation::Cell, ValueType::Int32, 1, Ramp<std::int32_t>(cells, 0, 3.0, 3.0)));
  set.Arrays.push_back(aoctest::MakeArray("counter",
    ArrayLocation::Point,
    ValueType::UInt16,
    1,
    Ramp<std::uint16_t>(points, f, 1e4, 3e4)));
  set.Arrays.push_back(aoctest::MakeArray(
    "small", ArrayLocation::Cell, ValueType::Int8, 1, Ramp<std::int8_t>(cells, f, 100.0, 0.0)));
  set.Arrays.push_back(aoctest::MakeArray("flags",
    ArrayLocation::Point,
    ValueType::UInt8,
    2,
    Ramp<std::uint8_t>(2 * points, f, 120.0, 125.0)));
  set.Arrays.push_back(aoctest::MakeArray("wide",
    ArrayLocation::Point,
    ValueType::UInt64,
    1,
    std::vector<std::uint64_t>(points, 0xFFFFFFFFFFFFFF00ull + static_cast<std::uint64_t>(f))));
  set.Arrays.push_back(aoctest::MakeArray(
    "i16", ArrayLocation::Cell, ValueType::Int16, 1, Ramp<std::int16_t>(cells, f, 3e4, 0.0)));
  set.Arrays.push_back(aoctest::MakeArray(
    "u32", ArrayLocation::Cell, ValueType::UInt32, 1, Ramp<std::uint32_t>(cells, f, 2e9, 2.1e9)));
  std::vector<std::uint8_t> ghosts(cells, 0);
  for (std::size_t c = 0; c < cells; c += 7)
  {
    ghosts[c] = 1;
  }
  set.Arrays.push_back(aoctest::MakeArray("ghost", ArrayLocation::Cell, ValueType::Bit, 1, ghosts));
  aoc::DataArray names;
  names.Name = "labels";
  names.Location = ArrayLocation::Field;
  names.Type = ValueType::String;
  names.Components = 1;
  names.Strings = { "plate", "step " + std::to_string(f / 3), "", std::string("\0x", 2) };
  names.Tuples = names.Strings.size();
  set.Arrays.push_back(names);
  set.Arrays.push_back(aoctest::MakeArray("time",
    ArrayLocation::Field,
    ValueType::Float64,
    1,
    std::vector<double>(static_cast<std::size_t>(1 + f % 3), 0.125 * f)));
  return set;
}

struct Coded
{
  std::vector<std::vector<std::uint8_t>> Packets;
  std::vector<aoc::FrameStatistics> Statistics;
  std::vector<aoc::AttributeSet> Reconstructions;
};

Coded EncodeAll(const aoc::CodecParameters& parameters,
  const std::vector<std::vector<float>>& frames,
  const aoc::Topology& topology,
  const std::vector<aoc::AttributeSet>& arrays)
{
  Coded coded;
  aoc::FrameEncoder encoder(parameters);
  for (std::size_t f = 0; f < frames.size(); ++f)
  {
    const bool keyframe = parameters.KeyframeInterval > 0 &&
      f % static_cast<std::size_t>(parameters.KeyframeInterval) == 0;
    aoc::FrameStatistics statistics;
    coded.Packets.push_back(
      encoder.Encode(frames[f].data(), topology, arrays[f], keyframe, &statistics));
    coded.Statistics.push_back(statistics);
    coded.Reconstructions.push_back(encoder.ReconstructedAttributes());
  }
  return coded;
}

/// Encodes and decodes; checks the decoder against the encoder and the guarantee against the
/// inputs. Returns the coded sequence.
Coded CheckRoundTrip(const aoc::CodecParameters& parameters,
  const std::vector<std::vector<float>>& frames,
  const aoc::Topology& topology,
  const std::vector<aoc::AttributeSet>& arrays,
  const std::string& label)
{
  const Coded coded = EncodeAll(parameters, frames, topology, arrays);
  aoc::FrameDecoder decoder(parameters);
  aoctest::FieldGuarantee guarantee(parameters.Fields);
  for (std::size_t f = 0; f < frames.size(); ++f)
  {
    decoder.Decode(coded.Packets[f].data(), coded.Packets[f].size());
    AOC_CHECK_MSG(decoder.Attributes() == coded.Reconstructions[f],
      label + " frame " + std::to_string(f) + ": the decoder differs from the encoder");
    const std::string broken =
      guarantee.Check(arrays[f], decoder.Attributes(), static_cast<int>(f));
    AOC_CHECK_MSG(broken.empty(), label + " " + broken);
    const aoc::FrameStatistics& statistics = coded.Statistics[f];
    AOC_CHECK_MSG(statistics.Arrays.size() == arrays[f].Arrays.size(), label);
    std::size_t arrayBytes = 0;
    for (std::size_t a = 0; a < statistics.Arrays.size(); ++a)
    {
      arrayBytes += statistics.Arrays[a].Bytes;
      AOC_CHECK_MSG(decoder.LastStatistics().Arrays.size() == statistics.Arrays.size() &&
          decoder.LastStatistics().Arrays[a].Bytes == statistics.Arrays[a].Bytes,
        label + ": the decoder counts other bytes for array " + std::to_string(a));
    }
    AOC_CHECK_MSG(
      statistics.TopologyBytes + statistics.PositionBytes + arrayBytes < statistics.Bytes,
      label + ": the parts of frame " + std::to_string(f) + " add up to more than the packet");
    AOC_CHECK(decoder.LastStatistics().TopologyBytes == statistics.TopologyBytes);
    AOC_CHECK(decoder.LastStatistics().PositionBytes == statistics.PositionBytes);
  }
  return coded;
}

void TestEveryTypeRoundTrips()
{
  const aoctest::SphereMesh sphere(Rings, Segments);
  std::vector<std::vector<float>> frames;
  std::vector<aoc::AttributeSet> arrays;
  for (int f = 0; f < 9; ++f)
  {
    frames.push_back(sphere.Frame(f));
    arrays.push_back(ArraysOf(sphere, f));
  }
  for (const double fieldError : { 1e-2, 1e-4, 1e-6 })
  {
    for (const int keyframes : { 0, 4 })
    {
      aoc::CodecParameters parameters =
        aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01, keyframes);
      parameters.Fields.FieldError = fieldError;
      CheckRoundTrip(parameters,
        frames,
        sphere.Mesh,
        arrays,
        "relative " + std::to_string(fieldError) + " keyframes " + std::to_string(keyframes));
    }
  }
  aoc::CodecParameters overrides = aoctest::CodecSettings(aoc::CodingMode::Paper, 0.01);
  overrides.Fields.Overrides["velocity"] = { aoc::ArrayBound::Kind::Lossless, 0.0 };
  overrides.Fields.Overrides["pressure"] = { aoc::ArrayBound::Kind::Absolute, 0.5 };
  overrides.Fields.Overrides["stress"] = { aoc::ArrayBound::Kind::Absolute, 1e-3 };
  overrides.Fields.Overrides["time"] = { aoc::ArrayBound::Kind::Lossless, 0.0 };
  const Coded coded = CheckRoundTrip(overrides, frames, sphere.Mesh, arrays, "overrides");
  AOC_CHECK_MSG(
    coded.Statistics[3].Arrays[0].AbsoluteBound.empty(), "a lossless array has no bound");
  AOC_CHECK(coded.Statistics[3].Arrays[2].AbsoluteBound == std::vector<double>{ 0.5 });
  AOC_CHECK(coded.Statistics[3].Arrays[2].MaxError[0] <= 0.5);
}

void TestNonFiniteValuesComeBackExactly()
{
  const aoctest::SphereMesh sphere(Rings, Segments);
  const std::size_t points = sphere.Mesh.NumberOfPoints;
  std::uint32_t payloadNaN = 0x7FA01234u; // a signalling NaN with a payload
  float signalling;
  std::memcpy(&signalling, &payloadNaN, 4);
  std::vector<std::vector<float>> frames;
  std::vector<aoc::AttributeSet> arrays;
  for (int f = 0; f < 6; ++f)
  {
    frames.push_back(sphere.Frame(f));
    std::vector<float> values = Ramp<float>(points, f, 2.0, 0.0);
    values[3] = std::numeric_limits<float>::quiet_NaN();
    values[4 + f] = std::numeric_limits<float>::infinity();
    values[20] = -std::numeric_limits<float>::infinity();
    values[21] = signalling;
    values[22] = -0.0f;
    values[23] = std::numeric_limits<float>::denorm_min();
    std::vector<double> wide = Ramp<double>(points, f, 2.0, 0.0);
    wide[5] = -std::numeric_limits<double>::quiet_NaN();
    wide[6] = std::numeric_limits<double>::infinity();
    aoc::AttributeSet set;
    set.Arrays.push_back(
      aoctest::MakeArray("mask", ArrayLocation::Point, ValueType::Float32, 1, values));
    set.Arrays.push_back(
      aoctest::MakeArray("wide", ArrayLocation::Point, ValueType::Float64, 1, wide));
    arrays.push_back(set);
  }
  for (const aoc::ArrayBound bound : { aoc::ArrayBound{ aoc::ArrayBound::Kind::Relative, 1e-3 },
         aoc::ArrayBound{ aoc::ArrayBound::Kind::Lossless, 0.0 } })
  {
    aoc::CodecParameters parameters = aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01);
    parameters.Fields.Overrides["mask"] = bound;
    parameters.Fields.Overrides["wide"] = bound;
    const Coded coded = CheckRoundTrip(parameters, frames, sphere.Mesh, arrays, "non-finite");
    const aoc::DataArray& decoded = coded.Reconstructions[2].Arrays[0];
    AOC_CHECK(std::memcmp(decoded.Values.data() + 4 * 21, &payloadNaN, 4) == 0);
  }
}

void TestUnchangedArraysCostAlmostNothing()
{
  const aoctest::SphereMesh sphere(Rings, Segments);
  const std::size_t points = sphere.Mesh.NumberOfPoints;
  std::vector<std::vector<float>> frames;
  std::vector<aoc::AttributeSet> moving, withStatic;
  for (int f = 0; f < 12; ++f)
  {
    frames.push_back(sphere.Frame(f));
    aoc::AttributeSet set;
    set.Arrays.push_back(aoctest::MakeArray("temperature",
      ArrayLocation::Point,
      ValueType::Float32,
      1,
      Ramp<float>(points, f, 5.0, 300.0)));
    moving.push_back(set);
    set.Arrays.push_back(aoctest::MakeArray(
      "rest", ArrayLocation::Point, ValueType::Float32, 3, Ramp<float>(3 * points, 0, 1.0, 0.0)));
    set.Arrays.push_back(aoctest::MakeArray("material",
      ArrayLocation::Cell,
      ValueType::Int32,
      1,
      Ramp<std::int32_t>(CellsOf(sphere.Mesh), 0, 4.0, 4.0)));
    withStatic.push_back(set);
  }
  const aoc::CodecParameters parameters = aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01);
  const Coded a = CheckRoundTrip(parameters, frames, sphere.Mesh, moving, "moving only");
  const Coded b = CheckRoundTrip(parameters, frames, sphere.Mesh, withStatic, "with static arrays");
  for (std::size_t f = 1; f < frames.size(); ++f)
  {
    AOC_CHECK_MSG(b.Packets[f].size() < a.Packets[f].size() + 2,
      "frame " + std::to_string(f) + ": two unchanged arrays cost " +
        std::to_string(b.Packets[f].size() - a.Packets[f].size()) + " bytes");
    AOC_CHECK(b.Statistics[f].Arrays[1].Bytes == 0 && b.Statistics[f].Arrays[2].Bytes == 0);
  }
  // Positions and arrays at rest: a still frame, the kind byte alone.
  std::vector<std::vector<float>> still(4, frames[0]);
  std::vector<aoc::AttributeSet> stillArrays(4, withStatic[0]);
  const Coded c = CheckRoundTrip(parameters, still, sphere.Mesh, stillArrays, "still");
  AOC_CHECK(c.Packets[2].size() == 1);
}

void TestSchemaChangeIsIntra()
{
  const aoctest::SphereMesh sphere(Rings, Segments);
  const std::size_t points = sphere.Mesh.NumberOfPoints;
  std::vector<std::vector<float>> frames;
  std::vector<aoc::AttributeSet> arrays;
  for (int f = 0; f < 8; ++f)
  {
    frames.push_back(sphere.Frame(f));
    aoc::AttributeSet set;
    if (f >= 2)
    {
      set.Arrays.push_back(aoctest::MakeArray("temperature",
        ArrayLocation::Point,
        ValueType::Float32,
        1,
        Ramp<float>(points, f, 5.0, 300.0)));
    }
    if (f >= 5)
    {
      set.Arrays.back().ComponentNames = { "T" };
    }
    arrays.push_back(set);
  }
  const Coded coded = CheckRoundTrip(aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01),
    frames,
    sphere.Mesh,
    arrays,
    "schema");
  for (std::size_t f = 0; f < frames.size(); ++f)
  {
    AOC_CHECK_MSG(coded.Statistics[f].Intra == (f == 0 || f == 2 || f == 5),
      "frame " + std::to_string(f) + " intra " + std::to_string(coded.Statistics[f].Intra));
  }
}

void TestInvalidInputsAreRefused()
{
  const aoctest::SphereMesh sphere(Rings, Segments);
  const std::vector<float> frame = sphere.Frame(0);
  aoc::FrameEncoder encoder(aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01));
  aoc::AttributeSet set;
  set.Arrays.push_back(aoctest::MakeArray("short",
    ArrayLocation::Point,
    ValueType::Float32,
    1,
    std::vector<float>(sphere.Mesh.NumberOfPoints - 1)));
  AOC_CHECK_THROWS(encoder.Encode(frame.data(), sphere.Mesh, set, false),
    "point array 'short' has 139 tuples but the mesh has 140 points");
  set.Arrays[0] = aoctest::MakeArray("bits",
    ArrayLocation::Cell,
    ValueType::Bit,
    1,
    std::vector<std::uint8_t>(CellsOf(sphere.Mesh), 2));
  AOC_CHECK_THROWS(encoder.Encode(frame.data(), sphere.Mesh, set, false),
    "cell array 'bits' holds 2 at value 0 (bit arrays hold 0 or 1)");
  aoc::FieldSettings settings;
  settings.Overrides["p"] = { aoc::ArrayBound::Kind::Absolute, -1.0 };
  AOC_CHECK_THROWS(settings.Validate(), "the bound of array 'p' -1");
}

void TestCorruptSectionsAreCodecErrors()
{
  const aoctest::SphereMesh sphere(Rings, Segments);
  std::vector<std::vector<float>> frames;
  std::vector<aoc::AttributeSet> arrays;
  for (int f = 0; f < 3; ++f)
  {
    frames.push_back(sphere.Frame(f));
    arrays.push_back(ArraysOf(sphere, f));
  }
  const aoc::CodecParameters parameters = aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01);
  const Coded coded = EncodeAll(parameters, frames, sphere.Mesh, arrays);
  int refused = 0, decoded = 0;
  for (std::size_t f = 0; f < coded.Packets.size(); ++f)
  {
    for (std::size_t cut = 1; cut < coded.Packets[f].size(); cut += 3)
    {
      for (const bool truncate : { true, false })
      {
        aoc::FrameDecoder decoder(parameters);
        for (std::size_t before = 0; before < f; ++before)
        {
          decoder.Decode(coded.Packets[before].data(), coded.Packets[before].size());
        }
        std::vector<std::uint8_t> packet = coded.Packets[f];
        if (truncate)
        {
          packet.resize(cut);
        }
        else
        {
          packet[cut] ^= 0x5A;
        }
        try
        {
          decoder.Decode(packet.data(), packet.size());
          ++decoded;
        }
        catch (const aoc::CodecError&)
        {
          ++refused;
        }
      }
    }
  }
  AOC_CHECK_MSG(refused > 0, "no corrupt packet was refused");
  std::cout << "corrupt packets: " << refused << " refused, " << decoded << " decoded\n";
}

void TestDeclaredSizesAreBounded()
{
  // An intra packet whose field array declares 2^40 tuples in a 2-byte stream.
  const aoctest::SphereMesh sphere(Rings, Segments);
  const std::vector<float> frame = sphere.Frame(0);
  aoc::AttributeSet set;
  set.Arrays.push_back(aoctest::MakeArray(
    "t", ArrayLocation::Field, ValueType::Float64, 1, std::vector<double>{ 1.0 }));
  const aoc::CodecParameters parameters = aoctest::CodecSettings(aoc::CodingMode::Predictive, 0.01);
  aoc::FrameEncoder encoder(parameters);
  aoc::FrameStatistics statistics;
  const std::vector<std::uint8_t> packet =
    encoder.Encode(frame.data(), sphere.Mesh, set, false, &statistics);
  // The packet ends with the array's stream: its tuple count (1, one byte), size and bytes.
  const std::size_t tuplesAt = packet.size() - statistics.Arrays[0].Bytes;
  AOC_CHECK(packet[tuplesAt] == 1);
  std::vector<std::uint8_t> crafted(packet.begin(), packet.begin() + static_cast<long>(tuplesAt));
  for (const std::uint8_t byte : { 0x80, 0x80, 0x80, 0x80, 0x80, 0x20 })
  {
    crafted.push_back(byte);
  }
  crafted.insert(crafted.end(), packet.begin() + static_cast<long>(tuplesAt + 1), packet.end());
  aoc::FrameDecoder decoder(parameters);
  AOC_CHECK_THROWS(
    decoder.Decode(crafted.data(), crafted.size()), "array 't' declares 1099511627776 tuples");
}

} // namespace

int main()
{
  TestEveryTypeRoundTrips();
  TestNonFiniteValuesComeBackExactly();
  TestUnchangedArraysCostAlmostNothing();
  TestSchemaChangeIsIntra();
  TestInvalidInputsAreRefused();
  TestCorruptSectionsAreCodecErrors();
  TestDeclaredSizesAreBounded();
  return aoctest::Finish("TestFieldArrays");
}
