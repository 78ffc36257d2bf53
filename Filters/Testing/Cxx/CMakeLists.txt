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

# Unstructured grids with point, cell and field arrays of every kind through every VTK path.
add_executable(TestAffineOctreeUnstructured TestAffineOctreeUnstructured.cxx)
target_link_libraries(TestAffineOctreeUnstructured PRIVATE
  AffineOctree::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
add_test(NAME AffineOctree.VTK.UnstructuredArrays
  COMMAND TestAffineOctreeUnstructured "${affineoctree_test_output}")
