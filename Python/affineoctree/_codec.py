"""numpy in, .aoc bytes out, and back: the checks and conversions in front of affineoctree._core.

Messages follow the command-line tool's (``aoctree encode``) for the same mistakes."""
import json
import os
import tempfile

import numpy as np

from . import _core

CodecError = _core.CodecError


def _positions(positions):
    positions = np.asarray(positions)
    if positions.ndim != 3 or positions.shape[2] != 3:
        raise ValueError(f"'positions' must have shape [frames, vertices, 3], not {list(positions.shape)}")
    if positions.dtype not in (np.float32, np.float64):
        raise TypeError(f"'positions' has type '{positions.dtype}' (expected float32 or float64)")
    if positions.shape[0] == 0 or positions.shape[1] == 0:
        raise ValueError(f"empty input ('positions' has {positions.shape[0]} frames of "
                         f"{positions.shape[1]} vertices)")
    return np.ascontiguousarray(positions, dtype=np.float32)


def _faces(faces):
    if faces is None:
        return None
    faces = np.asarray(faces)
    if faces.ndim != 2 or faces.shape[1] < 3:
        raise ValueError("'faces' must have shape [triangles, 3] (or [polygons, n])")
    if faces.size and not np.issubdtype(faces.dtype, np.integer):
        raise TypeError(f"'faces' has type '{faces.dtype}' (expected integer vertex ids)")
    if faces.dtype == np.uint64 and faces.size and faces.max() > np.iinfo(np.int64).max:
        raise ValueError(f"'faces' holds vertex id {faces.max()}, past any vertex")
    return np.ascontiguousarray(faces, dtype=np.int64)


def _times(times, frames):
    if times is None:
        return np.arange(frames, dtype=np.float64)
    times = np.ascontiguousarray(times, dtype=np.float64)
    if times.shape != (frames,):
        raise ValueError(f"'times' has {times.size} values for {frames} frames")
    return times


def _array(label, values, frames, tuples, what):
    values = np.asarray(values)
    kind, size = values.dtype.kind, values.dtype.itemsize
    if not ((kind == "b" and size == 1) or (kind in "iu" and size in (1, 2, 4, 8)) or
            (kind == "f" and size in (4, 8))):
        raise TypeError(f"{label} has type '{values.dtype}', which the codec cannot take")
    if values.ndim not in (2, 3) or values.shape[0] != frames:
        raise ValueError(f"{label} must have shape [frames, {what}] or [frames, {what}, components] "
                         f"with {frames} frames, not {list(values.shape)}")
    if tuples is not None and values.shape[1] != tuples:
        raise ValueError(f"{label} has {values.shape[1]} tuples a frame for {tuples} {what}")
    return np.ascontiguousarray(values, dtype=values.dtype.newbyteorder("="))


def _arrays(point_data, cell_data, field_data, frames, points, cells):
    """(name, location, array) for _core.save, in the order given: points, cells, then field data."""
    arrays = []
    for location, data, tuples, what in (("point", point_data, points, "points"),
                                         ("cell", cell_data, cells, "cells"),
                                         ("field", field_data, None, "tuples")):
        for name, values in (data or {}).items():
            label = f"{location}_data[{name!r}]"
            arrays.append((str(name), location, _array(label, values, frames, tuples, what)))
    return arrays


def save(path, positions, faces=None, *, max_error=0.01, mode="predictive", keyframe_interval=0,
         threads=0, times=None, point_data=None, cell_data=None, field_data=None, field_error=1e-3,
         array_errors=None, lossless_arrays=()):
    """Encodes a mesh sequence into the .aoc file `path`: the same bytes `aoctree encode` writes
    for the same arrays and options. See compress() for the arguments."""
    positions = _positions(positions)
    faces = _faces(faces)
    frames, points = positions.shape[:2]
    arrays = _arrays(point_data, cell_data, field_data, frames, points, 0 if faces is None else len(faces))
    _core.save(os.fspath(path), positions, faces, _times(times, frames),
               float(max_error), str(mode), int(keyframe_interval), int(threads), arrays,
               float(field_error), {str(k): float(v) for k, v in (array_errors or {}).items()},
               [str(name) for name in lossless_arrays])


def compress(positions, faces=None, *, max_error=0.01, mode="predictive", keyframe_interval=0,
             threads=0, times=None, point_data=None, cell_data=None, field_data=None, field_error=1e-3,
             array_errors=None, lossless_arrays=()):
    """Encodes a mesh sequence and returns the bytes of its .aoc file.

    positions: float32 or float64 [frames, vertices, 3] (float64 is rounded to float32 first).
    faces: integer vertex ids [triangles, 3] (or [polygons, n]), or None for a point cloud.
    max_error: every vertex of frame f stays within max_error x the largest edge of the bounding
        box of decoded frame f-1 (frame 0 and keyframes: their own box).
    mode: "predictive" (default) or "paper" (Wang & DeSouza as published).
    keyframe_interval: every n-th frame is coded on its own; 0 = only the first.
    threads: threads per frame, 0 = all hardware threads; the bytes are the same whatever the count.
    times: float [frames], default 0, 1, 2, ...
    point_data, cell_data, field_data: {name: array [frames, points|cells|tuples] or [frames, ...,
        components]} of bool, integer, float32 or float64 values. Integers and bools come back
        exactly; floats within their bound (NaN and infinities exactly):
    field_error: the default bound of float arrays, a fraction of each component's range over the
        frames coded so far (frame 0 up to the current one).
    array_errors: {name: absolute bound} for arrays that need their own.
    lossless_arrays: names of float arrays to keep bit for bit.
    Raises CodecError (a ValueError) on NaN/Inf coordinates, bad vertex ids or bad options, and
    TypeError naming an array of a type the codec cannot take."""
    with tempfile.TemporaryDirectory(prefix="affineoctree-") as folder:
        path = os.path.join(folder, "sequence.aoc")
        save(path, positions, faces, max_error=max_error, mode=mode,
             keyframe_interval=keyframe_interval, threads=threads, times=times, point_data=point_data,
             cell_data=cell_data, field_data=field_data, field_error=field_error,
             array_errors=array_errors, lossless_arrays=lossless_arrays)
        with open(path, "rb") as file:
            return file.read()


def load(path, *, threads=0):
    """Decodes the .aoc file `path`: a dict with positions (float32 [frames, vertices, 3]), faces
    (int64 [triangles, 3], or None for a point cloud), times (float64 [frames]) and point_data,
    cell_data and field_data ({name: array}, as save() took them; a one-component array as
    [frames, n]). Raises CodecError (a ValueError) for a missing, damaged or corrupt file."""
    return _core.load(os.fspath(path), int(threads))


def decompress(data, *, threads=0):
    """Decodes the bytes of an .aoc file (as compress() returns them); see load()."""
    with tempfile.TemporaryDirectory(prefix="affineoctree-") as folder:
        path = os.path.join(folder, "sequence.aoc")
        with open(path, "wb") as file:
            file.write(memoryview(data))
        try:
            return load(path, threads=threads)
        except CodecError as error:
            # The temporary file's name means nothing to the caller, who gave bytes.
            raise CodecError(str(error).replace(path, "data")) from None


def info(path, *, threads=0):
    """What `aoctree info` prints for `path`, as a dict (frames, vertices, bound, mode, keyframes,
    ratio, packet sizes, ...)."""
    return json.loads(_core.describe(os.fspath(path), int(threads)))
