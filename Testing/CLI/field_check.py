#!/usr/bin/python3
"""Checks of the aoctree command-line tool with point, cell and field arrays and unstructured
grids (issue 11), run by ctest (see CMakeLists.txt beside this file).

  field_check.py make-fields OUT.npz (surface|grid)
  field_check.py make-unsupported OUT.npz
  field_check.py roundtrip AOCTREE ORIG.npz PREFIX [ENCODE_OPTION...]
  field_check.py info AOCTREE FILE.aoc ORIG.npz [ENCODE_OPTION...]
  field_check.py pvd AOCTREE FILE.aoc DECODED.npz PREFIX
  field_check.py make-legacy DECODED.pvd OUT_DIR
  field_check.py vtk-input AOCTREE SERIES ORIG.npz PREFIX [ENCODE_OPTION...]
  field_check.py layout-change AOCTREE WORK_DIR
  field_check.py help AOCTREE

ORIG.npz may be shared:NAME, a sequence of ../shared/data (or $AOC_SHARED_DATA); the check exits
77 (skipped) when it is absent. A repository file may be given as repo:PATH. The bounds are
computed here from the original values, independently of the codec: a float array under the
relative bound REL must decode, in frame f, within REL x (the range of each component over the
frames 0..f of the original, finite values only); NaN and infinities must come back bit for bit.
Each check prints what it measured and exits 1 with the reason when it fails."""
import json
import os
import subprocess
import sys

import numpy as np

SKIPPED = 77
DEFAULT_FIELD_ERROR = 1e-3
# Relative slack on a bound: the bound is computed here in float64 from float32 values, as the
# codec does, so the slack only covers the last-bit rounding of that product.
BOUND_SLACK = 1e-9
ARRAY_PREFIXES = ("point_", "cell_", "field_")
TOPOLOGY_KEYS = ("faces", "offsets", "connectivity", "types", "polyhedron_offsets", "polyhedron_faces",
                 "verts_offsets", "verts_connectivity", "lines_offsets", "lines_connectivity",
                 "polys_offsets", "polys_connectivity", "strips_offsets", "strips_connectivity")
HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT_ROOT = os.path.dirname(os.path.dirname(HERE))


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def resolve(path):
    """shared:NAME (skips when absent) and repo:PATH (a file of this repository)."""
    if path.startswith("repo:"):
        return os.path.join(PROJECT_ROOT, path[len("repo:"):])
    if not path.startswith("shared:"):
        return path
    name = path[len("shared:"):]
    root = os.environ.get("AOC_SHARED_DATA") or os.path.join(PROJECT_ROOT, "..", "shared", "data")
    resolved = os.path.join(root, name, name + ".npz")
    if not os.path.exists(resolved):
        print(f"SKIP: shared data {resolved} is absent (set AOC_SHARED_DATA to its folder)")
        sys.exit(SKIPPED)
    return resolved


def run(command):
    completed = subprocess.run(command, capture_output=True, text=True)
    if completed.returncode != 0:
        fail(f"{' '.join(command)} exited {completed.returncode}: {completed.stderr.strip()}")
    return completed


def array_keys(archive):
    return [key for key in archive.files if key.startswith(ARRAY_PREFIXES)]


def array_name(key):
    return key.split("_", 1)[1]


def parse_bounds(options):
    """The bounds ENCODE_OPTIONS give: (field error, {name: ('absolute', v) | ('lossless',)}, dropped)."""
    field_error, overrides, dropped = DEFAULT_FIELD_ERROR, {}, set()
    for flag, value in zip(options[::2], options[1::2]):
        if flag == "--field-error":
            field_error = float(value)
        elif flag == "--array-error":
            name, bound = value.rsplit("=", 1)
            overrides[name] = ("absolute", float(bound))
        elif flag == "--lossless-array":
            overrides[value] = ("lossless",)
        elif flag == "--drop-array":
            dropped.add(value)
    return field_error, overrides, dropped


def as_components(values):
    """[F, N] or [F, N, C] as [F, N, C] in float64."""
    values = np.asarray(values, dtype=np.float64)
    return values[:, :, None] if values.ndim == 2 else values


def relative_bounds(original, field_error):
    """Per frame and component: field_error x the range of the finite values of frames 0..f."""
    values = as_components(original)
    finite = np.isfinite(values)
    low = np.where(finite, values, np.inf).min(axis=1)    # [F, C]
    high = np.where(finite, values, -np.inf).max(axis=1)
    low, high = np.minimum.accumulate(low, axis=0), np.maximum.accumulate(high, axis=0)
    spread = np.where(np.isfinite(high - low), high - low, 0.0)
    return field_error * spread


def same_bits(a, b):
    a, b = np.ascontiguousarray(a), np.ascontiguousarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def check_float_array(key, original, decoded, field_error, overrides):
    """Worst |decoded - original| / bound over frames, tuples and components (0 for exact arrays)."""
    name = array_name(key)
    kind = overrides.get(name, ("relative",))
    if kind[0] == "lossless":
        if not same_bits(original, decoded):
            fail(f"{key}: --lossless-array, but the values differ")
        return 0.0
    a, b = as_components(original), as_components(decoded)
    special = ~np.isfinite(a)
    if np.any(special):
        raw_a = np.ascontiguousarray(original).view(f"u{original.dtype.itemsize}")
        raw_b = np.ascontiguousarray(decoded).view(f"u{decoded.dtype.itemsize}")
        if np.any(raw_a.reshape(special.shape)[special] != raw_b.reshape(special.shape)[special]):
            fail(f"{key}: {int(special.sum())} NaN/Inf values do not come back bit for bit")
    if np.any(~np.isfinite(b[~special])):
        fail(f"{key}: finite values decode to NaN or infinity")
    if kind[0] == "absolute":
        bound = np.full((a.shape[0], a.shape[2]), kind[1])
    else:
        bound = relative_bounds(original, field_error)
    with np.errstate(invalid="ignore"):
        error = np.where(special, 0.0, np.abs(a - b)).max(axis=1)  # [F, C]
    allowed = bound * (1 + BOUND_SLACK)
    broken = error > allowed
    if np.any(broken):
        f, c = np.argwhere(broken)[0]
        fail(f"{key}: frame {f} component {c}: max error {error[f, c]:.9g} exceeds its bound {bound[f, c]:.9g}")
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(bound > 0, error / bound, 0.0)
    return float(ratio.max()) if ratio.size else 0.0


def compare_arrays(original_path, decoded_path, options):
    """Every array of the original (but the dropped ones) in the decoded file: same dtype and shape;
    floats within their bounds, everything else identical. The mesh arrays are identical."""
    field_error, overrides, dropped = parse_bounds(options)
    with np.load(original_path) as original, np.load(decoded_path) as decoded:
        for key in TOPOLOGY_KEYS:
            if key in original.files and len(original[key]) > 0:
                if key not in decoded.files:
                    fail(f"{key}: missing from the decoded file")
                if not np.array_equal(np.asarray(original[key], dtype=np.int64),
                                      np.asarray(decoded[key], dtype=np.int64)):
                    fail(f"{key}: the decoded connectivity differs")
        expected = [k for k in array_keys(original) if array_name(k) not in dropped and k not in dropped]
        present = array_keys(decoded)
        if sorted(present) != sorted(expected):
            fail(f"decoded arrays {sorted(present)}, expected {sorted(expected)}")
        lines = []
        for key in expected:
            a, b = original[key], decoded[key]
            if a.dtype.newbyteorder("=") != b.dtype.newbyteorder("=") or a.shape != b.shape:
                fail(f"{key}: decoded as {b.dtype} {b.shape}, the original is {a.dtype} {a.shape}")
            b = b.astype(a.dtype.newbyteorder("="))
            a = a.astype(a.dtype.newbyteorder("="))
            if a.dtype.kind == "f":
                worst = check_float_array(key, a, b, field_error, overrides)
                lines.append(f"{key} {a.dtype}{list(a.shape)}: max error / bound {worst:.4f}")
            else:
                if not np.array_equal(a, b):
                    fail(f"{key}: {np.count_nonzero(a != b)} values differ (must be exact)")
                lines.append(f"{key} {a.dtype}{list(a.shape)}: exact")
    print("\n".join(lines))
    return expected


def encode_decode(aoctree, original, prefix, options, decoded_suffix=".npz"):
    compressed, decoded = prefix + ".aoc", prefix + "_decoded" + decoded_suffix
    stats = prefix + ".encode.json"
    encoded = run([aoctree, "encode", original, compressed, "--force", "--stats-json", stats, *options])
    print(encoded.stdout.strip())
    if encoded.stderr.strip():
        print(encoded.stderr.strip())
    run([aoctree, "decode", compressed, decoded, "--force"])
    return compressed, decoded, stats


def roundtrip(aoctree, original, prefix, *options):
    original = resolve(original)
    os.makedirs(os.path.dirname(os.path.abspath(prefix)), exist_ok=True)
    compressed, decoded, stats_path = encode_decode(aoctree, original, prefix, list(options))
    expected = compare_arrays(original, decoded, list(options))
    with open(stats_path) as handle:
        stats = json.load(handle)
    reported = {(row["location"], row["name"]): row for row in stats["arrays"]}
    for key in expected:
        row = reported.get((key.split("_", 1)[0], array_name(key)))
        if row is None:
            fail(f"the encoder's statistics do not list {key}")
        if row.get("max_error_over_bound") is not None and row["max_error_over_bound"] > 1 + BOUND_SLACK:
            fail(f"{key}: the encoder reports max error / bound {row['max_error_over_bound']}")
    print(f"{len(expected)} arrays round-trip within their bounds; "
          f"{os.path.getsize(compressed)} bytes, whole file ratio {stats['whole_file_ratio']:.2f}")


def info(aoctree, compressed, original, *options):
    """`aoctree info` lists every array: layout, coded bytes, the ratio to its raw bytes, and its
    bound, which for relative bounds is REL x the component's range over the whole sequence."""
    original = resolve(original)
    field_error, overrides, dropped = parse_bounds(list(options))
    report = json.loads(run([aoctree, "info", compressed]).stdout)
    rows = {(row["location"], row["name"]): row for row in report["arrays"]}
    with np.load(original) as archive:
        keys = [k for k in array_keys(archive) if array_name(k) not in dropped]
        if sorted(rows) != sorted((k.split("_", 1)[0], array_name(k)) for k in keys):
            fail(f"info lists {sorted(rows)}, the input has {keys}")
        for key in keys:
            values = archive[key]
            row = rows[(key.split("_", 1)[0], array_name(key))]
            components = 1 if values.ndim == 2 else values.shape[2]
            if row["components"] != components or row["tuples"] != values.shape[1]:
                fail(f"{key}: info says {row['components']} components x {row['tuples']} tuples")
            if row["raw_bytes"] != values.nbytes:
                fail(f"{key}: info says {row['raw_bytes']} raw bytes, the array has {values.nbytes}")
            if not isinstance(row["bytes"], int) or row["bytes"] <= 0:
                fail(f"{key}: info gives no coded size ({row['bytes']!r})")
            if abs(row["ratio"] - values.nbytes / row["bytes"]) > 1e-9 * row["ratio"]:
                fail(f"{key}: ratio {row['ratio']} is not raw_bytes / bytes")
            kind = overrides.get(array_name(key), ("relative",))
            if values.dtype.kind != "f" or kind[0] == "lossless":
                if row["bound"] != "lossless":
                    fail(f"{key}: bound {row['bound']!r}, expected 'lossless'")
                continue
            # The largest bound allowed over the sequence: the absolute one, or REL x the whole
            # range (the range of frames 0..f only widens). The codec may code under a slightly
            # tighter bound (it stores a bound as a float32, and sends a new one only when the
            # allowed bound has grown noticeably), never a looser one.
            allowed = (np.full(components, kind[1]) if kind[0] == "absolute"
                       else relative_bounds(values, field_error)[-1])
            bound = np.asarray(row["bound"], dtype=np.float64)
            if bound.shape != allowed.shape or np.any(bound > allowed * (1 + 1e-7)) or \
                    np.any(bound < 0.9 * allowed):
                fail(f"{key}: bound {row['bound']}, allowed {list(allowed)}")
    parts = report["part_bytes"]
    if parts["arrays"] != sum(row["bytes"] for row in rows.values()):
        fail(f"part_bytes.arrays {parts['arrays']} is not the sum of the arrays' bytes")
    if parts["topology"] + parts["points"] + parts["arrays"] > report["packet_bytes"]["total"]:
        fail(f"the parts {parts} add up to more than the packets ({report['packet_bytes']['total']})")
    print(f"info lists {len(rows)} arrays with bounds, bytes and ratios; parts {parts}")
    for row in report["arrays"]:
        print(f"  {row['location']} {row['name']}: {row['type']} x{row['components']}, {row['bytes']} bytes, "
              f"ratio {row['ratio']:.2f}, bound {row['bound']}")


def read_pvd(path):
    """Every frame of a .pvd as {'points', 'kind', 'cells' (offsets, connectivity, types),
    'point'/'cell'/'field': {name: numpy array}}, through VTK's readers."""
    import xml.etree.ElementTree as ElementTree
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader

    frames = []
    folder = os.path.dirname(path)
    for data_set in ElementTree.parse(path).getroot().iter("DataSet"):
        reader = vtkXMLGenericDataObjectReader()
        reader.SetFileName(os.path.join(folder, data_set.get("file")))
        reader.Update()
        mesh = reader.GetOutput()
        frame = {"points": vtk_to_numpy(mesh.GetPoints().GetData()).copy(), "kind": mesh.GetClassName()}
        if mesh.IsA("vtkUnstructuredGrid"):
            cells = mesh.GetCells()
            frame["cells"] = (vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64),
                              vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64),
                              vtk_to_numpy(mesh.GetCellTypesArray()).astype(np.int64))
        for location, data in (("point", mesh.GetPointData()), ("cell", mesh.GetCellData()),
                               ("field", mesh.GetFieldData())):
            frame[location] = {}
            for i in range(data.GetNumberOfArrays()):
                array = data.GetAbstractArray(i)
                if array.GetName().startswith("AffineOctree"):
                    continue
                if array.IsA("vtkBitArray"):  # numpy_support does not take bit arrays
                    values = np.array([array.GetValue(v) for v in range(array.GetNumberOfValues())],
                                      dtype=np.uint8)
                else:
                    values = vtk_to_numpy(array).copy()
                frame[location][array.GetName()] = values
        frames.append(frame)
    return frames


def pvd(aoctree, compressed, decoded_npz, prefix):
    """Decoding to .pvd gives the same points, cells and arrays as decoding to .npz, bit for bit:
    .vtu files for an unstructured grid, .vtp for polydata."""
    target = prefix + ".pvd"
    run([aoctree, "decode", compressed, target, "--force"])
    frames = read_pvd(target)
    with np.load(decoded_npz) as archive:
        grid = "types" in archive.files
        expected_kind = "vtkUnstructuredGrid" if grid else "vtkPolyData"
        if len(frames) != archive["positions"].shape[0]:
            fail(f"{len(frames)} frames in the .pvd, {archive['positions'].shape[0]} in the .npz")
        for f, frame in enumerate(frames):
            if frame["kind"] != expected_kind:
                fail(f"frame {f} is a {frame['kind']}, expected a {expected_kind}")
            if not same_bits(frame["points"], archive["positions"][f]):
                fail(f"frame {f}: the .pvd points differ from the .npz")
            if grid:
                for got, key in zip(frame["cells"], ("offsets", "connectivity", "types")):
                    if not np.array_equal(got, archive[key].astype(np.int64)):
                        fail(f"frame {f}: the .vtu '{key}' differ from the .npz")
            for key in array_keys(archive):
                location, name = key.split("_", 1)
                got = frame[location].get(name)
                if got is None:
                    fail(f"frame {f}: {location} array '{name}' is missing from the .pvd")
                want = archive[key][f]
                if got.dtype.kind == "u" and want.dtype == bool:
                    got = got.astype(bool)
                if got.reshape(want.shape).tobytes() != np.ascontiguousarray(want).tobytes():
                    fail(f"frame {f}: {location} array '{name}' differs between .pvd and .npz")
    print(f"{len(frames)} {expected_kind} frames in the .pvd equal the .npz decode, every array included")


def vtk_input(aoctree, series, original, prefix, *options):
    """A .pvd of .vtu/.vtp frames as input: the decoded arrays are within their bounds of the
    original .npz (the series holds the same values)."""
    original = resolve(original)
    _, decoded, _ = encode_decode(aoctree, series, prefix, list(options))
    compare_arrays(original, decoded, list(options))
    print(f"{series} encoded with its arrays")


def make_legacy(series, folder):
    """The frames of a .pvd of .vtu files as a numbered series of legacy .vtk unstructured grids."""
    import xml.etree.ElementTree as ElementTree
    from vtkmodules.vtkIOLegacy import vtkUnstructuredGridWriter
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

    os.makedirs(folder, exist_ok=True)
    data_sets = list(ElementTree.parse(series).getroot().iter("DataSet"))
    for index, data_set in enumerate(data_sets):
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(os.path.dirname(series), data_set.get("file")))
        writer = vtkUnstructuredGridWriter()
        writer.SetInputConnection(reader.GetOutputPort())
        writer.SetFileName(os.path.join(folder, f"frame_{index:04d}.vtk"))
        writer.SetFileTypeToBinary()
        if not writer.Write():
            fail(f"cannot write {writer.GetFileName()}")
    print(f"{len(data_sets)} legacy .vtk frames in {folder}")


def make_fields(path, kind):
    """A small sequence with every kind of array: float32 vectors that start at rest (a zero range
    in frame 0), float64 scalars with NaN and infinities, constant int64 ids, bools, uint8 ghost
    levels, int16 materials, a field array; stored in C, Fortran and big-endian order."""
    rng = np.random.default_rng(11)
    frames = 12
    if kind == "surface":
        side = 12
        u = np.linspace(0.0, 1.0, side)
        x, y = np.meshgrid(u, u)
        rest = np.stack([x.ravel(), y.ravel(), np.zeros(side * side)], axis=1)
        a = (np.arange(side - 1)[:, None] * side + np.arange(side - 1)[None, :]).ravel()
        faces = np.concatenate([np.stack([a, a + 1, a + side + 1], 1), np.stack([a, a + side + 1, a + side], 1)])
        topology = {"faces": faces.astype(np.int32)}
        cells = len(faces)
    else:
        nx, ny, nz = 5, 4, 3
        index = lambda i, j, k: i + nx * (j + ny * k)
        rest = np.array([[i, j, k] for k in range(nz) for j in range(ny) for i in range(nx)], dtype=np.float64) / 4
        connectivity, offsets, types = [], [0], []
        for k in range(nz - 1):
            for j in range(ny - 1):
                for i in range(nx - 1):
                    corners = [index(i, j, k), index(i + 1, j, k), index(i + 1, j + 1, k), index(i, j + 1, k),
                               index(i, j, k + 1), index(i + 1, j, k + 1), index(i + 1, j + 1, k + 1),
                               index(i, j + 1, k + 1)]
                    if (i + j) % 3 == 0:  # five tetrahedra instead of the hexahedron
                        c = corners
                        for tet in ((c[0], c[1], c[3], c[4]), (c[1], c[2], c[3], c[6]), (c[4], c[5], c[6], c[1]),
                                    (c[4], c[6], c[7], c[3]), (c[1], c[3], c[4], c[6])):
                            connectivity += tet
                            offsets.append(len(connectivity))
                            types.append(10)
                    else:
                        connectivity += corners
                        offsets.append(len(connectivity))
                        types.append(12)
        topology = {"faces": np.zeros((0, 3), np.int32), "offsets": np.array(offsets, np.int64),
                    "connectivity": np.array(connectivity, np.int64), "types": np.array(types, np.uint8)}
        cells = len(types)
    vertices = len(rest)
    t = np.arange(frames, dtype=np.float64)[:, None, None]
    displacement = 0.05 * np.sin(0.7 * t) * np.sin(3 * rest[None, :, :] + 1.0) * (t > 0)
    positions = (rest[None] + displacement).astype(np.float32)
    temperature = 300 + 20 * np.cos(0.4 * t[:, :, 0] + 5 * rest[None, :, 0]) + rng.normal(0, 0.01, (frames, vertices))
    temperature[3, 5] = np.nan
    temperature[4, 7] = np.inf
    temperature[6, 2] = -np.inf
    arrays = {
        "point_displacement": displacement.astype(np.float32),
        "point_temperature": temperature,
        "point_node_id": np.broadcast_to(np.arange(vertices, dtype=np.int64) * 3 + 7, (frames, vertices)).copy(),
        "point_contact": (np.sin(t[:, :, 0] + 9 * rest[None, :, 0]) > 0.5),
        "cell_pressure": np.asfortranarray((1e5 + 1e3 * np.sin(0.3 * t[:, :, 0] + np.arange(cells)[None] / 7.0)
                                            ).astype(np.float32)),
        "cell_material": np.broadcast_to((np.arange(cells) % 4).astype(np.int16), (frames, cells)).copy(),
        "cell_ghost": np.broadcast_to((np.arange(cells) % 9 == 0).astype(np.uint8), (frames, cells)).copy(),
        "field_energy": (np.cumsum(rng.random((frames, 1, 2)), axis=0)).astype(">f8"),
    }
    np.savez(path, positions=positions, times=0.01 * np.arange(frames), **topology, **arrays)
    print(f"{path}: {frames} frames x {vertices} points, {cells} cells ({kind}), arrays {sorted(arrays)}")


def make_unsupported(path):
    """A sequence with a float16 point array, a type the codec cannot take."""
    positions = np.zeros((2, 4, 3), np.float32)
    positions[:, :, 0] = np.arange(4)
    positions[1, :, 1] = 0.5
    np.savez(path, positions=positions, faces=np.array([[0, 1, 2], [1, 2, 3]], np.int32),
             point_half=np.ones((2, 4), np.float16), point_kept=np.arange(8, dtype=np.float32).reshape(2, 4))


def layout_change(aoctree, work):
    """A .vtp series whose frame 1 has one more point array: encode warns naming the frame and the
    array and codes it intra; the .pvd decode gives each frame its own arrays; the .npz decode
    (one layout for all frames) is refused, saying so."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    folder = os.path.join(work, "layout_change")
    os.makedirs(folder, exist_ok=True)
    grid = np.array([[x, y, 0.0] for y in range(4) for x in range(4)])
    for index in range(3):
        mesh = vtkPolyData()
        points = vtkPoints()
        points.SetData(numpy_to_vtk(grid * (1 + 0.01 * index), deep=True))
        mesh.SetPoints(points)
        cells = vtkCellArray()
        for a in (0, 1, 2, 4, 5, 6, 8, 9, 10):
            cells.InsertNextCell(3, (a, a + 1, a + 5))
        mesh.SetPolys(cells)
        arrays = {"height": grid[:, 1] * (1 + index)}
        if index == 1:
            arrays["extra"] = grid[:, 0]
        for name, values in arrays.items():
            array = numpy_to_vtk(values, deep=True)
            array.SetName(name)
            mesh.GetPointData().AddArray(array)
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(mesh)
        writer.SetFileName(os.path.join(folder, f"step_{index}.vtp"))
        writer.Write()
    compressed = os.path.join(work, "layout_change.aoc")
    encoded = run([aoctree, "encode", folder, compressed, "--force"])
    print(encoded.stderr.strip())
    for frame, change in ((1, "point array 'extra' added"), (2, "point array 'extra' removed")):
        if not any(f"frame {frame}" in line and change in line and "intra" in line
                   for line in encoded.stderr.splitlines()):
            fail(f"encode did not warn that frame {frame} has its {change}")
    decoded = os.path.join(work, "layout_change_decoded.pvd")
    run([aoctree, "decode", compressed, decoded, "--force"])
    names = [sorted(frame["point"]) for frame in read_pvd(decoded)]
    if names != [["height"], ["extra", "height"], ["height"]]:
        fail(f"decoded point arrays per frame {names}")
    refused = subprocess.run([aoctree, "decode", compressed, os.path.join(work, "layout_change.npz"), "--force"],
                             capture_output=True, text=True)
    print(f"decode to .npz: exit {refused.returncode}, {refused.stderr.strip()!r}")
    if refused.returncode == 0 or "frame 1" not in refused.stderr or "decode to .pvd" not in refused.stderr:
        fail("decode to .npz should refuse arrays that change, naming the frame")
    print("array layout change: warned, intra coded, each .pvd frame has its own arrays")


def help_text(aoctree):
    text = run([aoctree, "--help"]).stdout
    for option in ("--field-error REL", "--array-error NAME=ABS", "--lossless-array NAME", "--drop-array NAME",
                   "point_NAME", "cell_NAME", "offsets", ".vtu"):
        if option not in text:
            fail(f"--help does not mention {option!r}")
    for command in ("encode", "decode", "info"):
        for flag in ("--help", "-h"):
            asked = subprocess.run([aoctree, command, "input.npz", flag], capture_output=True, text=True)
            if asked.returncode != 0 or asked.stdout != text or asked.stderr:
                fail(f"'aoctree {command} ... {flag}' exit {asked.returncode}, stderr {asked.stderr.strip()!r}: "
                     "should print the usage on stdout and exit 0")
    print("--help documents the array options and layouts; each command's --help and -h print it too")


CHECKS = {"make-fields": make_fields, "make-unsupported": make_unsupported, "make-legacy": make_legacy,
          "roundtrip": roundtrip, "layout-change": layout_change,
          "info": info, "pvd": pvd, "vtk-input": vtk_input, "help": help_text}

if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] not in CHECKS:
        sys.exit(__doc__)
    CHECKS[sys.argv[1]](*sys.argv[2:])
