"""Draco in its best fair mode for an animation: Draco's own vertex order (no preserve_order, which
costs it about 3.7x per frame), with the permutation back to the original order sent separately.

Draco renumbers the vertices along its connectivity traversal after welding the vertices that share
their position exactly in that frame. With fixed connectivity the permutation therefore depends only
on which vertices coincide: frames with the same coincidence pattern share one permutation. The
encoder recovers each distinct permutation once (a 20-bit encode of the first frame with that
pattern, matched to the original positions by nearest neighbour) and sends each once, zstd-19
compressed, with one permutation index per frame; the decoder reorders every decoded frame with it.
"""
import numpy as np

# Fine enough to tell every distinct vertex apart (checked), coarse enough to be quick: at 30 bits
# Draco takes seconds and gigabytes per frame of a few thousand vertices.
RECOVERY_BITS = 20
ZSTD_LEVEL = 19


def coincidence_pattern(frame_positions):
    """For every vertex, the lowest index of a vertex with bit for bit the same position (itself if
    none): the welding Draco does before its traversal."""
    rows = np.ascontiguousarray(frame_positions).view(np.dtype((np.void, frame_positions.dtype.itemsize * 3))).ravel()
    _, first, inverse = np.unique(rows, return_index=True, return_inverse=True)
    return first[inverse.ravel()].astype(np.int32)


def peer(positions, faces, me, fewest_bits, compression_level):
    """(parameters, compress, decompress) as benchmark.py's peers; fewest_bits is its per-frame
    quantization tuning (the same as for the order-preserving Draco)."""
    import DracoPy
    import zstandard
    from scipy.spatial import cKDTree

    frames, vertices, _ = positions.shape

    def encode(frame, bits):
        return DracoPy.encode(positions[frame], faces, quantization_bits=int(bits),
                              compression_level=compression_level, preserve_order=False)

    def decode(blob):
        return np.asarray(DracoPy.decode(blob).points, dtype=np.float32).reshape(-1, 3)

    def recover_permutation(frame, pattern):
        decoded = decode(encode(frame, RECOVERY_BITS))
        if len(np.unique(decoded, axis=0)) != len(np.unique(pattern)):
            raise RuntimeError(f"Draco: distinct vertices of frame {frame} share a point at {RECOVERY_BITS} bits, "
                               "so its permutation cannot be recovered")
        distance, permutation = cKDTree(decoded).query(positions[frame])
        # Draco's quantization step (its diagonal), plus a few float32 roundings of the largest coordinate.
        extent = float((positions[frame].max(axis=0) - positions[frame].min(axis=0)).max())
        tolerance = 2 * extent * 2.0 ** -RECOVERY_BITS + 4 * float(np.spacing(np.abs(positions[frame]).max()))
        if distance.max() > tolerance:
            raise RuntimeError(f"Draco: frame {frame}'s vertices not found in its {RECOVERY_BITS}-bit decoding "
                               f"(nearest at {distance.max():g})")
        return permutation.astype(np.int32)

    def permutations():
        """The distinct permutations, and the index of each frame's."""
        by_pattern, distinct, per_frame = {}, [], []
        for frame in range(frames):
            pattern = coincidence_pattern(positions[frame])
            key = pattern.tobytes()
            if key not in by_pattern:
                by_pattern[key] = len(distinct)
                distinct.append(recover_permutation(frame, pattern))
            per_frame.append(by_pattern[key])
        return distinct, np.asarray(per_frame, dtype=np.uint32)

    distinct, per_frame = permutations()
    bits_used = fewest_bits(positions, me, lambda frame, bits: decode(encode(frame, bits))[distinct[per_frame[frame]]])

    def side_blob(found, index):
        """The permutations' record: their count, each frame's index, the permutations."""
        side = np.concatenate([np.asarray([len(found)], np.uint32), index, *[p.view(np.uint32) for p in found]])
        return zstandard.ZstdCompressor(level=ZSTD_LEVEL).compress(side.tobytes())

    def compress():
        return [encode(frame, bits) for frame, bits in enumerate(bits_used)] + [side_blob(*permutations())]

    def decompress(blobs):
        side = np.frombuffer(zstandard.ZstdDecompressor().decompress(blobs[-1]), np.uint32)
        count = int(side[0])
        index = side[1:1 + frames]
        found = side[1 + frames:].view(np.int32).reshape(count, vertices)
        return np.stack([decode(blob)[found[index[frame]]] for frame, blob in enumerate(blobs[:-1])])

    return ({"quantization_bits_min": min(bits_used), "quantization_bits_max": max(bits_used),
             "compression_level": compression_level, "preserve_order": False,
             "distinct_permutations": len(distinct), "permutation_bytes": len(side_blob(distinct, per_frame))},
            compress, decompress)
