"""Compress a .pvd time series in pvpython with the plugin, save it as .aoc and reopen it.

    PV_PLUGIN_PATH=<build>/lib/paraview-5.11/plugins/AffineOctree \
    PYTHONPATH=<build>/lib/python3.11/dist-packages:Examples/Python \
    pvpython encode_with_pvpython.py OUTPUT_DIRECTORY [SERIES.pvd]

With the Debian package installed (or an install into ParaView's prefix) neither variable is
needed: ParaView loads the plugin at start-up.

Without SERIES.pvd a small synthetic series is written to OUTPUT_DIRECTORY first.
"""
import os
import sys

from paraview import simple

directory = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(directory, exist_ok=True)
if len(sys.argv) > 2:
    pvd = sys.argv[2]
else:
    from animated_sheet import write_pvd_series
    pvd = write_pvd_series(os.path.join(directory, "series"), frames=10)

simple.LoadDistributedPlugin("AffineOctree", remote=False, ns=globals())  # loaded at start-up, so known by name

series = simple.OpenDataFile(pvd)
encoder = AffineOctreeEncoder(Input=series, MaximumError=0.01, QuantizationBits=16)  # noqa: F821
aoc = os.path.join(directory, "animation.aoc")
simple.SaveData(aoc, proxy=encoder)  # every time step goes into the one file

decoded = simple.OpenDataFile(aoc)
times = decoded.TimestepValues
decoded.UpdatePipeline(times[-1])
print("%s: %d time steps, %d bytes, last frame %d points"
      % (aoc, len(times), os.path.getsize(aoc), decoded.GetDataInformation().GetNumberOfPoints()))
