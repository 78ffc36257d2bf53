# The VTK-free codec core: a static library the VTK module, the command-line tool and the unit
# tests link. Buildable on its own (cmake -S Filters/Core) for quick codec work.
cmake_minimum_required(VERSION 3.16)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(AffineOctreeCore LANGUAGES CXX)
  include(CTest)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_library(AffineOctreeCore STATIC
  AffineFit.cpp
  ArrayCompanion.cpp
  ArrayReport.cpp
  AttributeCoder.cpp
  CellCoder.cpp
  CellEdges.cpp
  CellNeighbours.cpp
  CellTypeTable.cpp
  CodecParameters.cpp
  Container.cpp
  Crc32.cpp
  DataArrays.cpp
  DeviationPredictor.cpp
  ExactArrayCoder.cpp
  FieldCoder.cpp
  FieldHistory.cpp
  FileInfo.cpp
  FrameDecoder.cpp
  FrameEncoder.cpp
  LaggedCellIds.cpp
  LargePageAllocator.cpp
  MeshNeighbours.cpp
  NeighbourLists.cpp
  ModeCoder.cpp
  OctreePartition.cpp
  PaperModeCoder.cpp
  PieceIndex.cpp
  PositionCoder.cpp
  PredictiveModeCoder.cpp
  RawPositions.cpp
  ReferenceWindow.cpp
  RecordChain.cpp
  RecurrenceFits.cpp
  SequenceFile.cpp
  StillFrame.cpp
  TopologyCoder.cpp
  TopologyParts.cpp
  ZeroedArray.cpp)
target_compile_features(AffineOctreeCore PUBLIC cxx_std_17)
set_target_properties(AffineOctreeCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(AffineOctreeCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(AffineOctreeCore PRIVATE Eigen3::Eigen PUBLIC Threads::Threads)
# Encoder and decoder must round every reconstruction identically, on any machine: no fused
# multiply-adds that one side might contract differently.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(AffineOctreeCore PRIVATE -ffp-contract=off)
endif()

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
