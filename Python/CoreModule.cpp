// affineoctree._core: the codec core for numpy arrays. It takes arrays already checked and
// converted by affineoctree/_codec.py (float32 positions [F, V, 3], int64 faces [T, n], float64
// times [F], point/cell/field arrays [F, N(, C)]) and codes them with the same core calls as
// `aoctree encode`, so the files are the same bytes. The interpreter lock is released while
// coding.
#include "AffineOctreeCodec.h"
#include "AffineOctreeContainer.h"
#include "FileInfo.h"
#include "NumpyAttributes.h"
#include "SequenceFile.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;

namespace
{
using Positions = py::array_t<float, py::array::c_style>;
using Faces = py::array_t<std::int64_t, py::array::c_style>;
using Times = py::array_t<double, py::array::c_style>;

aoc::CodingMode ParseMode(const std::string& name)
{
  for (int mode = 0; mode < aoc::NumberOfCodingModes; ++mode)
  {
    if (name == aoc::CodingModeName(static_cast<aoc::CodingMode>(mode)))
    {
      return static_cast<aoc::CodingMode>(mode);
    }
  }
  throw py::value_error("mode: '" + name + "' is not a coding mode (paper or predictive)");
}

aoc::Topology MeshTopology(const std::optional<Faces>& faces, std::uint64_t vertices)
{
  aoc::Topology topology;
  if (faces)
  {
    const std::int64_t* ids = faces->data();
    topology.Polys = aoc::UniformCells(
      aoc::NarrowCellValues(std::vector<std::int64_t>(ids, ids + faces->size()), "faces"),
      static_cast<std::size_t>(faces->shape(1)));
    aoc::RequirePointIdsBelow(
      aoc::LargestPointId(topology.Polys.Connectivity, "faces"), vertices, "positions");
  }
  topology.NumberOfPoints = vertices;
  return topology;
}

void Save(const std::string& path,
  const Positions& positions,
  const std::optional<Faces>& faces,
  const Times& times,
  double maxError,
  const std::string& mode,
  int keyframeInterval,
  int threads,
  const py::list& arrays,
  double fieldError,
  const std::map<std::string, double>& arrayErrors,
  const std::vector<std::string>& losslessArrays)
{
  aoc::CodecParameters parameters;
  parameters.MaximumError = maxError;
  parameters.KeyframeInterval = keyframeInterval;
  parameters.Mode = ParseMode(mode);
  parameters.Threads = threads;
  parameters.Fields.FieldError = fieldError;
  for (const auto& entry : arrayErrors)
  {
    parameters.Fields.Overrides[entry.first] = { aoc::ArrayBound::Kind::Absolute, entry.second };
  }
  for (const std::string& name : losslessArrays)
  {
    parameters.Fields.Overrides[name] = { aoc::ArrayBound::Kind::Lossless, 0.0 };
  }
  parameters.Fields.Validate();
  parameters.Validate();
  if (positions.ndim() != 3 || positions.shape(2) != 3 || (faces && faces->ndim() != 2) ||
    times.ndim() != 1 || times.shape(0) != positions.shape(0))
  {
    throw py::value_error("_core.save: arrays of the wrong shape (use affineoctree.save)");
  }
  const std::size_t frames = static_cast<std::size_t>(positions.shape(0));
  const std::size_t coordinates = static_cast<std::size_t>(positions.shape(1)) * 3;
  const aoc::Topology topology =
    MeshTopology(faces, static_cast<std::uint64_t>(positions.shape(1)));
  const float* coordinatesOfFrame0 = positions.data();
  const double* timeValues = times.data();
  const affineoctree::NumpyAttributeSource source(arrays, frames);

  py::gil_scoped_release unlocked;
  aoc::FrameEncoder encoder(parameters);
  aoc::FileWriter writer;
  writer.Open(path, parameters);
  aoc::AttributeSet attributes;
  for (std::size_t f = 0; f < frames; ++f)
  {
    aoc::FrameStatistics statistics;
    std::vector<std::uint8_t> packet;
    try
    {
      source.FrameAttributes(f, attributes);
      packet = encoder.Encode(coordinatesOfFrame0 + f * coordinates,
        topology,
        attributes,
        aoc::IsScheduledKeyframe(parameters, f),
        &statistics);
    }
    catch (const aoc::CodecError& error)
    {
      throw aoc::CodecError("frame " + std::to_string(f) + ": " + error.what());
    }
    writer.WriteFrame(timeValues[f], packet, statistics.Intra);
  }
  writer.Commit();
}

/// `values` as a numpy array of `shape` that owns them, without a copy.
template<typename Value>
py::array_t<Value> OwningArray(std::unique_ptr<std::vector<Value>> values,
  std::vector<py::ssize_t> shape)
{
  std::vector<Value>* owned = values.release();
  py::capsule owner(owned, [](void* held) { delete static_cast<std::vector<Value>*>(held); });
  return py::array_t<Value>(shape, owned->data(), owner);
}

/// The polygons of a mesh with only polygons of one size, as [T, n] ids; false otherwise.
bool UniformPolygons(const aoc::Topology& topology, std::size_t& corners)
{
  const aoc::CellArray& polys = topology.Polys;
  corners = polys.NumberOfCells() ? static_cast<std::size_t>(polys.Offsets[1]) : 3;
  if (topology.Verts.NumberOfCells() || topology.Lines.NumberOfCells() ||
    topology.Strips.NumberOfCells())
  {
    return false;
  }
  for (std::size_t cell = 0; cell < polys.NumberOfCells(); ++cell)
  {
    if (static_cast<std::size_t>(polys.Offsets[cell + 1] - polys.Offsets[cell]) != corners)
    {
      return false;
    }
  }
  return true;
}

py::dict Load(const std::string& path, int threads)
{
  auto positions = std::make_unique<std::vector<float>>();
  aoc::Topology mesh;
  std::vector<double> times;
  affineoctree::NumpyAttributeSink arrays;
  {
    py::gil_scoped_release unlocked;
    aoc::FileReader reader;
    aoc::OpenIntactFile(reader, path);
    times = reader.TimeValues();
    aoc::DecodeFile(reader,
      path,
      threads,
      [&](std::size_t f, const aoc::FrameDecoder& decoder)
      {
        if (f == 0)
        {
          mesh = decoder.CurrentTopology();
          positions->reserve(times.size() * decoder.Reconstruction().size());
        }
        else if (decoder.CurrentTopology() != mesh)
        {
          throw aoc::CodecError(path + ": frame " + std::to_string(f) +
            " has another mesh than frame 0: affineoctree.load returns one mesh for all frames");
        }
        positions->insert(
          positions->end(), decoder.Reconstruction().begin(), decoder.Reconstruction().end());
        arrays.AddFrame(f, decoder.Attributes(), path);
      });
  }
  std::size_t corners = 0;
  if (!UniformPolygons(mesh, corners))
  {
    throw aoc::CodecError(path +
      ": the mesh has cells other than polygons of one size, which affineoctree.load cannot "
      "return as faces yet");
  }
  py::dict sequence = arrays.Result(times.size());
  const py::ssize_t frames = static_cast<py::ssize_t>(times.size());
  sequence["positions"] = OwningArray(std::move(positions),
    { frames, static_cast<py::ssize_t>(mesh.NumberOfPoints), py::ssize_t{ 3 } });
  if (mesh.Polys.NumberOfCells())
  {
    sequence["faces"] = OwningArray(
      // int64 as VTK's ids and numpy's default integers, whatever the core holds them in.
      std::make_unique<std::vector<std::int64_t>>(
        mesh.Polys.Connectivity.begin(), mesh.Polys.Connectivity.end()),
      { static_cast<py::ssize_t>(mesh.Polys.NumberOfCells()), static_cast<py::ssize_t>(corners) });
  }
  else
  {
    sequence["faces"] = py::none();
  }
  sequence["times"] =
    OwningArray(std::make_unique<std::vector<double>>(std::move(times)), { frames });
  return sequence;
}

std::string Describe(const std::string& path, int threads)
{
  py::gil_scoped_release unlocked;
  return aoc::DescribeFile(path, threads);
}
} // namespace

PYBIND11_MODULE(_core, module)
{
  module.doc() = "The AffineOctree codec core on numpy arrays (use the functions of affineoctree).";
  py::register_exception<aoc::CodecError>(module, "CodecError", PyExc_ValueError);
  module.attr("format_version") =
    std::to_string(aoc::FormatMajorVersion) + "." + std::to_string(aoc::FormatMinorVersion);
  module.def("save",
    &Save,
    py::arg("path"),
    py::arg("positions"),
    py::arg("faces"),
    py::arg("times"),
    py::arg("max_error"),
    py::arg("mode"),
    py::arg("keyframe_interval"),
    py::arg("threads"),
    py::arg("arrays"),
    py::arg("field_error"),
    py::arg("array_errors"),
    py::arg("lossless_arrays"));
  module.def("load", &Load, py::arg("path"), py::arg("threads"));
  module.def("describe", &Describe, py::arg("path"), py::arg("threads"));
}
