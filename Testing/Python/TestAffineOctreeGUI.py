"""ParaView GUI smoke test (run with `paraview --script=THIS --exit` under xvfb-run): the plugin
loads in the real GUI, the encoder runs over an original (not yet compressed) series, the sample
animation of Scripts/make_sample.py, as the README's GUI walk does, and renders colored by
ReconstructionError while the animation scene steps through the time steps; File > Save Data
writes .aoc and the reader shows it; a multi-part .pvd goes through the piece writer and reader
(File > Save Data, File > Open), and the encoder and decoder filters applied to that
multi-part .pvd keep its two parts (shown colored by ReconstructionError, the decoder's parts equal
to the encoder's bit for bit). Then the same for a simulation, a .pvd of .vtu (an unstructured
grid with point, cell and field arrays): encoder with a Field Error and an Array Bounds row,
colored by a point array, saved as .aoc and read back as an unstructured grid with every array,
exact or within its bound (array_checks). The GUI's exit status does not reflect script errors, so
the outcome is written to the file named by AOC_GUI_RESULT: "OK" or the failure.

Environment: AOC_GUI_RESULT, AOC_GUI_OUTPUT (a folder), AOC_PLUGIN (the plugin file; unset for an
installed package, whose plugin ParaView must have loaded at start-up), PYTHONPATH (Scripts,
Examples/Python, Testing/Python)."""
import os
import traceback

result_path = os.environ["AOC_GUI_RESULT"]
output = os.environ["AOC_GUI_OUTPUT"]


def save_and_reopen(encoder, series, view, name):
    """File > Save Data of the encoder as `name` in the output folder, then File > Open of it,
    shown in place of the encoder; returns the reader."""
    from paraview import simple

    aoc = os.path.join(output, name)
    if os.path.exists(aoc):
        os.remove(aoc)
    simple.SaveData(aoc, proxy=encoder)
    reader = simple.OpenDataFile(aoc)
    assert reader.GetXMLName() == "AffineOctreeReader", reader.GetXMLName()
    assert list(reader.TimestepValues) == list(series.TimestepValues), list(reader.TimestepValues)
    simple.Hide(encoder, view)
    simple.Show(reader, view)
    return reader


def run():
    from paraview import simple
    from make_sample import write_sample

    if "AOC_PLUGIN" in os.environ:
        simple.LoadPlugin(os.environ["AOC_PLUGIN"], remote=False, ns=globals())
    else:
        assert "AffineOctreeEncoder" in dir(simple), "ParaView did not load the plugin at start-up"
        simple.LoadDistributedPlugin("AffineOctree", remote=False, ns=globals())
    original = write_sample(os.path.join(output, "sample_wave.npz"), 12, os.path.join(output, "original"))
    series = simple.OpenDataFile(original)
    encoder = AffineOctreeEncoder(Input=series, MaximumError=0.02)  # noqa: F821
    view = simple.GetActiveViewOrCreate("RenderView")
    display = simple.Show(encoder, view)
    simple.ColorBy(display, ("POINTS", "ReconstructionError"))
    # Stepping the animation scene, snapped to the data's time steps, as a user plays the series.
    scene = simple.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    for step in range(4):
        scene.AnimationTime = series.TimestepValues[step]
    assert view.ViewTime == series.TimestepValues[3], view.ViewTime
    simple.ResetCamera(view)
    simple.Render(view)
    display.RescaleTransferFunctionToDataRange(False, True)
    simple.Render(view)
    simple.SaveScreenshot(os.path.join(output, "encoder.png"), view, ImageResolution=[400, 300])

    reader = save_and_reopen(encoder, series, view, "gui.aoc")
    scene.AnimationTime = series.TimestepValues[-1]
    simple.Render(view)
    reader.UpdatePipeline(series.TimestepValues[-1])
    points = reader.GetDataInformation().GetNumberOfPoints()
    assert points == series.GetDataInformation().GetNumberOfPoints(), points
    simple.SaveScreenshot(os.path.join(output, "reader.png"), view, ImageResolution=[400, 300])
    simple.Hide(reader, view)
    parts = multipart_round_trip(simple, original, view)
    multipart_encoder(simple, parts, view)
    simulation(view, scene)


def simulation(view, scene):
    from array_checks import check_frame, track_ranges
    from paraview import simple
    from simulation_grid import grid, write_pvd_series

    failures = []

    def check(condition, message):
        if not condition:
            failures.append(message)

    series = simple.OpenDataFile(write_pvd_series(os.path.join(output, "simulation"), frames=5))
    times = list(series.TimestepValues)
    encoder = AffineOctreeEncoder(Input=series, FieldError=1e-4, ArrayBounds=["pressure", "absolute", "0.5"])  # noqa: F821
    display = simple.Show(encoder, view)
    simple.ColorBy(display, ("POINTS", "pressure"))
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = times[2]
    simple.Render(view)
    simple.SaveScreenshot(os.path.join(output, "simulation_encoder.png"), view, ImageResolution=[400, 300])
    reader = save_and_reopen(encoder, series, view, "simulation.aoc")
    ranges = {}
    for f, t in enumerate(times):
        expected = grid(f)
        track_ranges(ranges, expected)
        scene.AnimationTime = t
        simple.Render(view)
        reader.UpdatePipeline(t)
        check_frame(check, expected, reader.GetClientSideObject().GetOutputDataObject(0), ranges, 1e-4,
                    absolute={"pressure": 0.5}, what="GUI reader frame %d" % f)
    simple.SaveScreenshot(os.path.join(output, "simulation_reader.png"), view, ImageResolution=[400, 300])
    assert not failures, "\n".join(failures)


def multipart_round_trip(simple, original, view):
    """A multi-part .pvd (the sample twice, as parts 0 and 1: a multiblock in ParaView) saved as
    .aoc (the piece writer, one piece per part) and shown through the piece reader."""
    import xml.etree.ElementTree as ElementTree
    tree = ElementTree.parse(original)
    collection = tree.getroot().find("Collection")
    for entry in list(collection):
        twin = ElementTree.SubElement(collection, "DataSet", dict(entry.attrib))
        twin.set("part", "1")
        twin.set("file", os.path.join(os.path.dirname(original), entry.get("file")))
        entry.set("file", twin.get("file"))
    parts_pvd = os.path.join(output, "parts.pvd")
    tree.write(parts_pvd)
    parts = simple.OpenDataFile(parts_pvd)
    parts.UpdatePipeline(parts.TimestepValues[-1])
    aoc = os.path.join(output, "parts.aoc")
    if os.path.exists(aoc):
        os.remove(aoc)
    simple.SaveData(aoc, proxy=parts, MaximumError=0.02)
    reader = simple.OpenDataFile(aoc)
    assert reader.GetXMLName() == "AffineOctreePieceReader", reader.GetXMLName()
    assert list(reader.TimestepValues) == list(parts.TimestepValues), list(reader.TimestepValues)
    simple.Show(reader, view)
    simple.GetAnimationScene().AnimationTime = parts.TimestepValues[-1]
    simple.ResetCamera(view)
    simple.Render(view)
    reader.UpdatePipeline(parts.TimestepValues[-1])
    information = reader.GetDataInformation()
    assert information.GetNumberOfPoints() == parts.GetDataInformation().GetNumberOfPoints(), \
        information.GetNumberOfPoints()
    assert information.DataInformation.GetNumberOfDataSets() == 2, information.DataInformation.GetNumberOfDataSets()
    simple.SaveScreenshot(os.path.join(output, "pieces.png"), view, ImageResolution=[400, 300])
    simple.Hide(reader, view)
    return parts


def multipart_encoder(simple, parts, view):
    """Filters > Affine-Octree Encoder on the multi-part .pvd, then the decoder on the encoder:
    both give the two parts, each encoded on its own, the decoder's equal to the encoder's."""
    import numpy as np
    from composite_series import leaves
    from vtkmodules.util.numpy_support import vtk_to_numpy

    encoder = AffineOctreeEncoder(Input=parts, MaximumError=0.02)  # noqa: F821
    display = simple.Show(encoder, view)
    simple.ColorBy(display, ("POINTS", "ReconstructionError"))
    decoder = AffineOctreeDecoder(Input=encoder)  # noqa: F821
    scene = simple.GetAnimationScene()
    for t in parts.TimestepValues:
        scene.AnimationTime = t
        simple.Render(view)
        encoder.UpdatePipeline(t)
        decoder.UpdatePipeline(t)
        encoded = encoder.GetClientSideObject().GetOutputDataObject(0)
        assert encoded.GetClassName() == "vtkMultiBlockDataSet", encoded.GetClassName()
        mine, theirs = leaves(encoded), leaves(decoder.GetClientSideObject().GetOutputDataObject(0))
        assert len(mine) == 2 and [p for p, _ in mine] == [p for p, _ in theirs], (mine, theirs)
        for (_, a), (_, b) in zip(mine, theirs):
            assert np.array_equal(vtk_to_numpy(a.GetPoints().GetData()), vtk_to_numpy(b.GetPoints().GetData()))
            assert a.GetPointData().GetArray("ReconstructionError") is not None
    information = encoder.GetDataInformation()
    assert information.GetNumberOfPoints() == parts.GetDataInformation().GetNumberOfPoints(), \
        information.GetNumberOfPoints()
    simple.SaveScreenshot(os.path.join(output, "parts_encoder.png"), view, ImageResolution=[400, 300])
    simple.Hide(encoder, view)


try:
    run()
    outcome = "OK"
except Exception:  # the GUI would swallow it: report it instead
    outcome = traceback.format_exc()
with open(result_path, "w") as stream:
    stream.write(outcome)
