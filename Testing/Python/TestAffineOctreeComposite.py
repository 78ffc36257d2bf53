"""/usr/bin/python3 test of the encoder and decoder filters on composite input: a named, nested
vtkMultiBlockDataSet (with an empty slot and a multi-piece data set inside), a
vtkPartitionedDataSet and a vtkPartitionedDataSetCollection (composite_series), each encoded
frame by frame and decoded again. At every frame:
- the encoder's and the decoder's outputs have the input's class, hierarchy and block names;
- each leaf is encoded with a codec state of its own: bit for bit what an encoder given that leaf
  alone produces, and within ME of its own root cube (its own bounding cube for the intra frame 0,
  its previous reconstruction's after);
- the simulation grid's point, cell and field arrays are there, exact or within Field Error of
  their own ranges (array_checks), with their ReconstructionError arrays and packets;
- the decoder's leaves equal the encoder's byte for byte (points and every array it gives).
The source runs once per frame; random access (last frame, then frame 2) equals the sequential
walk; the progress is reported leaf by leaf; and a leaf that loses its points at frame 3 is an
error naming that frame.

Usage: python3 TestAffineOctreeComposite.py (PYTHONPATH: the build's site-packages,
Examples/Python and this folder)."""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand

from affineoctree import vtkAffineOctreeDecoder, vtkAffineOctreeEncoder
from array_checks import check_frame, track_ranges, values
from composite_series import CompositeSource, collection, leaves, multiblock, partitioned, structure
from vtk_messages import Messages

MAXIMUM_ERROR = 0.01
FIELD_ERROR = 1e-3
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED:", message)


def points_of(mesh):
    return vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float32).copy()


def encoder_of(source):
    encoder = vtkAffineOctreeEncoder()
    encoder.SetInputConnection(source.GetOutputPort())
    encoder.SetMaximumError(MAXIMUM_ERROR)
    encoder.SetFieldError(FIELD_ERROR)
    return encoder


def output_at(algorithm, time):
    algorithm.UpdateTimeStep(time)
    return algorithm.GetOutputDataObject(0)


def within_bound(decoded, original, previous, label):
    error = np.linalg.norm(decoded.astype(np.float64) - original.astype(np.float64), axis=1).max()
    cube = decoded if previous is None else previous
    edge = (cube.max(axis=0) - cube.min(axis=0)).max()
    check(error <= MAXIMUM_ERROR * edge * (1 + 1e-5),
          "%s: error %g within ME of its own root cube (%g)" % (label, error, MAXIMUM_ERROR * edge))


def arrays_of(mesh):
    """{(location, name): array} of the point and cell arrays."""
    found = {}
    for location, data in (("point", mesh.GetPointData()), ("cell", mesh.GetCellData())):
        for a in range(data.GetNumberOfArrays()):
            array = data.GetAbstractArray(a)
            found[(location, array.GetName())] = array
    return found


def same_bytes(encoded, decoded):
    """The decoder's leaf equals the encoder's: points, and every array but the encoder's
    ReconstructionError ones, byte for byte."""
    if not np.array_equal(points_of(encoded).view(np.uint8), points_of(decoded).view(np.uint8)):
        return False
    want = {key: array for key, array in arrays_of(encoded).items()
            if not key[1].endswith("ReconstructionError")}
    got = arrays_of(decoded)
    if sorted(want) != sorted(got):
        return False
    for key, array in want.items():
        a, b = values(array), values(got[key])
        if a.shape != b.shape or not (np.array_equal(a, b) if a.dtype == object
                                      else np.array_equal(a.view(np.uint8), b.view(np.uint8))):
            return False
    return True


def round_trip(name, output_type, make):
    source = CompositeSource(output_type, make)
    encoder = encoder_of(source)
    decoder = vtkAffineOctreeDecoder()
    decoder.SetInputConnection(encoder.GetOutputPort())
    paths = [path for path, _ in leaves(make(0))]
    alone = {}
    for path, leaf in leaves(make(0)):
        # The same leaf, and nothing else, through an encoder of its own.
        alone[path] = encoder_of(CompositeSource(
            leaf.GetClassName(), lambda f, path=path: dict(leaves(make(f)))[path]))
    ranges = {path: {} for path in paths}
    previous = {}
    sequential = []
    for f, t in enumerate(source.times):
        expected = make(f)
        encoded = output_at(encoder, t)
        label = "%s frame %d" % (name, f)
        check(encoded.GetClassName() == expected.GetClassName(),
              "%s: the encoder gives a %s (%s)" % (label, expected.GetClassName(), encoded.GetClassName()))
        check(structure(encoded) == structure(expected),
              "%s: the encoder keeps the hierarchy and block names\n  %s\n  %s"
              % (label, structure(encoded), structure(expected)))
        found = leaves(encoded)
        check([path for path, _ in found] == paths, "%s: every leaf with points is there" % label)
        sequential.append({path: points_of(leaf) for path, leaf in found})
        for (path, leaf), (_, original) in zip(found, leaves(expected)):
            where = "%s leaf %s" % (label, path)
            decoded = points_of(leaf)
            within_bound(decoded, points_of(original), previous.get(path), where)
            previous[path] = decoded
            check(np.array_equal(decoded.view(np.uint8),
                                 points_of(output_at(alone[path], t)).view(np.uint8)),
                  "%s: bit for bit the leaf encoded alone (a codec state of its own)" % where)
            check(leaf.GetPointData().GetArray("ReconstructionError") is not None and
                  leaf.GetFieldData().GetArray("AffineOctreePacket") is not None,
                  "%s: its ReconstructionError array and packet" % where)
            if leaf.IsA("vtkUnstructuredGrid"):
                track_ranges(ranges[path], original)
                check_frame(check, original, leaf, ranges[path], FIELD_ERROR, what=where)
        decoded_output = output_at(decoder, t)
        check(structure(decoded_output) == structure(expected),
              "%s: the decoder keeps the hierarchy and block names" % label)
        decoded_leaves = leaves(decoded_output)
        check([path for path, _ in decoded_leaves] == paths, "%s: the decoder gives every leaf" % label)
        for (path, leaf), (_, mine) in zip(found, decoded_leaves):
            check(same_bytes(leaf, mine), "%s leaf %s: the decoder equals the encoder byte for byte"
                  % (label, path))
    check(source.executions == len(source.times),
          "%s: the source runs once per frame (%d for %d)" % (name, source.executions, len(source.times)))

    # Random access from a fresh encoder: the last frame, then back to frame 2.
    fresh = encoder_of(CompositeSource(output_type, make))
    for f in (len(source.times) - 1, 2):
        got = {path: points_of(leaf) for path, leaf in leaves(output_at(fresh, source.times[f]))}
        check(sorted(got) == sorted(sequential[f]) and
              all(np.array_equal(got[p], sequential[f][p]) for p in got),
              "%s: random access to frame %d equals the sequential walk" % (name, f))
    return len(paths)


def progress_by_leaf():
    """Frame 0 of the multiblock (4 leaves) reports 1/4, 2/4, ... as each leaf is encoded."""
    encoder = encoder_of(CompositeSource("vtkMultiBlockDataSet", multiblock))
    reported = []
    encoder.AddObserver(vtkCommand.ProgressEvent, lambda caller, event: reported.append(caller.GetProgress()))
    output_at(encoder, 0.0)
    for step in (0.25, 0.5, 0.75, 1.0):
        check(any(abs(value - step) < 1e-9 for value in reported),
              "progress %g reported while encoding the leaves (%s)" % (step, sorted(set(reported))))


def changing_leaves():
    """/solid/grid holds no points from frame 3 on: an error naming frame 3."""
    source = CompositeSource("vtkMultiBlockDataSet", lambda f: multiblock(f, without_grid=f >= 3))
    encoder = encoder_of(source)
    messages = Messages(encoder)
    for t in source.times[:3]:
        output_at(encoder, t)
    check(not messages.errors, "frames 0-2 encode without errors (%s)" % messages.errors)
    encoder.UpdateTimeStep(source.times[3])
    text = "; ".join(messages.errors)
    check(len(messages.errors) == 1 and "Frame 3: the leaves with points of the vtkMultiBlockDataSet are "
          "/sheet, /solid/strips/[0], /solid/strips/[1], those of frame 0 were /sheet, /solid/grid, "
          "/solid/strips/[0], /solid/strips/[1]" in text and "must stay the same" in text,
          "a changed leaf set is an error naming frame 3 and the leaves (%s)" % text)


counts = [round_trip("multiblock", "vtkMultiBlockDataSet", multiblock),
          round_trip("partitioned", "vtkPartitionedDataSet", partitioned),
          round_trip("collection", "vtkPartitionedDataSetCollection", collection)]
check(counts == [4, 5, 3], "leaves per input: %s" % counts)
progress_by_leaf()
changing_leaves()

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("composite round trips OK")
