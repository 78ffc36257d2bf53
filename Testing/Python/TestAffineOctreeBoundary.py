"""/usr/bin/python3 test of what crosses from Python into the AffineOctree VTK classes: the
encoder's and the writer's setters clamp out-of-range values with a warning naming the property,
the value given and the value used, and refuse NaN with an error, leaving the value as it was (an
encoder or writer given NaN then updated keeps working, where it used to abort the process); and
vtkAffineOctreeWriter.Write() returns 0, with an error, whenever frame 0 cannot be encoded (NaN or
infinite coordinates, point ids out of range or negative), whether the writer encodes or an
encoder upstream does, and writes no file.

Usage: python3 TestAffineOctreeBoundary.py OUTPUT_DIRECTORY (PYTHONPATH: the build's
site-packages and Examples/Python)."""
import math
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkCellArray

from affineoctree import vtkAffineOctreeEncoder, vtkAffineOctreeWriter
from animated_sheet import AnimatedSheet, sheet
from vtk_messages import Messages

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED:", message)


# (setter, value given, value used, the warning's text), "" where nothing is to be said.
CLAMPS = [
    ("MaximumError", 0.05, 0.05, ""),
    ("MaximumError", 0.0, 0.0, ""),  # 0 is the lossless mode
    ("MaximumError", 1e-9, 1e-6, "MaximumError 1e-09 is outside [1e-06, 1]; using 1e-06"),
    ("MaximumError", 10.0, 1.0, "MaximumError 10 is outside [1e-06, 1]; using 1"),
    ("MaximumError", math.inf, 1.0, "MaximumError inf is outside [1e-06, 1]; using 1"),
    ("MaximumError", -math.inf, 1e-6, "MaximumError -inf is outside [1e-06, 1]; using 1e-06"),
    ("QuantizationBits", 12, 12, ""),
    ("QuantizationBits", 1, 4, "QuantizationBits 1 is outside [4, 24]; using 4"),
    ("QuantizationBits", 33, 24, "QuantizationBits 33 is outside [4, 24]; using 24"),
    ("QuantizationBits", -1, 4, "QuantizationBits -1 is outside [4, 24]; using 4"),
    ("KeyframeInterval", -1, 0, "KeyframeInterval -1 is outside [0, 2147483647]; using 0"),
    ("Mode", 2, 1, "Mode 2 is outside [0, 1]; using 1"),
    ("Mode", -1, 0, "Mode -1 is outside [0, 1]; using 0"),
    ("NumberOfThreads", -3, 0, "NumberOfThreads -3 is outside [0, 2147483647]; using 0"),
]


def check_setters(cls):
    name = cls.__name__
    algorithm = cls()
    messages = Messages(algorithm)
    for prop, given, used, warning in CLAMPS:
        messages.clear()
        getattr(algorithm, "Set" + prop)(given)
        what = "%s.Set%s(%r)" % (name, prop, given)
        check(getattr(algorithm, "Get" + prop)() == used, what + " uses %r" % used)
        check(not messages.errors, what + ": no error")
        if warning:
            check(len(messages.warnings) == 1 and messages.warnings[0].endswith(warning),
                  what + ": warns %r (got %r)" % (warning, messages.warnings))
        else:
            check(not messages.warnings, what + ": no warning in range (got %r)" % messages.warnings)
    algorithm.SetMaximumError(0.02)
    messages.clear()
    modified = algorithm.GetMTime()
    algorithm.SetMaximumError(math.nan)
    check(algorithm.GetMaximumError() == 0.02, name + ": NaN leaves MaximumError as it was")
    check(algorithm.GetMTime() == modified, name + ": NaN does not modify the object")
    check(len(messages.errors) == 1 and messages.errors[0].endswith("MaximumError cannot be NaN; it stays 0.02"),
          name + ": NaN is refused with an error (got %r)" % messages.errors)


def check_nan_then_update(directory):
    """Setting NaN and then running the pipeline: the process survives and the frames come out."""
    source = AnimatedSheet(frames=3)
    encoder = vtkAffineOctreeEncoder()
    messages = Messages(encoder)
    encoder.SetInputConnection(source.GetOutputPort())
    encoder.SetMaximumError(math.nan)
    encoder.UpdateTimeStep(source.times[2])
    check(any("cannot be NaN" in text for text in messages.errors), "encoder: NaN reported")
    check(encoder.GetOutputDataObject(0).GetNumberOfPoints() == 140, "encoder: frames still encode after NaN")

    path = os.path.join(directory, "nan_maximum_error.aoc")
    writer = vtkAffineOctreeWriter()
    writer_messages = Messages(writer)
    writer.SetInputConnection(source.GetOutputPort())
    writer.SetFileName(path)
    writer.SetMaximumError(math.nan)
    check(writer.Write() == 1 and os.path.exists(path), "writer: still writes after NaN")
    check(any("cannot be NaN" in text for text in writer_messages.errors), "writer: NaN reported")


def bad_frame(kind):
    """An animated sheet whose frame 0 cannot be encoded."""
    def frame(f, **options):
        mesh = sheet(f, **options)
        if f != 0:
            return mesh
        if kind in ("NaN", "infinite"):
            value = math.nan if kind == "NaN" else math.inf
            mesh.GetPoints().SetPoint(3, value, 0.0, 0.0)
        else:
            cells = vtkCellArray()
            cells.DeepCopy(mesh.GetPolys())
            cells.InsertNextCell(3, (0, 1, 100000 if kind == "out-of-range ids" else -1))
            mesh.SetPolys(cells)
        return mesh
    return frame


def check_frame0_failures(directory):
    import animated_sheet
    original = animated_sheet.sheet
    try:
        for kind in ("NaN", "infinite", "out-of-range ids", "negative ids"):
            animated_sheet.sheet = bad_frame(kind)
            for upstream in ("the writer encodes", "an encoder upstream"):
                what = "frame 0 with %s, %s" % (kind, upstream)
                path = os.path.join(directory, "frame0_%s_%s.aoc" % (kind.replace(" ", "_"), upstream.split()[1]))
                if os.path.exists(path):
                    os.remove(path)
                source = AnimatedSheet(frames=3)
                port = source.GetOutputPort()
                encoder = None
                if upstream == "an encoder upstream":
                    encoder = vtkAffineOctreeEncoder()
                    Messages(encoder)  # its own error is expected; keep it off the console
                    encoder.SetInputConnection(port)
                    port = encoder.GetOutputPort()
                writer = vtkAffineOctreeWriter()
                messages = Messages(writer)
                writer.SetInputConnection(port)
                writer.SetFileName(path)
                check(writer.Write() == 0, what + ": Write() returns 0")
                check(any("Frame 0" in text for text in messages.errors),
                      what + ": the writer reports frame 0 (got %r)" % messages.errors)
                check(not os.path.exists(path), what + ": no file")
    finally:
        animated_sheet.sheet = original


def main(directory):
    os.makedirs(directory, exist_ok=True)
    for cls in (vtkAffineOctreeEncoder, vtkAffineOctreeWriter):
        check_setters(cls)
    check_nan_then_update(directory)
    check_frame0_failures(directory)
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
