# Unit tests of the VTK-free codec core. Each test is one executable; add one with
#   add_aoc_core_test(TestSomething TestSomething.cpp [command-line arguments...])
function(add_aoc_core_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE AffineOctreeCore)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_test(NAME AffineOctreeCore.${name} COMMAND ${name} ${ARGN})
endfunction()

add_aoc_core_test(TestContainer TestContainer.cpp)
add_aoc_core_test(TestPaperCodec TestPaperCodec.cpp)
add_aoc_core_test(TestCorruptionSweep TestCorruptionSweep.cpp)
add_aoc_core_test(TestCodecGuarantees TestCodecGuarantees.cpp)
add_aoc_core_test(TestEdgeCases TestEdgeCases.cpp)
# Decodes the golden files in Data/ (Scripts/regenerate-golden.sh rewrites them).
add_aoc_core_test(TestGoldenFile TestGoldenFile.cpp "${CMAKE_CURRENT_SOURCE_DIR}/../../../Data")
# The fuzz seed corpus and the reproducers of fixed fuzzer findings, replayed through the fuzz
# target with the ordinary compiler.
add_aoc_core_test(TestFuzzCorpus Fuzz/ReplayFuzzInputs.cpp "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/corpus"
  "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/regressions")
target_sources(TestFuzzCorpus PRIVATE Fuzz/FuzzAocFile.cpp)
add_aoc_core_test(TestPredictiveMode TestPredictiveMode.cpp)
add_aoc_core_test(TestPrecision TestPrecision.cpp)
add_aoc_core_test(TestTopologyCoder TestTopologyCoder.cpp)
# Reads the shared .npz sequences with the command-line tool's reader, which needs only zlib.
find_package(ZLIB REQUIRED)
set(aoc_npz_reader_dir "${CMAKE_CURRENT_SOURCE_DIR}/../../../Tools/aoctree")
target_sources(TestPredictiveMode PRIVATE "${aoc_npz_reader_dir}/NpzArchive.cxx")
target_include_directories(TestPredictiveMode PRIVATE "${aoc_npz_reader_dir}")
target_link_libraries(TestPredictiveMode PRIVATE ZLIB::ZLIB)
target_sources(TestTopologyCoder PRIVATE "${aoc_npz_reader_dir}/NpzArchive.cxx")
target_include_directories(TestTopologyCoder PRIVATE "${aoc_npz_reader_dir}")
target_link_libraries(TestTopologyCoder PRIVATE ZLIB::ZLIB)

option(AOC_BUILD_FUZZERS "Build the libFuzzer target (needs clang and -fsanitize=fuzzer)" OFF)
if(AOC_BUILD_FUZZERS)
  add_subdirectory(Fuzz)
endif()
