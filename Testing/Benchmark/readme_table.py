#!/usr/bin/env python3
"""Renders the README's results table from a benchmark report (results/latest.json): one line per
row (sequence, ME), with every peer's ratio, the paper and the paper mode beside the paper's
figures, speed against SZ3, decode against a plain copy and peak memory per vertex.

    /usr/bin/python3 Testing/Benchmark/readme_table.py            # prints the table
    /usr/bin/python3 Testing/Benchmark/readme_table.py --write    # replaces it in README.md

--write replaces the lines between the README's two markers (BEGIN_MARK and END_MARK).
"""
import argparse
import json
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT_ROOT = os.path.dirname(os.path.dirname(HERE))
BEGIN_MARK = "<!-- results table: Testing/Benchmark/readme_table.py --write -->"
END_MARK = "<!-- end of results table -->"
SWEEP_BEGIN_MARK = "<!-- tight-bound table: Testing/Benchmark/readme_table.py --write -->"
SWEEP_END_MARK = "<!-- end of tight-bound table -->"
# issue 10: a multiple of the best lossy peer below ME 1% (by ME in percent), and of fpzip and zstd-19 lossless
TIGHT_BOUND_TARGETS = {0.1: 2.0, 0.01: 2.0, 0.001: 1.5, 0.0001: 1.5}
LOSSLESS_TARGETS = {"fpzip": 1.3, "zstd19": 2.0}
TIGHT_BOUND_PEERS = ["sz3", "zfp", "qdelta_zstd19"]
TARGET_OVER_PAPER = 4  # issue 4: four times the paper's ratio
PAPER_MODE_TOLERANCE = 0.25  # issue 13: the paper mode within 25% of each table ratio

# (column title, codecs whose ratios the cell shows, joined by " / ")
PEER_COLUMNS = [
    ("SZ3", ["sz3"]),
    ("ZFP", ["zfp"]),
    ("zstd-19", ["zstd19"]),
    ("quant+delta+zstd", ["qdelta_zstd19"]),
    ("Draco (own order + permutation)", ["draco_fair"]),
    ("ParaView XML ZLib / LZ4 / LZMA", ["vtp_zlib", "vtp_lz4", "vtp_lzma"]),
]
PEER_NAMES = {"sz3": "SZ3", "zfp": "ZFP", "zstd19": "zstd-19", "qdelta_zstd19": "quant+delta+zstd",
              "draco": "Draco ordered", "draco_fair": "Draco", "fpzip": "fpzip",
              "vtp_zlib": "XML ZLib", "vtp_lz4": "XML LZ4", "vtp_lzma": "XML LZMA"}


def number(value):
    """A ratio: two decimals below 10, one above."""
    return f"{value:.2f}" if value < 10 else f"{value:.1f}"


def median_mvfs(result, kind, tag, frames, vertices):
    seconds = result.get(f"{kind}_seconds_{tag}") if result else None
    return frames * vertices / statistics.median(seconds) / 1e6 if seconds else None


def pair(first, second):
    if first is None:
        return ""
    return f"{first:.1f} / {second:.1f}" if second is not None else f"{first:.1f} / -"


def quotient(numerator, denominator):
    return f"{numerator / denominator:.2f}" if numerator and denominator else ""


def table(report):
    header = (["sequence", "ME", "aoctree", "paper", "target", "paper mode (/ paper)"] +
              [title for title, _ in PEER_COLUMNS] +
              ["x best peer", "KG %", "enc Mvf/s 1T / 2T", "dec Mvf/s 1T / 2T", "SZ3 enc / dec Mvf/s",
               "enc / SZ3", "dec / SZ3", "2T / 1T enc / dec", "dec / copy", "peak B/vertex"])
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in report["rows"]:
        if row["me_percent"] < 1:
            continue  # the tight bounds and lossless have a table of their own
        results = {r["codec"]: r for r in row["results"] if "error" not in r}
        failed = {r["codec"]: r["error"] for r in row["results"] if "error" in r}
        mine = results.get("aoctree")
        paper = (row.get("paper") or {}).get("ratio")
        frames, vertices = row["frames"], row["vertices"]

        def ratio_of(codec):
            if codec in failed:
                return "failed"
            result = results.get(codec)
            if result is None:
                return "-"
            return number(result["ratio"]) + ("" if result["held"] else " (broke ME)")

        paper_mode = results.get("aoctree_paper")
        paper_mode_cell = ""
        if paper_mode:
            paper_mode_cell = f"{number(paper_mode['ratio'])} ({paper_mode['ratio'] / paper:.2f})" if paper else \
                number(paper_mode["ratio"])
        held_peers = [r for codec, r in results.items() if not codec.startswith("aoctree") and r["held"]]
        best = max(held_peers, key=lambda r: r["ratio"], default=None)
        sz3 = results.get("sz3")
        enc = [median_mvfs(mine, "encode", tag, frames, vertices) for tag in ("1t", "all")]
        dec = [median_mvfs(mine, "decode", tag, frames, vertices) for tag in ("1t", "all")]
        # A peer's timings are one list per kind (one thread), aoctree's one per thread count.
        sz3_speed = ([frames * vertices / statistics.median(sz3[f"{kind}_seconds"]) / 1e6 for kind in ("encode", "decode")]
                     if sz3 else [None, None])
        cells = [f"{row['label'].replace(' (generated)', '')} ({frames}{' x ' + format(vertices, ',') if vertices >= 10 ** 5 else ''})",
                 f"{row['me_percent']:g}%",
                 ratio_of("aoctree") if (mine or "aoctree" in failed) else "-",
                 number(paper) if paper else "n/a", number(TARGET_OVER_PAPER * paper) if paper else "",
                 paper_mode_cell]
        cells += [" / ".join(ratio_of(codec) for codec in codecs) for _, codecs in PEER_COLUMNS]
        cells += [f"{mine['ratio'] / best['ratio']:.2f} ({PEER_NAMES[best['codec']]})" if mine and best else "",
                  f"{mine['kg']:.2f}" if mine else "", pair(*enc), pair(*dec), pair(*sz3_speed),
                  quotient(enc[0], sz3_speed[0]), quotient(dec[0], sz3_speed[1]),
                  f"{quotient(enc[1], enc[0])} / {quotient(dec[1], dec[0])}" if enc[1] else "",
                  f"{mine['decode_fraction_of_copy_1t']:.3f}" if mine and "decode_fraction_of_copy_1t" in mine else "",
                  f"{mine['peak_bytes_per_vertex']:.0f}" if mine and "peak_bytes_per_vertex" in mine else ""]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def me_cell(me_percent):
    return "lossless" if me_percent == 0 else f"{me_percent / 100:g}"


def tight_bound_table(report):
    """The rows below ME 1% and the lossless rows, each against issue 10's target."""
    header = ["sequence", "ME", "aoctree", "SZ3", "ZFP", "quant+delta+zstd", "fpzip", "zstd-19",
              "x best peer (target)", "met", "enc / dec Mvf/s 1T"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in report["rows"]:
        if row["me_percent"] >= 1:
            continue
        results = {r["codec"]: r for r in row["results"] if "error" not in r}
        mine = results.get("aoctree")
        if mine is None:
            continue
        frames, vertices = row["frames"], row["vertices"]

        def ratio_of(codec):
            result = results.get(codec)
            return "" if result is None else number(result["ratio"]) + ("" if result["held"] else " (broke ME)")

        if row["me_percent"] == 0:
            against = [(codec, target) for codec, target in LOSSLESS_TARGETS.items() if codec in results]
        else:
            held = [results[c] for c in TIGHT_BOUND_PEERS if c in results and results[c]["held"]]
            best = max(held, key=lambda r: r["ratio"], default=None)
            target = TIGHT_BOUND_TARGETS.get(row["me_percent"])
            against = [(best["codec"], target)] if best and target else []
        multiples = [(codec, mine["ratio"] / results[codec]["ratio"], target) for codec, target in against]
        met = all(multiple >= target for _, multiple, target in multiples) and mine["held"]
        speeds = [median_mvfs(mine, kind, "1t", frames, vertices) for kind in ("encode", "decode")]
        cells = [f"{row['label'].replace(' (generated)', '')} ({frames})", me_cell(row["me_percent"]),
                 ratio_of("aoctree"), ratio_of("sz3"), ratio_of("zfp"), ratio_of("qdelta_zstd19"),
                 ratio_of("fpzip"), ratio_of("zstd19"),
                 "; ".join(f"{multiple:.2f} {PEER_NAMES[codec]} ({target:g})" for codec, multiple, target in multiples),
                 ("yes" if met else "**no**") if multiples else "",
                 pair(*speeds)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def paper_mode_notes(report):
    """One line per paper row where the paper mode is more than 25% from the table's ratio."""
    notes = []
    for row in report["rows"]:
        paper_mode = next((r for r in row["results"] if r["codec"] == "aoctree_paper" and "error" not in r), None)
        if paper_mode and row.get("paper"):
            quotient_to_paper = paper_mode["ratio"] / row["paper"]["ratio"]
            if abs(quotient_to_paper - 1) > PAPER_MODE_TOLERANCE:
                notes.append(f"{row['label']} {row['me_percent']:g}%: {quotient_to_paper:.2f}x the paper")
    return notes


def replace_between_marks(text, table_text, begin_mark=BEGIN_MARK, end_mark=END_MARK):
    begin, end = text.find(begin_mark), text.find(end_mark)
    if begin < 0 or end < begin:
        raise ValueError(f"the README has no '{begin_mark}' ... '{end_mark}' section")
    return text[:begin + len(begin_mark)] + "\n" + table_text + text[end:]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", default=os.path.join(HERE, "results", "latest.json"), help="the benchmark report")
    parser.add_argument("--readme", default=os.path.join(PROJECT_ROOT, "README.md"), help="the README to update")
    parser.add_argument("--write", action="store_true", help="replace the table in the README")
    arguments = parser.parse_args()
    with open(arguments.json) as handle:
        report = json.load(handle)
    table_text = table(report)
    outside = paper_mode_notes(report)
    if outside:
        table_text += "\nPaper mode more than 25% from the paper: " + "; ".join(outside) + ".\n"
    sweep_text = tight_bound_table(report)
    if not arguments.write:
        sys.stdout.write(table_text + "\n" + sweep_text)
        return 0
    with open(arguments.readme) as handle:
        text = handle.read()
    try:
        text = replace_between_marks(text, table_text)
        text = replace_between_marks(text, sweep_text, SWEEP_BEGIN_MARK, SWEEP_END_MARK)
    except ValueError as error:
        sys.exit(f"{arguments.readme}: {error}")
    with open(arguments.readme, "w") as handle:
        handle.write(text)
    print(f"{arguments.readme}: results table replaced ({len(report['rows'])} rows)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
