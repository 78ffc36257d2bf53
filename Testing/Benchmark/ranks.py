"""Rank scaling of the piece writer and reader: encode and decode of a partitioned mesh on 1 and 2
MPI ranks (issue 12's benchmark rows).

    /usr/bin/python3 Testing/Benchmark/ranks.py [--points-per-piece N] [--frames F] [--ranks 1,2]

runs `mpiexec -np R pvbatch --symmetric ranks.py --worker ...` for every R. The mesh has 2 pieces
(partitions) of N points each (default 1,048,576: 2.1M points) whatever R, so every run writes the
same pieces: on 1 rank one process codes both, on 2 ranks each rank codes its own. Each codec runs
on one thread (NumberOfThreads 1), so the speed-up measures the ranks, not the threads. Timed:
the piece writer's Write() (encode + write, after the frames were generated) and the piece
reader decoding every frame of its share, each between two barriers (the slowest rank counts;
the hashes of the decoded points are left out), each run --repeat times in the same MPI job, the fastest run
counting.
The decoded points of every piece and frame are hashed; the rows say whether the hashes agree.
The busiest rank's processor time is reported too: on a machine shared with other work the wall
clock of 2 ranks on 2 cores says more about the neighbours than about the code. Last, the
machine's own ceiling: what two processes get over one on kernels sharing nothing
(machine_scaling.py: compute, random gathers, streaming copies).
Writes results/ranks.json and results/ranks.md and prints the table.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT_ROOT = os.path.dirname(os.path.dirname(HERE))
PIECES = 2


def piece_points(piece, side, frame):
    """Piece `piece` of a rippling, drifting sheet: side x side points, float32 [V, 3]."""
    import numpy as np
    u, v = np.meshgrid(np.linspace(0.0, 1.0, side, dtype=np.float32),
                       np.linspace(0.0, 1.0, side, dtype=np.float32))
    x = u + piece
    z = 0.05 * np.sin(6.0 * x + 0.3 * frame) * np.cos(5.0 * v + 0.2 * frame)
    angle = 0.02 * frame
    points = np.stack([np.cos(angle) * x - np.sin(angle) * v + 0.01 * frame,
                       np.sin(angle) * x + np.cos(angle) * v, z], axis=-1)
    return points.reshape(-1, 3).astype(np.float32)


def grid_triangles(side):
    import numpy as np
    a = (np.arange(side - 1)[None, :] + side * np.arange(side - 1)[:, None]).ravel()
    first = np.stack([a, a + 1, a + side + 1], axis=-1)
    second = np.stack([a, a + side + 1, a + side], axis=-1)
    return np.concatenate([first, second]).astype(np.int64)


def worker(arguments):
    """Under pvbatch: this rank's pieces, timed writes and reads, hashes gathered on rank 0."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
    from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPartitionedDataSet, vtkPolyData
    from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
    from vtkmodules.vtkParallelCore import vtkMultiProcessController

    import affineoctree

    controller = vtkMultiProcessController.GetGlobalController()
    rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    side = int(round(arguments.points_per_piece ** 0.5))
    mine = [p for p in range(PIECES) if p * ranks // PIECES == rank]
    frames = arguments.frames
    times = [float(f) for f in range(frames)]
    cells = vtkCellArray()
    triangles = grid_triangles(side)
    offsets = np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(triangles.ravel(), deep=True))
    meshes = {}
    for f in range(frames):
        for p in mine:
            points = vtkPoints()
            points.SetData(numpy_to_vtk(piece_points(p, side, f), deep=True))
            mesh = vtkPolyData()
            mesh.SetPoints(points)
            mesh.SetPolys(cells)
            meshes[f, p] = mesh

    class Pieces(VTKPythonAlgorithmBase):
        """This rank's partitions of the precomputed frames."""

        def __init__(self):
            VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1,
                                            outputType="vtkPartitionedDataSet")

        def RequestInformation(self, request, in_info, out_info):
            info = out_info.GetInformationObject(0)
            info.Set(vtkStreamingDemandDrivenPipeline.TIME_STEPS(), times, len(times))
            info.Set(vtkStreamingDemandDrivenPipeline.TIME_RANGE(), [times[0], times[-1]], 2)
            return 1

        def RequestData(self, request, in_info, out_info):
            info = out_info.GetInformationObject(0)
            frame = int(round(info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP())))
            output = vtkPartitionedDataSet.GetData(out_info)
            for j, p in enumerate(mine):
                output.SetPartition(j, meshes[frame, p])
            return 1

    index = os.path.join(arguments.folder, "ranks%d.aoc" % ranks)
    # Each direction runs `repeat` times and the fastest counts (the busiest rank's time of that
    # run): on a shared machine the slower runs measure the neighbours, not the code.
    encode_seconds = encode_cpu = decode_seconds = decode_cpu = float("inf")
    ok = True
    for _ in range(arguments.repeat):
        writer = affineoctree.vtkAffineOctreePieceWriter()
        source = Pieces()
        writer.SetInputConnection(source.GetOutputPort())
        writer.SetFileName(index)
        writer.SetMaximumError(arguments.me)
        writer.SetNumberOfThreads(1)
        controller.Barrier()
        start, cpu_start = time.perf_counter(), time.process_time()
        ok = bool(writer.Write()) and ok
        cpu = time.process_time() - cpu_start
        controller.Barrier()
        seconds = time.perf_counter() - start
        if seconds < encode_seconds:
            encode_seconds, encode_cpu = seconds, cpu
    for _ in range(arguments.repeat):
        reader = affineoctree.vtkAffineOctreePieceReader()
        reader.SetFileName(index)
        reader.UpdateInformation()
        digests = {}
        controller.Barrier()
        start, cpu_start = time.perf_counter(), time.process_time()
        hashing, hashing_cpu = 0.0, 0.0
        for f, t in enumerate(times):
            reader.UpdateTimeStep(t, rank, ranks, 0)
            # The hashes (the check, not the decoding) are left out of the time.
            hash_start, hash_cpu_start = time.perf_counter(), time.process_time()
            output = reader.GetOutputDataObject(0)
            for p in range(output.GetNumberOfPartitions()):
                leaf = output.GetPartition(p)
                if leaf is not None:
                    points = vtk_to_numpy(leaf.GetPoints().GetData())
                    digests["%d/%d" % (p, f)] = hashlib.sha256(points.tobytes()).hexdigest()
            hashing += time.perf_counter() - hash_start
            hashing_cpu += time.process_time() - hash_cpu_start
        cpu = time.process_time() - cpu_start - hashing_cpu
        controller.Barrier()
        seconds = time.perf_counter() - start - hashing
        if seconds < decode_seconds:
            decode_seconds, decode_cpu = seconds, cpu

    sizes = [os.path.getsize(os.path.join(arguments.folder, name))
             for name in [os.path.basename(index)] +
             [os.path.join("ranks%d" % ranks, n) for n in os.listdir(os.path.join(arguments.folder, "ranks%d" % ranks))]]
    # Each rank's hashes through the scratch folder: simpler than a gather of strings.
    with open("%s.rank%d" % (arguments.result, rank), "w") as stream:
        json.dump({"ok": ok, "digests": digests, "encode_cpu": encode_cpu, "decode_cpu": decode_cpu}, stream)
    controller.Barrier()
    if rank == 0:
        digests, all_ok, cpu = {}, True, {"encode_cpu": 0.0, "decode_cpu": 0.0}
        for other in range(ranks):
            with open("%s.rank%d" % (arguments.result, other)) as stream:
                part = json.load(stream)
            digests.update(part["digests"])
            all_ok = all_ok and bool(part["ok"])
            for key in cpu:  # the busiest rank's processor time
                cpu[key] = max(cpu[key], part[key])
        with open(arguments.result, "w") as stream:
            json.dump({"ranks": ranks, "ok": all_ok,
                       "encode_seconds": encode_seconds, "decode_seconds": decode_seconds,
                       "encode_cpu_seconds": cpu["encode_cpu"], "decode_cpu_seconds": cpu["decode_cpu"],
                       "points": PIECES * side * side, "frames": frames, "bytes": sum(sizes),
                       "digests": digests}, stream)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--points-per-piece", type=int, default=1 << 20)
    parser.add_argument("--frames", type=int, default=4)
    parser.add_argument("--me", type=float, default=0.01, help="MaximumError (fraction of the root cube edge)")
    parser.add_argument("--ranks", default="1,2")
    parser.add_argument("--repeat", type=int, default=3,
                        help="runs of each direction in one MPI job; the fastest counts (default 3)")
    parser.add_argument("--scratch", default=os.path.join(PROJECT_ROOT, "build", "bench-scratch", "ranks"))
    parser.add_argument("--output", default=os.path.join(HERE, "results"))
    parser.add_argument("--pvbatch", default="pvbatch")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--folder", help=argparse.SUPPRESS)
    parser.add_argument("--result", help=argparse.SUPPRESS)
    arguments = parser.parse_args()
    if arguments.worker:
        worker(arguments)
        return None

    os.makedirs(arguments.scratch, exist_ok=True)
    os.makedirs(arguments.output, exist_ok=True)
    environment = dict(os.environ)
    environment["PYTHONPATH"] = os.path.join(PROJECT_ROOT, "build", "lib", "python3.11", "dist-packages")
    runs = []
    for ranks in [int(r) for r in arguments.ranks.split(",")]:
        result = os.path.join(arguments.scratch, "ranks%d.json" % ranks)
        command = ["mpiexec", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), arguments.pvbatch,
                   "--symmetric", os.path.abspath(__file__), "--worker", "--folder", arguments.scratch,
                   "--result", result, "--points-per-piece", str(arguments.points_per_piece),
                   "--frames", str(arguments.frames), "--me", str(arguments.me),
                   "--repeat", str(arguments.repeat)]
        subprocess.run(command, check=True, env=environment)
        with open(result) as stream:
            runs.append(json.load(stream))
    base = runs[0]
    lines = ["Fastest of %d runs of each direction, one MPI job per rank count.\n" % arguments.repeat,
             "| ranks | points | frames | file bytes | encode s | decode s | encode speed-up | decode speed-up "
             "| busiest rank's CPU s, encode / decode | CPU-time speed-up, encode / decode "
             "| decoded points identical to %d rank(s) |" % base["ranks"],
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for run in runs:
        lines.append("| %d | %d | %d | %d | %.2f | %.2f | %.2fx | %.2fx | %.2f / %.2f | %.2fx / %.2fx | %s |" % (
            run["ranks"], run["points"], run["frames"], run["bytes"], run["encode_seconds"], run["decode_seconds"],
            base["encode_seconds"] / run["encode_seconds"], base["decode_seconds"] / run["decode_seconds"],
            run["encode_cpu_seconds"], run["decode_cpu_seconds"],
            base["encode_cpu_seconds"] / run["encode_cpu_seconds"], base["decode_cpu_seconds"] / run["decode_cpu_seconds"],
            "yes" if run["digests"] == base["digests"] and run["ok"] else "NO"))
    table = "\n".join(lines)
    import machine_scaling  # beside this script; not needed by the pvbatch workers
    machine = machine_scaling.measure()
    table += "\n\nThis machine, two processes sharing nothing against one (machine_scaling.py):\n\n"
    table += machine_scaling.table(machine)
    print(table)
    with open(os.path.join(arguments.output, "ranks.md"), "w") as stream:
        stream.write(table + "\n")
    with open(os.path.join(arguments.output, "ranks.json"), "w") as stream:
        json.dump({"runs": [{key: value for key, value in run.items() if key != "digests"} for run in runs],
                   "machine_two_process_speedup": {name: row[2] for name, row in machine.items()}},
                  stream, indent=1)
    return 0 if all(run["digests"] == base["digests"] and run["ok"] for run in runs) else 1


if __name__ == "__main__":
    status = main()
    if status is not None:  # pvbatch workers end normally, which lets MPI shut down cleanly
        sys.exit(status)
