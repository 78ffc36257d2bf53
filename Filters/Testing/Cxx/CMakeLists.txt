add_executable(TestAffineOctreePipeline TestAffineOctreePipeline.cxx)
target_link_libraries(TestAffineOctreePipeline PRIVATE
  AffineOctree::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
set(affineoctree_test_output "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${affineoctree_test_output}")
add_test(NAME AffineOctree.VTK.Pipeline
  COMMAND TestAffineOctreePipeline "${affineoctree_test_output}")

add_executable(TestAffineOctreeScrubbing TestAffineOctreeScrubbing.cxx)
target_link_libraries(TestAffineOctreeScrubbing PRIVATE
  AffineOctree::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
add_test(NAME AffineOctree.VTK.Scrubbing
  COMMAND TestAffineOctreeScrubbing "${affineoctree_test_output}")
