# aoctree: the command-line encoder/decoder. Links the VTK-free codec core, the AffineOctree
# module (its conversions between VTK data sets and the core's points, cells and arrays) and VTK's
# readers and writers for .pvd/.vtp/.vtu/.vtk/.obj/.ply; .npz files go through libarchive (zip:
# stored, deflated, ZIP64), their .npy headers through NpyArray.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel IOGeometry IOLegacy IOPLY IOXML IOXMLParser)
find_package(LibArchive REQUIRED)
find_package(Threads REQUIRED)

# The .npz reader and writer, also used by the core's tests that read the shared data.
add_library(AffineOctreeNpz STATIC NpyArray.cxx NpzArchive.cxx)
target_compile_features(AffineOctreeNpz PUBLIC cxx_std_17)
target_include_directories(AffineOctreeNpz PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(AffineOctreeNpz PRIVATE LibArchive::LibArchive)

add_executable(aoctree
  aoctree.cxx
  MeshSequence.cxx
  NpzAttributes.cxx
  NpzFrameStream.cxx
  NpzSequence.cxx
  OutputFiles.cxx
  PartsCommand.cxx
  ProgressMeter.cxx
  PvdFrameSink.cxx
  VtkMessages.cxx
  VtkSequence.cxx)
target_compile_features(aoctree PRIVATE cxx_std_17)
target_link_libraries(aoctree PRIVATE
  AffineOctree::Filters
  AffineOctreeCore
  AffineOctreeNpz
  Threads::Threads
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOGeometry
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML
  VTK::IOXMLParser)
install(TARGETS aoctree RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
