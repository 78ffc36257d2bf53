# Runnable examples; each also runs as a test so that it keeps working.
add_executable(AffineOctreeExample Cxx/AffineOctreeExample.cxx)
target_include_directories(AffineOctreeExample PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters/Testing/Cxx") # DeformingMeshSource.h, a synthetic animation
target_link_libraries(AffineOctreeExample PRIVATE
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
  add_test(NAME AffineOctree.Example.VTKPython
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/encode_with_vtk.py"
      "${affineoctree_example_output}/example_vtk.aoc")
  add_test(NAME AffineOctree.Example.PVPython
    COMMAND "$<TARGET_FILE:ParaView::pvpython>"
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/encode_with_pvpython.py"
      "${affineoctree_example_output}/pvpython")
  set_tests_properties(AffineOctree.Example.VTKPython AffineOctree.Example.PVPython PROPERTIES
    ENVIRONMENT "PYTHONPATH=${AFFINEOCTREE_PYTHONPATH}:${CMAKE_CURRENT_SOURCE_DIR}/Python;PV_PLUGIN_PATH=${AFFINEOCTREE_PLUGIN_DIRECTORY}")
endif()
