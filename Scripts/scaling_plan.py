"""Lays out the piece index of a data-parallel run and reports what each rank reads and writes.

    python3 Scripts/scaling_plan.py [--ranks 1000] [--frames 1000] [--terabytes 100] ...

The index is built byte for byte as Docs/FORMAT.md ("Piece index") specifies, with the file names
and block paths the piece writer gives (`<stem>/<stem>_<rank>_<leaf>.aoc`, one partition level),
so its size is the real one; piece file sizes are the run's volume spread evenly over the pieces.
Reported: the index size and how it grows with ranks and frames, what the writing ranks send to
rank 0, what each reading rank reads for a given number of reading ranks (the index, its pieces'
record headers when opening them, the packets of one frame and of a seek from a keyframe), and
the collective operations of a write. Used for the figures in Docs/SCALING.md.
"""
import argparse
import struct
import zlib

RECORD_HEADER = 9        # a 100 MB packet's varint descriptor (5 bytes) + check value (FORMAT.md, Frame record)
FILE_FRAME = 44 + 24     # a piece file's header and trailer


def piece_index(stem, ranks, pieces_per_rank, frames):
    """The index bytes for `ranks` writers holding `pieces_per_rank` partitions each."""
    out = bytearray(b"AOCTPIDX")
    out += struct.pack("<HHB3xII", 6, 0, 0, frames, ranks * pieces_per_rank)
    out += struct.pack("<%dd" % frames, *[0.01 * f for f in range(frames)])
    piece = 0
    for rank in range(ranks):
        for leaf in range(pieces_per_rank):
            name = ("%s/%s_%d_%d.aoc" % (stem, stem, rank, leaf)).encode()
            out += struct.pack("<I", len(name)) + name
            out += struct.pack("<IQI", frames, 1 << 40, 1)   # frames, file size, path depth 1
            out += struct.pack("<II", piece, 0)              # the partition, no name
            piece += 1
    out += struct.pack("<I", zlib.crc32(bytes(out)))
    return bytes(out)


def human(size):
    for unit in ("B", "KB", "MB", "GB", "TB"):
        if size < 1000 or unit == "TB":
            return "%.3g %s" % (size, unit)
        size /= 1000.0
    return "%.3g TB" % size


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ranks", type=int, default=1000, help="writing ranks")
    parser.add_argument("--pieces-per-rank", type=int, default=1)
    parser.add_argument("--frames", type=int, default=1000)
    parser.add_argument("--terabytes", type=float, default=100.0, help="compressed volume of the whole run")
    parser.add_argument("--keyframe-interval", type=int, default=50)
    parser.add_argument("--readers", default="100,1000,4000", help="reading rank counts to report")
    arguments = parser.parse_args()

    ranks, frames = arguments.ranks, arguments.frames
    pieces = ranks * arguments.pieces_per_rank
    index = piece_index("run", ranks, arguments.pieces_per_rank, frames)
    per_piece = (len(index) - 8 - 16 - 8 * frames - 4) / pieces
    piece_bytes = arguments.terabytes * 1e12 / pieces
    packet = piece_bytes / frames
    print("Layout: %d writing ranks x %d piece(s) = %d pieces, %d frames, %s compressed in all"
          % (ranks, arguments.pieces_per_rank, pieces, frames, human(arguments.terabytes * 1e12)))
    print("")
    print("Piece index: %s (%d bytes): 28 fixed, %d for the time values (8 a frame), %.1f per piece"
          % (human(len(index)), len(index), 8 * frames, per_piece))
    for scale_ranks, scale_frames in ((ranks * 10, frames), (ranks, frames * 10)):
        grown = piece_index("run", scale_ranks, arguments.pieces_per_rank, scale_frames)
        print("  at %d ranks x %d frames: %s" % (scale_ranks, scale_frames, human(len(grown))))
    print("")
    print("Write, per rank: its piece file(s), %s each (%s a frame), streamed; then %.0f bytes of its"
          % (human(piece_bytes), human(packet), per_piece * arguments.pieces_per_rank))
    print("  index entries to rank 0 (a gather of %s in all); rank 0 writes the %s index."
          % (human(per_piece * pieces), human(len(index))))
    print("  Collectives: %d all-reduces of one int (one a frame, so all ranks stop together), one at"
          % frames)
    print("  the end, one gather of lengths, one gather-v of the entries, one broadcast of the count.")
    print("")
    print("| reading ranks | pieces a rank | index read | record headers read to open them | one frame's packets "
          "| seek from a keyframe (worst) | whole series |")
    print("|---|---|---|---|---|---|---|")
    for readers in [int(r) for r in arguments.readers.split(",")]:
        share = -(-pieces // readers) if readers < pieces else 1
        headers = share * (FILE_FRAME + RECORD_HEADER * frames)
        print("| %d | %d%s | %s | %s | %s | %s | %s |" % (
            readers, share, "" if readers <= pieces else " (%d ranks idle)" % (readers - pieces),
            human(len(index)), human(headers), human(share * packet),
            human(share * packet * arguments.keyframe_interval), human(share * piece_bytes)))


if __name__ == "__main__":
    main()
