"""The simulation rows of the benchmark (issue 11): point, cell and field arrays beside the points.

For each simulation sequence and relative bound REL (1e-2 ... 1e-5), aoctree encodes the whole
sequence with --field-error REL (and the points at ME = REL), and every float array is also given
to the peers a scientist uses for fields today, at the same absolute bound per component:
REL x the range of that component over the whole sequence.

- SZ3 (pysz), absolute-error mode, each component alone as [F, N] (time slowest) or [N, F] (time
  fastest), or all components together as [F, N, C] or [C, N, F] under the smallest component
  bound: the smallest passing file is the one reported, with its layout.
- ZFP (zfpy), fixed-accuracy mode, the same layouts, tolerance lowered until every value holds.
- fpzip (lossless), the array as one [F, N, C] array.

aoctree's bound is tighter than the peers': the range of the frames coded so far (frame 0 up to
the current one), not of the whole sequence. Every figure is measured here: bytes from `aoctree
info` and the peers' blobs, errors from the decoded values against the original.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import time

import numpy as np

FIELD_BOUNDS = [1e-2, 1e-3, 1e-4, 1e-5]
QUICK_BOUNDS = [1e-3]
QUICK_FRAMES = 60
PROJECT_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# (name, label, how to get it, in --quick): a shared sequence, one of the repository's Data/, or
# the arguments of a repository script that writes it (to the path given last; solving the large
# beam takes minutes, so it is made once under the scratch folder, and skipped with --no-generate).
FIELD_SEQUENCES = [
    ("skfem_plate_impact", "skfem_plate_impact (scikit-fem plate impact, surface)", "shared", True),
    ("beam_strike", "beam_strike small (Data/, tetrahedra)", "repo:Data/beam_strike.npz", True),
    ("beam_strike_large", "beam_strike large (scikit-fem beam, tetrahedra)",
     [os.path.join(PROJECT_ROOT, "Scripts", "generate-simulation.py"), "--size", "large"], False),
]
ZFP_TOLERANCE_STEPS = 6


def sequence_file(name, origin, shared_data, scratch):
    """The .npz of a row. A generated one is made once per scratch folder (the generator is
    deterministic, and solving takes minutes) and kept beside the script's arguments."""
    if origin == "shared":
        return os.path.join(shared_data, name, name + ".npz")
    if isinstance(origin, str) and origin.startswith("repo:"):
        return os.path.join(PROJECT_ROOT, origin[len("repo:"):])
    path = os.path.join(scratch, "generated", name + ".npz")
    made_with = path + ".arguments"
    os.makedirs(os.path.dirname(path), exist_ok=True)
    if os.path.exists(path) and os.path.exists(made_with):
        with open(made_with) as handle:
            if handle.read() == " ".join(origin):
                return path
    subprocess.run([sys.executable] + origin + [path], check=True, capture_output=True, text=True)
    with open(made_with, "w") as handle:
        handle.write(" ".join(origin))
    return path


def float_arrays(archive, frames):
    """{key: [F, N, C] float array} of the point_/cell_/field_ float arrays."""
    arrays = {}
    for key in archive.files:
        if key.startswith(("point_", "cell_", "field_")) and archive[key].dtype.kind == "f":
            values = np.asarray(archive[key][:frames])
            arrays[key] = values[:, :, None] if values.ndim == 2 else values
    return arrays


def whole_sequence_bounds(values, rel):
    """REL x the range of each component over the whole sequence (finite values)."""
    finite = np.where(np.isfinite(values), values, np.nan).astype(np.float64)
    return rel * (np.nanmax(finite, axis=(0, 1)) - np.nanmin(finite, axis=(0, 1)))


def running_bounds(values, rel):
    """REL x the range of each component over frames 0..f: aoctree's bound, per frame [F, C]."""
    values = values.astype(np.float64)
    finite = np.isfinite(values)
    low = np.minimum.accumulate(np.where(finite, values, np.inf).min(axis=1), axis=0)
    high = np.maximum.accumulate(np.where(finite, values, -np.inf).max(axis=1), axis=0)
    return rel * np.where(np.isfinite(high - low), high - low, 0.0)


def worst_over_bound(original, decoded, bounds):
    """max |decoded - original| / bound; `bounds` is [C] or [F, C]. NaN/Inf must be identical."""
    a, b = original.astype(np.float64), decoded.astype(np.float64)
    special = ~np.isfinite(a)
    if np.any(a[special].tobytes() != b[special].tobytes()):
        return math.inf
    with np.errstate(invalid="ignore"):
        error = np.where(special, 0.0, np.abs(a - b)).max(axis=1)  # [F, C]
    bounds = np.broadcast_to(bounds, error.shape)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(bounds > 0, error / bounds, np.where(error > 0, math.inf, 0.0))
    return float(ratio.max())


def timed(function):
    start = time.perf_counter()
    result = function()
    return result, time.perf_counter() - start


def layouts(values, bounds):
    """(name, [(array, bound)], rebuild(list of decoded arrays) -> [F, N, C]) for each layout."""
    frames, tuples, components = values.shape
    per_component = [np.ascontiguousarray(values[:, :, c]) for c in range(components)]
    options = [
        ("[F,N] per component", [(a, bounds[c]) for c, a in enumerate(per_component)],
         lambda parts: np.stack(parts, axis=2)),
        ("[N,F] per component", [(np.ascontiguousarray(a.T), bounds[c]) for c, a in enumerate(per_component)],
         lambda parts: np.stack([p.T for p in parts], axis=2)),
    ]
    if components > 1:
        smallest = float(np.min(bounds))
        options += [
            ("[F,N,C] one bound", [(np.ascontiguousarray(values), smallest)], lambda parts: parts[0]),
            ("[C,N,F] one bound", [(np.ascontiguousarray(values.transpose(2, 1, 0)), smallest)],
             lambda parts: parts[0].transpose(2, 1, 0)),
        ]
    return options


def sz3_best(values, bounds):
    import pysz

    def compress(array, bound):
        config = pysz.szConfig(array.shape)
        config.errorBoundMode = pysz.szErrorBoundMode.ABS
        config.absErrorBound = float(bound)
        return pysz.sz.compress(array, config)[0].tobytes()

    def decompress(blob, like):
        return pysz.sz.decompress(np.frombuffer(blob, np.uint8), like.dtype, like.shape)[0]

    return best_layout(values, bounds, compress, decompress)


def zfp_best(values, bounds):
    import zfpy

    def compress(array, bound):
        return zfpy.compress_numpy(array, tolerance=float(bound))

    def decompress(blob, like):
        return zfpy.decompress_numpy(blob)

    return best_layout(values, bounds, compress, decompress, tighten=True)


def best_layout(values, bounds, compress, decompress, tighten=False):
    """The smallest blob over the layouts whose decoded values hold `bounds`; a layout that does
    not hold is retried with its bounds halved (ZFP's tolerance is a target, not a guarantee)."""
    best = None
    for name, parts, rebuild in layouts(values, bounds):
        if any(bound <= 0 for _, bound in parts):
            continue
        scale = 1.0
        for _ in range(ZFP_TOLERANCE_STEPS if tighten else 1):
            blobs, compress_seconds = timed(lambda: [compress(array, bound * scale) for array, bound in parts])
            decoded, decompress_seconds = timed(
                lambda: rebuild([decompress(blob, array) for blob, (array, _) in zip(blobs, parts)]))
            worst = worst_over_bound(values, decoded, bounds)
            if worst <= 1.0:
                break
            scale *= 0.5
        if worst > 1.0:
            continue
        size = sum(len(blob) for blob in blobs)
        if best is None or size < best["bytes"]:
            best = {"bytes": size, "layout": name, "tolerance_scale": scale, "max_error_over_bound": worst,
                    "compress_seconds": compress_seconds, "decompress_seconds": decompress_seconds}
    return best


def fpzip_lossless(values):
    import fpzip
    blob, compress_seconds = timed(lambda: fpzip.compress(np.ascontiguousarray(values), precision=0, order="C"))
    decoded, decompress_seconds = timed(lambda: fpzip.decompress(blob, order="C").reshape(values.shape))
    if decoded.tobytes() != np.ascontiguousarray(values).tobytes():
        return None
    return {"bytes": len(blob), "compress_seconds": compress_seconds, "decompress_seconds": decompress_seconds}


def xml_frames(archive, frames):
    """The sequence's frames as VTK data sets (vtkPolyData with `faces`, else vtkUnstructuredGrid
    from `offsets` / `connectivity` / `types`) carrying every point_ and cell_ array, as aoctree
    codes them."""
    import paraview_xml
    point_arrays = {key[len("point_"):]: archive[key] for key in archive.files if key.startswith("point_")}
    cell_arrays = {key[len("cell_"):]: archive[key] for key in archive.files if key.startswith("cell_")}
    positions = archive["positions"]
    for f in range(frames):
        point_frame = {name: values[f] for name, values in point_arrays.items()}
        cell_frame = {name: values[f] for name, values in cell_arrays.items()}
        if "faces" in archive.files:
            yield paraview_xml.polydata_frame(positions[f], archive["faces"], point_frame, cell_frame)
        else:
            yield paraview_xml.unstructured_grid_frame(positions[f], archive["offsets"], archive["connectivity"],
                                                       archive["types"], point_frame, cell_frame)


def paraview_xml_bytes(source, frames, folder):
    """{compressor: bytes of the .pvd and its files} as ParaView's XML writers save the sequence
    (paraview_xml.py), or None without VTK's Python. The files are removed once measured."""
    try:
        import paraview_xml
    except ImportError:
        return None
    sizes = {}
    with np.load(source) as archive:
        frames = min(frames or archive["positions"].shape[0], archive["positions"].shape[0])
        for compressor in paraview_xml.COMPRESSORS:
            target = os.path.join(folder, compressor)
            try:
                sizes[compressor] = paraview_xml.write_series(target, xml_frames(archive, frames),
                                                              compressor).total_bytes
            except ImportError:
                return None
            finally:
                shutil.rmtree(target, ignore_errors=True)
    return sizes


def run_aoctree(aoctree, source, stem, rel, frames, repeat):
    container, decoded = stem + ".aoc", stem + ".decoded.npz"
    encode_json, decode_json = stem + ".encode.json", stem + ".decode.json"
    common = ["--force", "--repeat", str(repeat), "--threads", "1", "--quiet"]
    for command in (["encode", source, container, "--field-error", repr(rel), "--max-error", repr(max(rel, 1e-6)),
                     "--frames", str(frames), "--stats-json", encode_json] + common,
                    ["decode", container, decoded, "--stats-json", decode_json] + common):
        completed = subprocess.run([aoctree] + command, capture_output=True, text=True)
        if completed.returncode != 0:
            raise RuntimeError(f"aoctree {' '.join(command)} exited {completed.returncode}: "
                               f"{completed.stderr.strip()[-600:]}")
    info = json.loads(subprocess.run([aoctree, "info", container], capture_output=True, text=True,
                                     check=True).stdout)
    with open(encode_json) as handle:
        encode = json.load(handle)
    with open(decode_json) as handle:
        decode = json.load(handle)
    return container, decoded, info, encode, decode


def field_row(aoctree, name, label, source, rel, frames, repeat, stem, peers, xml_bytes=None):
    with np.load(source) as archive:
        total_frames = archive["positions"].shape[0]
        frames = min(frames or total_frames, total_frames)
        positions_bytes = archive["positions"][:frames].astype(np.float32).nbytes
        arrays = float_arrays(archive, frames)
    container, decoded_path, info, encode, decode = run_aoctree(aoctree, source, stem, rel, frames, repeat)
    size = os.path.getsize(container)
    listed = {(row["location"], row["name"]): row for row in info["arrays"]}
    raw_total = positions_bytes + sum(row["raw_bytes"] for row in info["arrays"])
    row = {"sequence": name, "label": label, "frames": frames, "field_error": rel, "bytes": size,
           "whole_file_ratio": raw_total / size, "points_ratio": info.get("points_ratio"),
           "part_bytes": info.get("part_bytes"),
           "encode_mb_per_s": raw_total / 1e6 / encode["encode_seconds_median"],
           "decode_mb_per_s": raw_total / 1e6 / decode["decode_seconds_median"], "arrays": [],
           "paraview_xml_bytes": xml_bytes}
    with np.load(decoded_path) as decoded_archive:
        decoded_arrays = float_arrays(decoded_archive, frames)
    for key, values in arrays.items():
        location, array = key.split("_", 1)
        listing = listed[(location, array)]
        result = {"array": key, "shape": list(values.shape), "dtype": str(values.dtype),
                  "raw_bytes": values.nbytes, "aoctree_bytes": listing["bytes"],
                  "aoctree_ratio": values.nbytes / listing["bytes"],
                  "aoctree_max_error_over_bound": worst_over_bound(values, decoded_arrays[key],
                                                                   running_bounds(values, rel))}
        finite = bool(np.all(np.isfinite(values)))
        bounds = whole_sequence_bounds(values, rel)
        result["peer_bounds"] = [float(b) for b in bounds]
        for peer, function in (("sz3", sz3_best), ("zfp", zfp_best)):
            if peer not in peers:
                continue
            outcome = function(values, bounds) if finite else None
            result[peer] = outcome
            if outcome:
                outcome["ratio"] = values.nbytes / outcome["bytes"]
                outcome["compress_mb_per_s"] = values.nbytes / 1e6 / outcome["compress_seconds"]
                outcome["decompress_mb_per_s"] = values.nbytes / 1e6 / outcome["decompress_seconds"]
        if "fpzip" in peers:
            lossless = fpzip_lossless(values)
            if lossless:
                lossless["ratio"] = values.nbytes / lossless["bytes"]
            result["fpzip"] = lossless
        if result.get("sz3"):
            result["aoctree_over_sz3"] = result["aoctree_ratio"] / result["sz3"]["ratio"]
        row["arrays"].append(result)
    return row


def run_field_rows(aoctree, shared_data, scratch, quick, repeat, available_peers, only=None, generate=True):
    """Every (sequence, bound) row; a failure or a skipped sequence is reported in its row, never
    dropped."""
    rows = []
    bounds = QUICK_BOUNDS if quick else FIELD_BOUNDS
    frames = QUICK_FRAMES if quick else None
    peers = {peer for peer in ("sz3", "zfp", "fpzip") if available_peers.get(peer, {}).get("ok")}
    for name, label, origin, in_quick in FIELD_SEQUENCES:
        if (quick and not in_quick) or (only and name not in only):
            continue
        if isinstance(origin, list) and not generate:
            rows.append({"sequence": name, "label": label, "skipped": "--no-generate (it is solved, not shared)"})
            continue
        try:
            source = sequence_file(name, origin, shared_data, scratch)
        except (OSError, subprocess.CalledProcessError) as error:
            rows.append({"sequence": name, "label": label, "error": f"cannot make the sequence: {error}"})
            continue
        if not os.path.exists(source):
            rows.append({"sequence": name, "label": label, "error": f"{source} is absent"})
            continue
        # The XML writers are lossless: one measure serves every bound.
        xml_bytes = paraview_xml_bytes(source, frames, os.path.join(scratch, f"fields_{name}_xml"))
        for rel in bounds:
            print(f"== fields: {label} REL {rel:g}", flush=True)
            stem = os.path.join(scratch, f"fields_{name}_rel{rel:g}")
            try:
                row = field_row(aoctree, name, label, source, rel, frames, repeat, stem, peers, xml_bytes)
            except Exception as error:  # reported in the table
                row = {"sequence": name, "label": label, "field_error": rel, "error": f"{type(error).__name__}: {error}"}
            rows.append(row)
            print("   " + short_field_row(row), flush=True)
    return rows


def short_field_row(row):
    if "skipped" in row:
        return "skipped: " + row["skipped"]
    if "error" in row:
        return "FAILED " + row["error"]
    parts = [f"whole {row['whole_file_ratio']:.2f}", f"points {row['points_ratio']:.2f}"]
    for array in row["arrays"]:
        sz3 = array.get("sz3")
        parts.append(f"{array['array']} {array['aoctree_ratio']:.2f}"
                     + (f" (SZ3 {sz3['ratio']:.2f})" if sz3 else ""))
    return ", ".join(parts)


def ratio_cell(outcome):
    if not outcome:
        return "n/a"
    layout = f" {outcome['layout']}" if "layout" in outcome else ""
    return f"{outcome['ratio']:.2f}{layout}"


def field_markdown(rows):
    lines = ["## Simulation sequences: point, cell and field arrays", "",
             "Per float array: ratio = raw bytes / coded bytes. aoctree: the array's bytes in the .aoc "
             "(`aoctree info`), bound REL x the range of each component over the frames coded so far; "
             "SZ3 and ZFP at REL x the component's range over the whole sequence, best layout shown; "
             "fpzip lossless. Points at ME = REL. Speeds in MB/s of raw input (points and arrays for "
             "aoctree, the array for the peers), one thread.", "",
             "| sequence | REL | whole-file ratio | points ratio | bytes: topology / points / arrays | "
             "array | aoctree ratio | SZ3 ratio | aoctree / SZ3 | ZFP ratio | fpzip lossless | "
             "aoctree max err / bound |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        if "error" in row or "skipped" in row:
            outcome = f"FAILED: {row['error']}" if "error" in row else f"skipped: {row['skipped']}"
            lines.append(f"| {row['label']} | {row.get('field_error', '')} | {outcome} |" + " |" * 9)
            continue
        parts = row.get("part_bytes") or {}
        head = (f"| {row['label']} | {row['field_error']:g} | {row['whole_file_ratio']:.2f} | "
                f"{row['points_ratio']:.2f} | {parts.get('topology')} / {parts.get('points')} / "
                f"{parts.get('arrays')} |")
        for index, array in enumerate(row["arrays"]):
            factor = array.get("aoctree_over_sz3")
            cells = (f" {array['array']} | {array['aoctree_ratio']:.2f} | {ratio_cell(array.get('sz3'))} | "
                     f"{factor:.2f}x |" if factor else f" {array['array']} | {array['aoctree_ratio']:.2f} | n/a | n/a |")
            cells += (f" {ratio_cell(array.get('zfp'))} | {ratio_cell(array.get('fpzip'))} | "
                      f"{array['aoctree_max_error_over_bound']:.3f} |")
            lines.append((head if index == 0 else "| | | | | |") + cells)
    lines += ["", "Whole file against what a ParaView user saves today: the same frames as a .pvd of .vtp/.vtu "
              "files from ParaView's XML writers (every point and cell array, appended raw data, the "
              "writers' default level), bytes and how many times larger than the .aoc.", "",
              "| sequence | REL | .aoc bytes | XML ZLib | XML LZ4 | XML LZMA |", "|---|---|---|---|---|---|"]
    for row in rows:
        if "error" in row or "skipped" in row:
            continue
        xml = row.get("paraview_xml_bytes") or {}
        cells = [f"{xml[c]} ({xml[c] / row['bytes']:.1f}x)" if c in xml else "n/a" for c in ("zlib", "lz4", "lzma")]
        lines.append(f"| {row['label']} | {row['field_error']:g} | {row['bytes']} | " + " | ".join(cells) + " |")
    lines += ["", "| sequence | REL | aoctree encode MB/s | aoctree decode MB/s | SZ3 compress / decompress MB/s | "
              "ZFP compress / decompress MB/s |", "|---|---|---|---|---|---|"]
    for row in rows:
        if "error" in row or "skipped" in row:
            continue

        def peer_speed(peer):
            outcomes = [a.get(peer) for a in row["arrays"]]
            if not outcomes or not all(outcomes):
                return "n/a"
            raw = sum(a["raw_bytes"] for a in row["arrays"])
            return (f"{raw / 1e6 / sum(o['compress_seconds'] for o in outcomes):.1f} / "
                    f"{raw / 1e6 / sum(o['decompress_seconds'] for o in outcomes):.1f}")
        lines.append(f"| {row['label']} | {row['field_error']:g} | {row['encode_mb_per_s']:.1f} | "
                     f"{row['decode_mb_per_s']:.1f} | {peer_speed('sz3')} | {peer_speed('zfp')} |")
    return "\n".join(lines) + "\n"
