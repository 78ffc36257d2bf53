"""Checks of the pip-installed affineoctree package, run by ctest with the venv's python (see
CMakeLists.txt beside this file). The CLI given is built from the same tree: the bytes are compared
with its output for the same arrays, never with stored files.

  pip_checks.py no-vtk
  pip_checks.py roundtrip WORK_DIR
  pip_checks.py same-bytes AOCTREE WORK_DIR
  pip_checks.py errors AOCTREE WORK_DIR
  pip_checks.py gil
  pip_checks.py shared AOCTREE NAME ME WORK_DIR   (exit 77 = skipped: no shared data)

Each check prints what it measured and exits 1 with the reason when it fails."""
import json
import os
import subprocess
import sys
import threading

import numpy as np

import affineoctree

# The bound as the CLI tests measure it (shared/checks/evaluate.py's definition, keyframes too).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "CLI"))
from cli_check import guarantee_ratio  # noqa: E402

SKIPPED = 77


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def wave(frames=24, rows=20, columns=30):
    """A rippling sheet: smooth non-rigid motion, fixed triangles."""
    y, x = np.mgrid[0:rows, 0:columns].astype(np.float64)
    t = np.arange(frames)[:, None, None]
    z = 0.8 * np.sin(0.4 * x + 0.3 * t) * np.cos(0.3 * y - 0.2 * t)
    positions = np.stack([np.broadcast_to(x + 0.05 * t, z.shape), np.broadcast_to(y, z.shape), z], axis=-1)
    ids = np.arange(rows * columns).reshape(rows, columns)
    a, b, c, d = ids[:-1, :-1], ids[:-1, 1:], ids[1:, :-1], ids[1:, 1:]
    faces = np.concatenate([np.stack([a, b, d], -1).reshape(-1, 3), np.stack([a, d, c], -1).reshape(-1, 3)])
    return positions.reshape(frames, rows * columns, 3).astype(np.float32), faces.astype(np.int32)


def check_roundtrip(label, positions, faces, me, **options):
    data = affineoctree.compress(positions, faces, max_error=me, **options)
    decoded = affineoctree.decompress(data)
    frames = positions.shape[0]
    interval = options.get("keyframe_interval", 0)
    intra = range(0, frames, interval) if interval else (0,)
    ratio = guarantee_ratio(positions, decoded["positions"], intra) / me
    expected_times = options.get("times", np.arange(frames))
    print(f"{label}: {len(data)} bytes, ratio {positions.size * 4 / len(data):.1f}, max error / ME {ratio:.4f}")
    if decoded["positions"].shape != positions.shape or decoded["positions"].dtype != np.float32:
        fail(f"{label}: decoded positions {decoded['positions'].shape} {decoded['positions'].dtype}")
    if ratio > 1 + 1e-5:
        fail(f"{label}: the bound does not hold (max error {ratio:.6f} x ME)")
    if faces is None:
        if decoded["faces"] is not None:
            fail(f"{label}: a point cloud decoded with faces")
    elif not np.array_equal(decoded["faces"], faces) or decoded["faces"].dtype != np.int64:
        fail(f"{label}: faces differ after the round trip")
    if not np.array_equal(decoded["times"], np.asarray(expected_times, dtype=np.float64)):
        fail(f"{label}: times differ: {decoded['times'][:5]}")
    return data


def no_vtk():
    try:
        import vtkmodules  # noqa: F401
        fail("this venv has vtkmodules: the check needs a Python without VTK")
    except ImportError:
        pass
    vtk_names = [name for name in dir(affineoctree) if name.startswith("vtk")]
    if vtk_names:
        fail(f"the pip package exposes VTK names {vtk_names}")
    for name in ("compress", "decompress", "save", "load", "info", "CodecError"):
        if not hasattr(affineoctree, name):
            fail(f"affineoctree.{name} is missing")
    print(f"affineoctree from {affineoctree.__file__}, format {affineoctree.format_version}, no VTK")


def roundtrip(work):
    positions, faces = wave()
    check_roundtrip("predictive", positions, faces, 0.01)
    check_roundtrip("float64 input", positions.astype(np.float64), faces, 0.01)
    check_roundtrip("paper", positions, faces, 0.005, mode="paper")
    check_roundtrip("keyframes every 7, one thread", positions, faces, 0.01, keyframe_interval=7, threads=1)
    check_roundtrip("point cloud", positions, None, 0.01)
    lossless = affineoctree.decompress(affineoctree.compress(positions, faces, max_error=0.0))
    if lossless["positions"].tobytes() != positions.tobytes():
        fail("lossless (max_error 0): the positions do not come back bit for bit")
    print("lossless: bit for bit")
    check_roundtrip("times", positions, faces, 0.01, times=0.25 * np.arange(len(positions)) + 3.0)
    path = os.path.join(work, "roundtrip.aoc")
    affineoctree.save(path, positions, faces, max_error=0.02)
    loaded = affineoctree.load(path)
    if guarantee_ratio(positions, loaded["positions"]) > 0.02 * (1 + 1e-5):
        fail("save/load: the bound does not hold")
    report = affineoctree.info(path)
    if (report["frames"], report["vertices"], report["cells"], report["max_error_bound"]) != \
            (len(positions), positions.shape[1], len(faces), 0.02):
        fail(f"info disagrees with what was saved: {report}")
    print("save/load/info: " + json.dumps({k: report[k] for k in ("frames", "vertices", "bytes", "coding_mode")}))


def run_cli(aoctree, *arguments):
    return subprocess.run([aoctree, *arguments], capture_output=True, text=True)


def same_bytes(aoctree, work):
    positions, faces = wave()
    sample = os.path.join(work, "wave.npz")
    np.savez(sample, positions=positions, faces=faces)
    cases = [("default", {}, []),
             ("paper, ME 0.003", {"mode": "paper", "max_error": 0.003}, ["--mode", "paper", "--max-error", "0.003"]),
             ("keyframes every 5", {"keyframe_interval": 5, "threads": 1}, ["--keyframe-interval", "5", "--threads", "1"]),
             ("ME 0.05", {"max_error": 0.05}, ["--max-error", "0.05"])]
    for label, options, flags in cases:
        cli_file = os.path.join(work, "cli.aoc")
        run = run_cli(aoctree, "encode", sample, cli_file, "--force", *flags)
        if run.returncode != 0:
            fail(f"{label}: aoctree encode failed: {run.stderr.strip()}")
        with open(cli_file, "rb") as file:
            expected = file.read()
        saved = os.path.join(work, "saved.aoc")
        affineoctree.save(saved, positions, faces, **options)
        with open(saved, "rb") as file:
            from_save = file.read()
        from_compress = affineoctree.compress(positions, faces, **options)
        print(f"{label}: CLI {len(expected)} bytes, save {len(from_save)}, compress {len(from_compress)}")
        if from_save != expected or from_compress != expected:
            fail(f"{label}: the bytes differ from aoctree encode's")
        run = run_cli(aoctree, "info", saved)
        if run.returncode != 0 or json.loads(run.stdout) != affineoctree.info(saved):
            fail(f"{label}: affineoctree.info differs from aoctree info: {run.stdout} {run.stderr}")
    decoded = affineoctree.load(saved)
    cli_decoded = os.path.join(work, "cli_decoded.npz")
    run = run_cli(aoctree, "decode", saved, cli_decoded, "--force")
    if run.returncode != 0 or not np.array_equal(np.load(cli_decoded)["positions"], decoded["positions"]):
        fail(f"affineoctree.load differs from aoctree decode {run.stderr.strip()}")
    print("load equals aoctree decode")


def expect_error(label, kind, expected, call):
    """`call` must raise `kind` whose message is `expected` (or ends with it, for a CLI message that
    also names the input file)."""
    try:
        call()
    except kind as error:
        message = str(error)
        print(f"{label}: {type(error).__name__}: {message}")
        if expected and not (message == expected or expected.endswith(": " + message)):
            fail(f"{label}: message {message!r}, expected {expected!r}")
        return
    except Exception as error:  # noqa: BLE001 - the wrong kind is the failure reported
        fail(f"{label}: raised {type(error).__name__} ({error}), expected {kind.__name__}")
    fail(f"{label}: no {kind.__name__} raised")


def cli_error(aoctree, *arguments):
    run = run_cli(aoctree, *arguments)
    if run.returncode == 0:
        fail(f"aoctree {' '.join(arguments)} should have failed")
    line = run.stderr.strip().splitlines()[-1]
    return line.split(": error: ", 1)[1]


def errors(aoctree, work):
    positions, faces = wave(frames=4, rows=5, columns=6)
    cases = []
    nan = positions.copy()
    nan[2, 5, 1] = np.nan
    cases.append(("NaN coordinate", nan, faces))
    too_big = faces.copy()
    too_big[3, 1] = positions.shape[1]
    cases.append(("vertex id past the positions", positions, too_big))
    negative = faces.copy()
    negative[1, 2] = -4
    cases.append(("negative vertex id", positions, negative))
    for label, case_positions, case_faces in cases:
        npz = os.path.join(work, "bad.npz")
        np.savez(npz, positions=case_positions, faces=case_faces)
        expected = cli_error(aoctree, "encode", npz, os.path.join(work, "bad.aoc"), "--force")
        expect_error(label, affineoctree.CodecError, expected,
                     lambda: affineoctree.compress(case_positions, case_faces))
        expect_error(label + " (save)", affineoctree.CodecError, expected,
                     lambda: affineoctree.save(os.path.join(work, "bad_save.aoc"), case_positions, case_faces))
        if os.path.exists(os.path.join(work, "bad_save.aoc")):
            fail(f"{label}: a refused save left a file behind")

    good = os.path.join(work, "good.aoc")
    affineoctree.save(good, positions, faces)
    with open(good, "rb") as file:
        data = file.read()
    damaged = {"truncated": data[:len(data) - 9], "garbage": b"not an aoc file" + data[15:],
               "flipped byte": data[:60] + bytes([data[60] ^ 0x40]) + data[61:]}
    for label, content in damaged.items():
        path = os.path.join(work, label.replace(" ", "_") + ".aoc")
        with open(path, "wb") as file:
            file.write(content)
        expected = cli_error(aoctree, "decode", path, os.path.join(work, "bad_decoded.npz"), "--force")
        expect_error(f"{label} file (load)", affineoctree.CodecError, expected, lambda: affineoctree.load(path))
        expected = cli_error(aoctree, "info", path)
        expect_error(f"{label} file (info)", affineoctree.CodecError, expected, lambda: affineoctree.info(path))
        expect_error(f"{label} bytes (decompress)", affineoctree.CodecError, None,
                     lambda: affineoctree.decompress(content))
    missing = os.path.join(work, "missing.aoc")
    expect_error("missing file", affineoctree.CodecError,
                 cli_error(aoctree, "info", missing), lambda: affineoctree.load(missing))

    expect_error("float16 point_data", TypeError, "point_data['p'] has type 'float16', which the codec cannot take",
                 lambda: affineoctree.compress(positions, faces, point_data={"p": positions[..., 0].astype(np.float16)}))
    expect_error("cell_data of the wrong length", ValueError,
                 f"cell_data['c'] has 3 tuples a frame for {len(faces)} cells",
                 lambda: affineoctree.compress(positions, faces, cell_data={"c": np.zeros((len(positions), 3))}))
    expect_error("integer positions", TypeError, None, lambda: affineoctree.compress(positions.astype(np.int32), faces))
    expect_error("2-D positions", ValueError, None, lambda: affineoctree.compress(positions[0], faces))
    expect_error("no frames", ValueError, None, lambda: affineoctree.compress(positions[:0], faces))
    expect_error("float faces", TypeError, None, lambda: affineoctree.compress(positions, faces.astype(np.float32)))
    expect_error("faces [T, 2]", ValueError, None, lambda: affineoctree.compress(positions, faces[:, :2]))
    expect_error("unknown mode", ValueError, "mode: 'fast' is not a coding mode (paper or predictive)",
                 lambda: affineoctree.compress(positions, faces, mode="fast"))
    expect_error("max_error between 0 (lossless) and 1e-6", affineoctree.CodecError, None,
                 lambda: affineoctree.compress(positions, faces, max_error=5e-7))
    expect_error("lossless paper mode", affineoctree.CodecError, None,
                 lambda: affineoctree.compress(positions, faces, max_error=0.0, mode="paper"))
    expect_error("times of the wrong length", ValueError, f"'times' has 3 values for {len(positions)} frames",
                 lambda: affineoctree.compress(positions, faces, times=[0, 1, 2]))
    expect_error("NaN time", affineoctree.CodecError, None,
                 lambda: affineoctree.compress(positions, faces, times=[0, np.nan, 2, 3]))


def gil():
    """While one thread codes, another must run: it counts the times it sees the coder inside
    _core (which it could not while the coder held the interpreter lock)."""
    positions, faces = wave(frames=120, rows=60, columns=80)
    inside = threading.Event()
    seen = 0
    real_save = affineoctree._codec._core.save

    def observed_save(*arguments):
        inside.set()
        try:
            real_save(*arguments)
        finally:
            inside.clear()

    affineoctree._codec._core.save = observed_save
    worker = threading.Thread(target=affineoctree.compress, args=(positions, faces), kwargs={"threads": 1})
    worker.start()
    while worker.is_alive():
        if inside.is_set():
            seen += 1
        worker.join(0.0005)
    affineoctree._codec._core.save = real_save
    print(f"the main thread ran {seen} times while the other was coding")
    if seen < 20:
        fail("the interpreter lock seems to be held while coding")


def shared(aoctree, name, me, work):
    here = os.path.dirname(os.path.abspath(__file__))
    roots = [os.environ.get("AOC_SHARED_DATA"), os.path.join(here, "..", "..", "..", "shared", "data")]
    originals = [os.path.join(r, name, name + ".npz") for r in roots if r]
    original = next((path for path in originals if os.path.exists(path)), None)
    if original is None:
        print(f"SKIP: shared data {name} is absent (looked for {', '.join(originals)})")
        sys.exit(SKIPPED)
    arrays = np.load(original)
    positions, faces = arrays["positions"], arrays["faces"]
    # Their arrays too (skfem_plate_impact's point fields), as aoctree encodes every array.
    fields = {location: {key[len(location) + 1:]: arrays[key] for key in arrays.files
                         if key.startswith(location + "_")} for location in ("point", "cell")}
    data = check_roundtrip(name, positions, faces, me, point_data=fields["point"], cell_data=fields["cell"])
    compressed = os.path.join(work, name + ".aoc")
    run = run_cli(aoctree, "encode", original, compressed, "--force", "--max-error", str(me))
    if run.returncode != 0:
        fail(f"aoctree encode failed: {run.stderr.strip()}")
    with open(compressed, "rb") as file:
        if file.read() != data:
            fail(f"{name}: affineoctree.compress bytes differ from aoctree encode's")
    print(f"{name}: bytes equal to aoctree encode's")
    evaluate = os.path.join(os.path.dirname(os.path.dirname(original)), "..", "checks", "evaluate.py")
    if os.path.exists(evaluate):
        decoded = os.path.join(work, name + "_decoded.npz")
        np.savez(decoded, positions=affineoctree.load(compressed)["positions"])
        run = subprocess.run([sys.executable, evaluate, original, decoded, compressed, str(me)],
                             capture_output=True, text=True)
        print("evaluate.py: " + run.stdout.strip())
        if run.returncode != 0:
            fail(f"evaluate.py exited {run.returncode}: {run.stderr.strip()}")


def main():
    command, arguments = sys.argv[1], sys.argv[2:]
    for path in arguments[-1:]:
        if command != "gil" and command != "no-vtk":
            os.makedirs(path, exist_ok=True)
    if command == "no-vtk":
        no_vtk()
    elif command == "roundtrip":
        roundtrip(arguments[0])
    elif command == "same-bytes":
        same_bytes(arguments[0], arguments[1])
    elif command == "errors":
        errors(arguments[0], arguments[1])
    elif command == "gil":
        gil()
    elif command == "shared":
        shared(arguments[0], arguments[1], float(arguments[2]), arguments[3])
    else:
        fail(f"unknown check {command}")
    print("OK")


main()
