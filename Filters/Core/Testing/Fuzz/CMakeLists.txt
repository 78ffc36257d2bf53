# libFuzzer target for the reader and decoder. Configure the core with clang++,
# -DAOC_BUILD_FUZZERS=ON and CMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
# (Scripts/fuzz.sh does all of it).
# RecordMutator.cpp: record-level mutations and splices of .aoc inputs (libFuzzer only).
add_executable(FuzzAocFile FuzzAocFile.cpp RecordMutator.cpp)
target_link_libraries(FuzzAocFile PRIVATE AffineOctreeCore)
target_link_options(FuzzAocFile PRIVATE -fsanitize=fuzzer)

add_executable(MakeFuzzSeeds MakeFuzzSeeds.cpp)
target_link_libraries(MakeFuzzSeeds PRIVATE AffineOctreeCore)
target_include_directories(MakeFuzzSeeds PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
