"""Checks of the pip-installed package's arrays (point_data, cell_data, field_data), run by ctest
with the venv's python (see CMakeLists.txt beside this file). The bounds are checked by the CLI
checks' independent computation (Testing/CLI/field_check.py) on the arrays saved as .npz.

  pip_array_checks.py roundtrip WORK_DIR
  pip_array_checks.py same-bytes AOCTREE WORK_DIR

Each check prints what it measured and exits 1 with the reason when it fails."""
import os
import subprocess
import sys

import numpy as np

import affineoctree

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "CLI"))
from field_check import compare_arrays, fail  # noqa: E402
from pip_checks import wave  # noqa: E402

# The bounds of both checks, as CLI options and as the package's arguments.
CLI_OPTIONS = ["--field-error", "1e-4", "--array-error", "temperature=0.5", "--lossless-array", "pressure"]
OPTIONS = {"field_error": 1e-4, "array_errors": {"temperature": 0.5}, "lossless_arrays": ["pressure"]}


def sequence():
    positions, faces = wave()
    frames, points = positions.shape[:2]
    t = np.arange(frames)[:, None]
    temperature = 300 + 10 * np.sin(0.2 * t + positions[:, :, 0])
    temperature[2, 3] = np.nan
    point_data = {"displacement": positions - positions[:1], "temperature": temperature,
                  "node_id": np.broadcast_to(np.arange(points, dtype=np.int64), (frames, points)),
                  "contact": positions[:, :, 2] > 0.5}
    cell_data = {"pressure": np.cos(0.1 * t + np.arange(len(faces))[None] / 9.0).astype(np.float32),
                 "material": np.broadcast_to((np.arange(len(faces)) % 3).astype(np.int16), (frames, len(faces)))}
    field_data = {"energy": np.cumsum(np.ones((frames, 1, 2)), axis=0)}
    return positions, faces, point_data, cell_data, field_data


def as_npz(path, positions, faces, point_data, cell_data, field_data):
    """The layout `aoctree` reads: point_/cell_/field_ keys after the mesh, in the package's order."""
    arrays = {f"{location}_{name}": values for location, data in
              (("point", point_data), ("cell", cell_data), ("field", field_data)) for name, values in data.items()}
    np.savez(path, positions=positions, faces=faces, times=np.arange(len(positions), dtype=np.float64), **arrays)


def roundtrip(work):
    os.makedirs(work, exist_ok=True)
    positions, faces, point_data, cell_data, field_data = sequence()
    data = affineoctree.compress(positions, faces, point_data=point_data, cell_data=cell_data,
                                 field_data=field_data, **OPTIONS)
    decoded = affineoctree.decompress(data)
    original, result = os.path.join(work, "arrays.npz"), os.path.join(work, "arrays_decoded.npz")
    as_npz(original, positions, faces, point_data, cell_data, field_data)
    as_npz(result, decoded["positions"], decoded["faces"], decoded["point_data"], decoded["cell_data"],
           decoded["field_data"])
    compare_arrays(original, result, CLI_OPTIONS)
    print(f"{len(data)} bytes; every array back within its bound, exact where it must be")


def same_bytes(aoctree, work):
    """affineoctree.save and `aoctree encode` of the same arrays write the same file."""
    os.makedirs(work, exist_ok=True)
    positions, faces, point_data, cell_data, field_data = sequence()
    sample, cli_file, saved = (os.path.join(work, name) for name in ("arrays.npz", "cli.aoc", "saved.aoc"))
    as_npz(sample, positions, faces, point_data, cell_data, field_data)
    run = subprocess.run([aoctree, "encode", sample, cli_file, "--force", *CLI_OPTIONS], capture_output=True,
                         text=True)
    if run.returncode != 0:
        fail(f"aoctree encode failed: {run.stderr.strip()}")
    affineoctree.save(saved, positions, faces, point_data=point_data, cell_data=cell_data,
                      field_data=field_data, **OPTIONS)
    with open(cli_file, "rb") as a, open(saved, "rb") as b:
        expected, got = a.read(), b.read()
    print(f"CLI {len(expected)} bytes, save {len(got)}")
    if expected != got:
        fail("affineoctree.save and aoctree encode wrote different bytes for the same arrays")


if __name__ == "__main__":
    checks = {"roundtrip": roundtrip, "same-bytes": same_bytes}
    if len(sys.argv) < 2 or sys.argv[1] not in checks:
        sys.exit(__doc__)
    checks[sys.argv[1]](*sys.argv[2:])
