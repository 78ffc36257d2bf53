#!/usr/bin/env bash
# Builds the project, makes the sample animation if needed (Data/sample_wave.npz, and the same
# frames as Data/out/original/sample_wave.pvd: open that one in ParaView to apply the encoder to
# an original series), compresses it at ME = 1% of the root cube, decodes it to
# Data/out/sample_wave_decoded.pvd and checks the bound.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${AOC_BUILD_DIR:-$root/build}" # another folder for development builds
bash "$root/Scripts/setup.sh"

sample="$root/Data/sample_wave.npz"
out="$root/Data/out"
tool="$build/bin/aoctree"
original="$out/original/sample_wave.pvd"
if [[ ! -f "$sample" || ! -f "$original" ]]; then
  /usr/bin/python3 "$root/Scripts/make_sample.py" --output "$sample" --pvd "$(dirname "$original")"
fi

"$tool" encode "$sample" "$out/sample_wave.aoc" --max-error 0.01 --force
"$tool" decode "$out/sample_wave.aoc" "$out/sample_wave_decoded.pvd" --force
# The check reads the decoded .pvd back and measures every vertex of every frame itself.
/usr/bin/python3 "$root/Testing/CLI/cli_check.py" bound "$sample" "$out/sample_wave_decoded.pvd" 0.01 \
  "$out/sample_wave.aoc"
echo "demo: original animation in $original (apply the encoder to it in ParaView)"
echo "demo: decoded animation in $out/sample_wave_decoded.pvd"
