"""The encoder filter on a partitioned input under MPI, no gathering: each rank asks a
piece-aware source (composite_series: partition p of 5 goes to rank p % ranks) for its piece of a
temporal vtkPartitionedDataSet and encodes the partitions it holds, each with its own codec state.
At every frame each rank's output holds exactly its own partitions, with their names, and each is
bit for bit (points and packet) the same partition of a serial encode of all 5; the decoder
filter on the rank's output gives those points back bit for bit.

Usage: mpiexec -np N pvbatch --symmetric TestAffineOctreeCompositeMPI.py (PYTHONPATH: the build's
Python package folder, Examples/Python and this folder)."""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet
from vtkmodules.vtkParallelCore import vtkMultiProcessController

from affineoctree import vtkAffineOctreeDecoder, vtkAffineOctreeEncoder
from composite_series import PARTITIONS, CompositeSource, partitioned

controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED (rank %d of %d): %s" % (rank, ranks, message))


def encoder_of(source):
    encoder = vtkAffineOctreeEncoder()
    encoder.SetInputConnection(source.GetOutputPort())
    encoder.SetMaximumError(0.01)
    encoder.SetKeyframeInterval(4)
    return encoder


def partitions_of(data):
    """(name, points, packet) of every partition."""
    found = []
    for j in range(data.GetNumberOfPartitions()):
        leaf = data.GetPartition(j)
        name = data.GetMetaData(j).Get(vtkCompositeDataSet.NAME()) if data.HasMetaData(j) else None
        packet = leaf.GetFieldData().GetArray("AffineOctreePacket")
        found.append((name, vtk_to_numpy(leaf.GetPoints().GetData()).copy(),
                      None if packet is None else vtk_to_numpy(packet).copy()))
    return found


check(ranks > 1, "runs on several ranks (%d)" % ranks)
local_source = CompositeSource("vtkPartitionedDataSet", partitioned, piece_aware=True)
local = encoder_of(local_source)
decoder = vtkAffineOctreeDecoder()
decoder.SetInputConnection(local.GetOutputPort())
serial_source = CompositeSource("vtkPartitionedDataSet", partitioned)
serial = encoder_of(serial_source)
mine = [p for p in range(PARTITIONS) if p % ranks == rank]
for f, t in enumerate(local_source.times):
    local.UpdateTimeStep(t, rank, ranks, 0)
    held = partitions_of(local.GetOutputDataObject(0))
    serial.UpdateTimeStep(t)
    everything = {name: (points, packet) for name, points, packet in partitions_of(serial.GetOutputDataObject(0))}
    check([name for name, _, _ in held] == ["p%d" % p for p in mine],
          "frame %d: rank %d encodes its own partitions %s only (%s)" % (f, rank, mine, [n for n, _, _ in held]))
    for name, points, packet in held:
        want_points, want_packet = everything.get(name, (None, None))
        check(want_points is not None and np.array_equal(points.view(np.uint8), want_points.view(np.uint8)),
              "frame %d partition %s: points bit for bit the serial encode's" % (f, name))
        check(packet is not None and want_packet is not None and np.array_equal(packet, want_packet),
              "frame %d partition %s: packet byte for byte the serial encode's" % (f, name))
    decoder.UpdateTimeStep(t, rank, ranks, 0)
    decoded = partitions_of(decoder.GetOutputDataObject(0))
    check([name for name, _, _ in decoded] == [name for name, _, _ in held] and
          all(np.array_equal(a[1], b[1]) for a, b in zip(decoded, held)),
          "frame %d: the decoder gives rank %d's partitions back bit for bit" % (f, rank))
check(local_source.executions == len(local_source.times),
      "the rank's source runs once per frame (%d)" % local_source.executions)

print("composite MPI: rank %d of %d, %s" % (rank, ranks, "FAILED" if failures else "OK"))
# Ending normally (not through sys.exit(0)) lets pvbatch shut its MPI ranks down cleanly.
if failures:
    sys.exit(1)
