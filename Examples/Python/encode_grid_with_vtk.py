"""Compress a simulation time series (an unstructured grid with point, cell and field arrays) with
plain VTK Python (/usr/bin/python3), save it and read it back with every array.

    PYTHONPATH=<build>/lib/python3.11/dist-packages:Examples/Python python3 encode_grid_with_vtk.py [OUT.aoc]
"""
import os
import sys

from affineoctree import vtkAffineOctreeEncoder, vtkAffineOctreeReader, vtkAffineOctreeWriter
from simulation_grid import SimulationGrid, grid

file_name = sys.argv[1] if len(sys.argv) > 1 else "simulation.aoc"
simulation = SimulationGrid(frames=8)  # any temporal vtkUnstructuredGrid source works here

encoder = vtkAffineOctreeEncoder()
encoder.SetInputConnection(simulation.GetOutputPort())
encoder.SetMaximumError(0.001)                        # points: 0.1% of the previous frame's cube
encoder.SetFieldError(1e-4)                           # float arrays: 1e-4 of each component's range
encoder.AddArrayBound("pressure", "absolute", 1.0)    # in the array's units
encoder.AddArrayBound("von_mises", "lossless", 0)     # bit for bit
encoder.GetCellDataArraySelection().DisableArray("label")  # dropped, with a warning

writer = vtkAffineOctreeWriter()
writer.SetInputConnection(encoder.GetOutputPort())
writer.SetFileName(file_name)
if not writer.Write():
    sys.exit("could not write " + file_name)

reader = vtkAffineOctreeReader()
reader.SetFileName(file_name)
reader.UpdateTimeStep(simulation.times[-1])
decoded, original = reader.GetOutputDataObject(0), grid(len(simulation.times) - 1)
print("%s: %d frames of a %s with %d points and %d cells, %d bytes"
      % (file_name, reader.GetNumberOfFrames(), decoded.GetClassName(), decoded.GetNumberOfPoints(),
         decoded.GetNumberOfCells(), os.path.getsize(file_name)))
missing = []
for location, data in (("point", decoded.GetPointData()), ("cell", decoded.GetCellData()),
                       ("field", decoded.GetFieldData())):
    names = [data.GetArrayName(a) for a in range(data.GetNumberOfArrays())]
    print("  %s arrays: %s" % (location, ", ".join(names)))
    expected = {"point": original.GetPointData(), "cell": original.GetCellData(),
                "field": original.GetFieldData()}[location]
    missing += [expected.GetArrayName(a) for a in range(expected.GetNumberOfArrays())
                if expected.GetArrayName(a) not in names and expected.GetArrayName(a) != "label"]
if decoded.GetClassName() != "vtkUnstructuredGrid" or missing:
    sys.exit("arrays missing from the file: %s" % missing)
