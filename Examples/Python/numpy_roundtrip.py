"""Compress a mesh sequence made with numpy, decompress it, and look at the error.

Needs only `pip install .` (from the repository root) and numpy; with PyVista installed it also
plots the last decoded frame coloured by each vertex's error. Run it as a script or cell by cell
(the `# %%` markers) in Jupyter or an editor that knows them.

usage: python numpy_roundtrip.py [OUTPUT_FOLDER] [--no-plot]"""
# %% A sequence: a sheet of triangles that ripples and turns, 60 frames of 40 x 60 vertices
import os
import sys
import tempfile

import numpy as np

import affineoctree

rows, columns, frames = 40, 60, 60
y, x = np.mgrid[0:rows, 0:columns] / 10.0
faces = []
for r in range(rows - 1):
    for c in range(columns - 1):
        a, b, d = r * columns + c, r * columns + c + 1, (r + 1) * columns + c
        faces += [(a, b, d), (b, d + 1, d)]
faces = np.array(faces, dtype=np.int32)
positions = np.empty((frames, rows * columns, 3), dtype=np.float32)
for f in range(frames):
    angle = 0.02 * f
    z = 0.3 * np.sin(1.5 * x + 0.3 * f) * np.cos(y - 0.1 * f)
    positions[f, :, 0] = (np.cos(angle) * x - np.sin(angle) * y).ravel()
    positions[f, :, 1] = (np.sin(angle) * x + np.cos(angle) * y).ravel()
    positions[f, :, 2] = z.ravel()
times = 0.04 * np.arange(frames)  # seconds

# %% Compress: every vertex within 0.5% of the previous decoded frame's bounding box
max_error = 0.005
data = affineoctree.compress(positions, faces, max_error=max_error, times=times)
print(f"{positions.nbytes} bytes of float32 positions -> {len(data)} bytes "
      f"(ratio {positions.nbytes / len(data):.1f})")

# %% Decompress and measure the error against the guarantee
decoded = affineoctree.decompress(data)
error = np.linalg.norm(decoded["positions"] - positions, axis=2)  # [frames, vertices]
previous = np.concatenate([decoded["positions"][:1], decoded["positions"][:-1]])
root_cube = (previous.max(axis=1) - previous.min(axis=1)).max(axis=1)  # frame 0: its own box
worst = (error.max(axis=1) / root_cube).max()
print(f"largest error {worst:.5f} of the root cube (bound {max_error}); "
      f"faces kept: {np.array_equal(decoded['faces'], faces)}; times kept: {np.array_equal(decoded['times'], times)}")
assert worst <= max_error * (1 + 1e-5)

# %% The same bytes as a file that ParaView's plugin and the aoctree CLI read
arguments = [a for a in sys.argv[1:] if not a.startswith("--")]
folder = arguments[0] if arguments else tempfile.mkdtemp(prefix="affineoctree-example-")
os.makedirs(folder, exist_ok=True)
path = os.path.join(folder, "ripple.aoc")
affineoctree.save(path, positions, faces, max_error=max_error, times=times)
report = affineoctree.info(path)
print(f"{path}: {report['frames']} frames x {report['vertices']} vertices, {report['bytes']} bytes, "
      f"{report['bits_per_vertex_per_frame']:.2f} bits per vertex per frame")

# %% Plot the last decoded frame coloured by its error (PyVista, if installed)
try:
    import pyvista
except ImportError:
    pyvista = None
if pyvista is None or "--no-plot" in sys.argv:
    print("plot skipped" + (" (PyVista is not installed)" if pyvista is None else ""))
else:
    cells = np.hstack([np.full((len(faces), 1), 3), decoded["faces"]]).ravel()
    mesh = pyvista.PolyData(decoded["positions"][-1], cells)
    mesh["error"] = error[-1]
    # Off screen, so the script also runs without a display; in Jupyter, mesh.plot(scalars="error")
    # shows it interactively.
    plotter = pyvista.Plotter(off_screen=True)
    plotter.add_mesh(mesh, scalars="error", cmap="viridis")
    picture = os.path.join(folder, "ripple_error.png")
    plotter.screenshot(picture)
    print(f"plot of the last frame's error saved to {picture}")
