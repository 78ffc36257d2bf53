"""Checks shared by the Python, pvpython and GUI tests of unstructured grids with arrays, computed
independently of the codec with numpy: a decoded frame has the input's cells, types and every
array (data type, components, component names, active-attribute roles); integer, bit, string and
ghost arrays are exact; floating-point arrays are within their bound (an absolute value, or the
relative FieldError times each component's range over the frames so far), NaN and infinities
exact."""
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_DOUBLE, VTK_FLOAT, vtkBitArray, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkDataSetAttributes

LOCATIONS = ("point", "cell", "field")


def _data(mesh, location):
    return {"point": mesh.GetPointData, "cell": mesh.GetCellData, "field": mesh.GetFieldData}[location]()


def _floating(array):
    return array.GetDataType() in (VTK_FLOAT, VTK_DOUBLE)


def values(array):
    """The values of any VTK array as a numpy array (strings and bits included), tuple by row."""
    if isinstance(array, vtkStringArray):
        return np.array([array.GetValue(i) for i in range(array.GetNumberOfValues())], dtype=object)
    if isinstance(array, vtkBitArray):
        return np.array([array.GetValue(i) for i in range(array.GetNumberOfValues())], dtype=np.uint8)
    result = vtk_to_numpy(array)
    return result.reshape(array.GetNumberOfTuples(), -1).copy()


def track_ranges(ranges, mesh):
    """Widens ranges[(location, name)] (per component [min, max] of the finite values) by `mesh`."""
    for location in LOCATIONS:
        data = _data(mesh, location)
        for a in range(data.GetNumberOfArrays()):
            array = data.GetAbstractArray(a)
            if not _floating(array):
                continue
            v = values(array).astype(np.float64)
            finite = np.where(np.isfinite(v), v, np.nan)
            low, high = np.nanmin(finite, axis=0), np.nanmax(finite, axis=0)
            key = (location, array.GetName())
            if key in ranges:
                low, high = np.fmin(ranges[key][0], low), np.fmax(ranges[key][1], high)
            ranges[key] = (low, high)


def _connectivity(mesh):
    cells = mesh.GetCells()
    return [vtk_to_numpy(cells.GetOffsetsArray()), vtk_to_numpy(cells.GetConnectivityArray()),
            vtk_to_numpy(mesh.GetCellTypesArray())]


def check_frame(check, expected, actual, ranges, field_error, absolute=None, lossless=(), dropped=(), what=""):
    """`actual` decodes `expected`: see the module's description. Arrays named in `dropped` must be
    absent; `absolute` maps array names to absolute bounds; `lossless` names exact float arrays."""
    absolute = absolute or {}
    check(actual is not None and actual.GetClassName() == "vtkUnstructuredGrid",
          "%s: the output is a vtkUnstructuredGrid (%s)" % (what, actual and actual.GetClassName()))
    if actual is None or actual.GetClassName() != "vtkUnstructuredGrid":
        return
    check(actual.GetNumberOfPoints() == expected.GetNumberOfPoints(), what + ": every point is there")
    check(all(np.array_equal(a, b) for a, b in zip(_connectivity(expected), _connectivity(actual))),
          what + ": offsets, connectivity and cell types are the input's")
    for location in LOCATIONS:
        expected_data, actual_data = _data(expected, location), _data(actual, location)
        for a in range(expected_data.GetNumberOfArrays()):
            source = expected_data.GetAbstractArray(a)
            name = source.GetName()
            label = "%s: %s array '%s'" % (what, location, name)
            decoded = actual_data.GetAbstractArray(name)
            if name in dropped:
                check(decoded is None, label + " is dropped")
                continue
            check(decoded is not None, label + " is there")
            if decoded is None:
                continue
            check(decoded.GetDataType() == source.GetDataType()
                  and decoded.GetNumberOfComponents() == source.GetNumberOfComponents()
                  and decoded.GetNumberOfTuples() == source.GetNumberOfTuples(),
                  label + " keeps its data type, components and tuples")
            check([decoded.GetComponentName(c) for c in range(source.GetNumberOfComponents())]
                  == [source.GetComponentName(c) for c in range(source.GetNumberOfComponents())],
                  label + " keeps its component names")
            if location != "field":
                for role in range(vtkDataSetAttributes.NUM_ATTRIBUTES):
                    was = expected_data.GetAbstractAttribute(role) is not None and \
                        expected_data.GetAbstractAttribute(role).GetName() == name
                    now = actual_data.GetAbstractAttribute(role) is not None and \
                        actual_data.GetAbstractAttribute(role).GetName() == name
                    check(was == now, "%s keeps its role as %s" % (label, vtkDataSetAttributes.GetAttributeTypeAsString(role)))
            want, got = values(source), values(decoded)
            if not _floating(source) or name in lossless:
                check(want.shape == got.shape and np.array_equal(want, got)
                      if want.dtype == object else np.array_equal(want.view(np.uint8), got.view(np.uint8)),
                      label + " is exact")
                continue
            if name in absolute:
                bound = np.full(want.shape[1], absolute[name])
            else:
                low, high = ranges[(location, name)]
                bound = field_error * np.where(high >= low, high - low, 0.0)
            finite = np.isfinite(want)
            error = np.abs(got.astype(np.float64) - want.astype(np.float64))
            within = np.all(np.where(finite, error <= bound * (1 + 1e-9), True))
            check(within, "%s is within its bound (largest error / bound %g)"
                  % (label, np.max(np.where(finite, error / np.maximum(bound, 1e-300), 0.0))))
            same_special = np.array_equal(np.isnan(want), np.isnan(got)) and \
                np.array_equal(np.where(np.isinf(want), want, 0), np.where(np.isinf(got), got, 0))
            check(same_special, label + " keeps its NaN and infinite values")
