#!/usr/bin/env bash
# Runs the benchmark in a venv that has the peers. Arguments go to benchmark.py (see --help), e.g.
#   Testing/Benchmark/run.sh --quick
#   Testing/Benchmark/run.sh --datasets chicken --me 1,5 --codec-args "--mode paper"
# Environment: AOC_BENCH_VENV (default build/bench-venv), AOC_SHARED_DATA (default ../shared/data).
# A peer that pip cannot install is not fatal: its log stays in the venv and the benchmark reports
# it as missing, with pip's reason.
set -euo pipefail

project_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
venv="${AOC_BENCH_VENV:-$project_root/build/bench-venv}"

if [ ! -x "$venv/bin/python" ]; then
  # Debian's python3 carries numpy and matplotlib; the pyenv python3 on PATH may not.
  /usr/bin/python3 -m venv --system-site-packages "$venv"
fi

# module name to import, then the pip requirement that provides it
peers=(
  "numpy numpy"
  "matplotlib matplotlib"
  "scipy scipy"
  "pysz pysz"
  "zfpy zfpy==1.0.1"
  "zstandard zstandard"
  "DracoPy DracoPy"
  "fpzip fpzip"
)
for peer in "${peers[@]}"; do
  read -r module requirement <<<"$peer"
  if ! "$venv/bin/python" -c "import $module" 2>/dev/null; then
    echo "installing $requirement into $venv"
    if ! "$venv/bin/python" -m pip install --disable-pip-version-check -q "$requirement" \
      >"$venv/pip-$module.log" 2>&1; then
      echo "warning: pip could not install $requirement (see $venv/pip-$module.log); it will be reported missing" >&2
    fi
  fi
done

exec "$venv/bin/python" "$project_root/Testing/Benchmark/benchmark.py" "$@"
