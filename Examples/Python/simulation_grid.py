"""A small simulation-like time series for the Python examples and tests, needing only VTK.

``grid(frame)`` is an unstructured grid of hexahedra and tetrahedra that bends over time, with the
arrays a solver writes: point ``displacement`` (float32, 3 components dx/dy/dz, active vectors),
``pressure`` (float64, active scalars), ``GlobalNodeId`` (vtkIdTypeArray, active global ids),
``fixed`` (vtkBitArray); cell ``material`` (int32, never changes), ``vtkGhostType`` (uint8),
``label`` (vtkStringArray), ``von_mises`` (float32); field ``TimeValue`` (float64).
``SimulationGrid`` is a temporal VTK source of it and ``write_pvd_series`` saves it as a ``.pvd``
collection of ``.vtu`` files, the form ParaView users have simulation output in.
"""
import math

from animated_sheet import write_collection
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import (vtkBitArray, vtkDoubleArray, vtkFloatArray, vtkIdTypeArray,
                                      vtkIntArray, vtkPoints, vtkStringArray, vtkUnsignedCharArray)
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_TETRA, vtkDataSetAttributes,
                                           vtkUnstructuredGrid)
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

BLOCKS = (6, 3, 2)


def _array(cls, name, components=1):
    array = cls()
    array.SetName(name)
    array.SetNumberOfComponents(components)
    return array


def grid(frame):
    """The grid of one frame: fixed cells (hexahedra, then tetrahedra), moving points, fields."""
    nx, ny, nz = (b + 1 for b in BLOCKS)

    def node(i, j, k):
        return i + nx * (j + ny * k)

    points = vtkPoints()
    points.SetDataTypeToFloat()
    displacement = _array(vtkFloatArray, "displacement", 3)
    for c, name in enumerate(("dx", "dy", "dz")):
        displacement.SetComponentName(c, name)
    pressure = _array(vtkDoubleArray, "pressure")
    ids = _array(vtkIdTypeArray, "GlobalNodeId")
    fixed = _array(vtkBitArray, "fixed")
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                x, y, z = 0.5 * i, 0.5 * j, 0.5 * k
                dz = 0.03 * frame * x * x * math.cos(0.6 * frame)
                dx = 0.01 * frame * z
                points.InsertNextPoint(x + dx, y, z + dz)
                displacement.InsertNextTuple3(dx, 0.002 * frame * y, dz)
                pressure.InsertNextValue(1e5 + 300.0 * math.sin(0.4 * frame + x) * (1.0 + y))
                ids.InsertNextValue(10 ** 12 + node(i, j, k))
                fixed.InsertNextValue(1 if i == 0 else 0)

    mesh = vtkUnstructuredGrid()
    mesh.SetPoints(points)
    mesh.Allocate()
    for k in range(BLOCKS[2]):
        for j in range(BLOCKS[1]):
            for i in range(BLOCKS[0]):
                c = (node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
                     node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1),
                     node(i, j + 1, k + 1))
                if i < BLOCKS[0] // 2:
                    mesh.InsertNextCell(VTK_HEXAHEDRON, 8, c)
                else:
                    for tetra in ((0, 1, 3, 4), (1, 2, 3, 6), (1, 4, 5, 6), (3, 4, 6, 7), (1, 3, 4, 6)):
                        mesh.InsertNextCell(VTK_TETRA, 4, [c[v] for v in tetra])

    material = _array(vtkIntArray, "material")
    ghosts = _array(vtkUnsignedCharArray, vtkDataSetAttributes.GhostArrayName())
    labels = _array(vtkStringArray, "label")
    von_mises = _array(vtkFloatArray, "von_mises")
    for cell in range(mesh.GetNumberOfCells()):
        material.InsertNextValue(mesh.GetCellType(cell))
        ghosts.InsertNextValue(vtkDataSetAttributes.DUPLICATECELL if cell % 7 == 3 else 0)
        labels.InsertNextValue("element %d%s" % (cell, " (clamped)" if cell % 6 == 0 else ""))
        von_mises.InsertNextValue(2e6 * abs(math.sin(0.3 * frame + 0.1 * cell)))

    point_data = mesh.GetPointData()
    point_data.SetVectors(displacement)
    point_data.SetScalars(pressure)
    point_data.SetGlobalIds(ids)
    point_data.AddArray(fixed)
    cell_data = mesh.GetCellData()
    for array in (material, ghosts, labels, von_mises):
        cell_data.AddArray(array)
    time = _array(vtkDoubleArray, "TimeValue")
    time.InsertNextValue(0.5 * frame)
    mesh.GetFieldData().AddArray(time)
    return mesh


class SimulationGrid(VTKPythonAlgorithmBase):
    """Temporal source: frame f at time ``f * time_spacing``."""

    def __init__(self, frames=8, time_spacing=0.5):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1,
                                        outputType="vtkUnstructuredGrid")
        self.frames = frames
        self.times = [f * time_spacing for f in range(frames)]

    def RequestInformation(self, request, in_info, out_info):
        info = out_info.GetInformationObject(0)
        info.Set(vtkStreamingDemandDrivenPipeline.TIME_STEPS(), self.times, len(self.times))
        info.Set(vtkStreamingDemandDrivenPipeline.TIME_RANGE(), [self.times[0], self.times[-1]], 2)
        return 1

    def RequestData(self, request, in_info, out_info):
        info = out_info.GetInformationObject(0)
        frame = 0
        if info.Has(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()):
            time = info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP())
            frame = min(range(self.frames), key=lambda f: abs(self.times[f] - time))
        vtkUnstructuredGrid.GetData(out_info).ShallowCopy(grid(frame))
        return 1


def write_pvd_series(directory, frames=8, time_spacing=0.5, name="simulation"):
    """Writes ``name_<f>.vtu`` for every frame and ``name.pvd`` listing them; returns the .pvd path."""
    return write_collection(directory, name, (grid(f) for f in range(frames)),
                            [f * time_spacing for f in range(frames)], vtkXMLUnstructuredGridWriter())
