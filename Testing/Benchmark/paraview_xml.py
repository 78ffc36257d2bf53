"""The baseline a ParaView user has today: the sequence saved as a .pvd of one XML file per frame
(.vtp from vtkXMLPolyDataWriter, .vtu from vtkXMLUnstructuredGridWriter), every array kept, with
one of the XML writers' compressors (ZLib, LZ4, LZMA; appended raw binary data, the writers'
default level), and read back with the matching XML reader.

Needs Debian's vtkmodules (/usr/bin/python3, or a venv made from it with system site packages).
write_series / read_series take any vtkPolyData or vtkUnstructuredGrid frames (polydata_frame and
unstructured_grid_frame build them from numpy arrays), so rows with cells and arrays can use them.
"""
import os
import xml.etree.ElementTree as ElementTree

import numpy as np

COMPRESSORS = ("zlib", "lz4", "lzma")


def _vtk_array(name, values):
    from vtkmodules.util import numpy_support
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values), deep=True)
    array.SetName(name)
    return array


def _points(positions):
    from vtkmodules.vtkCommonCore import vtkPoints
    points = vtkPoints()
    points.SetData(_vtk_array("Points", positions))
    return points


def _cell_array(offsets, connectivity):
    from vtkmodules.vtkCommonDataModel import vtkCellArray
    cells = vtkCellArray()
    cells.SetData(_vtk_array("offsets", np.asarray(offsets, np.int64)),
                  _vtk_array("connectivity", np.asarray(connectivity, np.int64)))
    return cells


def _add_arrays(data_set, point_arrays, cell_arrays):
    for name, values in (point_arrays or {}).items():
        data_set.GetPointData().AddArray(_vtk_array(name, values))
    for name, values in (cell_arrays or {}).items():
        data_set.GetCellData().AddArray(_vtk_array(name, values))
    return data_set


def polydata_frame(positions, faces, point_arrays=None, cell_arrays=None):
    """vtkPolyData: positions [V, 3], triangles [T, 3], optional {name: [V, ...]} / {name: [T, ...]}."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    poly = vtkPolyData()
    poly.SetPoints(_points(positions))
    poly.SetPolys(_cell_array(np.arange(0, 3 * len(faces) + 1, 3), np.asarray(faces).ravel()))
    return _add_arrays(poly, point_arrays, cell_arrays)


def unstructured_grid_frame(positions, offsets, connectivity, cell_types, point_arrays=None, cell_arrays=None):
    """vtkUnstructuredGrid from VTK's own layout: offsets [C + 1], connectivity, VTK cell types [C]."""
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
    grid = vtkUnstructuredGrid()
    grid.SetPoints(_points(positions))
    grid.SetCells(_vtk_array("types", np.asarray(cell_types, np.uint8)), _cell_array(offsets, connectivity))
    return _add_arrays(grid, point_arrays, cell_arrays)


class SeriesOnDisk:
    """A written .pvd and its frame files; total_bytes counts them all."""

    def __init__(self, collection, files):
        self.collection = collection
        self.files = files
        self.total_bytes = sum(os.path.getsize(path) for path in [collection] + files)


def _writer_for(data_set):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter
    if data_set.IsA("vtkPolyData"):
        return vtkXMLPolyDataWriter(), "vtp"
    if data_set.IsA("vtkUnstructuredGrid"):
        return vtkXMLUnstructuredGridWriter(), "vtu"
    raise TypeError(f"no XML writer here for {data_set.GetClassName()}")


def write_series(folder, frames, compressor):
    """Writes frames (an iterable of data sets) as folder/series.pvd + folder/frame_NNNNN.vt?."""
    if compressor not in COMPRESSORS:
        raise ValueError(f"unknown compressor {compressor}; known: {', '.join(COMPRESSORS)}")
    os.makedirs(folder, exist_ok=True)
    root = ElementTree.Element("VTKFile", type="Collection", version="0.1")
    collection = ElementTree.SubElement(root, "Collection")
    files = []
    for index, data_set in enumerate(frames):
        writer, extension = _writer_for(data_set)
        name = f"frame_{index:05d}.{extension}"
        writer.SetInputData(data_set)
        writer.SetFileName(os.path.join(folder, name))
        writer.SetDataModeToAppended()
        writer.EncodeAppendedDataOff()
        getattr(writer, {"zlib": "SetCompressorTypeToZLib", "lz4": "SetCompressorTypeToLZ4",
                         "lzma": "SetCompressorTypeToLZMA"}[compressor])()
        if not writer.Write():
            raise RuntimeError(f"{writer.GetClassName()} could not write {writer.GetFileName()}")
        ElementTree.SubElement(collection, "DataSet", timestep=str(index), part="0", file=name)
        files.append(writer.GetFileName())
    path = os.path.join(folder, "series.pvd")
    ElementTree.ElementTree(root).write(path, xml_declaration=True)
    return SeriesOnDisk(path, files)


def read_series(collection):
    """The data sets of a .pvd, in its order, each read by the XML reader of its extension."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader
    readers = {".vtp": vtkXMLPolyDataReader, ".vtu": vtkXMLUnstructuredGridReader}
    folder = os.path.dirname(collection)
    data_sets = []
    for entry in ElementTree.parse(collection).getroot().iter("DataSet"):
        path = os.path.join(folder, entry.get("file"))
        reader = readers[os.path.splitext(path)[1]]()
        reader.SetFileName(path)
        reader.Update()
        if reader.GetErrorCode() or reader.GetOutput().GetNumberOfPoints() == 0:
            raise RuntimeError(f"{reader.GetClassName()} could not read {path}")
        data_sets.append(reader.GetOutput())
    return data_sets


def positions_of(data_sets):
    """float32 [F, V, 3] of read data sets."""
    from vtkmodules.util import numpy_support
    return np.stack([numpy_support.vtk_to_numpy(data_set.GetPoints().GetData()) for data_set in data_sets])


def peer(positions, faces, folder, compressor):
    """(parameters, compress, decompress) as benchmark.py's peers, for a triangle-mesh sequence;
    the frames are built as data sets before the timing, so the time is the writer's and reader's."""
    frames = [polydata_frame(frame, faces) for frame in positions]
    return ({"writer": "vtkXMLPolyDataWriter", "compressor": compressor, "data_mode": "appended raw"},
            lambda: write_series(folder, frames, compressor),
            lambda series: positions_of(read_series(series.collection)))
