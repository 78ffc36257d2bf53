"""Simulation-size rows: a deforming torus the benchmark generates itself, streamed to and from disk
so that neither the generator nor the checks ever hold more than a frame or two of it.

The torus is a nu x nv grid of vertices (two triangles per grid quad, closed in both directions)
whose tube breathes, ripples and bends while the whole ring turns: smooth, deterministic motion of
every vertex, as a structural simulation writes it. Frame f is a pure function of (nu, nv, f), so
the checks regenerate the original frames instead of reading them back.
"""
import math
import zipfile

import numpy as np

# name -> (nu, nv, frames): 1M x 30 and 4M x 10 (the sizes of issue 13), and the 10M x 20 run.
TORUS_ROWS = {
    "torus_1m": (2000, 500, 30),
    "torus_4m": (4000, 1000, 10),
    "torus_10m": (5000, 2000, 20),
}


def torus_frame(nu, nv, frame):
    """float32 [nu * nv, 3]: vertex (i, j) at ring angle 2 pi i / nu and tube angle 2 pi j / nv."""
    t = 0.05 * frame
    theta = (2 * math.pi / nu) * np.arange(nu, dtype=np.float64)[:, None]
    phi = (2 * math.pi / nv) * np.arange(nv, dtype=np.float64)[None, :]
    tube = 0.3 * (1.0 + 0.1 * math.sin(2 * math.pi * t) + 0.15 * np.sin(3 * theta - 4 * t) * np.cos(2 * phi))
    ring = 1.0 + tube * np.cos(phi)
    turn = theta + 0.2 * t
    points = np.empty((nu, nv, 3), dtype=np.float32)
    points[..., 0] = ring * np.cos(turn)
    points[..., 1] = ring * np.sin(turn)
    points[..., 2] = tube * np.sin(phi) + 0.2 * math.sin(t) * np.sin(2 * theta)
    return points.reshape(-1, 3)


def torus_faces(nu, nv):
    """int32 [2 nu nv, 3], both directions wrapped, consistently oriented."""
    i = np.arange(nu)[:, None]
    j = np.arange(nv)[None, :]
    a = (i * nv + j).ravel()
    b = (((i + 1) % nu) * nv + j).ravel()
    c = (((i + 1) % nu) * nv + (j + 1) % nv).ravel()
    d = (i * nv + (j + 1) % nv).ravel()
    return np.concatenate([np.stack([a, b, c], axis=1), np.stack([a, c, d], axis=1)]).astype(np.int32)


def _write_member(archive, name, shape, dtype, chunks):
    """One stored .npy member written chunk by chunk (ZIP64, so past 4 GiB too)."""
    header = {"descr": np.lib.format.dtype_to_descr(np.dtype(dtype)), "fortran_order": False, "shape": shape}
    with archive.open(name + ".npy", "w", force_zip64=True) as member:
        np.lib.format.write_array_header_2_0(member, header)
        for chunk in chunks:
            member.write(np.ascontiguousarray(chunk, dtype=dtype).tobytes())


def write_torus_npz(path, nu, nv, frames):
    """The sequence as an uncompressed .npz (positions [F, V, 3] float32, faces [T, 3] int32)."""
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_STORED) as archive:
        _write_member(archive, "positions", (frames, nu * nv, 3), np.float32,
                      (torus_frame(nu, nv, f) for f in range(frames)))
        _write_member(archive, "faces", (2 * nu * nv, 3), np.int32, [torus_faces(nu, nv)])


def npz_frames(path, name="positions"):
    """Yields the frames of a C-ordered [F, V, 3] member of an .npz one at a time (stored or deflated)."""
    with zipfile.ZipFile(path) as archive, archive.open(name + ".npy") as member:
        version = np.lib.format.read_magic(member)
        if version not in ((1, 0), (2, 0)):
            raise ValueError(f"{path}: {name} is an .npy of version {version}; versions 1.0 and 2.0 are read")
        read_header = np.lib.format.read_array_header_1_0 if version == (1, 0) else np.lib.format.read_array_header_2_0
        shape, fortran_order, dtype = read_header(member)
        if fortran_order or len(shape) != 3:
            raise ValueError(f"{path}: {name} is {shape}, fortran_order={fortran_order}; expected C-ordered [F,V,3]")
        frame_bytes = shape[1] * shape[2] * dtype.itemsize
        for _ in range(shape[0]):
            yield np.frombuffer(member.read(frame_bytes), dtype=dtype).reshape(shape[1], shape[2])


def streamed_quality(original_frames, decoded_frames, me):
    """The guarantee and KG error of a decoded sequence, one frame at a time: max vertex distance of
    frame f over the longest box edge of decoded frame f-1 (frame 0: its own), as quality() does."""
    worst, error2, spread2, frames, previous_cube = 0.0, 0.0, 0.0, 0, None
    for original, decoded in zip(original_frames, decoded_frames):
        x = original.astype(np.float64)
        distance2 = ((x - decoded) ** 2).sum(axis=1)
        cube = float((decoded.max(axis=0) - decoded.min(axis=0)).max())
        worst = max(worst, math.sqrt(float(distance2.max())) / (previous_cube or cube))
        error2 += float(distance2.sum())
        spread2 += float(((x - x.mean(axis=0)) ** 2).sum())
        previous_cube = cube
        frames += 1
    return {"frames_checked": frames, "max_error_over_cube": worst, "kg": 100.0 * math.sqrt(error2 / spread2)}
