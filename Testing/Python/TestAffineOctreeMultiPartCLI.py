"""The command-line tool on a multi-part .pvd: `aoctree encode parts.pvd parts.aoc` writes one
piece file per part and a piece index, `aoctree info` lists the pieces, the VTK piece reader opens
the index as the multiblock ParaView's .pvd reader gives, every part within ME of its own root
cube; `decode` of the index writes a multi-part .pvd whose parts are the piece reader's blocks
bit for bit; decode of an index to .npz, a missing piece file and parts with different time
steps are clear errors.

Usage: python3 TestAffineOctreeMultiPartCLI.py AOCTREE OUTPUT_DIRECTORY (PYTHONPATH: the build's
Python package folder)."""
import os
import shutil
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import affineoctree
from piece_series import strip, write_inputs

aoctree, directory = sys.argv[1], sys.argv[2]
TIMES = [0.5 * f for f in range(5)]
MAXIMUM_ERROR = 0.01
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED:", message)


def run(*arguments):
    return subprocess.run([aoctree, *arguments], capture_output=True, text=True)


def points_of(mesh):
    return vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)


shutil.rmtree(directory, ignore_errors=True)
_, parts_pvd = write_inputs(os.path.join(directory, "inputs"), TIMES)
index = os.path.join(directory, "parts.aoc")
encoded = run("encode", parts_pvd, index, "--max-error", str(MAXIMUM_ERROR))
check(encoded.returncode == 0, "encode of a multi-part .pvd exits 0 (%s)" % encoded.stderr.strip())
check("wrote the piece index %s: 3 parts" % index in encoded.stdout, "encode reports the index (%s)" % encoded.stdout)
check(sorted(os.listdir(os.path.join(directory, "parts"))) == ["parts_0_%d.aoc" % p for p in range(3)],
      "one piece file per part beside the index")

info = run("info", index)
check(info.returncode == 0 and "3 pieces of a multiblock, 5 frames" in info.stdout and
      "piece 2: parts/parts_0_2.aoc" in info.stdout, "info lists the pieces (%s)" % info.stdout)

reader = affineoctree.vtkAffineOctreePieceReader()
reader.SetFileName(index)
previous = {}
for f, t in enumerate(TIMES):
    reader.UpdateTimeStep(t)
    output = reader.GetOutputDataObject(0)
    check(output.GetClassName() == "vtkMultiBlockDataSet" and output.GetNumberOfBlocks() == 3,
          "time %g: a multiblock of the 3 parts" % t)
    for b in range(min(3, output.GetNumberOfBlocks())):
        decoded = points_of(output.GetBlock(b).GetBlock(0))
        original = points_of(strip(f, 10 * b, 2 + 3 * b, columns=8 + b))
        cube = decoded if f == 0 else previous[b]
        edge = (cube.max(axis=0) - cube.min(axis=0)).max()
        error = np.linalg.norm(decoded - original, axis=1).max()
        check(error <= MAXIMUM_ERROR * edge * (1 + 1e-5), "time %g part %d: error %g within ME (%g)"
              % (t, b, error, MAXIMUM_ERROR * edge))
        previous[b] = decoded



def multi_part_collection(pvd):
    """{(time, part): the points of its file} of a .pvd collection, read with VTK's XML reader."""
    import xml.etree.ElementTree as ElementTree
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    frames = {}
    for entry in ElementTree.parse(pvd).getroot().iter("DataSet"):
        mesh_reader = vtkXMLPolyDataReader()
        mesh_reader.SetFileName(os.path.join(os.path.dirname(pvd), entry.get("file")))
        mesh_reader.Update()
        frames[(float(entry.get("timestep")), entry.get("part"))] = points_of(mesh_reader.GetOutput())
    return frames


decoded_pvd = os.path.join(directory, "decoded.pvd")
decoded = run("decode", index, decoded_pvd, "--stats-json", os.path.join(directory, "decode.json"))
check(decoded.returncode == 0 and "wrote %s: 3 pieces as parts" % decoded_pvd in decoded.stdout,
      "decode of an index to .pvd exits 0 and says so (%s %s)" % (decoded.stdout, decoded.stderr))
frames = multi_part_collection(decoded_pvd) if decoded.returncode == 0 else {}
check(sorted(frames) == sorted((t, str(p)) for t in TIMES for p in range(3)),
      "the decoded .pvd lists every time step of every piece as its part (%s)" % sorted(frames))
for t in TIMES:
    reader.UpdateTimeStep(t)
    output = reader.GetOutputDataObject(0)
    for p in range(3):
        check((t, str(p)) in frames and
              np.array_equal(frames[(t, str(p))], points_of(output.GetBlock(p).GetBlock(0))),
              "time %g: part %d of the decoded .pvd is the piece reader's block bit for bit" % (t, p))
check(all(os.path.exists(os.path.join(directory, "decode_part%d.json" % p)) for p in range(3)),
      "--stats-json of an index decode writes one report a piece")

to_npz = run("decode", index, os.path.join(directory, "x.npz"))
check(to_npz.returncode == 1 and "is a piece index: it decodes to a multi-part .pvd" in to_npz.stderr,
      "decode of an index to .npz says why not (%s)" % to_npz.stderr)
alone = os.path.join(directory, "alone")
os.makedirs(alone)
shutil.copy(index, alone)  # without its piece files
missing = run("decode", os.path.join(alone, "parts.aoc"), os.path.join(alone, "parts.pvd"))
check(missing.returncode == 1 and 'piece 0 ("parts/parts_0_0.aoc") cannot be read' in missing.stderr and
      not os.path.exists(os.path.join(alone, "parts.pvd")),
      "decode of an index whose piece file is missing names the piece, no .pvd written (%s)" % missing.stderr)

uneven = os.path.join(directory, "inputs", "uneven.pvd")
with open(parts_pvd) as source, open(uneven, "w") as target:
    target.write(source.read().replace('timestep="2.0" part="1"', 'timestep="2.25" part="1"'))
refused = run("encode", uneven, os.path.join(directory, "uneven.aoc"))
check(refused.returncode == 1 and "part 1 has other time steps than part 0" in refused.stderr and
      not os.path.exists(os.path.join(directory, "uneven.aoc")),
      "parts with other time steps are refused, no index written (%s)" % refused.stderr.strip())

print("multi-part CLI: %d failures" % len(failures))
sys.exit(1 if failures else 0)
