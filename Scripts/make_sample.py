#!/usr/bin/python3
"""Writes the project's sample animation: a closed tube that bends, twists and carries a travelling
bulge (smooth non-rigid motion, fixed connectivity). Deterministic: the same bytes on every run.

usage: make_sample.py [--output Data/sample_wave.npz] [--frames 60] [--pvd FOLDER]
                      [--rings 60] [--ring-vertices 40]
The .npz follows the shared-data layout: positions float32 [F,V,3], faces int32 [T,3], times [F].
--pvd also writes FOLDER/sample_wave.pvd with one ASCII .vtp per frame (for series-input tests).
--rings and --ring-vertices make larger meshes (1000 x 1000: a 1M-vertex sequence for timings)."""
import argparse
import os
import sys

import numpy as np

RING_VERTICES = 40
RINGS = 60
LENGTH = 4.0
RADIUS = 0.35


def rest_tube():
    """Points of an open tube along z, rings of RING_VERTICES, plus one cap centre per end."""
    angle = 2 * np.pi * np.arange(RING_VERTICES) / RING_VERTICES
    z = np.linspace(0.0, LENGTH, RINGS)
    theta, height = np.meshgrid(angle, z)  # [RINGS, RING_VERTICES]
    ring = np.stack([RADIUS * np.cos(theta), RADIUS * np.sin(theta), height], axis=-1).reshape(-1, 3)
    caps = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, LENGTH]])
    return np.concatenate([ring, caps]), theta.reshape(-1), height.reshape(-1)


def tube_faces():
    faces = []
    for r in range(RINGS - 1):
        for i in range(RING_VERTICES):
            a = r * RING_VERTICES + i
            b = r * RING_VERTICES + (i + 1) % RING_VERTICES
            c, d = a + RING_VERTICES, b + RING_VERTICES
            faces += [(a, b, d), (a, d, c)]
    bottom, top = RINGS * RING_VERTICES, RINGS * RING_VERTICES + 1
    last = (RINGS - 1) * RING_VERTICES
    for i in range(RING_VERTICES):
        j = (i + 1) % RING_VERTICES
        faces += [(bottom, j, i), (top, last + i, last + j)]
    return np.array(faces, dtype=np.int32)


def frame(rest, theta, height, t):
    """The tube at phase t in [0, 1): twist about the axis, a bulge wave, then a bend of the axis."""
    ring_count = RINGS * RING_VERTICES
    s = height / LENGTH  # 0..1 along the tube
    twist = 1.2 * np.sin(2 * np.pi * t) * s
    bulge = 1.0 + 0.25 * np.sin(2 * np.pi * (3.0 * s - 2.0 * t)) * np.sin(np.pi * s)
    radius = RADIUS * bulge
    x = radius * np.cos(theta + twist)
    y = radius * np.sin(theta + twist)
    points = np.empty_like(rest)
    points[:ring_count] = np.stack([x, y, height], axis=-1)
    points[ring_count:] = rest[ring_count:]
    # Bend: the axis follows an arc whose curvature swings with time; lateral offsets stay normal.
    curvature = 0.4 * np.sin(2 * np.pi * t + 0.3)
    z = points[:, 2]
    if abs(curvature) > 1e-9:
        phi = curvature * z
        radius_of_curve = 1.0 / curvature
        px = points[:, 0].copy()
        points[:, 0] = (radius_of_curve - px) * -np.cos(phi) + radius_of_curve
        points[:, 2] = (radius_of_curve - px) * np.sin(phi)
    points[:, 1] += 0.2 * np.sin(2 * np.pi * t) * (z / LENGTH) ** 2
    return points.astype(np.float32)


def write_vtp(path, points, faces):
    with open(path, "w") as out:
        out.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">\n')
        out.write(f'<PolyData><Piece NumberOfPoints="{len(points)}" NumberOfPolys="{len(faces)}">\n')
        out.write('<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">\n')
        out.write(" ".join(repr(float(v)) for v in points.reshape(-1)))
        out.write("\n</DataArray></Points>\n<Polys>\n")
        out.write('<DataArray type="Int64" Name="connectivity" format="ascii">\n')
        out.write(" ".join(str(int(v)) for v in faces.reshape(-1)))
        out.write('\n</DataArray>\n<DataArray type="Int64" Name="offsets" format="ascii">\n')
        out.write(" ".join(str(3 * (i + 1)) for i in range(len(faces))))
        out.write("\n</DataArray>\n</Polys>\n</Piece></PolyData>\n</VTKFile>\n")


def write_sample(output, frames, pvd=None):
    """Writes the sample to the .npz `output` and, given a folder `pvd`, as pvd/sample_wave.pvd too;
    returns the .pvd path (or None)."""
    rest, theta, height = rest_tube()
    faces = tube_faces()
    times = np.arange(frames, dtype=np.float64) / 24.0  # 24 frames per second
    positions = np.stack([frame(rest, theta, height, f / frames) for f in range(frames)])

    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    np.savez_compressed(output, positions=positions, faces=faces, times=times)
    print(f"wrote {output}: {frames} frames, {positions.shape[1]} vertices, {len(faces)} triangles")

    if not pvd:
        return None
    os.makedirs(pvd, exist_ok=True)
    entries = []
    for f in range(frames):
        name = f"sample_wave_{f:04d}.vtp"
        write_vtp(os.path.join(pvd, name), positions[f], faces)
        entries.append(f'    <DataSet timestep="{float(times[f])!r}" part="0" file="{name}"/>')
    series = os.path.join(pvd, "sample_wave.pvd")
    with open(series, "w") as out:
        out.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
        out.write("\n".join(entries) + "\n  </Collection>\n</VTKFile>\n")
    print(f"wrote {series}")
    return series


def main():
    global RINGS, RING_VERTICES
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default=os.path.join(here, "..", "Data", "sample_wave.npz"))
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--pvd", metavar="FOLDER")
    parser.add_argument("--rings", type=int, default=RINGS)
    parser.add_argument("--ring-vertices", type=int, default=RING_VERTICES)
    args = parser.parse_args()
    if args.frames < 1 or args.rings < 2 or args.ring_vertices < 3:
        sys.exit("make_sample.py: needs --frames >= 1, --rings >= 2, --ring-vertices >= 3")
    RINGS, RING_VERTICES = args.rings, args.ring_vertices
    write_sample(args.output, args.frames, args.pvd)


if __name__ == "__main__":
    main()
