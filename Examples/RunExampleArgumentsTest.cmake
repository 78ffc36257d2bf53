# AffineOctreeExample's arguments: --help prints the usage and exits 0, an unknown option or a
# second argument exits 2 with the reason on stderr, and none of them writes a file (the example
# once wrote its animation to a file named "--help").
#   cmake -DEXAMPLE=path/to/AffineOctreeExample -DWORK=scratch/folder -P RunExampleArgumentsTest.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(run_example expected_code expected_stdout expected_stderr)
  execute_process(COMMAND "${EXAMPLE}" ${ARGN}
    WORKING_DIRECTORY "${WORK}"
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code STREQUAL "${expected_code}")
    message(FATAL_ERROR "AffineOctreeExample ${ARGN}: exit code ${code}, expected ${expected_code}\n${out}${err}")
  endif()
  if(NOT out MATCHES "${expected_stdout}" OR NOT err MATCHES "${expected_stderr}")
    message(FATAL_ERROR "AffineOctreeExample ${ARGN}: unexpected output\nstdout: ${out}\nstderr: ${err}")
  endif()
  file(GLOB written "${WORK}/*")
  if(written)
    message(FATAL_ERROR "AffineOctreeExample ${ARGN} wrote ${written}")
  endif()
endfunction()

run_example(0 "^usage: AffineOctreeExample \\[OUTPUT.aoc\\]\n.*Exit codes" "^$" --help)
run_example(0 "^usage: AffineOctreeExample" "^$" -h)
run_example(2 "^$" "^AffineOctreeExample: unknown option --frames\nusage: " --frames)
run_example(2 "^$" "^AffineOctreeExample: too many arguments\nusage: " a.aoc b.aoc)
