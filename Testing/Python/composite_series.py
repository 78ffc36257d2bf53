"""Temporal composite sources for the composite tests of the encoder and decoder filters: a named,
nested multiblock (a sheet, a simulation grid with arrays, an empty slot and a multi-piece data
set of strips), a partitioned data set of strips and a partitioned data set collection, each leaf
a mesh of its own size and place (so that each has its own root cube). `piece_aware` sources give
the partitions of a partitioned data set to the ranks that ask for them (partition p to rank
p % ranks), as a parallel reader does."""
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonDataModel import (vtkCompositeDataSet, vtkDataObject, vtkMultiBlockDataSet,
                                           vtkMultiPieceDataSet, vtkPartitionedDataSet,
                                           vtkPartitionedDataSetCollection)
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm, vtkStreamingDemandDrivenPipeline

from animated_sheet import sheet  # Examples/Python
from piece_series import strip
from simulation_grid import grid  # Examples/Python

PARTITIONS = 5


def named(composite, index, name):
    composite.GetMetaData(index).Set(vtkCompositeDataSet.NAME(), name)


def moved(mesh, offset, scale):
    points = mesh.GetPoints()
    for i in range(points.GetNumberOfPoints()):
        x, y, z = points.GetPoint(i)
        points.SetPoint(i, scale * x + offset, scale * y, scale * z)
    return mesh


def multiblock(frame, without_grid=False):
    """/sheet, /solid/grid, /solid/empty (no data), /solid/strips/[0], /solid/strips/[1]."""
    root = vtkMultiBlockDataSet()
    root.SetNumberOfBlocks(2)
    root.SetBlock(0, sheet(frame))
    named(root, 0, "sheet")
    solid = vtkMultiBlockDataSet()
    solid.SetNumberOfBlocks(3)
    if not without_grid:
        solid.SetBlock(0, moved(grid(frame), 5.0, 2.0))
    named(solid, 0, "grid")
    named(solid, 1, "empty")
    strips = vtkMultiPieceDataSet()
    strips.SetNumberOfPieces(2)
    for p in range(2):
        strips.SetPiece(p, moved(strip(frame, 3 * p, 2 + p), -3.0 * p, 1.0 + p))
    solid.SetBlock(2, strips)
    named(solid, 2, "strips")
    root.SetBlock(1, solid)
    named(root, 1, "solid")
    return root


def partition(frame, p):
    return moved(strip(frame, 3 * p, 2 + p % 3), 2.0 * p, 1.0 + 0.5 * p)


def partitioned(frame, piece=0, pieces=1):
    """Partitions p of PARTITIONS with p % pieces == piece, named "p<p>"."""
    data = vtkPartitionedDataSet()
    local = [p for p in range(PARTITIONS) if p % pieces == piece]
    data.SetNumberOfPartitions(len(local))
    for j, p in enumerate(local):
        data.SetPartition(j, partition(frame, p))
        named(data, j, "p%d" % p)
    return data


def collection(frame):
    """/left with 2 partitions, /right with 1 (a sheet)."""
    data = vtkPartitionedDataSetCollection()
    data.SetNumberOfPartitionedDataSets(2)
    left = vtkPartitionedDataSet()
    left.SetNumberOfPartitions(2)
    for j in range(2):
        left.SetPartition(j, partition(frame, j + 1))
    right = vtkPartitionedDataSet()
    right.SetNumberOfPartitions(1)
    right.SetPartition(0, moved(sheet(frame), 0.0, 3.0))
    data.SetPartitionedDataSet(0, left)
    data.SetPartitionedDataSet(1, right)
    named(data, 0, "left")
    named(data, 1, "right")
    return data


class CompositeSource(VTKPythonAlgorithmBase):
    """Frames of `make(frame)` (or `make(frame, piece, pieces)` when `piece_aware`) at times
    0, 0.5, ...; counts its executions."""

    def __init__(self, output_type, make, frames=6, piece_aware=False):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1, outputType=output_type)
        self.make, self.piece_aware = make, piece_aware
        self.times = [0.5 * f for f in range(frames)]
        self.executions = 0

    def RequestInformation(self, request, in_info, out_info):
        info = out_info.GetInformationObject(0)
        info.Set(vtkStreamingDemandDrivenPipeline.TIME_STEPS(), self.times, len(self.times))
        info.Set(vtkStreamingDemandDrivenPipeline.TIME_RANGE(), [self.times[0], self.times[-1]], 2)
        if self.piece_aware:
            info.Set(vtkAlgorithm.CAN_HANDLE_PIECE_REQUEST(), 1)
        return 1

    def RequestData(self, request, in_info, out_info):
        self.executions += 1
        info = out_info.GetInformationObject(0)
        time = info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()) \
            if info.Has(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()) else 0.0
        frame = min(range(len(self.times)), key=lambda f: abs(self.times[f] - time))
        if self.piece_aware:
            data = self.make(frame, info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_PIECE_NUMBER()),
                             info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_NUMBER_OF_PIECES()))
        else:
            data = self.make(frame)
        output = vtkDataObject.GetData(out_info)
        output.ShallowCopy(data)
        output.GetInformation().Set(vtkDataObject.DATA_TIME_STEP(), self.times[frame])
        return 1


def structure(data):
    """The hierarchy of a data object as nested tuples: class, and per child its name and
    structure (None for an empty slot); a leaf data set is its class name."""
    if data is None:
        return None
    if not data.IsA("vtkDataObjectTree"):
        return data.GetClassName()
    if data.IsA("vtkPartitionedDataSetCollection"):
        count, child = data.GetNumberOfPartitionedDataSets(), data.GetPartitionedDataSet
    elif data.IsA("vtkPartitionedDataSet"):
        count, child = data.GetNumberOfPartitions(), data.GetPartitionAsDataObject
    else:
        count, child = data.GetNumberOfBlocks(), data.GetBlock
    children = []
    for i in range(count):
        name = data.GetMetaData(i).Get(vtkCompositeDataSet.NAME()) if data.HasMetaData(i) else None
        children.append((name, structure(child(i))))
    return (data.GetClassName(), tuple(children))


def leaves(data):
    """(path, leaf) of every leaf that holds points, the path a tuple of child indices."""
    found = []

    def walk(node, path):
        if node is None:
            return
        if not node.IsA("vtkDataObjectTree"):
            if node.GetNumberOfPoints() > 0:
                found.append((path, node))
            return
        if node.IsA("vtkPartitionedDataSetCollection"):
            children = [node.GetPartitionedDataSet(i) for i in range(node.GetNumberOfPartitionedDataSets())]
        elif node.IsA("vtkPartitionedDataSet"):
            children = [node.GetPartitionAsDataObject(i) for i in range(node.GetNumberOfPartitions())]
        else:
            children = [node.GetBlock(i) for i in range(node.GetNumberOfBlocks())]
        for i, child in enumerate(children):
            walk(child, path + (i,))

    walk(data, ())
    return found
