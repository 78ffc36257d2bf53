#include "FileInfo.h"
#include "ArrayReport.h"
#include "JsonWriter.h"
#include "SequenceFile.h"

#include <algorithm>
#include <numeric>

namespace aoc
{

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : (n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

std::string DescribeFile(const std::string& path,
  int threads,
  const std::function<void(std::size_t frame, std::size_t frames, const FrameDecoder&)>& frameDone)
{
  FileReader reader;
  OpenIntactFile(reader, path);

  Topology firstTopology;
  std::vector<std::size_t> keyframes, topologyChanges;
  std::vector<double> packetBytes;
  double vertexFrames = 0.0;
  std::size_t matrices = 0, direct = 0, topologyBytes = 0, positionBytes = 0;
  ArrayReport arrays;
  DecodeFile(reader,
    path,
    threads,
    [&](std::size_t f, const FrameDecoder& decoder)
    {
      matrices += decoder.LastStatistics().Matrices;
      direct += decoder.LastStatistics().DirectVertices;
      topologyBytes += decoder.LastStatistics().TopologyBytes;
      positionBytes += decoder.LastStatistics().PositionBytes;
      arrays.AddFrame(decoder.Attributes(), decoder.LastStatistics().Arrays);
      const Topology& topology = decoder.CurrentTopology();
      if (f == 0)
      {
        firstTopology = topology;
      }
      else if (topology.NumberOfPoints != firstTopology.NumberOfPoints)
      {
        topologyChanges.push_back(f);
      }
      vertexFrames += static_cast<double>(topology.NumberOfPoints);
      packetBytes.push_back(static_cast<double>(decoder.LastStatistics().Bytes));
      if (reader.Frame(f).Intra)
      {
        keyframes.push_back(f);
      }
      if (frameDone)
      {
        frameDone(f, reader.NumberOfFrames(), decoder);
      }
    });
  const CodecParameters& parameters = reader.Parameters();
  const std::vector<double> times = reader.TimeValues();
  const double bytes = static_cast<double>(reader.FileSize());

  JsonWriter json;
  json.BeginObject();
  json.Key("file").Value(path);
  json.Key("format_version")
    .Value(std::to_string(reader.MajorVersion()) + "." + std::to_string(reader.MinorVersion()));
  json.Key("bytes").Value(static_cast<std::size_t>(reader.FileSize()));
  json.Key("frames").Value(reader.NumberOfFrames());
  json.Key("vertices").Value(static_cast<std::size_t>(firstTopology.NumberOfPoints));
  json.Key("frames_with_other_vertex_counts").Value(topologyChanges);
  const bool grid = firstTopology.Kind == MeshKind::UnstructuredGrid;
  json.Key("mesh").Value(grid ? "unstructured grid" : "polydata");
  json.Key("cells").Value(CellCount(firstTopology));
  json.Key("cell_kinds").BeginObject();
  if (grid)
  {
    json.Key("cells").Value(firstTopology.Cells.NumberOfCells());
    json.Key("polyhedra").Value(firstTopology.PolyhedronFaces.NumberOfCells());
  }
  else
  {
    json.Key("verts").Value(firstTopology.Verts.NumberOfCells());
    json.Key("lines").Value(firstTopology.Lines.NumberOfCells());
    json.Key("polys").Value(firstTopology.Polys.NumberOfCells());
    json.Key("strips").Value(firstTopology.Strips.NumberOfCells());
  }
  json.EndObject();
  json.Key("max_error_bound").Value(parameters.MaximumError);
  json.Key("quantization_bits").Value(parameters.QuantizationBits);
  json.Key("keyframe_interval").Value(parameters.KeyframeInterval);
  json.Key("coding_mode").Value(CodingModeName(parameters.Mode));
  json.Key("keyframes").Value(keyframes);
  json.Key("time_range").Value(std::vector<double>{ times.front(), times.back() });
  json.Key("ratio").Value(vertexFrames * 12.0 / bytes);
  // Against everything the file carries: the float32 points and the arrays' raw values.
  json.Key("whole_file_ratio").Value((vertexFrames * 12.0 + arrays.RawBytes()) / bytes);
  json.Key("bits_per_vertex_per_frame").Value(8.0 * bytes / vertexFrames);
  // Counted while decoding every frame, as the encoder counts them.
  json.Key("matrices").Value(matrices);
  json.Key("direct_vertices").Value(direct);
  const double total = std::accumulate(packetBytes.begin(), packetBytes.end(), 0.0);
  json.Key("packet_bytes").BeginObject();
  json.Key("total").Value(total);
  json.Key("first_frame").Value(packetBytes.front());
  json.Key("min").Value(*std::min_element(packetBytes.begin(), packetBytes.end()));
  json.Key("median").Value(Median(packetBytes));
  json.Key("mean").Value(total / static_cast<double>(packetBytes.size()));
  json.Key("max").Value(*std::max_element(packetBytes.begin(), packetBytes.end()));
  json.EndObject();
  // The parts of the packets: connectivity (intra frames), points, and the arrays.
  json.Key("part_bytes").BeginObject();
  json.Key("topology").Value(topologyBytes);
  json.Key("points").Value(positionBytes);
  json.Key("arrays").Value(arrays.CodedBytes());
  json.EndObject();
  json.Key("points_ratio")
    .Value(positionBytes > 0 ? vertexFrames * 12.0 / static_cast<double>(positionBytes) : 0.0);
  json.Key("arrays");
  arrays.Write(json);
  json.EndObject();
  return json.Text();
}

} // namespace aoc
