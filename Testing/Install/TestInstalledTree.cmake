# cmake -P script behind AffineOctree.Install.FindPackage (see CMakeLists.txt for the arguments).
# Fails with the first step that goes wrong and its output.

# run(DESCRIPTION COMMAND...): runs the command, fails the test with its output unless it succeeds.
function(run description)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${description} failed (${status}):\n${output}")
  endif()
  message(STATUS "${description}: ok")
endfunction()

set(prefix "${WORK_DIRECTORY}/prefix")
set(examples_build "${WORK_DIRECTORY}/examples")
file(REMOVE_RECURSE "${WORK_DIRECTORY}")
file(MAKE_DIRECTORY "${WORK_DIRECTORY}")

run("cmake --install into ${prefix}" "${CMAKE_COMMAND}" --install "${BUILD_DIRECTORY}" --prefix "${prefix}")
foreach(installed IN ITEMS
    lib/cmake/AffineOctree/AffineOctreeConfig.cmake
    lib/cmake/AffineOctree/AffineOctreeConfigVersion.cmake
    lib/cmake/AffineOctree/AffineOctree-targets.cmake
    include/AffineOctree/vtkAffineOctreeEncoder.h
    bin/plugins/AffineOctree/AffineOctree.so)
  if(NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "the install has no ${installed}")
  endif()
endforeach()

# Only the install prefix tells CMake where AffineOctree is; the compiler and its cache come along.
set(configure_arguments -G "${GENERATOR}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_C_COMPILER=${C_COMPILER}"
  "-DCMAKE_PREFIX_PATH=${prefix}")
if(COMPILER_LAUNCHER)
  list(APPEND configure_arguments "-DCMAKE_CXX_COMPILER_LAUNCHER=${COMPILER_LAUNCHER}")
endif()
run("configure Examples/ against the install" "${CMAKE_COMMAND}" -S "${EXAMPLES_SOURCE}"
  -B "${examples_build}" ${configure_arguments})
run("build Examples/" "${CMAKE_COMMAND}" --build "${examples_build}")
run("the examples' tests against the install" "${CMAKE_CTEST_COMMAND}" --test-dir "${examples_build}"
  --output-on-failure)

# The version file: a later major version must be refused, naming the version found.
set(consumer "${WORK_DIRECTORY}/next-major")
file(MAKE_DIRECTORY "${consumer}")
string(REGEX MATCH "^[0-9]+" major "${PROJECT_VERSION}")
math(EXPR next_major "${major} + 1")
file(WRITE "${consumer}/CMakeLists.txt"
  "cmake_minimum_required(VERSION 3.16)\nproject(NextMajor LANGUAGES NONE)\n"
  "find_package(AffineOctree ${next_major}.0 REQUIRED)\n")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${consumer}" -B "${consumer}/build"
  "-DCMAKE_PREFIX_PATH=${prefix}" RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(status EQUAL 0 OR NOT output MATCHES "version: ${PROJECT_VERSION}")
  message(FATAL_ERROR "find_package(AffineOctree ${next_major}.0) should fail naming ${PROJECT_VERSION}:\n${output}")
endif()
message(STATUS "find_package(AffineOctree ${next_major}.0) refused: ok")
