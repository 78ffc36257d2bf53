# AffineOctree: an Affine-Octree animated-mesh codec as a VTK module, a ParaView plugin and a
# command-line tool. Build folders hold predictable paths (printed at the end of configuration):
#   bin/                                      executables (aoctree, examples, tests)
#   lib/                                      libraries
#   lib/paraview-5.11/plugins/AffineOctree/   the ParaView plugin
#   lib/python3/site-packages/affineoctree/   the Python package
cmake_minimum_required(VERSION 3.16)
project(AffineOctree VERSION 1.0.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The first python3 on PATH may be an interpreter without the distribution's vtkmodules.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS "/usr/bin/python3")
  set(Python3_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "Python interpreter that has vtkmodules")
endif()

option(BUILD_SHARED_LIBS "Build shared libraries (required by the ParaView plugin)" ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

include(CTest)

# Listing components keeps ParaView from requiring every Qt and third-party development package.
find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager VTKExtensionsCore)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel IOCore ParallelCore Python WrappingPythonCore)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_subdirectory(Filters/Core)

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES AffineOctree::Filters
  PROVIDES_MODULES affineoctree_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${affineoctree_modules}
  INSTALL_EXPORT AffineOctree
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/AffineOctree"
  TEST_DIRECTORY_NAME NONE)

set(AFFINEOCTREE_PYTHON_DESTINATION "lib/python3/site-packages")
set(AFFINEOCTREE_PYTHONPATH "${CMAKE_BINARY_DIR}/${AFFINEOCTREE_PYTHON_DESTINATION}")
vtk_module_wrap_python(
  MODULES ${affineoctree_modules}
  TARGET AffineOctree::Python
  PYTHON_PACKAGE affineoctree
  MODULE_DESTINATION "${AFFINEOCTREE_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF)
# The wrapping makes one extension module per VTK module; the package (Python/affineoctree) adds
# the numpy functions of its _core module and re-exports the VTK classes.
add_subdirectory(Python)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS affineoctree_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS_FILE_NAME "affineoctree.plugins.xml"
  DISABLE_XML_DOCUMENTATION ON
  PLUGINS ${affineoctree_plugins})
set(AFFINEOCTREE_PLUGIN_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/AffineOctree")
set(AFFINEOCTREE_PLUGIN_FILE "${AFFINEOCTREE_PLUGIN_DIRECTORY}/AffineOctree.so")

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Tools/aoctree/CMakeLists.txt")
  add_subdirectory(Tools/aoctree)
endif()

add_subdirectory(Examples)

if(BUILD_TESTING)
  add_subdirectory(Filters/Testing/Cxx)
  add_subdirectory(Testing/Python)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Testing/CLI/CMakeLists.txt")
    add_subdirectory(Testing/CLI)
  endif()
  add_subdirectory(Testing/Pip)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Benchmark/CMakeLists.txt")
    add_subdirectory(Testing/Benchmark)
  endif()
endif()

message(STATUS "AffineOctree ParaView plugin: ${AFFINEOCTREE_PLUGIN_FILE}")
message(STATUS "AffineOctree Python package folder (add to PYTHONPATH): ${AFFINEOCTREE_PYTHONPATH}")
