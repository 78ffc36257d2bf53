"""Run by pvpython for benchmark.py --huge: decodes every frame of an .aoc through the plugin's
reader, encodes the decoded series again through its encoder and writer (SaveData), and prints one
JSON line: frames, vertices, seconds of each half and the process's own peak RSS (VmHWM, which an
exec'd process does not inherit).

    pvpython pvpython_roundtrip.py PLUGIN.so INPUT.aoc OUTPUT.aoc MAX_ERROR
"""
import json
import sys
import time

from paraview.simple import LoadPlugin, OpenDataFile, SaveData, servermanager  # noqa: E402


def peak_rss_kib():
    with open("/proc/self/status") as handle:
        for line in handle:
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    raise RuntimeError("no VmHWM in /proc/self/status")


def main(plugin, source, target, max_error):
    LoadPlugin(plugin, remote=False, ns=globals())
    reader = OpenDataFile(source)
    steps = list(reader.TimestepValues)
    start = time.perf_counter()
    vertices = None
    for step in steps:
        reader.UpdatePipeline(step)
        vertices = reader.GetDataInformation().GetNumberOfPoints()
    decode_seconds = time.perf_counter() - start
    encoder = globals()["AffineOctreeEncoder"](Input=reader, MaximumError=max_error)
    start = time.perf_counter()
    SaveData(target, proxy=encoder)
    encode_seconds = time.perf_counter() - start
    servermanager.Disconnect()
    print(json.dumps({"frames": len(steps), "vertices": vertices, "decode_seconds": decode_seconds,
                      "encode_seconds": encode_seconds, "peak_rss_kib": peak_rss_kib()}))


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]))
