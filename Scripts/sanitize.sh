#!/usr/bin/env bash
# Builds the whole project (codec core, VTK module, Python package, ParaView plugin, CLI, examples,
# tests) with AddressSanitizer + UndefinedBehaviorSanitizer in its own folder (build-asan) and runs
# the whole ctest suite under them. Every sanitizer report aborts the process that triggered it, so
# a clean run means no report at all.
#
#   Scripts/sanitize.sh [extra ctest arguments for every pass, e.g. --timeout 900]
#
# Two passes, because the Python and ParaView tests run interpreters that are not instrumented:
# 1. the tests whose programs are ours (C++ tests, examples, aoctree through cli_check.py), with
#    leak detection;
# 2. the tests run by python3, pvpython, pvbatch under mpiexec and the ParaView GUI, which load our
#    instrumented libraries into those interpreters: the ASan and UBSan runtimes are preloaded (they
#    must come first in the library list) and leak detection is off (LeakSanitizer reports leaks
#    in `python3 -c pass` alone, and every leak's stack runs through the interpreter, so no
#    suppression could single out ours; pass 1 checks our VTK classes for leaks from C++); the
#    other checks stay on but one, below.
#
# Environment: AOC_ASAN_BUILD (build folder, default build-asan), AOC_ASAN_JOBS (default 2).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${AOC_ASAN_BUILD:-$root/build-asan}"
jobs="${AOC_ASAN_JOBS:-2}"

sanitize="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# -O1 -g1: optimized enough for the tests to run quickly under the sanitizers, and stack traces
# still name file and line.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DBUILD_TESTING=ON \
  -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DCMAKE_C_FLAGS_DEBUG="-O1 -g1" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DCMAKE_C_FLAGS="$sanitize" -DCMAKE_CXX_FLAGS="$sanitize" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined" >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
ninja -C "$build" -j "$jobs"

common_asan="halt_on_error=1:abort_on_error=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
interpreted='^AffineOctree\.(Example\.(VTKPython|PVPython)|Python\.|ParaView\.)'
status=0
# run_tests DESCRIPTION ASAN_OPTIONS CTEST_ARGUMENTS...: records a failure and goes on.
run_tests()
{
  echo "sanitize: $1"
  ASAN_OPTIONS="$2" ctest --test-dir "$build" --output-on-failure "${@:3}" || status=1
}

# The pip tests build the package anew with pip's own flags, not these: nothing of ours there is
# instrumented, so they run in test.sh only.
run_tests "pass 1, our programs (leak detection on)" \
  "$common_asan:strict_string_checks=1:detect_leaks=1" -j "$jobs" -E "$interpreted|^cli\.|^pip\." "$@"
# One at a time: the cli tests share a work folder, and the failure tests check that it holds no
# temporary file, which a concurrent encode or decode may have there.
run_tests "pass 1, the command-line tool's tests (leak detection on)" \
  "$common_asan:strict_string_checks=1:detect_leaks=1" -R '^cli\.' "$@"
# No strict_string_checks here: the GUI's libxkbcommon-x11 hands strndup a buffer that is not
# NUL-terminated, which strndup allows but that check reports.
LD_PRELOAD="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)" \
  run_tests "pass 2, Python, pvpython, pvbatch (MPI) and the GUI with the runtimes preloaded" \
  "$common_asan:detect_leaks=0" -j "$jobs" -R "$interpreted" "$@"
exit "$status"
