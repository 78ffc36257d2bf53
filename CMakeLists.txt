# AffineOctree: an Affine-Octree animated-mesh codec as a VTK module, a ParaView plugin and a
# command-line tool. Build folders hold predictable paths (printed at the end of configuration),
# and `cmake --install` puts the same layout under its prefix:
#   bin/                                      executables (aoctree, examples, tests)
#   lib/                                      libraries
#   lib/paraview-5.11/plugins/AffineOctree/   the ParaView plugin
#   lib/python3.11/dist-packages/affineoctree/  the Python package (site-packages off Debian)
#   lib/cmake/AffineOctree/                   find_package(AffineOctree) (install tree only)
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
set(AFFINEOCTREE_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/AffineOctree")
vtk_module_build(
  MODULES ${affineoctree_modules}
  INSTALL_EXPORT AffineOctree
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/AffineOctree"
  CMAKE_DESTINATION "${AFFINEOCTREE_CMAKE_DESTINATION}"
  TEST_DIRECTORY_NAME NONE)

# ---- Python package `affineoctree` (build tree and install rules: keep them in this block) ----
# lib/pythonX.Y/<site folder> is on the interpreter's path under both /usr and /usr/local, so an
# install into either prefix imports without PYTHONPATH; Debian names the folder dist-packages.
execute_process(
  COMMAND "${Python3_EXECUTABLE}" -c
    "import os, site, sys; print('lib/python%d.%d/%s' % (sys.version_info[:2] + (os.path.basename(site.getsitepackages()[0]),)))"
  OUTPUT_VARIABLE affineoctree_python_site
  OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE affineoctree_python_status)
if(NOT affineoctree_python_status EQUAL 0)
  message(FATAL_ERROR "${Python3_EXECUTABLE} could not name its site-packages folder")
endif()
set(AFFINEOCTREE_PYTHON_DESTINATION "${affineoctree_python_site}" CACHE STRING
  "Folder under the prefix (and the build folder) that holds the Python package affineoctree")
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
# the numpy functions of its _core module and re-exports the VTK classes. Python/CMakeLists.txt
# installs it to AFFINEOCTREE_PYTHON_DESTINATION.
add_subdirectory(Python)
# ---- end of the Python package block ----

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS affineoctree_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS_FILE_NAME "affineoctree.plugins.xml"
  AUTOLOAD AffineOctree
  PLUGINS ${affineoctree_plugins})
set(AFFINEOCTREE_PLUGIN_DESTINATION "${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/AffineOctree")
set(AFFINEOCTREE_PLUGIN_DIRECTORY "${CMAKE_BINARY_DIR}/${AFFINEOCTREE_PLUGIN_DESTINATION}")
set(AFFINEOCTREE_PLUGIN_FILE "${AFFINEOCTREE_PLUGIN_DIRECTORY}/AffineOctree.so")
include(CMake/AffineOctreePluginAutoLoad.cmake)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Tools/aoctree/CMakeLists.txt")
  add_subdirectory(Tools/aoctree)
endif()

add_subdirectory(Examples)

include(CMake/AffineOctreePackageConfig.cmake)
include(CMake/AffineOctreeDebianPackage.cmake)

if(BUILD_TESTING)
  add_subdirectory(Filters/Testing/Cxx)
  add_subdirectory(Testing/Python)
  add_subdirectory(Testing/Install)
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
