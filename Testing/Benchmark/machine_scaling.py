"""How two processes share this machine: the speed-up that two concurrent processes get over one
on kernels with no shared data, the ceiling of any 2-rank or 2-thread figure measured here.

    /usr/bin/python3 Testing/Benchmark/machine_scaling.py

Each kernel runs in one process, then in two at once (started together); the speed-up is the
two processes' combined throughput over the one's (2.0x: two independent cores). The kernels:
- compute: an integer loop in the interpreter (registers and the first-level cache only);
- gather: random reads of a 256 MiB table (the latency-bound lookups of neighbour lists);
- stream: copies of a 512 MiB buffer (memory bandwidth).
ranks.py prints this table beside its rank timings.
"""
import argparse
import multiprocessing
import statistics
import sys
import time

import numpy as np

GATHER_TABLE_BYTES = 256 << 20
STREAM_BUFFER_BYTES = 512 << 20


def compute_kernel():
    value = 1
    for _ in range(3_000_000):
        value = (value * 1103515245 + 12345) & 0x7FFFFFFF
    return value


def gather_kernel(state={}):
    if "table" not in state:
        generator = np.random.default_rng(12)
        state["table"] = np.arange(GATHER_TABLE_BYTES // 4, dtype=np.uint32)
        state["indices"] = generator.integers(0, GATHER_TABLE_BYTES // 4, size=8_000_000)
    return int(np.take(state["table"], state["indices"]).sum())


def stream_kernel(state={}):
    if "source" not in state:
        state["source"] = np.ones(STREAM_BUFFER_BYTES // 4, dtype=np.float32)
        state["target"] = np.empty_like(state["source"])
        np.copyto(state["target"], state["source"])
    for _ in range(4):
        np.copyto(state["target"], state["source"])
    return 0


KERNELS = {"compute": compute_kernel, "gather": gather_kernel, "stream": stream_kernel}


def timed(name, start, results, repeat):
    kernel = KERNELS[name]
    kernel()  # the first call allocates and touches the kernel's memory
    start.wait()
    seconds = []
    for _ in range(repeat):
        begin = time.perf_counter()
        kernel()
        seconds.append(time.perf_counter() - begin)
    results.put(statistics.median(seconds))


def concurrent_seconds(name, processes, repeat):
    """The median kernel time of each of `processes` processes started together (the slowest)."""
    context = multiprocessing.get_context("spawn")
    start, results = context.Barrier(processes + 1), context.Queue()
    workers = [context.Process(target=timed, args=(name, start, results, repeat)) for _ in range(processes)]
    for worker in workers:
        worker.start()
    start.wait()
    seconds = [results.get() for _ in workers]
    for worker in workers:
        worker.join()
    return max(seconds)


def measure(repeat=3):
    """{kernel: (seconds in one process, seconds in each of two, speed-up of two over one)}."""
    rows = {}
    for name in KERNELS:
        alone = concurrent_seconds(name, 1, repeat)
        paired = concurrent_seconds(name, 2, repeat)
        rows[name] = (alone, paired, 2.0 * alone / paired)
    return rows


def table(rows):
    lines = ["| kernel | 1 process s | each of 2 processes s | 2-process speed-up |", "|---|---|---|---|"]
    for name, (alone, paired, speedup) in rows.items():
        lines.append("| %s | %.3f | %.3f | %.2fx |" % (name, alone, paired, speedup))
    return "\n".join(lines)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeat", type=int, default=3, help="timed runs of each kernel (the median counts)")
    print(table(measure(parser.parse_args().repeat)))
    sys.exit(0)
