# Unit tests of the VTK-free codec core. Each test is one executable; add one with
#   add_aoc_core_test(TestSomething TestSomething.cpp [command-line arguments...])
function(add_aoc_core_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE AffineOctreeCore)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_test(NAME AffineOctreeCore.${name} COMMAND ${name} ${ARGN})
endfunction()

# Also checks the order of the blocks Docs/FORMAT.md describes.
add_aoc_core_test(TestContainer TestContainer.cpp "${CMAKE_CURRENT_SOURCE_DIR}/../../../Docs/FORMAT.md")
add_aoc_core_test(TestPaperCodec TestPaperCodec.cpp)
add_aoc_core_test(TestCorruptionSweep TestCorruptionSweep.cpp)
add_aoc_core_test(TestCodecGuarantees TestCodecGuarantees.cpp)
add_aoc_core_test(TestEdgeCases TestEdgeCases.cpp)
# 32-bit point ids and offsets: refused values and meshes at every way in.
add_aoc_core_test(TestCellIdWidth TestCellIdWidth.cpp)
# The coders' own rounding and bit counting against the standard library's.
add_aoc_core_test(TestArithmetic TestArithmetic.cpp)
add_aoc_core_test(TestCheckpoints TestCheckpoints.cpp)
add_aoc_core_test(TestSharedTopology TestSharedTopology.cpp)
# Crafted packets declaring 1e8 and 1e9 points, decoded in capped child processes.
add_aoc_core_test(TestDecodeMemoryBounds TestDecodeMemoryBounds.cpp)
# Decodes the golden files in Data/ (Scripts/regenerate-golden.sh rewrites them).
add_aoc_core_test(TestGoldenFile TestGoldenFile.cpp "${CMAKE_CURRENT_SOURCE_DIR}/../../../Data")
# The fuzz seed corpus and the reproducers of fixed fuzzer findings, replayed through the fuzz
# target with the ordinary compiler.
add_aoc_core_test(TestFuzzCorpus Fuzz/ReplayFuzzInputs.cpp "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/corpus"
  "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/regressions")
target_sources(TestFuzzCorpus PRIVATE Fuzz/FuzzAocFile.cpp)
# Chicken at ME 1% from the shared data beside the repository (skipped if absent).
add_aoc_core_test(TestPredictiveMode TestPredictiveMode.cpp "${CMAKE_CURRENT_SOURCE_DIR}/../../../../shared/data")
add_aoc_core_test(TestPrecision TestPrecision.cpp)
add_aoc_core_test(TestDeviationTrials TestDeviationTrials.cpp)
add_aoc_core_test(TestLongTermReference TestLongTermReference.cpp)
# The shared meshes' round trips read the data beside the repository (skipped if absent).
add_aoc_core_test(TestTopologyCoder TestTopologyCoder.cpp "${CMAKE_CURRENT_SOURCE_DIR}/../../../../shared/data")
# Large meshes: their polys coded in parts, the same bytes on any thread count.
add_aoc_core_test(TestTopologyParts TestTopologyParts.cpp)
# The connectivity coder's per-point tables: resident only where written.
add_aoc_core_test(TestZeroedArray TestZeroedArray.cpp)
# The edge tables in huge pages.
add_aoc_core_test(TestLargePageAllocator TestLargePageAllocator.cpp)
# The predictive mode's mesh neighbour lists, the same on any thread count.
add_aoc_core_test(TestNeighbourLists TestNeighbourLists.cpp)
add_aoc_core_test(TestCellNeighbours TestCellNeighbours.cpp)
# The predicted frames' 16-bit code magnitudes and their 32-bit escapes.
add_aoc_core_test(TestCodeMagnitudeTable TestCodeMagnitudeTable.cpp)
add_aoc_core_test(TestCellCoder TestCellCoder.cpp "${CMAKE_CURRENT_SOURCE_DIR}/../../../Data")
# Against zstd-19 on the raw VTK arrays of Data/beam_strike.npz and a hexahedral block.
add_aoc_core_test(TestCellCompression TestCellCompression.cpp "${CMAKE_CURRENT_SOURCE_DIR}/../../../Data")
add_aoc_core_test(TestStillFrames TestStillFrames.cpp)
add_aoc_core_test(TestRootCube TestRootCube.cpp)
add_aoc_core_test(TestFieldArrays TestFieldArrays.cpp)
# The field encoder's per-value passes (range, bounds, largest errors, tuple norms), per component.
add_aoc_core_test(TestFieldValuePasses TestFieldValuePasses.cpp)
# skfem_plate_impact's fields, from the shared data beside the repository (skipped if absent).
add_aoc_core_test(TestPlateFields TestPlateFields.cpp "${CMAKE_CURRENT_SOURCE_DIR}/../../../../shared/data")
# Vibrating fields: a synthetic sphere and Data/beam_strike.npz's fields, in both modes.
add_aoc_core_test(TestFieldRecurrences TestFieldRecurrences.cpp "${CMAKE_CURRENT_SOURCE_DIR}/../../../Data")
add_aoc_core_test(TestPieceIndex TestPieceIndex.cpp)
# The encoder's carried recurrence fits equal the fits summed afresh, bit for bit.
add_aoc_core_test(TestRecurrenceFits TestRecurrenceFits.cpp)
# Read the shared .npz sequences with the command-line tool's reader (AffineOctreeNpz).
target_link_libraries(TestPredictiveMode PRIVATE AffineOctreeNpz)
target_link_libraries(TestTopologyCoder PRIVATE AffineOctreeNpz)
target_link_libraries(TestCellCoder PRIVATE AffineOctreeNpz)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
target_link_libraries(TestCellCompression PRIVATE AffineOctreeNpz PkgConfig::ZSTD)
target_link_libraries(TestPlateFields PRIVATE AffineOctreeNpz)
target_link_libraries(TestFieldRecurrences PRIVATE AffineOctreeNpz)

option(AOC_BUILD_FUZZERS "Build the libFuzzer target (needs clang and -fsanitize=fuzzer)" OFF)
if(AOC_BUILD_FUZZERS)
  add_subdirectory(Fuzz)
endif()
