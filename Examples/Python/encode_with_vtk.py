"""Compress an animated mesh with plain VTK Python (/usr/bin/python3), save and reread it.

    PYTHONPATH=<build>/lib/python3.11/dist-packages:Examples/Python python3 encode_with_vtk.py [OUT.aoc]
"""
import os
import sys

from affineoctree import vtkAffineOctreeEncoder, vtkAffineOctreeReader, vtkAffineOctreeWriter
from animated_sheet import AnimatedSheet

file_name = sys.argv[1] if len(sys.argv) > 1 else "animation.aoc"
animation = AnimatedSheet(frames=12)  # any temporal vtkPolyData source works here

encoder = vtkAffineOctreeEncoder()
encoder.SetInputConnection(animation.GetOutputPort())
encoder.SetMaximumError(0.01)

writer = vtkAffineOctreeWriter()
writer.SetInputConnection(encoder.GetOutputPort())
writer.SetFileName(file_name)
if not writer.Write():
    sys.exit("could not write " + file_name)

reader = vtkAffineOctreeReader()
reader.SetFileName(file_name)
reader.UpdateInformation()
worst = 0.0
for time in animation.times:
    reader.UpdateTimeStep(time)  # decoded frame, as ParaView would show it
    encoder.UpdateTimeStep(time)
    worst = max(worst, encoder.GetOutput().GetFieldData().GetArray("AffineOctreeMaxError").GetTuple1(0))
points = reader.GetOutput().GetNumberOfPoints()
raw = len(animation.times) * points * 12
print("%s: %d frames of %d vertices, %d bytes, ratio %.1f, max error %.3f%% of the root cube"
      % (file_name, reader.GetNumberOfFrames(), points, os.path.getsize(file_name),
         raw / os.path.getsize(file_name), 100 * worst))
