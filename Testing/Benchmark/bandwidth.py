"""This machine's memory bandwidth as the benchmark states it: the time of a plain copy (numpy,
one thread) of as many bytes as a decoder writes, the physical floor of any decoder's time."""
import statistics
import time

import numpy as np

LARGEST_COPY_BYTES = 1 << 30  # past this, the rate of a 1 GiB copy is scaled to the size


def copy_seconds(byte_count, repeat=5):
    """Median seconds of copying byte_count bytes from one buffer to another (both touched first)."""
    measured = min(byte_count, LARGEST_COPY_BYTES)
    source = np.ones(max(1, measured // 4), dtype=np.float32)
    target = np.empty_like(source)
    np.copyto(target, source)
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        np.copyto(target, source)
        times.append(time.perf_counter() - start)
    return statistics.median(times) * byte_count / source.nbytes


def decode_fraction_of_copy(result, byte_count, seconds_of_copy):
    """Adds to an aoctree result its decode time over the copy's, per thread count measured."""
    for tag in ("1t", "all"):
        seconds = result.get(f"decode_seconds_{tag}")
        if seconds:
            result[f"decode_fraction_of_copy_{tag}"] = seconds_of_copy / statistics.median(seconds)
    result["copy_seconds"] = seconds_of_copy
    result["copy_gb_per_s"] = byte_count / seconds_of_copy / 1e9
