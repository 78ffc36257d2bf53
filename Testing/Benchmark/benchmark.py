#!/usr/bin/env python3
"""Affine-Octree benchmark: the paper's rows and the peers a scientist would use instead, side by side.

Every number comes from decoding what was written and comparing it with the original here; nothing is
taken from an encoder's own statistics except its in-process timings and peak memory.

The error guarantee checked for every codec: each vertex of frame f lies within ME x (longest edge of
the bounding box of the DECODED frame f-1) of its original, Euclidean; frame 0 is measured against its
own decoded box (the paper's root cube).

Run through run.sh (it makes the venv with the peers); see --help for the options.
"""
import argparse
import concurrent.futures
import contextlib
import gc
import json
import math
import multiprocessing
import os
import platform
import resource
import shlex
import statistics
import subprocess
import sys
import time

import numpy as np

import bandwidth
import field_benchmark
import large_meshes

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT_ROOT = os.path.dirname(os.path.dirname(HERE))

# (folder, label, frames used, MEs in percent): the paper's rows, then the other shared sequences.
DATASETS = [
    ("chicken_crossing", "Chicken", 400, [1, 5, 10, 15, 25]),
    ("cow_elastic", "Cow", 193, [1, 5, 10, 15]),
    ("dance", "Dance", 190, [1, 2, 3, 5]),
    ("horse_gallop", "horse_gallop", None, [1, 5]),
    ("horse_collapse", "horse_collapse", None, [1, 5]),
    ("elephant_gallop", "elephant_gallop", None, [1, 5]),
    ("struck_sheet", "struck_sheet (generated)", None, [1, 5]),
    ("skfem_plate_impact", "skfem_plate_impact", None, [1, 5]),
]
# --sweep: from the paper's 1% down to 1e-6 of the root cube, and lossless (ME 0, compared bit for bit).
SWEEP_ME_PERCENT = [1, 0.1, 0.01, 0.001, 0.0001, 0]
ALIASES = {"chicken": "chicken_crossing", "cow": "cow_elastic", "horse": "horse_gallop",
           "elephant": "elephant_gallop", "collapse": "horse_collapse", "sheet": "struck_sheet"}

# Wang & DeSouza, Tables II-IV: compression ratio (and KG error where the table gives it), by ME in
# percent. Only the entries we could confirm are listed; the others print "n/a".
PAPER = {
    "chicken_crossing": {1: {"ratio": 20.5}, 5: {"ratio": 59.9}, 10: {"ratio": 122.0}},
    "cow_elastic": {1: {"ratio": 11.4}, 5: {"ratio": 28.8}},
    "dance": {1: {"ratio": 32.9}, 5: {"ratio": 96.0}},
}
PAPER_NOTE = ("Paper figures (Tables II-IV) known here: Chicken 1/5/10% ratio 20.5/59.9/122, Cow 1/5% "
              "11.4/28.8, Dance 1/5% 32.9/96. The remaining entries (Chicken 15/25%, Cow 10/15%, Dance 2/3%) "
              "and the paper's KG errors could not be found with the search tool: printed as n/a.")
PSNR_NOTE = ("PSNR(paper): the paper's exact PSNR formula could not be found with the search tool; this "
             "column is the common animated-mesh form, the mean over frames of 10 log10(d_f^2 / MSE_f), d_f "
             "the bounding-box diagonal of original frame f and MSE_f the mean squared vertex distance (frames "
             "decoded exactly are left out of that mean). PSNR(diag) is 20 log10(d / RMSE), d the largest diagonal of the sequence, RMSE over all "
             "vertex-frames.")

XML_PEERS = {"vtp_zlib": "zlib", "vtp_lz4": "lz4", "vtp_lzma": "lzma"}  # peer -> compressor
PEERS = ["sz3", "zfp", "zstd19", "qdelta_zstd19", "draco", "draco_fair", "fpzip"] + list(XML_PEERS)
LOSSLESS_PEERS = {"zstd19", "fpzip"} | set(XML_PEERS)
# Peers whose output carries the connectivity itself (the others pay for the faces through zstd-19).
CONNECTIVITY_INCLUDED_PEERS = {"draco", "draco_fair"} | set(XML_PEERS)
# Run on lossless rows only: fpzip's lossy mode bounds relative precision, not a distance.
LOSSLESS_ONLY_PEERS = {"fpzip"}
PEER_LABELS = {"aoctree": "aoctree", "sz3": "SZ3", "zfp": "ZFP", "zstd19": "zstd-19 lossless",
               "qdelta_zstd19": "quant+delta+zstd-19", "draco": "Draco/frame ordered",
               "draco_fair": "Draco/frame + permutation", "fpzip": "fpzip lossless",
               "vtp_zlib": "ParaView XML ZLib", "vtp_lz4": "ParaView XML LZ4", "vtp_lzma": "ParaView XML LZMA",
               "aoctree_paper": "aoctree paper mode"}
PEER_MODULES = {"sz3": "pysz", "zfp": "zfpy", "zstd19": "zstandard", "qdelta_zstd19": "zstandard",
                "draco": "DracoPy", "draco_fair": "DracoPy", "fpzip": "fpzip",
                "vtp_zlib": "vtkmodules", "vtp_lz4": "vtkmodules", "vtp_lzma": "vtkmodules"}
# ParaView XML with LZ4 and LZMA: LZMA took 2 minutes per write of Chicken (a loaded 2-core VM); --quick keeps
# ZLib, ParaView's default, to stay within two minutes.
QUICK_SKIPPED_PEERS = ["vtp_lz4", "vtp_lzma"]
GUARANTEE_TOLERANCE = 1e-5  # relative slack on the bound, the same as ../shared/checks/evaluate.py
ZSTD_LEVEL = 19
DRACO_COMPRESSION_LEVEL = 7


def shared_data_dir():
    return os.environ.get("AOC_SHARED_DATA") or os.path.normpath(
        os.path.join(PROJECT_ROOT, "..", "shared", "data"))


def struck_sheet(side=64, rest_frames=20, ringing_frames=40, scale=10.0):
    """Stillness, as simulations write it: a flat sheet of side x side vertices at rest, struck at its
    centre, ringing down while a dent forms and a ripple spreads (the vertices it has not reached stay
    exactly flat), every fourth ringing frame a repeat of the one before (a restart dump), then at
    rest again. A repeated frame is bit for bit the frame before it (the core tests' StruckSheet,
    larger, longer and struck harder)."""
    u = np.linspace(-1.0, 1.0, side)
    x, y = np.meshgrid(u, u)
    r = np.sqrt(x * x + y * y)
    dent_shape = np.where(r < 0.5, -0.1 * (1.0 - r * r / 0.25) ** 2, 0.0)
    frames = []
    for f in range(2 * rest_frames + ringing_frames):
        ringing = min(f - rest_frames, ringing_frames - 1) + 1 if f >= rest_frames else 0
        t = float(ringing - ringing // 4)
        front = 0.05 * t
        ripple = 0.3 * math.exp(-t / 12.0) * np.sin(7.0 * (front - r))
        z = np.where(r < front, dent_shape * (1.0 - math.exp(-t / 4.0)) + ripple, 0.0)
        frames.append(np.stack([scale * x, scale * y, scale * z], axis=-1).reshape(-1, 3))
    positions = np.ascontiguousarray(np.stack(frames), dtype=np.float32)
    a = (np.arange(side - 1)[:, None] * side + np.arange(side - 1)[None, :]).ravel()
    faces = np.concatenate([np.stack([a, a + 1, a + side + 1], axis=1),
                            np.stack([a, a + side + 1, a + side], axis=1)]).astype(np.int32)
    return positions, faces


# Sequences the benchmark makes itself (deterministically), written to the scratch folder.
GENERATED = {"struck_sheet": struck_sheet}


def sequence_path(folder, scratch):
    """The .npz of a row: a shared sequence, or a generated one (written afresh by every run). A
    mesh row compares the positions alone, as the peers get them: a shared sequence that carries
    arrays (the simulation's fields, which the field rows measure) is copied without them, since
    `aoctree encode` keeps every array of its input."""
    if folder not in GENERATED:
        shared = os.path.join(shared_data_dir(), folder, folder + ".npz")
        with np.load(shared) as archive:
            if set(archive.files) <= {"positions", "faces", "frame_files"}:
                return shared
            positions, faces = archive["positions"], archive["faces"]
    else:
        positions, faces = GENERATED[folder]()
    path = os.path.join(scratch, "generated", folder + ".npz")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    np.savez(path, positions=positions, faces=faces)
    return path


def still_frames(positions):
    """Frames that repeat the frame before them bit for bit."""
    return np.concatenate([[False], (positions[1:] == positions[:-1]).all(axis=(1, 2))])


def load_sequence(path, frames):
    with np.load(path) as archive:
        positions = archive["positions"]
        faces = archive["faces"]
    if frames is not None:
        positions = positions[:frames]
    return np.ascontiguousarray(positions, dtype=np.float32), np.ascontiguousarray(faces, dtype=np.int32)


def longest_box_edges(positions):
    return (positions.max(axis=1) - positions.min(axis=1)).max(axis=1).astype(np.float64)


def root_cubes(decoded):
    """Root cube edge of every frame, from the decoded sequence (frame 0: its own box)."""
    edges = longest_box_edges(decoded)
    cubes = np.empty_like(edges)
    cubes[0] = edges[0]
    cubes[1:] = edges[:-1]
    return cubes


def conservative_bounds(original, me):
    """Per-frame Euclidean bound from the ORIGINAL boxes, the smaller of frame f-1's and f's box, so
    that a decoder's slightly different box does not make the guarantee fail by a hair."""
    edges = longest_box_edges(original)
    previous = np.concatenate([edges[:1], edges[:-1]])
    return me * np.minimum(edges, previous)


def worst_error_over_cube(original, decoded):
    distance = np.sqrt(((original.astype(np.float64) - decoded.astype(np.float64)) ** 2).sum(axis=2))
    return float((distance.max(axis=1) / root_cubes(decoded)).max())


def holds(original, decoded, me):
    return worst_error_over_cube(original, decoded) <= me * (1 + GUARANTEE_TOLERANCE)


def bit_exact(original, decoded):
    return original.shape == decoded.shape and np.array_equal(original.view(np.uint32), decoded.view(np.uint32))


def me_label(me_percent):
    return "lossless" if me_percent == 0 else f"{me_percent:g}%"


def quality(original, decoded, me):
    """Every distortion figure of one decoded sequence against its original; at ME 0 (lossless)
    the bound holds only if every float comes back bit for bit."""
    x = original.astype(np.float64)
    y = decoded.astype(np.float64)
    distance2 = ((x - y) ** 2).sum(axis=2)
    worst = worst_error_over_cube(original, decoded)
    kg = 100.0 * math.sqrt(distance2.sum()) / float(np.linalg.norm(x - x.mean(axis=1, keepdims=True)))
    diagonals = np.linalg.norm(x.max(axis=1) - x.min(axis=1), axis=1)
    mse_frames = distance2.mean(axis=1)
    rmse = math.sqrt(float(mse_frames.mean()))
    psnr_diag = 20 * math.log10(diagonals.max() / rmse) if rmse > 0 else math.inf
    lossy = mse_frames > 0
    psnr_paper = float(np.mean(10 * np.log10(diagonals[lossy] ** 2 / mse_frames[lossy]))) if lossy.any() else math.inf
    exact = bit_exact(original, decoded)
    held = exact if me == 0 else worst <= me * (1 + GUARANTEE_TOLERANCE)
    return {"max_error_over_cube": worst, "held": held, "bit_exact": exact, "kg": kg,
            "psnr_paper_form": psnr_paper, "psnr_diag": psnr_diag, "rmse": rmse,
            "frames_decoded_exactly": int((~lossy).sum())}


def median_seconds(function, repeat):
    times = []
    result = None
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return statistics.median(times), times, result


def mvfs(frames, vertices, seconds):
    return frames * vertices / seconds / 1e6 if seconds and seconds > 0 else None


def largest_passing(parameter_low, parameter_high, passes, steps):
    """Bisection for the largest parameter that passes. The peers' errors grow with their parameter
    only roughly monotonically, so the starting point is checked too, and lowered until it passes."""
    low, high = parameter_low, parameter_high
    for _ in range(steps):
        if passes(low):
            break
        low, high = low / 2, low
    else:
        raise RuntimeError(f"no parameter down to {low:g} holds the bound")
    if passes(high):
        return high
    for _ in range(steps):
        middle = math.sqrt(low * high)
        if passes(middle):
            low = middle
        else:
            high = middle
    return low


def connectivity_bytes(faces):
    """What a positions-only coder must add to ship the mesh: the faces through zstd-19."""
    import zstandard
    return len(zstandard.ZstdCompressor(level=ZSTD_LEVEL).compress(faces.tobytes()))


# --- Peers. Each is tuned on the row, then returns (parameters, compress() -> blob,
# decompress(blob) -> float32 [F,V,3]); the harness times both and measures the last decoded output.

def time_major(positions):
    """[F,V,3] -> [3V, F] contiguous: the time axis fastest."""
    return np.ascontiguousarray(positions.transpose(2, 1, 0).reshape(-1, positions.shape[0]))


def from_time_major(array, shape):
    frames, vertices, _ = shape
    return np.ascontiguousarray(array.reshape(3, vertices, frames).transpose(2, 1, 0))


def single_bound_start(positions, me):
    """Per-coordinate bound e that holds by construction for a coder taking one bound per sequence:
    the decoded box edge is at least the original's minus 2e, so sqrt(3) e <= ME (edge - 2e)."""
    return float(conservative_bounds(positions, me).min() / (math.sqrt(3) + 2 * me))


def peer_sz3(positions, faces, me, tuning_steps):
    import pysz
    array = time_major(positions)

    def compress_with(bound):
        config = pysz.szConfig(array.shape)
        config.errorBoundMode = pysz.szErrorBoundMode.ABS
        config.absErrorBound = float(bound)
        return pysz.sz.compress(array, config)[0].tobytes()

    def decompress(blob):
        compressed = np.frombuffer(blob, np.uint8)
        return from_time_major(pysz.sz.decompress(compressed, np.float32, array.shape)[0], positions.shape)

    start = single_bound_start(positions, me)
    bound = largest_passing(start, start * math.sqrt(3),
                            lambda b: holds(positions, decompress(compress_with(b)), me), tuning_steps)
    return ({"abs_error_bound": bound, "layout": "[3V, F] time fastest"},
            lambda: compress_with(bound), decompress)


def peer_zfp(positions, faces, me, tuning_steps):
    import zfpy
    array = time_major(positions)

    def decompress(blob):
        return from_time_major(zfpy.decompress_numpy(blob), positions.shape)

    start = single_bound_start(positions, me)
    tolerance = largest_passing(start, start * 8,
                                lambda t: holds(positions, decompress(zfpy.compress_numpy(array, tolerance=t)), me),
                                tuning_steps + 2)
    return ({"tolerance": tolerance, "layout": "[3V, F] time fastest"},
            lambda: zfpy.compress_numpy(array, tolerance=tolerance), decompress)


def peer_zstd19(positions, faces, me, tuning_steps):
    import zstandard
    raw = positions.tobytes()

    def decompress(blob):
        return np.frombuffer(zstandard.ZstdDecompressor().decompress(blob), np.float32).reshape(positions.shape)

    return ({"level": ZSTD_LEVEL}, lambda: zstandard.ZstdCompressor(level=ZSTD_LEVEL).compress(raw), decompress)


def peer_qdelta_zstd19(positions, faces, me, tuning_steps):
    """Uniform quantization (one step for the sequence), temporal delta, zstd-19 on the smallest
    integer type that holds the deltas, laid out time fastest (the smallest of the layouts tried)."""
    import zstandard
    origin = positions.reshape(-1, 3).min(axis=0).astype(np.float64)

    def quantize(step):
        return np.rint((positions.astype(np.float64) - origin) / step).astype(np.int64)

    def reconstruct(levels, step, at):
        return (levels * step + at).astype(np.float32)

    def compress_with(step):
        levels = quantize(step)
        deltas = time_major(np.diff(levels, axis=0, prepend=np.zeros_like(levels[:1])))
        dtype = np.int16 if np.abs(deltas).max() < 2 ** 15 else np.int32
        header = np.array([step, *origin], np.float64).tobytes() + bytes([np.dtype(dtype).itemsize])
        return header + zstandard.ZstdCompressor(level=ZSTD_LEVEL).compress(deltas.astype(dtype).tobytes())

    def decompress(blob):
        step, *blob_origin = np.frombuffer(blob[:32], np.float64)
        dtype = np.int16 if blob[32] == 2 else np.int32
        deltas = np.frombuffer(zstandard.ZstdDecompressor().decompress(blob[33:]), dtype)
        levels = np.cumsum(from_time_major(deltas, positions.shape).astype(np.int64), axis=0)
        return reconstruct(levels, step, np.array(blob_origin))

    # The quantization error does not depend on the entropy coder: tune the step on it alone.
    start = 2 * single_bound_start(positions, me)
    step = largest_passing(start, start * math.sqrt(3),
                           lambda s: holds(positions, reconstruct(quantize(s), s, origin), me), tuning_steps)
    return {"step": step}, lambda: compress_with(step), decompress


def fewest_draco_bits(positions, me, decoded_frame):
    """Per frame, the fewest Draco quantization bits whose decoded frame holds its bound against the
    decoded previous frame; decoded_frame(frame, bits) gives the frame back in the original vertex
    order. Returns the bits of every frame."""
    bounds = conservative_bounds(positions, me)
    bits_used, previous = [], None
    for frame in range(positions.shape[0]):
        reference_cube = None if previous is None else float((previous.max(axis=0) - previous.min(axis=0)).max())

        def decoded_if_held(bits):
            frame_decoded = decoded_frame(frame, bits)
            cube = reference_cube or float((frame_decoded.max(axis=0) - frame_decoded.min(axis=0)).max())
            error = float(np.sqrt(((positions[frame].astype(np.float64) - frame_decoded) ** 2).sum(axis=1)).max())
            return frame_decoded if error <= me * cube * (1 + GUARANTEE_TOLERANCE) else None

        # Start from Draco's quantizer worst case (half of extent / (2^bits - 1) per coordinate), then
        # walk down while the decoded frame holds (the real error is smaller), or up until it does.
        extent = float((positions[frame].max(axis=0) - positions[frame].min(axis=0)).max())
        bits = min(30, max(1, math.ceil(math.log2(math.sqrt(3) * extent / (2 * bounds[frame]) + 1))))
        held = decoded_if_held(bits)
        while held is None and bits < 30:
            bits += 1
            held = decoded_if_held(bits)
        if held is None:
            raise RuntimeError(f"Draco: no quantization holds the bound on frame {frame}")
        while bits > 1:
            lower = decoded_if_held(bits - 1)
            if lower is None:
                break
            bits, held = bits - 1, lower
        bits_used.append(bits)
        previous = held
    return bits_used


def peer_draco(positions, faces, me, tuning_steps):
    """Draco on every frame (mesh with its faces), vertex order preserved (preserve_order), the
    fewest quantization bits per frame that hold its bound."""
    import DracoPy

    def encode(frame, bits):
        return DracoPy.encode(positions[frame], faces, quantization_bits=int(bits),
                              compression_level=DRACO_COMPRESSION_LEVEL, preserve_order=True)

    def decode(blob):
        return np.asarray(DracoPy.decode(blob).points, dtype=np.float32).reshape(-1, 3)

    bits_used = fewest_draco_bits(positions, me, lambda frame, bits: decode(encode(frame, bits)))
    return ({"quantization_bits_min": min(bits_used), "quantization_bits_max": max(bits_used),
             "compression_level": DRACO_COMPRESSION_LEVEL, "preserve_order": True},
            lambda: [encode(frame, bits) for frame, bits in enumerate(bits_used)],
            lambda blobs: np.stack([decode(blob) for blob in blobs]))


def peer_draco_fair(positions, faces, me, tuning_steps):
    """Draco's own vertex order (no preserve_order) with the permutation sent separately: see
    draco_fair.py."""
    import draco_fair
    return draco_fair.peer(positions, faces, me, fewest_draco_bits, DRACO_COMPRESSION_LEVEL)


def peer_fpzip(positions, faces, me, tuning_steps):
    """fpzip at precision 0: lossless, the positions as one [F, V, 3] array."""
    import fpzip

    def decompress(blob):
        return fpzip.decompress(blob, order="C").reshape(positions.shape)

    return ({"precision": 0}, lambda: fpzip.compress(positions, precision=0, order="C"), decompress)


def xml_peer(compressor):
    """ParaView's XML writer and reader (see paraview_xml.py), the files in the job's workspace."""
    def peer(positions, faces, me, tuning_steps, workspace):
        import paraview_xml
        return paraview_xml.peer(positions, faces, workspace, compressor)
    return peer


PEER_FUNCTIONS = {"sz3": peer_sz3, "zfp": peer_zfp, "zstd19": peer_zstd19,
                  "qdelta_zstd19": peer_qdelta_zstd19, "draco": peer_draco, "draco_fair": peer_draco_fair,
                  "fpzip": peer_fpzip, **{peer: xml_peer(compressor) for peer, compressor in XML_PEERS.items()}}


def blob_size(blob):
    if hasattr(blob, "total_bytes"):  # files on disk (paraview_xml.SeriesOnDisk)
        return blob.total_bytes
    return sum(len(part) for part in blob) if isinstance(blob, list) else len(blob)


def reset_peak_memory():
    """Lowers the kernel's peak-RSS mark to the current RSS (Linux >= 4.0), so that the peak seen
    afterwards is the peer's timed runs, not the tuning and checks before them."""
    gc.collect()
    with contextlib.suppress(OSError):
        with open("/proc/self/clear_refs", "w") as handle:
            handle.write("5")


def peak_memory_mib():
    with contextlib.suppress(OSError, ValueError):
        with open("/proc/self/status") as handle:
            for line in handle:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024.0
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def run_peer_job(job, queue):
    """One peer on one row, in a fresh process so that its peak memory is its own."""
    try:
        positions, faces = load_sequence(job["path"], job["frames"])
        frames, vertices, _ = positions.shape
        workspace = {"workspace": os.path.join(job["scratch"], "peers", job["peer"])} if job["peer"] in XML_PEERS else {}
        parameters, compress, decompress = PEER_FUNCTIONS[job["peer"]](
            positions, faces, job["me"], job["tuning_steps"], **workspace)
        reset_peak_memory()
        compress_seconds, compress_times, blob = median_seconds(compress, job["repeat"])
        decompress_seconds, decompress_times, decoded = median_seconds(lambda: decompress(blob), job["repeat"])
        peak_mib = peak_memory_mib()
        size = blob_size(blob)
        extra = 0 if job["peer"] in CONNECTIVITY_INCLUDED_PEERS else connectivity_bytes(faces)
        total = size + extra
        result = {"codec": job["peer"], "bytes": total, "bytes_positions": size, "bytes_connectivity": extra,
                  "ratio": frames * vertices * 12 / total, "bpvf": 8 * total / (frames * vertices),
                  "parameters": parameters, "threads": 1,
                  "encode_seconds": compress_times, "decode_seconds": decompress_times,
                  "encode_mvfs_1t": mvfs(frames, vertices, compress_seconds),
                  "decode_mvfs_1t": mvfs(frames, vertices, decompress_seconds),
                  "peak_rss_mib": peak_mib}
        result.update(quality(positions, decoded, job["me"]))
        queue.put(result)
    except Exception as error:  # reported in the table, never dropped
        queue.put({"codec": job["peer"], "error": f"{type(error).__name__}: {error}"})


def run_peer(job, timeout):
    context = multiprocessing.get_context("spawn")
    queue = context.Queue()
    process = context.Process(target=run_peer_job, args=(job, queue))
    process.start()
    try:
        result = queue.get(timeout=timeout)
    except Exception:
        result = {"codec": job["peer"], "error": f"no result within {timeout} s"}
    process.join(10)
    if process.is_alive():
        process.terminate()
    if process.exitcode not in (0, None) and "error" not in result:
        result["error"] = f"peer process exited with {process.exitcode}"
    return result


def peer_availability():
    """Import every peer module; a missing one is reported with the reason, never dropped."""
    available = {}
    for peer, module in PEER_MODULES.items():
        try:
            imported = __import__(module)
            available[peer] = {"ok": True, "module": module,
                               "version": getattr(imported, "__version__", package_version(module))}
        except Exception as error:
            reason = f"import {module} failed: {type(error).__name__}: {error}"
            log = os.path.join(sys.prefix, f"pip-{module}.log")
            if os.path.exists(log):
                with open(log, errors="replace") as handle:
                    lines = [line.strip() for line in handle if line.strip()]
                if lines:
                    reason += f"; pip said: {lines[-1]}"
            available[peer] = {"ok": False, "module": module, "reason": reason}
    return available


def package_version(module):
    try:
        from importlib import metadata
        return metadata.version({"pysz": "pysz", "zfpy": "zfpy", "DracoPy": "DracoPy", "fpzip": "fpzip"}.get(module, module))
    except Exception:
        return "unknown"


# --- Our codec, through its command-line tool.

class Aoctree:
    """The CLI. Its usage text (`aoctree --help`) says whether it takes a thread count: a
    `--threads N` option, or the AOC_THREADS environment variable; with neither the codec is taken
    as single-threaded and only the one-thread figures are measured."""

    def __init__(self, executable, extra_arguments, repeat, threads):
        self.executable = executable
        self.extra = extra_arguments
        self.repeat = repeat
        try:
            completed = subprocess.run([executable, "--help"], capture_output=True, text=True, timeout=30)
            usage = completed.stdout + completed.stderr
        except (OSError, subprocess.TimeoutExpired):
            usage = ""
        self.thread_option = "--threads" in usage
        self.thread_environment = "AOC_THREADS" in usage
        self.threads = threads if (self.thread_option or self.thread_environment) else 1

    def threads_note(self, requested):
        if self.threads == 1:
            return ("single-threaded: the CLI offers no thread control (neither --threads nor AOC_THREADS "
                    "in its usage), so the 'all threads' figures are not measured")
        return (f"threads set with {'--threads' if self.thread_option else 'AOC_THREADS'}; "
                f"'all' = {requested} threads")

    def run(self, arguments, threads):
        """Runs one CLI command. It starts from a forked shell, not straight from this process: a
        child exec'd from Python's vfork inherits Python's peak RSS, which would swamp the CLI's own."""
        environment = dict(os.environ, AOC_THREADS=str(threads))
        command = [self.executable] + arguments
        if self.thread_option:
            command += ["--threads", str(threads)]
        completed = subprocess.run(["/bin/sh", "-c", '"$0" "$@"; exit $?'] + command, capture_output=True,
                                   text=True, env=environment)
        if completed.returncode != 0:
            raise RuntimeError(f"{shlex.join(command)} exited {completed.returncode}: "
                               f"{(completed.stdout + completed.stderr).strip()[-800:]}")

    def info(self, container):
        completed = subprocess.run([self.executable, "info", container], capture_output=True, text=True,
                                   timeout=600)
        if completed.returncode != 0:
            raise RuntimeError(f"aoctree info {container} exited {completed.returncode}: {completed.stderr.strip()}")
        return json.loads(completed.stdout)


def read_stats(path):
    with open(path) as handle:
        return json.load(handle)


def run_aoctree(codec, row, positions, scratch, name="aoctree"):
    """The CLI on one row, its decoded output checked against the original sequence in memory."""
    result, encode, decoded_path = run_aoctree_files(codec, row, scratch, name)
    frames = row["frames"]
    packet_bytes = np.asarray(encode["per_frame"]["packet_bytes"], dtype=np.float64)
    predicted = np.ones(frames, dtype=bool)
    predicted[encode["keyframes"]] = False
    still = still_frames(positions) & predicted
    if still.any():
        # The codec's packets (kind byte included); the container adds each record's header and CRC.
        result["still_frames"] = int(still.sum())
        result["packet_bytes_per_still_frame"] = float(packet_bytes[still].mean())
        result["packet_bytes_per_other_predicted_frame"] = float(packet_bytes[predicted & ~still].mean())
    with np.load(decoded_path) as archive:
        decoded = np.asarray(archive["positions"], dtype=np.float32)
    if decoded.shape != positions.shape:
        raise RuntimeError(f"decoded shape {decoded.shape} differs from the original {positions.shape}")
    result.update(quality(positions, decoded, row["me"]))
    return result


def run_aoctree_files(codec, row, scratch, name):
    """Encodes and decodes row["path"] with the CLI (one thread, then all), times both, counts the
    matrices; returns the result so far, the one-thread encoder statistics and the decoded .npz."""
    frames, vertices = row["frames"], row["vertices"]
    source = row["path"]
    stem = os.path.join(scratch, f"{row['folder']}_me{row['me_percent']:g}" + ("" if name == "aoctree" else "_" + name))
    container, decoded_path = stem + ".aoc", stem + ".decoded.npz"
    result = {"codec": name, "arguments": codec.extra}
    for threads in [1] if codec.threads == 1 else [1, codec.threads]:
        tag = "1t" if threads == 1 else "all"
        encode_stats, decode_stats = f"{stem}.encode.{tag}.json", f"{stem}.decode.{tag}.json"
        codec.run(["encode", source, container, "--max-error", repr(row["me"]), "--frames",
                                str(frames), "--force", "--repeat", str(codec.repeat), "--stats-json", encode_stats]
                               + codec.extra, threads)
        codec.run(["decode", container, decoded_path, "--force", "--repeat", str(codec.repeat),
                                "--stats-json", decode_stats], threads)
        encode, decode = read_stats(encode_stats), read_stats(decode_stats)
        for kind, stats in (("encode", encode), ("decode", decode)):
            seconds = [float(t) for t in stats[f"{kind}_seconds"]]
            result[f"{kind}_seconds_{tag}"] = seconds
            result[f"{kind}_mvfs_{tag}"] = mvfs(frames, vertices, statistics.median(seconds))
            result[f"{kind}_peak_rss_mib_{tag}"] = stats["peak_rss_kib"] / 1024.0
        if threads == 1:
            result["encoder_statistics"] = {key: value for key, value in encode.items() if key != "per_frame"}
            encode_1t = encode
    result["threads_all"] = codec.threads
    result["peak_rss_mib"] = max(result["encode_peak_rss_mib_1t"], result["decode_peak_rss_mib_1t"])
    peak_all = max(value for key, value in result.items() if key.endswith(("_peak_rss_mib_1t", "_peak_rss_mib_all")))
    result["peak_bytes_per_vertex"] = peak_all * 2 ** 20 / vertices
    size = os.path.getsize(container)
    result.update({"bytes": size, "ratio": frames * vertices * 12 / size, "bpvf": 8 * size / (frames * vertices)})
    info = codec.info(container)
    result["info"] = info
    if info.get("frames") != frames or info.get("vertices") != vertices:
        raise RuntimeError(f"aoctree info reports {info.get('frames')} x {info.get('vertices')}, "
                           f"expected {frames} x {vertices}")
    # `info` counts the matrices while decoding the file; the encoder's own count must agree.
    if info.get("matrices") != encode.get("matrices"):
        raise RuntimeError(f"aoctree info counts {info.get('matrices')} matrices in the file, the encoder "
                           f"reported {encode.get('matrices')}")
    result["matrices"] = info["matrices"]
    return result, encode_1t, decoded_path


# --- Scale: the generated torus rows (1M and 4M vertices) and the 10M x 20 run (--huge).

LARGE_ROWS = ["torus_1m", "torus_4m"]
HUGE_ROW = "torus_10m"
LARGE_ME_PERCENT = 1
LARGE_PEERS = ["sz3", "zfp"]


def torus_row(name, scale, scratch):
    """A generated torus row (written afresh); scale < 1 shrinks it, to try the harness quickly."""
    nu, nv, frames = large_meshes.TORUS_ROWS[name]
    nu, nv = (max(8, round(n * math.sqrt(scale))) for n in (nu, nv))
    path = os.path.join(scratch, "generated", name + ".npz")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    large_meshes.write_torus_npz(path, nu, nv, frames)
    return {"folder": name, "label": f"{name} (generated)", "path": path, "frames": frames, "vertices": nu * nv,
            "me_percent": LARGE_ME_PERCENT, "me": LARGE_ME_PERCENT / 100.0, "results": [], "paper": None,
            "torus": [nu, nv]}


def run_large_aoctree(codec, row, scratch):
    """The CLI on a torus row, checked frame by frame against the regenerated original frames."""
    result, _, decoded_path = run_aoctree_files(codec, row, scratch, "aoctree")
    nu, nv = row["torus"]
    originals = (large_meshes.torus_frame(nu, nv, frame) for frame in range(row["frames"]))
    result.update(large_meshes.streamed_quality(originals, large_meshes.npz_frames(decoded_path), row["me"]))
    if result["frames_checked"] != row["frames"]:
        raise RuntimeError(f"{decoded_path} holds {result['frames_checked']} frames, expected {row['frames']}")
    result.update({"held": result["max_error_over_cube"] <= row["me"] * (1 + GUARANTEE_TOLERANCE),
                   "bit_exact": False, "psnr_paper_form": None, "psnr_diag": None})
    os.remove(decoded_path)
    return result


def run_pvpython_roundtrip(codec, pvpython, plugin, row, container, scratch):
    """pvpython_roundtrip.py on an .aoc: every frame decoded through the plugin's reader, then
    encoded again through its encoder; its peak RSS per vertex, its output checked by `aoctree info`."""
    target = os.path.join(scratch, row["folder"] + ".pvpython.aoc")
    command = [pvpython, os.path.join(HERE, "pvpython_roundtrip.py"), plugin, container, target, repr(row["me"])]
    completed = subprocess.run(["/bin/sh", "-c", '"$0" "$@"; exit $?'] + command, capture_output=True, text=True)
    if completed.returncode != 0:
        last_line = (completed.stderr.strip().splitlines() or ["(no output)"])[-1]
        raise RuntimeError(f"{shlex.join(command)} exited {completed.returncode}: {last_line}")
    result = json.loads(completed.stdout.strip().splitlines()[-1])
    if (result["frames"], result["vertices"]) != (row["frames"], row["vertices"]):
        raise RuntimeError(f"pvpython decoded {result['frames']} x {result['vertices']}, "
                           f"expected {row['frames']} x {row['vertices']}")
    info = codec.info(target)
    if (info.get("frames"), info.get("vertices")) != (row["frames"], row["vertices"]):
        raise RuntimeError(f"aoctree info reports {info.get('frames')} x {info.get('vertices')} in {target}")
    result.update({"codec": "aoctree_pvpython", "bytes": os.path.getsize(target),
                   "peak_bytes_per_vertex": result["peak_rss_kib"] * 1024 / row["vertices"]})
    return result


def large_rows(arguments, codec, availability, requested):
    """The torus rows asked for: aoctree (and pvpython on the --huge one) and the large-row peers."""
    names = [name for name in LARGE_ROWS if not arguments.quick and
             (arguments.datasets is None or name in arguments.datasets.split(","))]
    if arguments.huge or (arguments.datasets and HUGE_ROW in arguments.datasets.split(",")):
        names.append(HUGE_ROW)
    rows = []
    for name in names:
        row = torus_row(name, arguments.large_scale, arguments.scratch)
        print(f"== {row['label']} ({row['frames']} frames x {row['vertices']} vertices) ME {LARGE_ME_PERCENT}%",
              flush=True)
        huge = name == HUGE_ROW
        if codec:
            # One run on one thread: the huge row is there for its peak memory, not a median.
            row_codec = Aoctree(codec.executable, codec.extra, 1, 1) if huge else codec
            try:
                result = run_large_aoctree(row_codec, row, arguments.scratch)
                bandwidth.decode_fraction_of_copy(result, row["frames"] * row["vertices"] * 12,
                                                  bandwidth.copy_seconds(row["frames"] * row["vertices"] * 12))
            except Exception as error:
                result = {"codec": "aoctree", "error": f"{type(error).__name__}: {error}"}
            row["results"].append(result)
            print("   aoctree:", short(result), flush=True)
            if huge and "error" not in result:
                try:
                    pvpython = run_pvpython_roundtrip(codec, arguments.pvpython, arguments.plugin, row,
                                                      os.path.join(arguments.scratch, f"{name}_me{LARGE_ME_PERCENT:g}.aoc"),
                                                      arguments.scratch)
                except Exception as error:
                    pvpython = {"codec": "aoctree_pvpython", "error": f"{type(error).__name__}: {error}"}
                row["pvpython"] = pvpython
                print("   pvpython:", json.dumps(pvpython), flush=True)
        for peer in [] if huge else [p for p in LARGE_PEERS if p in requested]:
            result = ({"codec": peer, "error": "missing: " + availability[peer]["reason"]}
                      if not availability[peer]["ok"] else
                      run_peer({"peer": peer, "path": row["path"], "frames": row["frames"], "me": row["me"],
                                "repeat": arguments.repeat, "tuning_steps": arguments.tuning_steps,
                                "scratch": arguments.scratch}, arguments.peer_timeout))
            row["results"].append(result)
            print(f"   {peer}:", short(result), flush=True)
        row["summary"] = summarize(row)
        os.remove(row["path"])
        rows.append(row)
    return rows


# --- Reporting.

def machine_description():
    model = platform.processor() or "unknown"
    with contextlib.suppress(OSError):
        with open("/proc/cpuinfo") as handle:
            for line in handle:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    memory = None
    with contextlib.suppress(OSError, ValueError):
        with open("/proc/meminfo") as handle:
            memory = int(handle.readline().split()[1]) / 2 ** 20
    return {"cpu": model, "logical_cores": os.cpu_count(),
            "usable_cores": len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count(),
            "memory_gib": round(memory, 1) if memory else None, "os": platform.platform(),
            "python": platform.python_version(), "numpy": np.__version__,
            "load_average_at_start": list(os.getloadavg())}


def finite_json(value):
    """Strict JSON: infinities (a lossless PSNR) become the string "inf", numpy scalars plain numbers."""
    if isinstance(value, dict):
        return {key: finite_json(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_json(item) for item in value]
    if isinstance(value, (np.floating, float)):
        return float(value) if math.isfinite(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, (np.integer, np.bool_)):
        return value.item()
    return value


def fmt(value, digits=2):
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return "yes" if value else "**NO**"
    if isinstance(value, float):
        if math.isinf(value):
            return "inf"
        return f"{value:.{digits}f}"
    return str(value)


def speed_cell(result, kind):
    single = result.get(f"{kind}_mvfs_1t")
    every = result.get(f"{kind}_mvfs_all")
    if single is None:
        return "n/a"
    return f"{single:.2f} / {every:.2f}" if every is not None else f"{single:.2f} / -"


def copy_fraction_cell(result):
    single = result.get("decode_fraction_of_copy_1t")
    every = result.get("decode_fraction_of_copy_all")
    if single is None:
        return ""
    return f"{single:.3f} / {every:.3f}" if every is not None else f"{single:.3f} / -"


def markdown(report):
    machine = report["machine"]
    lines = ["# Affine-Octree benchmark", "",
             f"Machine: {machine['cpu']}, {machine['logical_cores']} logical cores "
             f"({machine['usable_cores']} usable), {machine['memory_gib']} GiB, {machine['os']}; "
             f"load average at start {machine['load_average_at_start'][0]:.2f} (other processes on the machine "
             f"slow the timings). "
             f"Run {report['started']}, {report['wall_seconds']:.0f} s.", "",
             f"aoctree: `{report['aoctree']['executable']}` {report['aoctree']['arguments'] or ''}; "
             f"{report['aoctree']['threads_note']}", ""]
    if report.get("peer_processes_at_once", 1) > 1:
        lines += [f"Quick run: the peers ran {report['peer_processes_at_once']} at a time (one per core), so "
                  "their throughput figures are indicative only; a full run times each peer alone.", ""]
    reused = sorted({r["reused_from"] for row in report["rows"] for r in row["results"] if "reused_from" in r})
    if reused:
        lines += ["Peer results marked *(earlier run)* were taken from " + "; ".join(reused) + " (`--reuse-peers`): "
                  "the peers are deterministic, so their ratios and errors are what a new run gives; their "
                  "timings are that run's.", ""]
    lines.append("Peers: " + "; ".join(
        f"{PEER_LABELS[p]} ({a['module']} {a.get('version', '')})" if a["ok"] else
        f"{PEER_LABELS[p]} MISSING ({a['reason']})" for p, a in report["peers"].items()))
    lines += ["",
              "| sequence | F x V | ME | codec | ratio | paper ratio | bpvf | bytes | matrices | max err / cube | "
              "held | KG % | paper KG | PSNR(paper) dB | PSNR(diag) dB | enc MVF/s 1T / all | "
              "dec MVF/s 1T / all | dec / copy 1T / all | peak MiB | peak B/vertex |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in report["rows"]:
        paper = PAPER.get(row["folder"], {}).get(row["me_percent"], {})
        for result in row["results"]:
            label = PEER_LABELS[result["codec"]] + (" *(earlier run)*" if "reused_from" in result else "")
            prefix = f"| {row['label']} | {row['frames']} x {row['vertices']} | {me_label(row['me_percent'])} | {label} |"
            if "error" in result:
                lines.append(prefix + f" failed: {result['error'].replace('|', '/')} |" + " |" * 15)
                continue
            mine = result["codec"].startswith("aoctree")
            lines.append(prefix + " " + " | ".join([
                fmt(result["ratio"]), fmt(paper.get("ratio")) if mine else "",
                fmt(result["bpvf"], 3), str(result["bytes"]), fmt(result.get("matrices")) if mine else "",
                f"{100 * result['max_error_over_cube']:.3f}%", fmt(result["held"]), fmt(result["kg"], 3),
                fmt(paper.get("kg")) if mine else "", fmt(result["psnr_paper_form"]), fmt(result["psnr_diag"]),
                speed_cell(result, "encode"), speed_cell(result, "decode"), copy_fraction_cell(result),
                fmt(result.get("peak_rss_mib"), 1), fmt(result.get("peak_bytes_per_vertex"), 0)]) + " |")
        summary = row.get("summary")
        if summary:
            lines.append(f"| {row['label']} | | {me_label(row['me_percent'])} | *aoctree vs best peer* | "
                         f"{summary} |" + " |" * 15)
        mine = next((r for r in row["results"] if r["codec"] == "aoctree" and "still_frames" in r), None)
        if mine:
            lines.append(f"| {row['label']} | | {row['me_percent']:g}% | *aoctree still frames* | "
                         f"{still_summary(mine)} |" + " |" * 15)
        if "pvpython" in row:
            lines.append(f"| {row['label']} | | {me_label(row['me_percent'])} | *pvpython round trip* | "
                         f"{pvpython_summary(row['pvpython'])} |" + " |" * 15)
    lines += ["", "Notes:",
              "- ratio = F x V x 12 / bytes (raw float32 positions); bytes = the whole .aoc file for aoctree. "
              "Positions-only peers also pay for the connectivity (faces through zstd-19); Draco codes the "
              "faces in every frame.",
              "- max err / cube: the largest vertex distance of frame f over the longest box edge of decoded "
              "frame f-1 (frame 0: its own), checked on the decoded data; held = within ME (lossless rows: "
              "every float32 bit for bit).",
              "- Lossless rows (ME 0, `--max-error 0`) run the lossless peers only (zstd-19, fpzip at "
              "precision 0); fpzip runs on lossless rows only.",
              "- Peers at the same bound: each peer's parameter is tuned (bisection) to the largest value "
              "that still holds the bound on its decoded output. SZ3, ZFP and quant+delta take one bound for "
              "the whole sequence, so the smallest frame cube limits them; Draco is tuned per frame.",
              "- SZ3, ZFP and quant+delta see the positions as a [3V, F] array (time fastest). Draco/frame "
              "ordered runs with preserve_order (Draco's order-preserving path, far larger). Draco/frame + "
              "permutation is Draco's best fair mode: its own vertex order, with the permutation back to "
              "the original order sent once per distinct welding pattern (frames whose coincident "
              "vertices are the same share it), zstd-19 compressed, and counted in its bytes "
              "(draco_fair.py).",
              "- ParaView XML: the sequence as a .pvd of one .vtp per frame from vtkXMLPolyDataWriter "
              "(appended raw binary, its default compression level, every array kept), read back with "
              "vtkXMLPolyDataReader; lossless, run once per sequence; its enc / dec figures are the write "
              "and read of every file (paraview_xml.py).",
              "- aoctree paper mode: `--mode paper` on the rows that have the paper's figures; its paper "
              "ratio column is the table's, ratio_over_paper in latest.json their quotient.",
              "- dec / copy: a plain numpy copy (one thread) of the decoded bytes (F x V x 12) over the "
              "decode time: the fraction of this machine's memory bandwidth the decoder reaches.",
              "- peak B/vertex: aoctree's peak RSS (the largest of encode and decode, every thread count) "
              "over the vertex count.",
              "- torus_1m / torus_4m (generated): a deforming torus of 1M vertices x 30 frames and 4M x 10 "
              "(large_meshes.py), ME 1%, checked frame by frame; peers SZ3 and ZFP only. torus_10m (`--huge`): "
              "10M x 20, aoctree through the CLI (one run each on one thread, not a median) and pvpython.",
              "- Throughput: million vertex-frames per second, median of the repeats, in-process (aoctree: "
              "the CLI's own timing of the codec calls, excluding file reading and writing; peers: the "
              "compress and decompress calls, decompress including the reshape back to [F,V,3]). Peers run "
              "single-threaded; zstd-19 lossless is measured once per sequence (its output does not depend "
              "on ME).",
              "- matrices: counted by `aoctree info` while decoding the file (paper mode: leaf affine "
              "matrices; predictive mode: clusters whose motion is updated), checked equal to the "
              "encoder's own count.",
              "- peak MiB: aoctree, the CLI's own peak RSS from --stats-json (encode or decode, the larger, 1 "
              "thread); "
              "peers, the peak RSS of a fresh Python process (interpreter, numpy, the input) during the "
              "timed compress and decompress runs, after the tuning.",
              "- KG = 100 ||A - A'||_F / ||A - E(A)||_F, E(A) the per-frame centroid.",
              "- aoctree still frames (sequences with frames that repeat the one before bit for bit): the mean "
              "packet bytes of those frames (keyframes aside) and of the other predicted frames, from the "
              "encoder's statistics "
              "(the packets' kind byte included; the container adds each record's descriptor and checksum).",
              f"- {PSNR_NOTE}", f"- {PAPER_NOTE}"]
    return "\n".join(lines) + "\n"


def plot(report, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    folders = []
    for row in report["rows"]:
        if row["folder"] not in folders:
            folders.append(row["folder"])
    figure, axes = plt.subplots(2, len(folders), figsize=(4.6 * len(folders), 8.5), squeeze=False)
    markers = {"aoctree": "o", "sz3": "s", "zfp": "^", "zstd19": "x", "qdelta_zstd19": "D", "draco": "v",
               "draco_fair": "<", "fpzip": "P", "vtp_zlib": "1", "vtp_lz4": "2", "vtp_lzma": "3", "aoctree_paper": "h"}
    for column, folder in enumerate(folders):
        rows = [r for r in report["rows"] if r["folder"] == folder]
        # Over decades of ME (the sweep) the ME axis is logarithmic; lossless rows (ME 0) cannot sit
        # on it and are drawn as dotted horizontal lines instead.
        log_me = min((r["me_percent"] for r in rows if r["me_percent"] > 0), default=1) < 0.1
        for index, codec in enumerate(["aoctree", "aoctree_paper"] + PEERS):
            color = f"C{index}"
            results = [(r["me_percent"], res) for r in rows for res in r["results"]
                       if res["codec"] == codec and "error" not in res]
            points = sorted((me, res["kg"], res["ratio"]) for me, res in results if me > 0)
            lossless = [res["ratio"] for me, res in results if me == 0]
            if points:
                me, kg, ratio = zip(*points)
                axes[0][column].plot(kg, ratio, marker=markers[codec], color=color, label=PEER_LABELS[codec])
                axes[1][column].plot(me, ratio, marker=markers[codec], color=color, label=PEER_LABELS[codec])
            for value in lossless:
                axes[1][column].axhline(value, linestyle=":", color=color, label=f"{PEER_LABELS[codec]} (lossless)")
        paper = PAPER.get(folder, {})
        paper_me = sorted(m for m in paper if any(r["me_percent"] == m for r in rows))
        if paper_me:
            axes[1][column].plot(paper_me, [paper[m]["ratio"] for m in paper_me], "k*", markersize=13,
                                 linestyle="none", label="paper (Tables II-IV)")
            with_kg = [m for m in paper_me if "kg" in paper[m]]
            if with_kg:
                axes[0][column].plot([paper[m]["kg"] for m in with_kg], [paper[m]["ratio"] for m in with_kg],
                                     "k*", markersize=13, linestyle="none", label="paper")
        label = rows[0]["label"]
        axes[0][column].set(title=f"{label}: ratio vs KG error", xlabel="KG error (%)", ylabel="ratio",
                            yscale="log")
        axes[1][column].set(title=f"{label}: ratio vs ME" + ("" if paper_me else " (no paper figures)"),
                            xlabel="ME (% of root cube)", ylabel="ratio", yscale="log",
                            xscale="log" if log_me else "linear")
        for axis in (axes[0][column], axes[1][column]):
            axis.grid(True, which="both", alpha=0.3)
            axis.legend(fontsize=7)
    figure.suptitle("Affine-Octree vs peers at the same error bound\n(the paper's KG errors are not "
                    "available: its points are on the ratio-vs-ME panels)", fontsize=10)
    figure.tight_layout()
    figure.savefig(path, dpi=80)
    plt.close(figure)


def summarize(row):
    mine = next((r for r in row["results"] if r["codec"] == "aoctree" and "error" not in r), None)
    peers = [r for r in row["results"] if not r["codec"].startswith("aoctree") and "error" not in r and r["held"]]
    if not mine or not peers:
        return None
    best = max(peers, key=lambda r: r["ratio"])
    row["best_peer"] = {"codec": best["codec"], "ratio": best["ratio"]}
    return f"{mine['ratio'] / best['ratio']:.2f}x the best peer ({PEER_LABELS[best['codec']]}, {best['ratio']:.2f})"


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="Chicken at ME 1%% with all peers only")
    parser.add_argument("--ranks", action="store_true", help="only the MPI rank-scaling rows (ranks.py: a "
                        "2.1M-point partitioned mesh encoded and decoded on 1 and 2 ranks)")
    parser.add_argument("--datasets", help="comma-separated folders or short names (chicken, cow, dance, "
                        "horse_gallop, horse_collapse, elephant_gallop, sheet: the generated struck_sheet)")
    parser.add_argument("--me", help="comma-separated ME values in percent, kept where a sequence lists them "
                        "(or all given values for a sequence with --any-me)")
    parser.add_argument("--any-me", action="store_true", help="run the --me values on every sequence")
    parser.add_argument("--sweep", action="store_true", help="the bound sweep on every selected sequence: ME "
                        + ", ".join(me_label(m) for m in SWEEP_ME_PERCENT).replace("%", "%%"))
    parser.add_argument("--with-sweep", action="store_true", help="each sequence's own rows and the bound sweep "
                        "in one report (the README's two tables)")
    parser.add_argument("--reuse-peers", action="append", default=[], metavar="REPORT.json",
                        help="take a peer's result from an earlier report (latest.json) where it has the same "
                        "sequence, frame count and ME, instead of running the peer again; the peers are "
                        "deterministic, so their ratios and errors are the same, and their timings are those of "
                        "that run (repeatable; the first report that has the row wins)")
    parser.add_argument("--aoctree", default=os.path.join(PROJECT_ROOT, "build", "bin", "aoctree"),
                        help="the aoctree executable (default: build/bin/aoctree)")
    parser.add_argument("--codec-args", default="", help="extra arguments for `aoctree encode`, e.g. '--mode paper'")
    parser.add_argument("--peers", help="comma-separated peers to run, or 'none' (default: all; with --quick "
                        "all but " + ", ".join(QUICK_SKIPPED_PEERS) + ")")
    parser.add_argument("--no-aoctree", action="store_true", help="peers only")
    parser.add_argument("--repeat", type=int, default=3, help="timed repeats (median), at least 3")
    parser.add_argument("--threads", type=int, default=os.cpu_count(), help="'all threads' count for aoctree")
    parser.add_argument("--tuning-steps", type=int, default=7, help="bisection steps when tuning a peer")
    parser.add_argument("--peer-timeout", type=float, default=1800, help="seconds allowed per peer and row")
    parser.add_argument("--scratch", default=os.path.join(PROJECT_ROOT, "build", "bench-scratch"),
                        help="folder for .aoc and decoded files (outside the sources)")
    parser.add_argument("--output", default=os.path.join(HERE, "results"), help="folder for latest.{md,json}, rd.png")
    parser.add_argument("--no-paper-mode", action="store_true",
                        help="skip the paper-mode aoctree runs on the rows that have the paper's figures")
    parser.add_argument("--huge", action="store_true", help="also the 10M-vertex x 20-frame torus through the CLI "
                        "and pvpython (peak memory reported; several minutes, about 6 GB of scratch)")
    parser.add_argument("--large-scale", type=float, default=1.0,
                        help="vertex count factor for the generated torus rows (below 1 to try the harness quickly)")
    parser.add_argument("--pvpython", default="pvpython", help="pvpython for the --huge run")
    parser.add_argument("--plugin", default=os.path.join(PROJECT_ROOT, "build", "lib", "paraview-5.11", "plugins",
                                                         "AffineOctree", "AffineOctree.so"),
                        help="the plugin pvpython loads for the --huge run")
    parser.add_argument("--no-generate", action="store_true",
                        help="skip the simulation rows whose sequence is solved rather than shared (the large "
                        "beam: about 10 minutes, once; kept under --scratch)")
    parser.add_argument("--fields", choices=["yes", "no", "only"], default="yes",
                        help="the simulation rows (point/cell/field arrays against SZ3, ZFP, fpzip; "
                        "field_benchmark.py): with the others (default; --quick: one bound on the first "
                        f"{field_benchmark.QUICK_FRAMES} frames), not at all, or alone")
    arguments = parser.parse_args()
    if arguments.repeat < 3:
        parser.error("--repeat must be at least 3 (the figures are medians of at least 3 runs)")
    return arguments


def select_rows(arguments):
    if arguments.fields == "only":
        return []
    if arguments.quick:
        chosen = [(DATASETS[0], [1])]
    else:
        wanted = None
        if arguments.datasets:
            wanted = {ALIASES.get(name.strip().lower(), name.strip().lower()) for name in arguments.datasets.split(",")}
            unknown = wanted - {d[0] for d in DATASETS} - set(LARGE_ROWS) - {HUGE_ROW}
            if unknown:
                sys.exit(f"unknown dataset(s): {', '.join(sorted(unknown))}")
        mes = [float(v) for v in arguments.me.split(",")] if arguments.me else None
        chosen = []
        for dataset in DATASETS:
            if wanted is not None and dataset[0] not in wanted:
                continue
            if arguments.with_sweep and mes is None:
                values = dataset[3] + [m for m in SWEEP_ME_PERCENT if m not in dataset[3]]
            elif arguments.sweep:
                values = SWEEP_ME_PERCENT
            else:
                values = dataset[3] if mes is None else (mes if arguments.any_me else [m for m in dataset[3] if m in mes])
            if values:
                chosen.append((dataset, values))
    return chosen


def main():
    arguments = parse_arguments()
    if arguments.ranks:
        sys.exit(subprocess.call([sys.executable, os.path.join(HERE, "ranks.py"), "--output", arguments.output]))
    started = time.strftime("%Y-%m-%d %H:%M:%S %Z")
    wall_start = time.perf_counter()
    data = shared_data_dir()
    if not os.path.isdir(data):
        sys.exit(f"shared data folder not found: {data} (set AOC_SHARED_DATA)")
    os.makedirs(arguments.scratch, exist_ok=True)
    os.makedirs(arguments.output, exist_ok=True)
    availability = peer_availability()
    if arguments.peers is None:
        requested = [p for p in PEERS if not (arguments.quick and p in QUICK_SKIPPED_PEERS)]
    else:
        requested = [] if arguments.peers == "none" else [p.strip() for p in arguments.peers.split(",")]
    for peer in requested:
        if peer not in PEERS:
            sys.exit(f"unknown peer {peer}; known: {', '.join(PEERS)}")

    codec = None
    aoctree_note = "not run (--no-aoctree)"
    if not arguments.no_aoctree:
        if not (os.path.isfile(arguments.aoctree) and os.access(arguments.aoctree, os.X_OK)):
            sys.exit(f"aoctree executable not found: {arguments.aoctree} (build it, or pass --aoctree)")
        codec = Aoctree(arguments.aoctree, shlex.split(arguments.codec_args), arguments.repeat, arguments.threads)
        aoctree_note = codec.threads_note(arguments.threads)
    paper_codec = None
    if codec and not arguments.no_paper_mode:
        paper_codec = Aoctree(arguments.aoctree, shlex.split(arguments.codec_args) + ["--mode", "paper"],
                              arguments.repeat, arguments.threads)

    report = {"started": started, "machine": machine_description(), "peers": availability,
              "aoctree": {"executable": arguments.aoctree, "arguments": arguments.codec_args,
                          "threads_note": aoctree_note},
              "notes": {"psnr": PSNR_NOTE, "paper": PAPER_NOTE}, "rows": []}
    lossless_results = {}  # a lossless peer gives the same output at every ME: run once per sequence
    earlier_peers = earlier_peer_results(arguments.reuse_peers)
    peer_workers = min(2, os.cpu_count() or 1) if arguments.quick else 1
    report["peer_processes_at_once"] = peer_workers
    for (folder, label, frames, _), mes in select_rows(arguments):
        path = sequence_path(folder, arguments.scratch)
        positions, _ = load_sequence(path, frames)
        for me_percent in mes:
            row = {"folder": folder, "label": label, "path": path,
                   "frames": positions.shape[0], "vertices": positions.shape[1],
                   "me_percent": me_percent, "me": me_percent / 100.0, "results": [],
                   "paper": PAPER.get(folder, {}).get(me_percent)}
            print(f"== {label} ({row['frames']} frames) ME {me_label(me_percent)}", flush=True)
            row_peers = [p for p in requested if (p in LOSSLESS_PEERS if me_percent == 0 else p not in LOSSLESS_ONLY_PEERS)]
            if codec:
                try:
                    result = run_aoctree(codec, row, positions, arguments.scratch)
                except Exception as error:
                    result = {"codec": "aoctree", "error": f"{type(error).__name__}: {error}"}
                row["results"].append(result)
                print("   aoctree:", short(result), flush=True)
                if paper_codec and row["paper"]:
                    row["results"].append(paper_mode_result(paper_codec, row, positions, arguments.scratch))
                    print("   aoctree paper mode:", short(row["results"][-1]), flush=True)
                add_decode_fraction_of_copy(row)

            def peer_result(peer):
                if not availability[peer]["ok"]:
                    return {"codec": peer, "error": "missing: " + availability[peer]["reason"]}
                earlier = earlier_peers.get((folder, row["frames"], me_percent, peer))
                if earlier is not None:
                    return earlier
                if peer in LOSSLESS_PEERS and (folder, peer) in lossless_results:
                    result = dict(lossless_results[(folder, peer)], reused_from_first_me_of_sequence=True)
                    result["held"] = (result["bit_exact"] if row["me"] == 0 else
                                      result["max_error_over_cube"] <= row["me"] * (1 + GUARANTEE_TOLERANCE))
                    return result
                return run_peer({"peer": peer, "path": path, "frames": row["frames"], "me": row["me"],
                                 "repeat": arguments.repeat, "tuning_steps": arguments.tuning_steps,
                                 "scratch": arguments.scratch},
                                arguments.peer_timeout)

            # A full run times each peer alone; --quick runs them side by side, one per core, to
            # stay within a minute (its peer timings are then indicative only, as the table says).
            with concurrent.futures.ThreadPoolExecutor(max_workers=peer_workers) as pool:
                for peer, result in zip(row_peers, pool.map(peer_result, row_peers)):
                    if peer in LOSSLESS_PEERS and "error" not in result:
                        lossless_results.setdefault((folder, peer), result)
                    row["results"].append(result)
                    print(f"   {peer}:", short(result), flush=True)
            row["summary"] = summarize(row)
            report["rows"].append(row)
    if arguments.fields != "only":
        report["rows"] += large_rows(arguments, codec, availability, requested)
    if codec and arguments.fields != "no":
        report["field_rows"] = field_benchmark.run_field_rows(
            arguments.aoctree, data, arguments.scratch, arguments.quick, arguments.repeat, availability,
            generate=not arguments.no_generate)
    report["wall_seconds"] = time.perf_counter() - wall_start

    table = markdown(report)
    if report.get("field_rows"):
        table += "\n" + field_benchmark.field_markdown(report["field_rows"])
    with open(os.path.join(arguments.output, "latest.md"), "w") as handle:
        handle.write(table)
    with open(os.path.join(arguments.output, "latest.json"), "w") as handle:
        json.dump(finite_json(report), handle, indent=1)
    if report["rows"]:  # --fields only has no mesh rows to plot
        plot(report, os.path.join(arguments.output, "rd.png"))
    print()
    print(table)
    print(f"written: {arguments.output}/latest.md, latest.json" + (", rd.png" if report["rows"] else ""))
    broken = [f"{r['label']} {me_label(r['me_percent'])} {res['codec']}" for r in report["rows"] for res in r["results"]
              if res["codec"].startswith("aoctree") and ("error" in res or not res["held"])]
    broken += [f"{r['label']} REL {r.get('field_error')}" for r in report.get("field_rows", [])
               if "error" in r or any(a["aoctree_max_error_over_bound"] > 1 for a in r.get("arrays", []))]
    if broken:
        print("aoctree failed or broke the guarantee on: " + "; ".join(broken))
        return 1
    return 0


def earlier_peer_results(report_paths):
    """(folder, frames, ME %, peer) -> that peer's result in the first of the earlier reports that has it
    (named by the run that measured it: a result that report had reused keeps its own origin)."""
    found = {}
    for path in report_paths:
        with open(path) as handle:
            report = json.load(handle)
        origin = f"{path} ({report.get('started', 'unknown time')})"
        for row in report.get("rows", []):
            for result in row["results"]:
                key = (row["folder"], row["frames"], row["me_percent"], result["codec"])
                if result["codec"] in PEERS and "error" not in result and key not in found:
                    found[key] = dict(result, reused_from=result.get("reused_from", origin))
    return found


def paper_mode_result(paper_codec, row, positions, scratch):
    """aoctree --mode paper on a row of the paper's Tables II-IV, with its ratio over the table's."""
    try:
        result = run_aoctree(paper_codec, row, positions, scratch, name="aoctree_paper")
    except Exception as error:
        return {"codec": "aoctree_paper", "error": f"{type(error).__name__}: {error}"}
    result["ratio_over_paper"] = result["ratio"] / row["paper"]["ratio"]
    return result


def add_decode_fraction_of_copy(row):
    """Each aoctree result's decode time as a fraction of a plain copy of the decoded bytes."""
    byte_count = row["frames"] * row["vertices"] * 12
    seconds_of_copy = bandwidth.copy_seconds(byte_count)
    for result in row["results"]:
        if result["codec"].startswith("aoctree") and "error" not in result:
            bandwidth.decode_fraction_of_copy(result, byte_count, seconds_of_copy)


def pvpython_summary(result):
    if "error" in result:
        return "failed: " + result["error"].replace("|", "/")
    return (f"decoded every frame through the plugin's reader in {result['decode_seconds']:.1f} s, encoded "
            f"again in {result['encode_seconds']:.1f} s ({result['bytes']} bytes); peak RSS "
            f"{result['peak_rss_kib'] / 1024:.0f} MiB = {result['peak_bytes_per_vertex']:.0f} bytes per vertex")


def still_summary(result):
    return (f"{result['still_frames']} frames repeat the one before: {result['packet_bytes_per_still_frame']:.2f} "
            f"packet bytes per still frame (other predicted frames: "
            f"{result['packet_bytes_per_other_predicted_frame']:.1f})")


def short(result):
    if "error" in result:
        return "FAILED " + result["error"]
    still = f"; {still_summary(result)}" if "still_frames" in result else ""
    return (f"ratio {result['ratio']:.2f} KG {result['kg']:.3f}% max/cube {100 * result['max_error_over_cube']:.3f}% "
            f"held {result['held']} enc {fmt(result.get('encode_mvfs_1t'))} dec {fmt(result.get('decode_mvfs_1t'))} MVF/s"
            + still)


if __name__ == "__main__":
    sys.exit(main())
