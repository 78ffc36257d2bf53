"""Data-parallel round trips through the piece writer and reader, on any number of MPI ranks.

Usage: [mpiexec -np N] pvbatch --symmetric TestAffineOctreePieces.py PLUGIN.so OUTPUT_DIRECTORY
(pvpython for N = 1; PYTHONPATH: the build's Python package folder and this folder).

1. A partitioned polydata series (a .pvd of .pvtp files, 5 pieces per step, which ParaView's
   parallel reader shares among the ranks) is written by the piece writer: every rank writes the
   mesh it holds as one piece. Read back on the same ranks (M = P), each rank's piece equals the
   serial decode of the index bit for bit and keeps the guarantee against its own root cube;
   its vtkGhostType point and cell arrays come back exactly.
   The same for a partitioned unstructured grid (a .pvd of .pvtu files, 5 pieces a step) with
   point, cell and field arrays, written with a Field Error and an Array Bounds table: every array
   of each rank's piece is there, within its bound or exact, and byte for byte the serial decode.
2. A multi-part .pvd (3 parts, a multiblock in ParaView, all of it on the first rank) is saved with
   SaveData (the factory picks the piece writer for composite data) and read back on N ranks:
   with 3 pieces, N = 2 and 4 are M < P and M > P. Block hierarchy and names come back.
3. On the first rank, the standalone reader asked for piece r of M, for M = 1..7, decodes exactly
   the share the index gives that rank, and together the shares are the serial decode.
4. Rank r of 2 decodes its share from a copy of the index beside its own piece files alone, and a
   replaced piece file is an error naming the piece.
5. Serially: block names and the hierarchy of a named multiblock and of a partitioned data set
   collection come back.
"""
import os
import sys

import numpy as np

plugin, directory = sys.argv[1], sys.argv[2]

from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonCore import vtkIntArray  # noqa: E402
from vtkmodules.vtkParallelCore import vtkMultiProcessController  # noqa: E402

import affineoctree  # noqa: E402
from array_checks import check_frame, track_ranges, values  # noqa: E402
from piece_series import UNSTRUCTURED_PIECES, strip, write_inputs, write_unstructured_inputs  # noqa: E402
from vtk_messages import Messages  # noqa: E402

controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1
failures = []
MAXIMUM_ERROR = 0.01
FIELD_ERROR = 1e-4
PRESSURE_BOUND = 0.5
FRAMES = 6
TIMES = [0.25 * f for f in range(FRAMES)]


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED (rank %d of %d): %s" % (rank, ranks, message))


def barrier():
    if controller and ranks > 1:
        controller.Barrier()


def points_of(mesh):
    return vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float32).copy()


def leaves(data):
    """(flat index, leaf) of every non-empty leaf of a composite data set, in order."""
    found = []
    iterator = data.NewIterator()
    iterator.SkipEmptyNodesOff()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        leaf = iterator.GetCurrentDataObject()
        if leaf is not None and leaf.GetNumberOfPoints() > 0:
            found.append((iterator.GetCurrentFlatIndex(), leaf))
        iterator.GoToNextItem()
    return found


def serial_decode(index, time, piece=0, pieces=1):
    """The standalone reader (no ParaView proxy) asked for one piece of `pieces`."""
    reader = affineoctree.vtkAffineOctreePieceReader()
    reader.SetFileName(index)
    reader.UpdateInformation()
    reader.UpdatePiece(piece, pieces, 0)
    reader.UpdateTimeStep(time, piece, pieces, 0)
    output = reader.GetOutputDataObject(0)
    return output, reader.GetNumberOfLocalPieces(), reader.GetNumberOfPieces()


def within_bound(decoded, original, previous, label):
    """The guarantee of one piece: within ME of its root cube (its own for the intra frame 0)."""
    error = np.linalg.norm(decoded.astype(np.float64) - original, axis=1).max()
    cube = decoded if previous is None else previous
    edge = (cube.max(axis=0) - cube.min(axis=0)).max()
    check(error <= MAXIMUM_ERROR * edge * (1 + 1e-5),
          "%s: error %g within ME of its own root cube (%g)" % (label, error, MAXIMUM_ERROR * edge))


def ghosts_come_back(original, decoded, frame):
    """vtkGhostType of points and cells, exactly."""
    name = "vtkGhostType"
    for kind in ("GetPointData", "GetCellData"):
        expected, got = getattr(original, kind)().GetArray(name), getattr(decoded, kind)().GetArray(name)
        check(expected is not None, "frame %d: the partitioned input has its %s ghost array" % (frame, kind[3:]))
        check(expected is not None and got is not None and np.array_equal(vtk_to_numpy(expected), vtk_to_numpy(got)),
              "frame %d: %s vtkGhostType comes back exactly" % (frame, kind[3:]))


def partitioned_round_trip(pvd, folder):
    source = simple.OpenDataFile(pvd)
    index = os.path.join(folder, "partitioned.aoc")
    writer = servermanager.writers.AffineOctreePieceWriter(Input=source, FileName=index,
                                                           MaximumError=MAXIMUM_ERROR)
    writer.UpdatePipeline()
    written = writer.GetClientSideObject()
    check(written.GetNumberOfPieces() == min(ranks, 5),
          "one piece per rank holding points (%d)" % written.GetNumberOfPieces())
    check(written.GetNumberOfLocalPieces() == (1 if rank < 5 else 0),
          "this rank wrote its own piece (%d)" % written.GetNumberOfLocalPieces())
    check(os.path.exists(os.path.join(folder, "partitioned", "partitioned_%d_0.aoc" % rank)),
          "rank %d's piece file is where the index names it" % rank)
    barrier()

    reader = simple.OpenDataFile(index)
    check(reader.GetXMLName() == "AffineOctreePieceReader", "OpenDataFile picks the piece reader")
    check(list(reader.TimestepValues) == TIMES, "the piece reader reports the time steps")
    previous = None
    for f, t in enumerate(TIMES):
        source.UpdatePipeline(t)
        original = points_of(source.GetClientSideObject().GetOutputDataObject(0))
        reader.UpdatePipeline(t)
        output = reader.GetClientSideObject().GetOutputDataObject(0)
        check(output.GetClassName() == "vtkPartitionedDataSet" and
              output.GetNumberOfPartitions() == min(ranks, 5),
              "frame %d: a vtkPartitionedDataSet laid out for every piece" % f)
        local = leaves(output)
        check(len(local) == 1 and local[0][0] == rank + 1, "frame %d: rank %d decodes its own piece only" % (f, rank))
        if len(local) != 1:
            continue
        decoded = points_of(local[0][1])
        serial, _, _ = serial_decode(index, t)
        check(np.array_equal(decoded, points_of(serial.GetPartition(rank))),
              "frame %d: piece %d equals the serial decode bit for bit" % (f, rank))
        within_bound(decoded, original, previous, "partitioned frame %d piece %d" % (f, rank))
        previous = decoded
        ghosts_come_back(source.GetClientSideObject().GetOutputDataObject(0), local[0][1], f)
    simple.Delete(reader)
    simple.Delete(writer)
    return index


def array_names(mesh):
    """The point, cell and field arrays, leaving out the field arrays the reader adds of its own
    (AffineOctreeFrame, AffineOctreePacket, ...)."""
    names = [[data.GetAbstractArray(a).GetName() for a in range(data.GetNumberOfArrays())]
             for data in (mesh.GetPointData(), mesh.GetCellData(), mesh.GetFieldData())]
    names[2] = [name for name in names[2] if not name.startswith("AffineOctree")]
    return [sorted(location) for location in names]


def same_bytes(first, second):
    """Points, cells and every array of two unstructured grids, byte for byte."""
    if array_names(first) != array_names(second) or not np.array_equal(points_of(first), points_of(second)):
        return False
    for data in ((first.GetPointData(), second.GetPointData()), (first.GetCellData(), second.GetCellData()),
                 (first.GetFieldData(), second.GetFieldData())):
        for a in range(data[0].GetNumberOfArrays()):
            name = data[0].GetAbstractArray(a).GetName()
            want, got = values(data[0].GetAbstractArray(name)), values(data[1].GetAbstractArray(name))
            if want.shape != got.shape or not (np.array_equal(want, got) if want.dtype == object
                                               else np.array_equal(want.view(np.uint8), got.view(np.uint8))):
                return False
    return all(np.array_equal(vtk_to_numpy(a), vtk_to_numpy(b)) for a, b in
               ((first.GetCells().GetOffsetsArray(), second.GetCells().GetOffsetsArray()),
                (first.GetCells().GetConnectivityArray(), second.GetCells().GetConnectivityArray()),
                (first.GetCellTypesArray(), second.GetCellTypesArray())))


def unstructured_round_trip(pvd, folder):
    """A partitioned unstructured grid with point, cell and field arrays (a .pvd of .pvtu files, 5
    pieces a step) through the piece writer with a Field Error and an Array Bounds table: every
    rank's piece has every array of what it holds, within its bound (exact for integer, bit,
    string, ghost and lossless arrays), and equals the serial decode byte for byte."""
    source = simple.OpenDataFile(pvd)
    index = os.path.join(folder, "unstructured.aoc")
    writer = servermanager.writers.AffineOctreePieceWriter(
        Input=source, FileName=index, MaximumError=MAXIMUM_ERROR, FieldError=FIELD_ERROR,
        ArrayBounds=["pressure", "absolute", str(PRESSURE_BOUND), "von_mises", "lossless", "0"])
    writer.UpdatePipeline()
    check(writer.GetClientSideObject().GetNumberOfPieces() == min(ranks, UNSTRUCTURED_PIECES),
          "unstructured: one piece per rank")
    barrier()
    reader = simple.OpenDataFile(index)
    ranges, previous = {}, None
    for f, t in enumerate(TIMES):
        source.UpdatePipeline(t)
        original = source.GetClientSideObject().GetOutputDataObject(0)
        track_ranges(ranges, original)
        reader.UpdatePipeline(t)
        local = leaves(reader.GetClientSideObject().GetOutputDataObject(0))
        check(len(local) == 1 and local[0][0] == rank + 1,
              "unstructured frame %d: rank %d decodes its own piece only" % (f, rank))
        if len(local) != 1:
            continue
        decoded = local[0][1]
        label = "unstructured frame %d piece %d" % (f, rank)
        check(array_names(decoded) == array_names(original),
              "%s: every array of the piece and no other (%s)" % (label, array_names(decoded)))
        check_frame(check, original, decoded, ranges, FIELD_ERROR, absolute={"pressure": PRESSURE_BOUND},
                    lossless=("von_mises",), what=label)
        ghosts_come_back(original, decoded, f)
        serial, _, _ = serial_decode(index, t)
        check(same_bytes(decoded, serial.GetPartition(rank)), "%s equals the serial decode byte for byte" % label)
        points = points_of(decoded)
        within_bound(points, points_of(original).astype(np.float64), previous, label)
        previous = points
    simple.Delete(reader)
    simple.Delete(writer)


def share_of(rank, ranks, pieces):
    """The pieces PiecesOfRank gives a rank (Filters/Core/PieceIndex.cpp), written out again."""
    if ranks >= pieces:
        return list(range(rank, rank + 1)) if rank < pieces else []
    return list(range(rank * pieces // ranks, (rank + 1) * pieces // ranks))


def multipart_round_trip(pvd, folder):
    """The .pvd reader gives every rank a share of each part while the writer walks time, so the
    index lists one piece per part and rank (parts 0..2 serially)."""
    source = simple.OpenDataFile(pvd)
    index = os.path.join(folder, "parts.aoc")
    if os.path.exists(index) and rank == 0:
        os.remove(index)
    barrier()
    simple.SaveData(index, proxy=source, MaximumError=MAXIMUM_ERROR)
    barrier()
    check(os.path.exists(index), "SaveData wrote the piece index of the multi-part .pvd")
    reader = simple.OpenDataFile(index)
    reader.UpdatePipelineInformation()
    pieces = reader.GetClientSideObject().GetNumberOfPieces()
    check(pieces == 3 * ranks, "one piece per part and rank (%d pieces)" % pieces)
    # Pieces come in the order of the ranks that wrote them, then of their leaves: piece p is
    # part p % 3 of writer rank p // 3, which the .pvd reader puts in block [p % 3][p // 3].
    flat_of_piece = [2 + (p % 3) * (ranks + 1) + p // 3 for p in range(pieces)]
    previous = {}
    for f, t in enumerate(TIMES):
        reader.UpdatePipeline(t)
        output = reader.GetClientSideObject().GetOutputDataObject(0)
        check(output.GetClassName() == "vtkMultiBlockDataSet" and output.GetNumberOfBlocks() == 3 and
              all(output.GetBlock(b).GetClassName() == "vtkMultiBlockDataSet" for b in range(3)),
              "frame %d: the multiblock hierarchy of the .pvd comes back" % f)
        local = leaves(output)
        serial, _, _ = serial_decode(index, t)
        reference = leaves(serial)
        check(sorted(flat for flat, _ in reference) == sorted(flat_of_piece),
              "frame %d: the serial read holds every piece" % f)
        expected = [flat_of_piece[p] for p in share_of(rank, ranks, pieces)]
        check([flat for flat, _ in local] == expected,
              "frame %d: rank %d of %d decodes its share of the %d pieces %s (%s)"
              % (f, rank, ranks, pieces, expected, [flat for flat, _ in local]))
        reference = dict(reference)
        for flat, leaf in local:
            check(flat in reference and np.array_equal(points_of(leaf), points_of(reference[flat])),
                  "frame %d: leaf %d equals the serial decode bit for bit" % (f, flat))
        if pieces == 3:  # one piece per part: the part files are the originals
            for b in range(3):
                decoded = points_of(serial.GetBlock(b).GetBlock(0))
                original = points_of(strip(f, 10 * b, 2 + 3 * b, columns=8 + b)).astype(np.float64)
                within_bound(decoded, original, previous.get(b), "multi-part frame %d part %d" % (f, b))
                previous[b] = decoded
    simple.Delete(reader)
    return index, pieces


def shares_of_any_number_of_ranks(index, pieces):
    full, decoded, listed = serial_decode(index, TIMES[3])
    check(decoded == listed == pieces, "the serial read decodes every piece (%d of %d)" % (decoded, listed))
    reference = {flat: points_of(leaf) for flat, leaf in leaves(full)}
    for m in range(1, pieces + 3):
        union = {}
        for r in range(m):
            output, local, _ = serial_decode(index, TIMES[3], r, m)
            expected = len(share_of(r, m, pieces))
            check(local == expected, "piece %d of %d decodes %d pieces (%d)" % (r, m, expected, local))
            for flat, leaf in leaves(output):
                check(flat not in union, "piece %d of %d: leaf %d decoded once" % (r, m, flat))
                union[flat] = points_of(leaf)
        check(sorted(union) == sorted(reference) and
              all(np.array_equal(union[k], reference[k]) for k in reference),
              "%d ranks together decode the serial result bit for bit" % m)


def reads_only_its_pieces(index, pieces, folder):
    """Rank r of 2 opens only the files of its share: beside a copy of the index that holds no
    other piece file, its share still decodes, bit for bit as the serial read."""
    import shutil
    full, _, _ = serial_decode(index, TIMES[2])
    reference = dict(leaves(full))
    for r in range(2):
        copy = os.path.join(folder, "share%d" % r)
        shutil.rmtree(copy, ignore_errors=True)
        os.makedirs(os.path.join(copy, "parts"))
        shutil.copy(index, copy)
        # Piece p is leaf p % 3 of writer rank p // 3 (every writer rank held 3 leaves).
        for p in share_of(r, 2, pieces):
            name = os.path.join("parts", "parts_%d_%d.aoc" % (p // 3, p % 3))
            shutil.copy(os.path.join(folder, name), os.path.join(copy, name))
        check(len(os.listdir(os.path.join(copy, "parts"))) == len(share_of(r, 2, pieces)),
              "share %d of 2: the copy holds its own piece files only" % r)
        output, local, _ = serial_decode(os.path.join(copy, os.path.basename(index)), TIMES[2], r, 2)
        decoded = leaves(output)
        check(local == len(share_of(r, 2, pieces)) and len(decoded) == local and
              all(np.array_equal(points_of(leaf), points_of(reference[flat])) for flat, leaf in decoded),
              "share %d of 2 decodes from its own piece files alone (%d pieces)" % (r, local))


def replaced_piece_is_named(index, folder):
    piece = os.path.join(folder, "parts", "parts_0_1.aoc")
    with open(piece, "ab") as stream:
        stream.write(b"x")
    reader = affineoctree.vtkAffineOctreePieceReader()
    messages = Messages(reader)
    reader.SetFileName(index)
    reader.Update()
    check(any('piece 1 ("parts/parts_0_1.aoc") has' in text and "the index recorded" in text
              for text in messages.errors),
          "a replaced piece file is an error naming it (got %r)" % messages.errors)


def named_hierarchies(folder):
    """Serially (a writer of its own calls collectives that need every rank): block names and the
    hierarchy of a vtkMultiBlockDataSet and of a vtkPartitionedDataSetCollection come back."""
    from vtkmodules.vtkCommonDataModel import (vtkCompositeDataSet, vtkMultiBlockDataSet,
                                               vtkPartitionedDataSet, vtkPartitionedDataSetCollection)
    wing = vtkMultiBlockDataSet()
    wing.SetBlock(0, strip(0, 0, 2))
    wing.GetMetaData(0).Set(vtkCompositeDataSet.NAME(), "left")
    wing.SetBlock(1, strip(0, 4, 3))
    wing.GetMetaData(1).Set(vtkCompositeDataSet.NAME(), "right")
    blocks = vtkMultiBlockDataSet()
    blocks.SetBlock(0, wing)
    blocks.GetMetaData(0).Set(vtkCompositeDataSet.NAME(), "wing")
    blocks.SetBlock(1, strip(0, 9, 1))
    blocks.GetMetaData(1).Set(vtkCompositeDataSet.NAME(), "tail")
    collection = vtkPartitionedDataSetCollection()
    for i, (name, strips) in enumerate((("solid", 2), ("fluid", 1))):
        partitioned = vtkPartitionedDataSet()
        for j in range(strips):
            partitioned.SetPartition(j, strip(0, 3 * j + i, 2))
        collection.SetPartitionedDataSet(i, partitioned)
        collection.GetMetaData(i).Set(vtkCompositeDataSet.NAME(), name)

    def name_of(parent, i):
        return parent.GetMetaData(i).Get(vtkCompositeDataSet.NAME()) if parent.HasMetaData(i) else None

    for label, data in (("multiblock", blocks), ("collection", collection)):
        writer = affineoctree.vtkAffineOctreePieceWriter()
        writer.SetInputData(data)
        writer.SetFileName(os.path.join(folder, label + ".aoc"))
        writer.SetMaximumError(MAXIMUM_ERROR)
        check(writer.Write() == 1 and writer.GetNumberOfPieces() == 3, "%s: 3 pieces written" % label)
        back, decoded, _ = serial_decode(os.path.join(folder, label + ".aoc"), 0.0)
        check(decoded == 3 and back.GetClassName() == data.GetClassName(),
              "%s: a %s of 3 pieces comes back (%s)" % (label, data.GetClassName(), back.GetClassName()))
        originals, decodeds = leaves(data), leaves(back)
        check([flat for flat, _ in originals] == [flat for flat, _ in decodeds],
              "%s: every leaf in its place" % label)
        for (flat, original), (_, leaf) in zip(originals, decodeds):
            within_bound(points_of(leaf), points_of(original).astype(np.float64), None,
                         "%s leaf %d" % (label, flat))
    back = serial_decode(os.path.join(folder, "multiblock.aoc"), 0.0)[0]
    check([name_of(back, i) for i in range(2)] == ["wing", "tail"] and
          [name_of(back.GetBlock(0), i) for i in range(2)] == ["left", "right"],
          "the names of blocks and nested blocks come back")
    back = serial_decode(os.path.join(folder, "collection.aoc"), 0.0)[0]
    check([name_of(back, i) for i in range(2)] == ["solid", "fluid"] and
          [back.GetPartitionedDataSet(i).GetNumberOfPartitions() for i in range(2)] == [2, 1],
          "the partitioned data sets keep their names and partitions")


simple.LoadPlugin(plugin, remote=False, ns=globals())
folder = os.path.join(directory, "np%d" % ranks)
inputs = os.path.join(folder, "inputs")
if rank == 0:
    write_inputs(inputs, TIMES)
    write_unstructured_inputs(inputs, TIMES)
barrier()
partitioned_pvd, parts_pvd = os.path.join(inputs, "partitioned.pvd"), os.path.join(inputs, "parts.pvd")
partitioned_round_trip(partitioned_pvd, folder)
barrier()
unstructured_round_trip(os.path.join(inputs, "unstructured.pvd"), folder)
barrier()
parts_index, parts_pieces = multipart_round_trip(parts_pvd, folder)
barrier()
if rank == 0:
    shares_of_any_number_of_ranks(parts_index, parts_pieces)
    reads_only_its_pieces(parts_index, parts_pieces, folder)
    replaced_piece_is_named(parts_index, folder)
if ranks == 1:
    named_hierarchies(folder)

# Every rank ends with the same verdict; ending normally lets pvbatch shut MPI down cleanly.
local_failures = vtkIntArray()
local_failures.InsertNextValue(len(failures))
total = vtkIntArray()
total.SetNumberOfValues(1)
if controller and ranks > 1:
    controller.AllReduce(local_failures, total, 2)  # vtkCommunicator.SUM_OP
else:
    total.SetValue(0, len(failures))
print("rank %d of %d: %d failures here, %d in all" % (rank, ranks, len(failures), total.GetValue(0)))
if total.GetValue(0):
    sys.exit(1)
