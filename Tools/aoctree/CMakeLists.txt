# aoctree: the command-line encoder/decoder. The tool itself links the VTK-free codec core and
# reads and writes .npz through libarchive (zip: stored, deflated, ZIP64), their .npy headers
# through NpyArray. The VTK formats (.pvd/.vtp/.vtu/.vtk/.obj/.ply) are the module aoctree-vtk.so
# (VTK's readers and writers, the AffineOctree module's conversions between VTK data sets and the
# core's points, cells and arrays), which the tool loads only when a command names one of them
# (VtkFormats.h), so that .npz and .aoc work maps no VTK library.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel IOGeometry IOLegacy IOPLY IOXML IOXMLParser)
find_package(LibArchive REQUIRED)
find_package(Threads REQUIRED)

# The .npz reader and writer, also used by the core's tests that read the shared data.
add_library(AffineOctreeNpz STATIC NpyArray.cxx NpzArchive.cxx)
target_compile_features(AffineOctreeNpz PUBLIC cxx_std_17)
target_include_directories(AffineOctreeNpz PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(AffineOctreeNpz PRIVATE LibArchive::LibArchive)

# The module sits at the same path relative to the tool in the build tree as in the install tree.
file(RELATIVE_PATH aoctree_bin_to_lib "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")

add_executable(aoctree
  aoctree.cxx
  MeshSequence.cxx
  NpzAttributes.cxx
  NpzFrameStream.cxx
  NpzSequence.cxx
  OutputFiles.cxx
  PartsCommand.cxx
  ProgressMeter.cxx
  VtkFormatsLoader.cxx)
target_compile_features(aoctree PRIVATE cxx_std_17)
target_compile_definitions(aoctree PRIVATE
  "AOCTREE_VTK_MODULE_PATH=\"${aoctree_bin_to_lib}/aoctree-vtk.so\"")
# The module calls back into the tool (its sequence interfaces, warnings, temporary outputs), so
# the tool exports its symbols.
set_target_properties(aoctree PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(aoctree PRIVATE
  AffineOctreeCore
  AffineOctreeNpz
  Threads::Threads
  ${CMAKE_DL_LIBS})
install(TARGETS aoctree RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

add_library(aoctree-vtk MODULE
  PvdFrameSink.cxx
  VtkFormatsModule.cxx
  VtkMessages.cxx
  VtkSequence.cxx)
target_compile_features(aoctree-vtk PRIVATE cxx_std_17)
# Installed, it finds the AffineOctree module's library beside it wherever the prefix is.
set_target_properties(aoctree-vtk PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  INSTALL_RPATH "$ORIGIN")
# What the module calls of the tool resolves against the running tool's exported symbols.
target_link_libraries(aoctree-vtk PRIVATE
  AffineOctree::Filters
  AffineOctreeCore
  Threads::Threads
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOGeometry
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML
  VTK::IOXMLParser)
# Built whenever the tool is, so that the tool never runs without its module.
add_dependencies(aoctree aoctree-vtk)
install(TARGETS aoctree-vtk LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
