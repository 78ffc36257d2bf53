# Installs AffineOctreeConfig.cmake and its version file beside the targets file that
# vtk_module_build writes for INSTALL_EXPORT AffineOctree (AffineOctree-targets.cmake), so that
# find_package(AffineOctree) works against an install tree.
include(CMakePackageConfigHelpers)

set(AFFINEOCTREE_PLUGIN_INSTALL_FILE "${AFFINEOCTREE_PLUGIN_DESTINATION}/AffineOctree.so")
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/AffineOctreeConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/AffineOctreeConfig.cmake"
  INSTALL_DESTINATION "${AFFINEOCTREE_CMAKE_DESTINATION}"
  PATH_VARS AFFINEOCTREE_PLUGIN_INSTALL_FILE AFFINEOCTREE_PYTHON_DESTINATION)
# 1.x files and classes stay compatible; a 2.0 may not.
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/AffineOctreeConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/AffineOctreeConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/AffineOctreeConfigVersion.cmake"
  DESTINATION "${AFFINEOCTREE_CMAKE_DESTINATION}")
