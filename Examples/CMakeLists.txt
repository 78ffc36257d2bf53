# Runnable examples; each also runs as a test so that it keeps working. Built either inside the
# project's build, or on its own against an installed AffineOctree, as any other project would:
#   cmake -S Examples -B build-examples -DCMAKE_PREFIX_PATH=<install prefix>
# (Testing/Install does that in CI).
cmake_minimum_required(VERSION 3.16)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(AffineOctreeExamples LANGUAGES C CXX)
  include(CTest)
  find_package(AffineOctree 1.0 REQUIRED)
  set(affineoctree_examples_python "${AffineOctree_PYTHON_EXECUTABLE}")
  set(affineoctree_examples_pythonpath "${AffineOctree_PYTHONPATH}")
  get_filename_component(affineoctree_examples_plugin_directory "${AffineOctree_PLUGIN_FILE}" DIRECTORY)
else()
  set(affineoctree_examples_python "${Python3_EXECUTABLE}")
  set(affineoctree_examples_pythonpath "${AFFINEOCTREE_PYTHONPATH}")
  set(affineoctree_examples_plugin_directory "${AFFINEOCTREE_PLUGIN_DIRECTORY}")
endif()

add_executable(AffineOctreeExample Cxx/AffineOctreeExample.cxx)
target_include_directories(AffineOctreeExample PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/Testing/Cxx") # DeformingMeshSource.h, a synthetic animation
target_link_libraries(AffineOctreeExample PRIVATE
  AffineOctree::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)

add_executable(UnstructuredGridExample Cxx/UnstructuredGridExample.cxx)
target_include_directories(UnstructuredGridExample PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/Testing/Cxx") # DeformingGridSource.h, a synthetic simulation
target_link_libraries(UnstructuredGridExample PRIVATE
  AffineOctree::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)

if(BUILD_TESTING)
  set(affineoctree_example_output "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
  file(MAKE_DIRECTORY "${affineoctree_example_output}")
  add_test(NAME AffineOctree.Example.Cxx
    COMMAND AffineOctreeExample "${affineoctree_example_output}/example_cxx.aoc")
  add_test(NAME AffineOctree.Example.CxxArguments
    COMMAND "${CMAKE_COMMAND}" "-DEXAMPLE=$<TARGET_FILE:AffineOctreeExample>"
      "-DWORK=${affineoctree_example_output}/arguments"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunExampleArgumentsTest.cmake")
  add_test(NAME AffineOctree.Example.CxxUnstructuredGrid
    COMMAND UnstructuredGridExample "${affineoctree_example_output}/example_grid_cxx.aoc")
  add_test(NAME AffineOctree.Example.VTKPython
    COMMAND "${affineoctree_examples_python}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/encode_with_vtk.py"
      "${affineoctree_example_output}/example_vtk.aoc")
  add_test(NAME AffineOctree.Example.VTKPythonUnstructuredGrid
    COMMAND "${affineoctree_examples_python}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/encode_grid_with_vtk.py"
      "${affineoctree_example_output}/example_grid_vtk.aoc")
  add_test(NAME AffineOctree.Example.PVPython
    COMMAND "$<TARGET_FILE:ParaView::pvpython>"
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/encode_with_pvpython.py"
      "${affineoctree_example_output}/pvpython")
  set_tests_properties(AffineOctree.Example.VTKPython AffineOctree.Example.VTKPythonUnstructuredGrid
    AffineOctree.Example.PVPython PROPERTIES
    ENVIRONMENT "PYTHONPATH=${affineoctree_examples_pythonpath}:${CMAKE_CURRENT_SOURCE_DIR}/Python;PV_PLUGIN_PATH=${affineoctree_examples_plugin_directory}")
endif()
