"""A small animated mesh for the Python examples and tests, needing only VTK.

``AnimatedSheet`` is a temporal VTK source (a rippling, rotating sheet of triangles) and
``write_pvd_series`` saves it as a ``.pvd`` collection of ``.vtp`` files, the form ParaView users
usually have their animations in.
"""
import math
import os

from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def sheet(frame, rows=10, columns=14):
    """The mesh of one frame: fixed triangles, points moved by a ripple and a rotation."""
    angle = 0.06 * frame
    points = vtkPoints()
    points.SetDataTypeToFloat()
    for r in range(rows):
        for c in range(columns):
            x, y = 0.1 * c, 0.1 * r
            z = 0.12 * math.sin(2.0 * x + 0.35 * frame) * math.cos(1.2 * y)
            points.InsertNextPoint(math.cos(angle) * x - math.sin(angle) * y + 0.015 * frame,
                                   math.sin(angle) * x + math.cos(angle) * y, z)
    triangles = vtkCellArray()
    for r in range(rows - 1):
        for c in range(columns - 1):
            a = r * columns + c
            triangles.InsertNextCell(3, (a, a + 1, a + columns + 1))
            triangles.InsertNextCell(3, (a, a + columns + 1, a + columns))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(triangles)
    return mesh


class AnimatedSheet(VTKPythonAlgorithmBase):
    """Temporal source: frame f at time ``f * time_spacing``."""

    def __init__(self, frames=10, time_spacing=0.5):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1,
                                        outputType="vtkPolyData")
        self.frames = frames
        self.times = [f * time_spacing for f in range(frames)]
        self.executions = 0

    def RequestInformation(self, request, in_info, out_info):
        info = out_info.GetInformationObject(0)
        info.Set(vtkStreamingDemandDrivenPipeline.TIME_STEPS(), self.times, len(self.times))
        info.Set(vtkStreamingDemandDrivenPipeline.TIME_RANGE(), [self.times[0], self.times[-1]], 2)
        return 1

    def RequestData(self, request, in_info, out_info):
        self.executions += 1
        info = out_info.GetInformationObject(0)
        frame = 0
        if info.Has(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()):
            time = info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP())
            frame = min(range(self.frames), key=lambda f: abs(self.times[f] - time))
        output = vtkPolyData.GetData(out_info)
        output.ShallowCopy(sheet(frame))
        return 1


def write_collection(directory, name, meshes, times, writer):
    """Writes each mesh with ``writer`` (a VTK XML writer) as ``name_<f>.<its extension>`` and
    ``name.pvd`` listing them at ``times``; returns the .pvd path."""
    os.makedirs(directory, exist_ok=True)
    entries = []
    for f, (mesh, time) in enumerate(zip(meshes, times)):
        file_name = "%s_%03d.%s" % (name, f, writer.GetDefaultFileExtension())
        writer.SetInputData(mesh)
        writer.SetFileName(os.path.join(directory, file_name))
        writer.Write()
        entries.append('    <DataSet timestep="%r" part="0" file="%s"/>' % (time, file_name))
    pvd = os.path.join(directory, name + ".pvd")
    with open(pvd, "w") as stream:
        stream.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                     '  <Collection>\n%s\n  </Collection>\n</VTKFile>\n' % "\n".join(entries))
    return pvd


def write_pvd_series(directory, frames=10, time_spacing=0.5, name="sheet"):
    """Writes ``name_<f>.vtp`` for every frame and ``name.pvd`` listing them; returns the .pvd path."""
    return write_collection(directory, name, (sheet(f) for f in range(frames)),
                            [f * time_spacing for f in range(frames)], vtkXMLPolyDataWriter())
