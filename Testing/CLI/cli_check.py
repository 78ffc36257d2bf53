#!/usr/bin/python3
"""Checks of the aoctree command-line tool, run by ctest (see CMakeLists.txt beside this file).

  cli_check.py bound ORIG.npz DECODED.(npz|pvd) ME [FILE.aoc]
  cli_check.py same-positions A.(npz|pvd) B.(npz|pvd)
  cli_check.py times ORIG.npz DECODED.(npz|pvd)
  cli_check.py info AOCTREE FILE.aoc ORIG.npz ME [ENCODE_STATS.json]
  cli_check.py fails AOCTREE SUBSTRING [--unchanged PATH] [--absent PATH] [--clean DIR] -- ARGS...
  cli_check.py roundtrip AOCTREE INPUT ORIG.npz ME OUTPUT_PREFIX [ENCODE_OPTION...]
  cli_check.py make-bad-npz OUT.npz (vertices|wide-id|nan|empty|crc)
  cli_check.py damage IN.aoc OUT.aoc (truncate|garbage)
  cli_check.py varying-vertex-count AOCTREE WORK_DIR
  cli_check.py unordered-times AOCTREE SAMPLE.npz WORK_DIR ME
  cli_check.py shared-data AOCTREE NAME ME WORK_DIR   (exit 77 = skipped: no shared data)
  cli_check.py npz-layout AOCTREE SAMPLE.npz WORK_DIR ME LAYOUT
  cli_check.py compressed-npz-output AOCTREE FILE.aoc WORK_DIR
  cli_check.py pvd-output AOCTREE FILE.aoc WORK_DIR
  cli_check.py vtk-module AOCTREE FILE.aoc SERIES.pvd WORK_DIR
  cli_check.py no-faces AOCTREE WORK_DIR
  cli_check.py counts-wording AOCTREE SAMPLE.npz WORK_DIR
  cli_check.py progress AOCTREE FILE.aoc WORK_DIR
  cli_check.py permissions AOCTREE FILE.aoc WORK_DIR UMASK
  cli_check.py killed AOCTREE WORK_DIR (SIGTERM|SIGINT) (npz|pvd)
  cli_check.py stale-temporaries AOCTREE FILE.aoc WORK_DIR
  cli_check.py disk-full AOCTREE FILE.aoc WORK_DIR (npz|pvd)   (exit 77 = skipped: no tmpfs)

Each check prints what it measured and exits 1 with the reason when it fails."""
import hashlib
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import zipfile

import numpy as np

SKIPPED = 77


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def load_positions(path):
    """positions [F,V,3] from an .npz, or from a .pvd collection of .vtp files (via VTK)."""
    if path.endswith(".npz"):
        return np.load(path)["positions"]
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    import xml.etree.ElementTree as ElementTree

    folder = os.path.dirname(path)
    frames = []
    for data_set in ElementTree.parse(path).getroot().iter("DataSet"):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(folder, data_set.get("file")))
        reader.Update()
        frames.append(vtk_to_numpy(reader.GetOutput().GetPoints().GetData()).copy())
    return np.stack(frames)


def load_times(path):
    if path.endswith(".npz"):
        return np.load(path)["times"]
    import xml.etree.ElementTree as ElementTree
    return np.array([float(d.get("timestep")) for d in ElementTree.parse(path).getroot().iter("DataSet")])


def check_times(original_path, decoded_path):
    original, decoded = load_times(original_path), load_times(decoded_path)
    print(f"{len(decoded)} time values, first {decoded[:3]}")
    if original.shape != decoded.shape or np.any(original != decoded):
        fail(f"time values differ: original {original[:5]}..., decoded {decoded[:5]}...")


def guarantee_ratio(original, decoded, intra_frames=(0,)):
    """max over frames and vertices of |x - x'| / root cube, the root cube of frame f being the
    largest bounding-box edge of decoded frame f-1; an intra frame (frame 0, keyframes) is coded
    without a reference, so its root cube is its own."""
    distance = np.linalg.norm(original.astype(np.float64) - decoded.astype(np.float64), axis=2)
    reference = np.concatenate([decoded[:1], decoded[:-1]]).astype(np.float64)
    reference[list(intra_frames)] = decoded[list(intra_frames)]
    cube = (reference.max(axis=1) - reference.min(axis=1)).max(axis=1)
    return (distance.max(axis=1) / cube).max()


def check_bound(original_path, decoded_path, me, compressed_path=None, intra_frames=(0,)):
    original = np.load(original_path)["positions"]
    decoded = load_positions(decoded_path)
    if decoded.shape != original.shape:
        fail(f"decoded shape {decoded.shape} differs from the original {original.shape}")
    worst = guarantee_ratio(original, decoded, intra_frames)
    ratio = original.size * 4 / os.path.getsize(compressed_path) if compressed_path else float("nan")
    print(f"frames={original.shape[0]} vertices={original.shape[1]} ratio={ratio:.2f} "
          f"max error={worst:.6f} of the root cube (ME {me})")
    if worst > me * (1 + 1e-5):
        fail(f"max error {worst} exceeds ME {me}")


def check_same_positions(first, second):
    a, b = load_positions(first), load_positions(second)
    if a.shape != b.shape:
        fail(f"{first} has shape {a.shape}, {second} has {b.shape}")
    if a.dtype != np.float32 or b.dtype != np.float32:
        fail(f"positions are {a.dtype} and {b.dtype}, expected float32")
    differing = np.count_nonzero(a != b)
    print(f"{a.shape[0]} frames x {a.shape[1]} vertices compared, {differing} coordinates differ")
    if differing:
        fail("the two decodes differ")


def check_info(aoctree, aoc_path, original_path, me, encode_stats=None):
    run = subprocess.run([aoctree, "info", aoc_path], capture_output=True, text=True)
    if run.returncode != 0:
        fail(f"info exited {run.returncode}: {run.stderr.strip()}")
    info = json.loads(run.stdout)
    original = np.load(original_path)
    frames, vertices, _ = original["positions"].shape
    expected = {
        "frames": frames,
        "vertices": vertices,
        "cells": len(original["faces"]),
        "bytes": os.path.getsize(aoc_path),
        "max_error_bound": me,
        "quantization_bits": 16,
        "keyframe_interval": 0,
        "keyframes": [0],
    }
    for key, value in expected.items():
        if info.get(key) != value:
            fail(f"info[{key!r}] = {info.get(key)!r}, expected {value!r}")
    for key in ("format_version", "matrices", "direct_vertices", "packet_bytes", "ratio"):
        if key not in info:
            fail(f"info has no {key!r}")
    if info["packet_bytes"]["total"] >= info["bytes"] or info["packet_bytes"]["min"] <= 0:
        fail(f"implausible packet sizes {info['packet_bytes']} for a {info['bytes']}-byte file")
    if abs(info["ratio"] - frames * vertices * 12 / info["bytes"]) > 1e-9 * info["ratio"]:
        fail(f"info ratio {info['ratio']} is not F*V*12/bytes")
    if encode_stats:
        with open(encode_stats) as stats_file:
            stats = json.load(stats_file)
        for key in ("matrices", "direct_vertices"):
            if info[key] != stats[key]:
                fail(f"info counts {key}={info[key]} while decoding, the encoder counted {stats[key]}")
        expected.update(matrices=stats["matrices"], direct_vertices=stats["direct_vertices"])
    print("info fields as expected: " + ", ".join(f"{k}={info[k]}" for k in expected))


def digest(path):
    with open(path, "rb") as data:
        return hashlib.sha256(data.read()).hexdigest()


def check_fails(aoctree, substring, options, arguments):
    unchanged = {path: digest(path) for path in options.get("--unchanged", [])}
    run = subprocess.run([aoctree] + arguments, capture_output=True, text=True)
    lines = [line for line in run.stderr.splitlines() if "warning:" not in line]
    print(f"exit {run.returncode}, stderr: {run.stderr.strip()!r}")
    if run.returncode == 0:
        fail("expected a non-zero exit status")
    if run.returncode < 0:
        fail(f"killed by signal {-run.returncode} instead of failing cleanly")
    if len(lines) != 1:
        fail(f"expected one line of reason on stderr, got {len(lines)}")
    if substring.lower() not in lines[0].lower():
        fail(f"the reason does not mention {substring!r}")
    for path, before in unchanged.items():
        if not os.path.exists(path) or digest(path) != before:
            fail(f"{path} was modified by a failed run")
    for path in options.get("--absent", []):
        if os.path.exists(path):
            fail(f"{path} was created by a failed run")
    for folder in options.get("--clean", []):
        leftovers = [name for name in os.listdir(folder) if ".part-" in name]
        if leftovers:
            fail(f"temporary files left behind in {folder}: {leftovers}")


def make_bad_npz(path, kind):
    """kind 'vertices': faces reference a vertex past the positions; 'wide-id': int64 faces with a
    vertex id of 2^31, past the 32-bit ids of the codec's meshes; 'nan': a NaN in frame 2;
    'empty': no frames; 'crc': a stored archive with one byte of the positions changed."""
    vertices = 10
    positions = np.zeros((3, vertices, 3), dtype=np.float32)
    positions[:, :, 0] = np.arange(vertices)
    positions[:, :, 1] = np.arange(vertices) ** 2 % 7
    faces = np.array([[0, 1, 2], [2, 3, 4]], dtype=np.int32)
    if kind == "vertices":
        faces[1, 2] = vertices
    elif kind == "wide-id":
        faces = faces.astype(np.int64)
        faces[1, 2] = 2 ** 31
    elif kind == "nan":
        positions[2, 5, 1] = np.nan
    elif kind == "empty":
        positions = positions[:0]
    np.savez(path, positions=positions, faces=faces)
    if kind == "crc":
        with open(path, "r+b") as data:
            content = data.read()
            at = content.index(b"\x93NUMPY") + 128 + 40  # inside the first member's data
            data.seek(at)
            data.write(bytes([content[at] ^ 0x5A]))


def unordered_times(aoctree, sample, work, me):
    """The sample with time values that go back, repeat and jump: a round trip within ME that gives
    back exactly those values, in that order."""
    with np.load(sample) as archive:
        positions, faces = archive["positions"], archive["faces"]
    times = np.array([(7.0, 3.0, 3.0, -1.5, 1e9, 0.1)[f % 6] + 0.25 * (f // 6)
                      for f in range(len(positions))])
    original = os.path.join(work, "unordered_times.npz")
    np.savez(original, positions=positions, faces=faces, times=times)
    _, decoded = roundtrip(aoctree, original, original, me, os.path.join(work, "unordered_times"))
    check_times(original, decoded)
    print(f"{len(times)} unsorted, repeated time values given back exactly")


def roundtrip(aoctree, source, original, me, prefix, encode_options=()):
    """Encodes any supported input, decodes to .npz and checks the bound against ORIGINAL."""
    compressed, decoded = prefix + ".aoc", prefix + "_decoded.npz"
    encode = [aoctree, "encode", source, compressed, "--max-error", str(me), "--force", *encode_options]
    for command in (encode,
                    [aoctree, "decode", compressed, decoded, "--force"]):
        run = subprocess.run(command, capture_output=True, text=True)
        print(run.stdout.strip())
        if run.returncode != 0:
            fail(f"{' '.join(command)} exited {run.returncode}: {run.stderr.strip()}")
    info = subprocess.run([aoctree, "info", compressed], capture_output=True, text=True)
    if info.returncode != 0:
        fail(f"info {compressed} exited {info.returncode}: {info.stderr.strip()}")
    check_bound(original, decoded, me, compressed, json.loads(info.stdout)["keyframes"])
    return compressed, decoded


def damage(source, target, how):
    with open(source, "rb") as data:
        content = data.read()
    if how == "truncate":
        content = content[: len(content) * 2 // 3]
    else:
        content = bytes((i * 131 + 7) % 256 for i in range(len(content)))
    with open(target, "wb") as out:
        out.write(content)


def varying_vertex_count(aoctree, work):
    """A series whose frame 1 has one more vertex: encode warns naming the frame and intra-codes
    it, and both commands say "16-17 vertices (the count changes)"; .pvd output keeps both
    meshes; .npz output (one mesh for all frames) is refused."""
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Scripts"))
    from make_sample import write_vtp

    folder = os.path.join(work, "varying")
    os.makedirs(folder, exist_ok=True)
    grid = np.array([[x, y, 0.0] for y in range(4) for x in range(4)], dtype=np.float32)
    faces = np.array([[a, a + 1, a + 5] for a in (0, 1, 2, 4, 5, 6, 8, 9, 10)], dtype=np.int32)
    extra = np.vstack([grid, [[1.5, 1.5, 1.0]]]).astype(np.float32)
    extra_faces = np.vstack([faces, [[5, 6, 16]]]).astype(np.int32)
    for index, (points, cells) in enumerate([(grid, faces), (extra, extra_faces), (grid * 1.01, faces)]):
        write_vtp(os.path.join(folder, f"step_{index}.vtp"), points, cells)
    compressed = os.path.join(work, "varying.aoc")
    run = subprocess.run([aoctree, "encode", folder, compressed, "--force"], capture_output=True, text=True)
    print(run.stdout.strip(), run.stderr.strip())
    if run.returncode != 0:
        fail(f"encode exited {run.returncode}: {run.stderr.strip()}")
    if "frame 1" not in run.stderr or "vertex count changes from 16 to 17" not in run.stderr:
        fail("encode did not warn about the vertex count change at frame 1")
    if "encoded 3 frames x 16-17 vertices (the count changes):" not in run.stdout:
        fail("encode did not say that the vertex count changes")
    decoded = os.path.join(work, "varying_decoded.pvd")
    run = subprocess.run([aoctree, "decode", compressed, decoded, "--force"], capture_output=True, text=True)
    if run.returncode != 0:
        fail(f"decode to .pvd exited {run.returncode}: {run.stderr.strip()}")
    if not run.stdout.startswith("decoded 3 frames x 16-17 vertices (the count changes) from"):
        fail(f"decode did not say that the vertex count changes: {run.stdout.strip()!r}")
    import xml.etree.ElementTree as ElementTree
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    counts = []
    for data_set in ElementTree.parse(decoded).getroot().iter("DataSet"):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(work, data_set.get("file")))
        reader.Update()
        counts.append(reader.GetOutput().GetNumberOfPoints())
    if counts != [16, 17, 16]:
        fail(f"decoded vertex counts {counts}, expected [16, 17, 16]")
    run = subprocess.run([aoctree, "decode", compressed, os.path.join(work, "varying.npz"), "--force"],
                         capture_output=True, text=True)
    print(f"decode to .npz: exit {run.returncode}, {run.stderr.strip()!r}")
    if run.returncode == 0 or "17 vertices instead of 16" not in run.stderr:
        fail("decode to .npz should refuse a changing vertex count, naming the counts")
    if os.path.exists(os.path.join(work, "varying.npz")):
        fail("a refused .npz was left behind")


def shared_data(aoctree, name, me, work):
    """Encodes and decodes a shared sequence; exit 77 (skip) when the data is absent."""
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.join(here, "..", "..", "..", "shared", "data")
    root = os.environ.get("AOC_SHARED_DATA") or default
    original = os.path.join(root, name, name + ".npz")
    if not os.path.exists(original):
        print(f"SKIP: shared data {original} is absent (set AOC_SHARED_DATA to its folder)")
        sys.exit(SKIPPED)
    os.makedirs(work, exist_ok=True)
    compressed, decoded = roundtrip(aoctree, original, original, me, os.path.join(work, name))
    evaluate = os.path.join(root, "..", "checks", "evaluate.py")
    if os.path.exists(evaluate):
        run = subprocess.run([sys.executable, evaluate, original, decoded, compressed, str(me)],
                             capture_output=True, text=True)
        print("evaluate.py: " + run.stdout.strip())
        if run.returncode != 0:
            fail(f"evaluate.py exited {run.returncode}: {run.stderr.strip()}")
    else:
        print(f"note: {evaluate} absent, independent check not run")


def own_folder(work, name):
    """A folder of the check's own: the failure checks look for temporaries in WORK itself."""
    folder = os.path.join(work, name)
    os.makedirs(folder, exist_ok=True)
    return folder


def run_tool(command, **kwargs):
    run = subprocess.run(command, capture_output=True, text=True, **kwargs)
    if run.returncode != 0:
        fail(f"{' '.join(command)} exited {run.returncode}: {run.stderr.strip()}")
    return run


def write_npz_layout(sample, path, layout):
    """The sample re-saved the way numpy writes other arrays: the values are the same, so the
    encoded file must be the same bytes."""
    with np.load(sample) as archive:
        positions, faces, times = archive["positions"], archive["faces"], archive["times"]
    if layout == "fortran":
        # Transposed arrays: numpy writes them Fortran-ordered (fortran_order: True).
        arrays = dict(positions=np.asfortranarray(positions), faces=np.asfortranarray(faces), times=times)
        np.savez(path, **arrays)
    elif layout == "fortran-compressed":
        arrays = dict(positions=positions.transpose(2, 1, 0).copy().transpose(2, 1, 0),
                      faces=faces.T.copy().T, times=times)
        np.savez_compressed(path, **arrays)
    elif layout == "big-endian":
        arrays = dict(positions=positions.astype(">f8"), faces=faces.astype(">u4"), times=times.astype(">f8"))
        np.savez(path, **arrays)
    elif layout == "int64-faces":
        arrays = dict(positions=positions, faces=faces.astype(np.int64), times=times)
        np.savez_compressed(path, **arrays)
    elif layout == "zip64":
        # Python's zipfile writes the ZIP64 records of a > 4 GiB archive (sizes and offsets in
        # ZIP64 extra fields, 0xffffffff in the classic ones, the ZIP64 end of directory) when
        # its limits are lowered: the same structures on a small file.
        limits = zipfile.ZIP64_LIMIT, zipfile.ZIP_FILECOUNT_LIMIT
        zipfile.ZIP64_LIMIT, zipfile.ZIP_FILECOUNT_LIMIT = 1 << 10, 0
        try:
            np.savez(path, positions=positions, faces=faces, times=times)
        finally:
            zipfile.ZIP64_LIMIT, zipfile.ZIP_FILECOUNT_LIMIT = limits
        with open(path, "rb") as data:
            content = data.read()
        if b"PK\x06\x06" not in content or b"\xff\xff\xff\xff" not in content:
            fail("the ZIP64 test archive has no ZIP64 end record or saturated fields")
        arrays = None
    else:
        fail(f"unknown layout {layout}")
    with np.load(path) as archive:
        if arrays and layout.startswith("fortran") and not archive["positions"].flags["F_CONTIGUOUS"]:
            fail("numpy did not write a Fortran-ordered array")
        if not np.array_equal(archive["positions"].astype(np.float32), positions):
            fail("the re-saved positions differ")


def npz_layout(aoctree, sample, work, me, layout):
    work = own_folder(work, f"layout_{layout}")
    reference = os.path.join(work, "layout_reference.aoc")
    run_tool([aoctree, "encode", sample, reference, "--max-error", me, "--force", "--quiet"])
    variant = os.path.join(work, f"layout_{layout}.npz")
    write_npz_layout(sample, variant, layout)
    encoded = os.path.join(work, f"layout_{layout}.aoc")
    run_tool([aoctree, "encode", variant, encoded, "--max-error", me, "--force", "--quiet"])
    if digest(encoded) != digest(reference):
        fail(f"the {layout} .npz encodes to other bytes than the C-ordered sample")
    print(f"{layout} .npz input: the same {os.path.getsize(encoded)} bytes as the plain sample")


def compressed_npz_output(aoctree, compressed, work):
    work = own_folder(work, "compressed_output")
    stored, deflated = os.path.join(work, "out_stored.npz"), os.path.join(work, "out_deflated.npz")
    run_tool([aoctree, "decode", compressed, stored, "--force", "--quiet"])
    run_tool([aoctree, "decode", compressed, deflated, "--force", "--quiet", "--compress"])
    for path, method in ((stored, zipfile.ZIP_STORED), (deflated, zipfile.ZIP_DEFLATED)):
        with zipfile.ZipFile(path) as archive:
            if archive.testzip() is not None:
                fail(f"{path}: a member fails its CRC")
            methods = {info.filename: info.compress_type for info in archive.infolist()}
        if set(methods.values()) != {method}:
            fail(f"{path}: members {methods}, expected method {method} for all")
    with np.load(stored) as a, np.load(deflated) as b:
        for key in ("positions", "faces", "times"):
            if a[key].dtype != b[key].dtype or not np.array_equal(a[key], b[key]):
                fail(f"'{key}' differs between the stored and the deflated .npz")
    if os.path.getsize(deflated) >= os.path.getsize(stored):
        fail("the deflated .npz is not smaller than the stored one")
    print(f"stored {os.path.getsize(stored)} bytes, deflated {os.path.getsize(deflated)} bytes, same arrays")


def pvd_output(aoctree, compressed, work):
    """The .vtp files are raw appended binary with no compressor and 32-bit cells, and the same
    bytes whatever the number of writer threads."""
    work = own_folder(work, "pvd_output")
    outputs = []
    for threads in (1, 2):
        target = os.path.join(work, f"pvd_threads{threads}.pvd")
        run_tool([aoctree, "decode", compressed, target, "--force", "--quiet", "--threads", str(threads)])
        outputs.append(target)
    folders = [os.path.splitext(target)[0] for target in outputs]
    names = sorted(os.listdir(folders[0]))
    renamed = [name.replace("threads1", "threads2") for name in names]
    if renamed != sorted(os.listdir(folders[1])) or not names:
        fail(f"the two decodes wrote different files: {names} and {sorted(os.listdir(folders[1]))}")
    for name, other in zip(names, renamed):
        if digest(os.path.join(folders[0], name)) != digest(os.path.join(folders[1], other)):
            fail(f"{name} differs between 1 and 2 writer threads")
    with open(os.path.join(folders[0], names[0]), "rb") as data:
        content = data.read()
    head = content.split(b"<AppendedData")[0].decode()
    if "compressor=" in head:
        fail(f"{names[0]} is compressed: {head[:300]}")
    if b'<AppendedData encoding="raw">' not in content or 'format="appended"' not in head:
        fail(f"{names[0]} is not raw appended binary")
    if '<DataArray type="Int32" Name="connectivity"' not in head:
        fail(f"{names[0]} does not store its cells as Int32: {head}")
    a = open(outputs[0]).read().replace("pvd_threads1", "X")
    b = open(outputs[1]).read().replace("pvd_threads2", "X")
    if a != b:
        fail("the two .pvd collections differ")
    print(f"{len(names)} .vtp files, raw appended, Int32 cells, identical with 1 and 2 writer threads")


def vtk_module(aoctree, compressed, series, work):
    """The tool links no VTK library, and .npz and .aoc work needs none: a copy of the tool away
    from its VTK formats module decodes and encodes .npz to the same bytes, and a .pvd asked of
    it fails with one line naming the file and the module it cannot load."""
    work = own_folder(work, "vtk_module")
    linked = [line.split()[0] for line in run_tool(["ldd", aoctree]).stdout.splitlines()
              if "vtk" in line.lower()]
    if linked:
        fail(f"{aoctree} links VTK libraries: {linked}")
    lone = os.path.join(work, "bin", "aoctree")
    os.makedirs(os.path.dirname(lone), exist_ok=True)
    shutil.copy2(aoctree, lone)
    module = os.path.join(work, "lib", "aoctree-vtk.so")
    if os.path.exists(module):
        fail(f"{module} should not exist")
    decoded, lone_decoded = os.path.join(work, "tool.npz"), os.path.join(work, "lone.npz")
    run_tool([aoctree, "decode", compressed, decoded, "--force", "--quiet"])
    run_tool([lone, "decode", compressed, lone_decoded, "--force", "--quiet"])
    encoded, lone_encoded = os.path.join(work, "tool.aoc"), os.path.join(work, "lone.aoc")
    run_tool([aoctree, "encode", decoded, encoded, "--max-error", "0.01", "--force", "--quiet"])
    run_tool([lone, "encode", decoded, lone_encoded, "--max-error", "0.01", "--force", "--quiet"])
    for ours, theirs in ((decoded, lone_decoded), (encoded, lone_encoded)):
        if digest(ours) != digest(theirs):
            fail(f"{theirs} (tool without its VTK module) differs from {ours}")
    pvd = os.path.join(work, "lone.pvd")
    for arguments, asking in ((["decode", compressed, pvd, "--force"], pvd),
                              (["encode", series, os.path.join(work, "series.aoc"), "--force"], series)):
        run = subprocess.run([lone] + arguments, capture_output=True, text=True)
        expected = f"{asking}: reading or writing VTK formats needs {module}, which cannot be loaded: "
        lines = run.stderr.splitlines()
        if run.returncode <= 0 or len(lines) != 1 or expected not in lines[0]:
            fail(f"{' '.join(arguments[:1])} to or from a VTK format without the module: exit "
                 f"{run.returncode}, stderr {run.stderr.strip()!r}, expected one line with {expected!r}")
        print(f"{arguments[0]} without the module: {lines[0]}")
    if os.path.exists(pvd) or os.path.exists(os.path.splitext(pvd)[0]) or temporaries_in(work):
        fail("the failed decode left files behind")
    print(f"ldd lists no VTK library; without {module}: same .npz and .aoc bytes as the tool")


def no_faces(aoctree, work):
    """A mesh without triangles: the decoded .npz still has 'faces', empty [0, 3] int32."""
    work = own_folder(work, "no_faces")
    positions = np.random.default_rng(3).random((4, 50, 3)).astype(np.float32)
    source = os.path.join(work, "points_only.npz")
    np.savez(source, positions=positions)
    compressed, decoded = os.path.join(work, "points_only.aoc"), os.path.join(work, "points_only_decoded.npz")
    run_tool([aoctree, "encode", source, compressed, "--force", "--quiet"])
    run_tool([aoctree, "decode", compressed, decoded, "--force", "--quiet"])
    with np.load(decoded) as archive:
        if "faces" not in archive.files:
            fail(f"no 'faces' key in {decoded}: {archive.files}")
        faces = archive["faces"]
    if faces.shape != (0, 3) or faces.dtype != np.int32:
        fail(f"'faces' is {faces.dtype} {faces.shape}, expected int32 (0, 3)")
    # And the file reads back in (an empty 'faces' is valid input).
    run_tool([aoctree, "encode", decoded, os.path.join(work, "points_only_again.aoc"), "--force", "--quiet"])
    print("'faces' present, int32 (0, 3), and the file encodes again")


def counts_wording(aoctree, sample, work):
    work = own_folder(work, "counts_wording")
    run = run_tool([aoctree, "encode", sample, os.path.join(work, "one_frame.aoc"), "--force", "--frames", "1"])
    if "encoded 1 frame x 2402 vertices:" not in run.stdout:
        fail(f"expected 'encoded 1 frame x 2402 vertices:', got {run.stdout.strip()!r}")
    run = run_tool([aoctree, "decode", os.path.join(work, "one_frame.aoc"), os.path.join(work, "one_frame.npz"),
                    "--force"])
    if not run.stdout.startswith("decoded 1 frame x 2402 vertices from"):
        fail(f"expected 'decoded 1 frame x 2402 vertices from', got {run.stdout.strip()!r}")
    print("'1 frame' as expected (varying-vertex-count checks the wording of a changing count)")


def run_on_terminal(command):
    """Runs `command` with stderr on a pseudo-terminal (stdout a pipe); returns (status, stderr)."""
    import pty
    controller, terminal = pty.openpty()
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=terminal, stdin=subprocess.DEVNULL)
    os.close(terminal)
    captured = b""
    while True:
        try:
            chunk = os.read(controller, 65536)
        except OSError:  # EIO: the terminal's last writer is gone
            break
        if not chunk:
            break
        captured += chunk
    os.close(controller)
    process.stdout.read()
    return process.wait(), captured.decode(errors="replace")


def progress(aoctree, compressed, work):
    sample = os.path.join(work, "sample_wave.npz")
    work = own_folder(work, "progress")
    target = os.path.join(work, "progress.npz")
    frames = json.loads(run_tool([aoctree, "info", compressed]).stdout)["frames"]
    status, terminal = run_on_terminal([aoctree, "decode", compressed, target, "--force"])
    print(f"on a terminal: exit {status}, stderr {terminal[-160:]!r}")
    if status != 0:
        fail("decode on a terminal failed")
    if f"decoding: {frames}/{frames} frames (100%)" not in terminal or " left" not in terminal \
            or "M vertex-frames/s" not in terminal or "decoding: 1/" not in terminal:
        fail("no progress line (frames done, throughput, time left) on the terminal")
    if not terminal.endswith("\r\033[K"):
        fail("the progress line is not erased at the end")
    status, terminal = run_on_terminal([aoctree, "encode", sample,
                                        os.path.join(work, "progress.aoc"), "--force"])
    if status != 0 or f"encoding: {frames}/{frames} frames (100%)" not in terminal:
        fail(f"no progress line while encoding: {terminal[-160:]!r}")
    status, terminal = run_on_terminal([aoctree, "decode", compressed, target, "--force", "--quiet"])
    if status != 0 or terminal:
        fail(f"--quiet still wrote {terminal!r} on the terminal")
    run = run_tool([aoctree, "decode", compressed, target, "--force"])
    if run.stderr:
        fail(f"stderr is not a terminal, yet the tool wrote {run.stderr!r}")
    print("progress shown on a terminal, erased at the end; nothing with --quiet or without a terminal")


def permissions(aoctree, compressed, work, umask_text):
    umask = int(umask_text, 8)
    folder = os.path.join(work, f"umask_{umask_text}")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    previous = os.umask(umask)
    try:
        for name in ("decoded.npz", "decoded.pvd", "decoded_again.npz"):
            run_tool([aoctree, "decode", compressed, os.path.join(folder, name), "--force", "--quiet",
                      *(["--compress"] if name == "decoded_again.npz" else [])])
    finally:
        os.umask(previous)
    expected_file, expected_folder = 0o666 & ~umask, 0o777 & ~umask
    paths = [os.path.join(folder, n) for n in ("decoded.npz", "decoded.pvd", "decoded_again.npz")]
    vtp_folder = os.path.join(folder, "decoded")
    paths += [os.path.join(vtp_folder, n) for n in sorted(os.listdir(vtp_folder))]
    for path in paths:
        mode = os.stat(path).st_mode & 0o777
        if mode != expected_file:
            fail(f"{path} has mode {mode:04o}, expected {expected_file:04o} under umask {umask_text}")
    mode = os.stat(vtp_folder).st_mode & 0o777
    if mode != expected_folder:
        fail(f"{vtp_folder} has mode {mode:04o}, expected {expected_folder:04o} under umask {umask_text}")
    print(f"umask {umask_text}: {len(paths)} files {expected_file:04o}, the .vtp folder {expected_folder:04o}")


def temporaries_in(folder):
    return sorted(name for name in os.listdir(folder) if ".part-" in name)


def tree_digest(path):
    if os.path.isdir(path):
        return {name: digest(os.path.join(path, name)) for name in sorted(os.listdir(path))}
    return digest(path)


def killed(aoctree, work, signal_name, kind):
    """A decode killed by SIGTERM/SIGINT while writing leaves no temporaries and the previous
    output as it was."""
    number = getattr(signal, signal_name)
    folder = os.path.join(work, f"killed_{signal_name}_{kind}")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    big = os.path.join(work, "killable.aoc")
    # Made again whenever the tool is newer than it, so that a format change cannot leave a stale one.
    if not os.path.exists(big) or os.path.getmtime(big) < os.path.getmtime(aoctree):
        source = os.path.join(work, "killable.npz")
        subprocess.run([sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                                     "Scripts", "make_sample.py"), "--output", source,
                        "--frames", "40", "--rings", "300", "--ring-vertices", "200"], check=True,
                       capture_output=True)
        run_tool([aoctree, "encode", source, big + ".tmp.aoc", "--force", "--quiet"])
        os.replace(big + ".tmp.aoc", big)
    target = os.path.join(folder, "decoded." + kind)
    previous = os.path.join(work, "sample.aoc")
    run_tool([aoctree, "decode", previous, target, "--quiet"])
    before = {path: tree_digest(path) for path in (target, os.path.splitext(target)[0]) if os.path.exists(path)}
    process = subprocess.Popen([aoctree, "decode", big, target, "--force", "--quiet"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    # Wait until the decode is writing: its temporary exists (and holds a frame, for .pvd).
    deadline = time.monotonic() + 300
    while process.poll() is None and time.monotonic() < deadline:
        parts = temporaries_in(folder)
        writing = [p for p in parts if os.path.isdir(os.path.join(folder, p)) and os.listdir(os.path.join(folder, p))] \
            if kind == "pvd" else [p for p in parts if os.path.getsize(os.path.join(folder, p)) > 1 << 20]
        if writing:
            break
        time.sleep(0.005)
    if process.poll() is not None:
        fail(f"the decode ended (exit {process.returncode}) before it could be signalled")
    process.send_signal(number)
    _, stderr = process.communicate(timeout=120)
    print(f"after {signal_name}: exit {process.returncode}, stderr {stderr.decode().strip()!r}")
    if process.returncode != -number:
        fail(f"expected death by {signal_name} (exit {-number}), got {process.returncode}")
    left = temporaries_in(folder)
    if left:
        fail(f"temporaries left behind: {left}")
    after = {path: tree_digest(path) for path in before}
    if after != before:
        fail("the previous output was modified")
    print(f"{signal_name} during a .{kind} decode: no temporaries, previous output untouched")


def stale_temporaries(aoctree, compressed, work):
    """Temporaries of a process that no longer runs on this machine are removed by the next run to
    the same output; those of live processes and of other machines stay."""
    folder = os.path.join(work, "stale")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    gone = subprocess.Popen(["true"])
    gone.wait()
    host = socket.gethostname()
    stale_file = os.path.join(folder, f"decoded.npz.part-{gone.pid}.{host}-aB3dE9")
    stale_folder = os.path.join(folder, f"decoded.part-{gone.pid}.{host}-Zz0099")
    stale_collection = os.path.join(folder, f"decoded.pvd.part-{gone.pid}.{host}-q1w2e3")
    live = os.path.join(folder, f"decoded.npz.part-{os.getpid()}.{host}-live00")
    elsewhere = os.path.join(folder, f"decoded.npz.part-{gone.pid}.another-host-xyz123")
    unrelated = os.path.join(folder, f"other.npz.part-{gone.pid}.{host}-abcdef")
    for path in (stale_file, stale_collection, live, elsewhere, unrelated):
        with open(path, "wb") as data:
            data.write(b"partial")
    os.makedirs(stale_folder)
    with open(os.path.join(stale_folder, "decoded_000000.vtp"), "wb") as data:
        data.write(b"partial")
    npz = run_tool([aoctree, "decode", compressed, os.path.join(folder, "decoded.npz"), "--quiet"])
    pvd = run_tool([aoctree, "decode", compressed, os.path.join(folder, "decoded.pvd"), "--quiet"])
    print(npz.stderr.strip(), pvd.stderr.strip())
    for path in (stale_file, stale_folder, stale_collection):
        if os.path.exists(path):
            fail(f"stale temporary {path} was not removed")
        if os.path.basename(path) not in npz.stderr + pvd.stderr:
            fail(f"the removal of {path} was not reported")
    for path in (live, elsewhere, unrelated):
        if not os.path.exists(path):
            fail(f"{path} was removed: it is not a stale temporary of this output")
    print("stale temporaries removed and reported; live, other-machine and other-output ones kept")


def disk_full(aoctree, compressed, work, kind):
    """Decoding onto a full file system fails with the system's reason and leaves nothing."""
    mount = os.path.join(work, f"tiny_tmpfs_{kind}")
    os.makedirs(mount, exist_ok=True)
    subprocess.run(["umount", mount], capture_output=True)
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", mount], capture_output=True, text=True)
    if mounted.returncode != 0:
        print(f"SKIP: cannot mount a 1 MiB tmpfs ({mounted.stderr.strip() or 'mount failed'}); "
              "needs root or CAP_SYS_ADMIN")
        sys.exit(SKIPPED)
    try:
        target = os.path.join(mount, "decoded." + kind)
        run = subprocess.run([aoctree, "decode", compressed, target, "--quiet"], capture_output=True, text=True)
        print(f"exit {run.returncode}, stderr {run.stderr.strip()!r}")
        lines = [line for line in run.stderr.splitlines() if "warning:" not in line]
        if run.returncode != 1 or len(lines) != 1:
            fail("expected exit status 1 and one line of reason")
        if "No space left on device" not in lines[0]:
            fail("the reason does not say 'No space left on device'")
        if os.listdir(mount):
            fail(f"left behind on the full file system: {os.listdir(mount)}")
    finally:
        subprocess.run(["umount", mount], capture_output=True)
    print(f".{kind} onto a full disk: 'No space left on device', nothing left behind")


# The checks of files in and out, called with their command-line arguments as they are.
FILE_CHECKS = {
    "npz-layout": npz_layout,
    "compressed-npz-output": compressed_npz_output,
    "pvd-output": pvd_output,
    "vtk-module": vtk_module,
    "no-faces": no_faces,
    "counts-wording": counts_wording,
    "progress": progress,
    "permissions": permissions,
    "killed": killed,
    "stale-temporaries": stale_temporaries,
    "disk-full": disk_full,
}


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    command, arguments = sys.argv[1], sys.argv[2:]
    if command == "bound":
        check_bound(arguments[0], arguments[1], float(arguments[2]), *arguments[3:4])
    elif command == "times":
        check_times(arguments[0], arguments[1])
    elif command == "same-positions":
        check_same_positions(arguments[0], arguments[1])
    elif command == "info":
        check_info(arguments[0], arguments[1], arguments[2], float(arguments[3]),
                   arguments[4] if len(arguments) > 4 else None)
    elif command == "fails":
        split = arguments.index("--")
        head, tail = arguments[:split], arguments[split + 1:]
        options = {}
        for flag, path in zip(head[2::2], head[3::2]):
            options.setdefault(flag, []).append(path)
        check_fails(head[0], head[1], options, tail)
    elif command == "make-bad-npz":
        make_bad_npz(arguments[0], arguments[1])
    elif command == "roundtrip":
        roundtrip(arguments[0], arguments[1], arguments[2], float(arguments[3]), arguments[4], arguments[5:])
    elif command == "damage":
        damage(arguments[0], arguments[1], arguments[2])
    elif command == "varying-vertex-count":
        varying_vertex_count(arguments[0], arguments[1])
    elif command == "unordered-times":
        unordered_times(arguments[0], arguments[1], arguments[2], float(arguments[3]))
    elif command == "shared-data":
        shared_data(arguments[0], arguments[1], float(arguments[2]), arguments[3])
    elif command in FILE_CHECKS:
        FILE_CHECKS[command](*arguments)
    else:
        sys.exit(f"unknown check {command!r}\n{__doc__}")


if __name__ == "__main__":
    main()
