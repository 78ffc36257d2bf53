"""pvpython test of the ParaView plugin: loads it, applies the encoder to a .pvd time series,
saves .aoc with SaveData, reopens it with OpenDataFile and checks every time step against the
encoder's output (bit for bit), the error bound against the input, and the decoder filter, in both
coding modes (Paper and the default Predictive); and that MaximumError = NaN followed by an update
is refused with an error and leaves the session running (it used to abort it), out-of-range values
being clamped with a warning that says so; and a .pvd of .vtu (an unstructured grid with point,
cell and field arrays) through the encoder's properties by name (FieldError, ArrayBounds,
CellArrays), SaveData and OpenDataFile: every array there, exact or within its bound
(array_checks), the deselected one dropped; and a multi-part .pvd (a multiblock from ParaView's
PVD reader) through the encoder and decoder by property name: the multiblock's hierarchy kept,
every part within Maximum Error of its own root cube, the decoder equal to the encoder bit for
bit, and SaveData of the encoder (the piece writer, writing the encoder's packets) read back bit
for bit (serial runs only: in parallel the serial PVD reader gives every part to the first rank).

Usage: pvpython TestAffineOctreePlugin.py PLUGIN.so OUTPUT_DIRECTORY (PYTHONPATH: the build's
Python package folder and Examples/Python). Also runs as `mpiexec -np 2 pvbatch ...`: the serial
.pvd reader gives the whole mesh to the first rank, which writes the file.

With `--installed=PREFIX` in place of PLUGIN.so it tests an install into ParaView's prefix (the
Debian package, Scripts/test-deb.sh): ParaView must have loaded the plugin at start-up from PREFIX,
the plugin is then loaded by name, and `affineoctree` must come from PREFIX with no PYTHONPATH
to it (PYTHONPATH: Examples/Python only)."""
import os
import sys

import numpy as np

plugin, directory = sys.argv[1], sys.argv[2]

from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

import affineoctree  # noqa: E402  (client-side objects get their real class)
from animated_sheet import write_pvd_series  # noqa: E402
from array_checks import check_frame, track_ranges  # noqa: E402
from composite_series import leaves, structure  # noqa: E402
from piece_series import write_inputs  # noqa: E402
from simulation_grid import grid, write_pvd_series as write_grid_series  # noqa: E402
from vtk_messages import Messages  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED:", message)


def plugin_loaded_at_start_up():
    """The file ParaView loaded the AffineOctree plugin from before this script asked, or None."""
    plugins = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager().GetLocalInformation()
    for index in range(plugins.GetNumberOfPlugins()):
        if plugins.GetPluginName(index) == "AffineOctree" and plugins.GetPluginLoaded(index):
            return plugins.GetPluginFileName(index)
    return None


def output_at(proxy, time):
    proxy.UpdatePipeline(time)
    return proxy.GetClientSideObject().GetOutputDataObject(0)


def points_at(proxy, time):
    return vtk_to_numpy(output_at(proxy, time).GetPoints().GetData()).astype(np.float32).copy()


def packet_at(proxy, time):
    return vtk_to_numpy(output_at(proxy, time).GetFieldData().GetArray("AffineOctreePacket")).copy()


if plugin.startswith("--installed="):
    prefix = os.path.join(plugin[len("--installed="):], "")
    loaded = plugin_loaded_at_start_up()
    check(loaded is not None and os.path.realpath(loaded).startswith(prefix),
          "ParaView loaded the plugin at start-up from %s (%s)" % (prefix, loaded))
    check(os.path.realpath(affineoctree.__file__).startswith(prefix),
          "affineoctree is imported from %s (%s)" % (prefix, affineoctree.__file__))
    simple.LoadDistributedPlugin("AffineOctree", remote=False, ns=globals())
else:
    simple.LoadPlugin(plugin, remote=False, ns=globals())
os.makedirs(directory, exist_ok=True)
pvd = write_pvd_series(os.path.join(directory, "series"), frames=9)

series = simple.OpenDataFile(pvd)
times = list(series.TimestepValues)
check(len(times) == 9, "the .pvd series has 9 time steps (%d)" % len(times))
maximum_error = 0.01
check(AffineOctreeEncoder(Input=series).Mode == "Predictive", "the encoder defaults to Predictive mode")  # noqa: F821
MODE_VALUES = {"Paper": 0, "Predictive": 1}


def mode_of(proxy, time):
    """The coding mode recorded with a frame (the Mode component of AffineOctreeParameters)."""
    return int(output_at(proxy, time).GetFieldData().GetArray("AffineOctreeParameters").GetComponent(0, 3))


def round_trip(mode):
    """Encoder -> SaveData -> OpenDataFile (-> decoder) in one coding mode."""
    encoder = AffineOctreeEncoder(Input=series, MaximumError=maximum_error, KeyframeInterval=0,  # noqa: F821
                                  Mode=mode)
    check(list(encoder.TimestepValues) == times, "%s: the encoder reports the input time steps" % mode)

    encoded, packets, previous = [], [], None
    for f, t in enumerate(times):
        original = points_at(series, t)
        reconstruction = points_at(encoder, t)
        error = np.linalg.norm(reconstruction.astype(np.float64) - original, axis=1).max()
        if previous is None and mode == "Paper":
            check(error == 0.0, "Paper: the first frame is lossless (error %g)" % error)
        else:
            # A predictive intra frame is bounded by its own root cube, other frames by the previous one.
            cube = reconstruction if previous is None else previous
            edge = (cube.max(axis=0) - cube.min(axis=0)).max()
            check(error <= maximum_error * edge * (1 + 1e-5),
                  "%s: frame %d error %g within ME of the root cube (%g)" % (mode, f, error, maximum_error * edge))
        encoded.append(reconstruction)
        packets.append(packet_at(encoder, t))
        previous = reconstruction

    aoc = os.path.join(directory, "plugin_round_trip_%s.aoc" % mode.lower())
    if os.path.exists(aoc):
        os.remove(aoc)
    simple.SaveData(aoc, proxy=encoder)
    check(os.path.exists(aoc), "%s: SaveData wrote %s" % (mode, aoc))

    reader = simple.OpenDataFile(aoc)
    check(reader is not None and reader.GetXMLName() == "AffineOctreeReader", "OpenDataFile picks the .aoc reader")
    check(list(reader.TimestepValues) == times, "%s: the reader reports the original time values" % mode)
    decoder = AffineOctreeDecoder(Input=encoder)  # noqa: F821
    for f, t in enumerate(times):
        check(np.array_equal(points_at(reader, t), encoded[f]), "%s, time %g: file equals the encoder's output" % (mode, t))
        check(np.array_equal(packet_at(reader, t), packets[f]), "%s, time %g: file packet equals the encoder's" % (mode, t))
        check(np.array_equal(points_at(decoder, t), encoded[f]), "%s, time %g: decoder equals the encoder's output" % (mode, t))
    check(mode_of(reader, times[0]) == MODE_VALUES[mode], "%s: the file records the encoder's mode" % mode)
    # Scrubbing backwards: still the same frames.
    for f in (8, 2, 5):
        check(np.array_equal(points_at(reader, times[f]), encoded[f]), "%s: reader scrubbing to frame %d" % (mode, f))

    # One thread or all: the same packets.
    single = AffineOctreeEncoder(Input=series, MaximumError=maximum_error, Mode=mode, NumberOfThreads=1)  # noqa: F821
    check(all(np.array_equal(packet_at(single, t), packets[f]) for f, t in enumerate(times)),
          "%s: NumberOfThreads 1 gives the same packets as all threads" % mode)
    for proxy in (single, decoder, reader, encoder):
        simple.Delete(proxy)
    print("pvpython round trip (%s): %d time steps, %d bytes" % (mode, len(times), os.path.getsize(aoc)))
    return os.path.getsize(aoc)


def nan_maximum_error():
    encoder = AffineOctreeEncoder(Input=series)  # noqa: F821
    messages = Messages(encoder.GetClientSideObject())
    encoder.MaximumError = float("nan")
    encoder.UpdatePipeline(times[1])
    check(any(text.endswith("MaximumError cannot be NaN; it stays 0.01") for text in messages.errors),
          "MaximumError NaN is refused with an error (got %r)" % messages.errors)
    check(output_at(encoder, times[1]).GetNumberOfPoints() == 140, "the encoder still encodes after NaN")
    encoder.MaximumError = 1e-9
    encoder.QuantizationBits = 33
    check(any(text.endswith("MaximumError 1e-09 is outside [1e-06, 1]; using 1e-06") for text in messages.warnings) and
          any(text.endswith("QuantizationBits 33 is outside [4, 24]; using 24") for text in messages.warnings),
          "clamped values are warned about (got %r)" % messages.warnings)
    simple.Delete(encoder)


def unstructured_round_trip():
    """A .pvd of .vtu with arrays: encoder properties by name -> SaveData -> OpenDataFile."""
    grids = simple.OpenDataFile(write_grid_series(os.path.join(directory, "grid_series"), frames=6))
    grid_times = list(grids.TimestepValues)
    encoder = AffineOctreeEncoder(Input=grids, FieldError=1e-4,  # noqa: F821
                                  ArrayBounds=["pressure", "absolute", "0.5", "von_mises", "lossless", "0"])
    encoder.UpdatePipeline(grid_times[0])
    encoder.UpdatePipelineInformation()
    listed = list(encoder.GetProperty("CellArrayInfo"))
    check(listed[0::2] == ["material", "vtkGhostType", "label", "von_mises"] and set(listed[1::2]) == {"1"},
          "the encoder lists the input's cell arrays, all selected (%r)" % listed)
    encoder.CellArrays = ["material", "vtkGhostType", "von_mises"]  # every cell array but label
    aoc = os.path.join(directory, "plugin_grid.aoc")
    if os.path.exists(aoc):
        os.remove(aoc)
    simple.SaveData(aoc, proxy=encoder)
    reader = simple.OpenDataFile(aoc)
    ranges = {}
    for f, t in enumerate(grid_times):
        expected = grid(f)
        track_ranges(ranges, expected)
        for name, proxy in (("encoder", encoder), ("reader", reader)):
            check_frame(check, expected, output_at(proxy, t), ranges, 1e-4, absolute={"pressure": 0.5},
                        lossless=("von_mises",), dropped=("label",), what="pvpython %s frame %d" % (name, f))
    print("pvpython unstructured grid: %d time steps, %d bytes" % (len(grid_times), os.path.getsize(aoc)))
    for proxy in (reader, encoder, grids):
        simple.Delete(proxy)


def multipart_encoder():
    """A multi-part .pvd: encoder and decoder by property name, SaveData and OpenDataFile."""
    parts = simple.OpenDataFile(write_inputs(os.path.join(directory, "parts_series"), [0.0, 0.5, 1.0, 1.5])[1])
    times = list(parts.TimestepValues)
    encoder = AffineOctreeEncoder(Input=parts, MaximumError=0.01, KeyframeInterval=3)  # noqa: F821
    decoder = AffineOctreeDecoder(Input=encoder)  # noqa: F821
    previous, encoded = {}, []
    for f, t in enumerate(times):
        original = output_at(parts, t)
        output = output_at(encoder, t)
        check(output.GetClassName() == "vtkMultiBlockDataSet" and structure(output) == structure(original),
              "multi-part frame %d: the encoder keeps the PVD reader's hierarchy (%s)" % (f, structure(output)))
        found = leaves(output)
        check(len(found) == 3, "multi-part frame %d: three parts encoded (%d)" % (f, len(found)))
        encoded.append(found)
        for (path, leaf), (_, part) in zip(found, leaves(original)):
            got = vtk_to_numpy(leaf.GetPoints().GetData()).astype(np.float64)
            error = np.linalg.norm(got - vtk_to_numpy(part.GetPoints().GetData()), axis=1).max()
            cube = previous.get(path, got)
            edge = (cube.max(axis=0) - cube.min(axis=0)).max()
            check(error <= 0.01 * edge * (1 + 1e-5),
                  "multi-part frame %d part %s: error %g within ME of its own root cube" % (f, path, error))
            previous[path] = got
        decoded = leaves(output_at(decoder, t))
        check([path for path, _ in decoded] == [path for path, _ in found] and
              all(np.array_equal(vtk_to_numpy(a.GetPoints().GetData()), vtk_to_numpy(b.GetPoints().GetData()))
                  for (_, a), (_, b) in zip(found, decoded)),
              "multi-part frame %d: the decoder equals the encoder bit for bit" % f)
        encoded[-1] = [(path, vtk_to_numpy(leaf.GetPoints().GetData()).copy()) for path, leaf in found]
    aoc = os.path.join(directory, "plugin_parts.aoc")
    simple.SaveData(aoc, proxy=encoder)
    reader = simple.OpenDataFile(aoc)
    check(reader.GetXMLName() == "AffineOctreePieceReader", "the encoder's parts are saved as pieces")
    for f, t in enumerate(times):
        read = leaves(output_at(reader, t))
        check(len(read) == 3 and all(np.array_equal(vtk_to_numpy(leaf.GetPoints().GetData()), points)
                                     for (_, leaf), (_, points) in zip(read, encoded[f])),
              "multi-part frame %d: the saved pieces read back as the encoder's parts bit for bit" % f)
    print("pvpython multi-part .pvd: %d parts, %d time steps, %d bytes" % (len(encoded[0]), len(times), os.path.getsize(aoc)))
    for proxy in (reader, decoder, encoder, parts):
        simple.Delete(proxy)


nan_maximum_error()
unstructured_round_trip()
if servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions() == 1:
    multipart_encoder()
sizes = {mode: round_trip(mode) for mode in MODE_VALUES}
check(sizes["Predictive"] < sizes["Paper"], "Predictive files are smaller than Paper ones (%s)" % sizes)
# Ending normally (not through sys.exit(0)) lets pvbatch shut its MPI ranks down cleanly.
if failures:
    sys.exit(1)
