"""/usr/bin/python3 test of the wrapped package: `from affineoctree import ...` works next to the
distribution's vtkmodules, and an encode -> write -> read -> decode round trip through Python is
bit-identical in both coding modes, with the encoder running each frame once when played forward;
the Mode and NumberOfThreads properties and their defaults; the reader and the decoder give every
frame of a fixed topology the same cell arrays (no new copy of the cells a frame), and the reader
decodes frame 0 once (on opening, kept for the first request); an unstructured grid with point, cell
and field arrays through the encoder, writer and reader (array_checks: every array there, exact or
within its bound), with an array left out of the selection dropped.

Usage: python3 TestAffineOctreePython.py OUTPUT_DIRECTORY (PYTHONPATH: the build's site-packages
and Examples/Python)."""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from affineoctree import (vtkAffineOctreeDecoder, vtkAffineOctreeEncoder,
                          vtkAffineOctreeReader, vtkAffineOctreeWriter)
from animated_sheet import AnimatedSheet
from array_checks import check_frame, track_ranges
from simulation_grid import SimulationGrid, grid

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED:", message)


def points(algorithm, time):
    algorithm.UpdateTimeStep(time)
    return vtk_to_numpy(algorithm.GetOutputDataObject(0).GetPoints().GetData()).copy()


def mode_of(algorithm):
    """The coding mode recorded with the current output (Mode component of AffineOctreeParameters)."""
    return int(algorithm.GetOutputDataObject(0).GetFieldData().GetArray("AffineOctreeParameters").GetComponent(0, 3))


def check_properties():
    for cls in (vtkAffineOctreeEncoder, vtkAffineOctreeWriter):
        algorithm = cls()
        name = cls.__name__
        check(algorithm.GetQuantizationBits() == 16, name + ": default QuantizationBits")
        algorithm.SetQuantizationBits(99)
        check(algorithm.GetQuantizationBits() == 24, name + ": QuantizationBits is clamped to 24")
        check(algorithm.GetMode() == vtkAffineOctreeEncoder.PREDICTIVE == 1, name + ": Predictive is the default mode")
        algorithm.SetModeToPaper()
        check(algorithm.GetMode() == vtkAffineOctreeEncoder.PAPER == 0, name + ": SetModeToPaper")
        algorithm.SetMode(7)
        check(algorithm.GetMode() == vtkAffineOctreeEncoder.PREDICTIVE, name + ": Mode is clamped to [0, 1]")
        check(algorithm.GetNumberOfThreads() == 0, name + ": all threads by default")
        algorithm.SetNumberOfThreads(-3)
        check(algorithm.GetNumberOfThreads() == 0, name + ": NumberOfThreads is clamped to >= 0")


def round_trip(directory, mode):
    """encode -> write -> read -> decode in one coding mode; returns the file size."""
    source = AnimatedSheet(frames=8)
    encoder = vtkAffineOctreeEncoder()
    encoder.SetInputConnection(source.GetOutputPort())
    encoder.SetMaximumError(0.01)
    encoder.SetMode(mode)

    encoded = [points(encoder, t) for t in source.times]
    check(source.executions == len(source.times),
          "mode %d: sequential encode executes the source once per frame (%d)" % (mode, source.executions))
    packets = []
    for t in source.times:
        encoder.UpdateTimeStep(t)
        field = encoder.GetOutputDataObject(0).GetFieldData()
        packets.append(vtk_to_numpy(field.GetArray("AffineOctreePacket")).copy())
        check(field.GetArray("AffineOctreeParameters").GetTuple(0)[0] == 0.01, "parameters in field data")
        check(mode_of(encoder) == mode, "mode %d in the encoder's field data" % mode)

    path = os.path.join(directory, "python_round_trip_mode%d.aoc" % mode)
    writer = vtkAffineOctreeWriter()
    writer.SetInputConnection(encoder.GetOutputPort())
    writer.SetFileName(path)
    check(writer.Write() == 1 and os.path.getsize(path) == writer.GetBytesWritten(), "write " + path)

    reader = vtkAffineOctreeReader()
    reader.SetFileName(path)
    reader.UpdateInformation()
    check(reader.GetNumberOfFrames() == len(source.times), "frames in the file")
    # Opening decodes frame 0 (to learn the kind of mesh) and keeps it as the reader's state.
    opened = reader.GetNumberOfDecodedFrames()
    reader.UpdateTimeStep(source.times[0])
    check(opened == 1 and reader.GetNumberOfDecodedFrames() == 1,
          "mode %d: frame 0 is decoded once, on opening, not again for the first request (%d, then %d)"
          % (mode, opened, reader.GetNumberOfDecodedFrames()))
    decoder = vtkAffineOctreeDecoder()
    decoder.SetInputConnection(reader.GetOutputPort())
    connectivity = {"reader": set(), "decoder": set()}
    for f, t in enumerate(source.times):
        check(np.array_equal(points(reader, t), encoded[f]), "mode %d: reader frame %d is bit-identical" % (mode, f))
        check(mode_of(reader) == mode, "mode %d: the reader reports the encoder's mode" % mode)
        check(np.array_equal(points(decoder, t), encoded[f]), "mode %d: decoder frame %d is bit-identical" % (mode, f))
        for name, algorithm in (("reader", reader), ("decoder", decoder)):
            # Held (not only its address), so that a freed array's address cannot come back.
            array = algorithm.GetOutputDataObject(0).GetPolys().GetConnectivityArray()
            connectivity[name].add((array.__this__, array))
    for name, arrays in connectivity.items():
        check(len(arrays) == 1, "mode %d: the %s gives every frame the same cells, not a copy a frame (%d arrays)"
              % (mode, name, len(arrays)))
        packet = vtk_to_numpy(reader.GetOutputDataObject(0).GetFieldData().GetArray("AffineOctreePacket"))
        check(np.array_equal(packet, packets[f]), "mode %d: reader packet %d" % (mode, f))

    # A writer encoding on one thread writes the same file as the all-thread encoder.
    single = os.path.join(directory, "python_single_thread_mode%d.aoc" % mode)
    self_encoding = vtkAffineOctreeWriter()
    self_encoding.SetInputConnection(source.GetOutputPort())
    self_encoding.SetMode(mode)
    self_encoding.SetNumberOfThreads(1)
    self_encoding.SetFileName(single)
    check(self_encoding.Write() == 1, "write " + single)
    with open(path, "rb") as a, open(single, "rb") as b:
        check(a.read() == b.read(), "mode %d: one thread writes the same bytes as all threads" % mode)

    size = os.path.getsize(path)
    ratio = (len(source.times) * encoded[0].nbytes) / size
    print("python round trip (mode %d): %d frames, %d bytes, ratio %.1f" % (mode, len(source.times), size, ratio))
    return size


def check_unstructured(directory):
    """A simulation grid with arrays: encoder (bound table, a deselected array) -> writer -> reader."""
    source = SimulationGrid(frames=6)
    encoder = vtkAffineOctreeEncoder()
    encoder.SetInputConnection(source.GetOutputPort())
    encoder.SetFieldError(1e-4)
    encoder.AddArrayBound("pressure", "absolute", 0.5)
    encoder.AddArrayBound("von_mises", "lossless", 0)
    encoder.GetCellDataArraySelection().DisableArray("label")
    check(encoder.GetNumberOfArrayBounds() == 2, "two entries in the array bound table")
    path = os.path.join(directory, "python_grid.aoc")
    writer = vtkAffineOctreeWriter()
    writer.SetInputConnection(encoder.GetOutputPort())
    writer.SetFileName(path)
    check(writer.Write() == 1, "write " + path)
    reader = vtkAffineOctreeReader()
    reader.SetFileName(path)
    ranges = {}
    cells = set()
    for f, t in enumerate(source.times):
        expected = grid(f)
        track_ranges(ranges, expected)
        for name, algorithm in (("encoder", encoder), ("reader", reader)):
            algorithm.UpdateTimeStep(t)
            check_frame(check, expected, algorithm.GetOutputDataObject(0), ranges, 1e-4,
                        absolute={"pressure": 0.5}, lossless=("von_mises",), dropped=("label",),
                        what="python %s frame %d" % (name, f))
        read = reader.GetOutputDataObject(0)
        held = (read.GetCells().GetConnectivityArray(), read.GetCellTypesArray())
        cells.add((held[0].__this__, held[1].__this__, held))
        errors = encoder.GetOutputDataObject(0).GetPointData().GetArray("displacementReconstructionError")
        check(errors is not None and errors.GetNumberOfTuples() == expected.GetNumberOfPoints(),
              "frame %d: the encoder shows displacementReconstructionError" % f)
    check(len(cells) == 1, "the reader gives every frame of the grid the same cells and cell types (%d)" % len(cells))
    print("python unstructured grid: %d frames, %d bytes" % (len(source.times), os.path.getsize(path)))


def main(directory):
    os.makedirs(directory, exist_ok=True)
    check_properties()
    paper = round_trip(directory, vtkAffineOctreeEncoder.PAPER)
    predictive = round_trip(directory, vtkAffineOctreeEncoder.PREDICTIVE)
    check(predictive < paper, "Predictive (%d bytes) is smaller than Paper (%d bytes)" % (predictive, paper))
    check_unstructured(directory)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
