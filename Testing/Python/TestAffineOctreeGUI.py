"""ParaView GUI smoke test (run with `paraview --script=THIS --exit` under xvfb-run): the plugin
loads in the real GUI, the encoder runs over an original (not yet compressed) series, the sample
animation of Scripts/make_sample.py, as the README's GUI walk does, and renders colored by
ReconstructionError while the animation scene steps through the time steps; File > Save Data
writes .aoc and the reader shows it; a multi-part .pvd goes through the piece writer and reader
(File > Save Data, File > Open). The GUI's exit status does not reflect script errors, so the
outcome is written to the file named by AOC_GUI_RESULT: "OK" or the failure.

Environment: AOC_GUI_RESULT, AOC_GUI_OUTPUT (a folder), AOC_PLUGIN (the plugin file; unset for an
installed package, whose plugin ParaView must have loaded at start-up), PYTHONPATH (Scripts)."""
import os
import traceback

result_path = os.environ["AOC_GUI_RESULT"]
output = os.environ["AOC_GUI_OUTPUT"]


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

    aoc = os.path.join(output, "gui.aoc")
    if os.path.exists(aoc):
        os.remove(aoc)
    simple.SaveData(aoc, proxy=encoder)
    reader = simple.OpenDataFile(aoc)
    assert reader.GetXMLName() == "AffineOctreeReader", reader.GetXMLName()
    assert list(reader.TimestepValues) == list(series.TimestepValues), list(reader.TimestepValues)
    simple.Hide(encoder, view)
    simple.Show(reader, view)
    scene.AnimationTime = series.TimestepValues[-1]
    simple.Render(view)
    reader.UpdatePipeline(series.TimestepValues[-1])
    points = reader.GetDataInformation().GetNumberOfPoints()
    assert points == series.GetDataInformation().GetNumberOfPoints(), points
    simple.SaveScreenshot(os.path.join(output, "reader.png"), view, ImageResolution=[400, 300])
    simple.Hide(reader, view)
    multipart_round_trip(simple, original, view)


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


try:
    run()
    outcome = "OK"
except Exception:  # the GUI would swallow it: report it instead
    outcome = traceback.format_exc()
with open(result_path, "w") as stream:
    stream.write(outcome)
