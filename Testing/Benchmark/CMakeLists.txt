# ctest checks of the benchmark's own pieces (no timing, no shared data): the generated torus, the
# streamed checks, the ParaView XML round trip, Draco's permutation, the README table. The Draco
# round trip needs the bench venv (Testing/Benchmark/run.sh makes it): it runs there when the venv
# existed at configure time, and is skipped, saying so, by Debian's python3.
set(benchmark_rows_test "${CMAKE_CURRENT_SOURCE_DIR}/test_benchmark_rows.py")
add_test(NAME benchmark.rows COMMAND "${Python3_EXECUTABLE}" "${benchmark_rows_test}" -v)
set(benchmark_venv_python "${PROJECT_BINARY_DIR}/bench-venv/bin/python")
if(EXISTS "${benchmark_venv_python}")
  add_test(NAME benchmark.rows_bench_venv COMMAND "${benchmark_venv_python}" "${benchmark_rows_test}" -v)
endif()
