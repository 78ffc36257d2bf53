"""The meshes of the piece tests: strips of a rippling sheet, written as a partitioned series (a
.pvd of .pvtp files, 5 pieces a step, with vtkGhostType point and cell arrays) and as a multi-part
.pvd (3 parts a step); and a partitioned unstructured grid (a .pvd of .pvtu files, 5 pieces a
step): simulation_grid's grid with its arrays, one copy a piece, side by side."""
import os
import xml.etree.ElementTree as ElementTree

import numpy as np
from vtkmodules.vtkCommonCore import vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkDataSetAttributes, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter

from animated_sheet import sheet  # Examples/Python
from simulation_grid import grid  # Examples/Python

UNSTRUCTURED_PIECES = 5


def strip(frame, first_row, rows, columns=12):
    """Rows [first_row, first_row + rows] of a rippling sheet: strips that share their edge rows
    stitch into one sheet, as a simulation's partitions do."""
    points = vtkPoints()
    points.SetDataTypeToFloat()
    for r in range(first_row, first_row + rows + 1):
        for c in range(columns):
            x, y = 0.1 * c, 0.1 * r
            points.InsertNextPoint(x + 0.02 * frame, y, 0.1 * np.sin(2.0 * x + 0.4 * frame + y))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(sheet(0, rows + 1, columns).GetPolys())  # the same grid of triangles
    return mesh


def with_ghosts(mesh, columns=12):
    """Marks the strip's first row as duplicates of the strip before it (vtkGhostType points) and
    its first cell as hidden (a cell ghost value the pipeline keeps): pieces stitch by them."""
    points = vtkUnsignedCharArray()
    points.SetName(vtkDataSetAttributes.GhostArrayName())
    for i in range(mesh.GetNumberOfPoints()):
        points.InsertNextValue(vtkDataSetAttributes.DUPLICATEPOINT if i < columns else 0)
    cells = vtkUnsignedCharArray()
    cells.SetName(vtkDataSetAttributes.GhostArrayName())
    for i in range(mesh.GetNumberOfCells()):
        cells.InsertNextValue(vtkDataSetAttributes.HIDDENCELL if i == 0 else 0)
    mesh.GetPointData().AddArray(points)
    mesh.GetCellData().AddArray(cells)
    return mesh


def write_inputs(folder, times):
    """The partitioned series (pvd of pvtp) and the multi-part pvd; returns both .pvd paths."""
    os.makedirs(folder, exist_ok=True)
    writer = vtkXMLPolyDataWriter()
    partitioned, parts = [], []
    for f, t in enumerate(times):
        pieces = []
        for p in range(5):
            name = "strip_%d_%d.vtp" % (f, p)
            writer.SetInputData(with_ghosts(strip(f, 3 * p, 3)))
            writer.SetFileName(os.path.join(folder, name))
            writer.Write()
            pieces.append('<Piece Source="%s"/>' % name)
        pvtp = "strips_%d.pvtp" % f
        with open(os.path.join(folder, pvtp), "w") as stream:
            stream.write('<?xml version="1.0"?>\n<VTKFile type="PPolyData" version="0.1">\n'
                         '<PPolyData GhostLevel="0"><PPointData><PDataArray type="UInt8" '
                         'Name="vtkGhostType"/></PPointData><PCellData><PDataArray type="UInt8" '
                         'Name="vtkGhostType"/></PCellData><PPoints><PDataArray type="Float32" '
                         'NumberOfComponents="3"/></PPoints>\n%s\n</PPolyData></VTKFile>\n'
                         % "\n".join(pieces))
        partitioned.append('<DataSet timestep="%r" part="0" file="%s"/>' % (t, pvtp))
        for p in range(3):
            name = "part_%d_%d.vtp" % (f, p)
            writer.SetInputData(strip(f, 10 * p, 2 + 3 * p, columns=8 + p))
            writer.SetFileName(os.path.join(folder, name))
            writer.Write()
            parts.append('<DataSet timestep="%r" part="%d" file="%s"/>' % (t, p, name))
    paths = []
    for name, entries in (("partitioned.pvd", partitioned), ("parts.pvd", parts)):
        paths.append(os.path.join(folder, name))
        with open(paths[-1], "w") as stream:
            stream.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                         '<Collection>\n%s\n</Collection>\n</VTKFile>\n' % "\n".join(entries))
    return paths


def grid_piece(frame, piece):
    """Piece `piece` of the partitioned unstructured grid: simulation_grid's grid moved along y by
    its height, its pressure offset by the piece (so pieces differ in values, not only places),
    and its first row of points marked as duplicates of the piece before it (vtkGhostType).
    Without the bit array `fixed`: VTK 9.2's .pvtu reader does not read the bit arrays of pieces
    (their values are whatever memory held), so the input itself would not be repeatable."""
    mesh = grid(frame)
    mesh.GetPointData().RemoveArray("fixed")
    points = mesh.GetPoints()
    for i in range(points.GetNumberOfPoints()):
        x, y, z = points.GetPoint(i)
        points.SetPoint(i, x, y + 1.5 * piece, z)
    pressure = mesh.GetPointData().GetArray("pressure")
    for i in range(pressure.GetNumberOfTuples()):
        pressure.SetValue(i, pressure.GetValue(i) + 1000.0 * piece)
    ghosts = vtkUnsignedCharArray()
    ghosts.SetName(vtkDataSetAttributes.GhostArrayName())
    for i in range(mesh.GetNumberOfPoints()):
        duplicate = piece > 0 and abs(mesh.GetPoint(i)[1] - 1.5 * piece) < 1e-6
        ghosts.InsertNextValue(vtkDataSetAttributes.DUPLICATEPOINT if duplicate else 0)
    mesh.GetPointData().AddArray(ghosts)
    return mesh


def _parallel_arrays(vtu, section):
    """The opening tag's attributes (active-attribute roles) and the PDataArray/PArray entries of a
    .pvtu's `section` (PointData, CellData): those of one of its (ASCII) pieces."""
    data = next(ElementTree.parse(vtu).getroot().iter(section))
    roles = " ".join('%s="%s"' % item for item in data.attrib.items())
    entries = []
    for element in data:
        attributes = {k: v for k, v in element.attrib.items() if k not in ("format", "RangeMin", "RangeMax")}
        entries.append("<P%s %s/>" % (element.tag, " ".join('%s="%s"' % item for item in attributes.items())))
    return "<P%s %s>%s</P%s>" % (section, roles, "".join(entries), section)


def write_unstructured_inputs(folder, times):
    """The partitioned unstructured grid series (pvd of pvtu); returns the .pvd path."""
    os.makedirs(folder, exist_ok=True)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetDataModeToAscii()  # the .pvtu header is made from the pieces' XML
    steps = []
    for f, t in enumerate(times):
        pieces = []
        for p in range(UNSTRUCTURED_PIECES):
            name = "grid_%d_%d.vtu" % (f, p)
            writer.SetInputData(grid_piece(f, p))
            writer.SetFileName(os.path.join(folder, name))
            writer.Write()
            pieces.append('<Piece Source="%s"/>' % name)
        first = os.path.join(folder, "grid_%d_0.vtu" % f)
        pvtu = "grid_%d.pvtu" % f
        with open(os.path.join(folder, pvtu), "w") as stream:
            stream.write('<?xml version="1.0"?>\n<VTKFile type="PUnstructuredGrid" version="0.1">\n'
                         '<PUnstructuredGrid GhostLevel="0">%s%s<PPoints><PDataArray type="Float32" NumberOfComponents="3"/>'
                         '</PPoints>\n%s\n</PUnstructuredGrid></VTKFile>\n'
                         % (_parallel_arrays(first, "PointData"), _parallel_arrays(first, "CellData"),
                            "\n".join(pieces)))
        steps.append('<DataSet timestep="%r" part="0" file="%s"/>' % (t, pvtu))
    path = os.path.join(folder, "unstructured.pvd")
    with open(path, "w") as stream:
        stream.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                     '<Collection>\n%s\n</Collection>\n</VTKFile>\n' % "\n".join(steps))
    return path
