# The numpy binding affineoctree._core and the package's Python files. Two ways in:
# - pip (scikit-build-core, pyproject.toml at the repository root points here): this folder is the
#   source root; it builds the VTK-free core from ../Filters/Core and installs the package into the
#   wheel. No VTK, no ParaView.
# - the ParaView build (root CMakeLists.txt adds this folder): the module and the Python files go
#   beside the VTK-wrapped AffineOctreeFilters, so one package has both.
cmake_minimum_required(VERSION 3.16)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(AffineOctreePython LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(BUILD_TESTING OFF)
  # Eigen from the system first; else from the cmeel-eigen build requirement (pyproject.toml).
  find_package(Eigen3 3.3 NO_MODULE QUIET)
  if(NOT Eigen3_FOUND)
    find_package(Python 3.9 REQUIRED COMPONENTS Interpreter)
    execute_process(
      COMMAND "${Python_EXECUTABLE}" -c
        "import cmeel, os; print(os.path.join(os.path.dirname(os.path.dirname(cmeel.__file__)), 'cmeel.prefix'))"
      OUTPUT_VARIABLE affineoctree_cmeel_prefix OUTPUT_STRIP_TRAILING_WHITESPACE)
    find_package(Eigen3 3.3 REQUIRED NO_MODULE PATHS "${affineoctree_cmeel_prefix}" NO_DEFAULT_PATH)
  endif()
  message(STATUS "AffineOctree: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
  add_subdirectory(../Filters/Core core)
  set(affineoctree_package_destination affineoctree)
else()
  set(Python_EXECUTABLE "${Python3_EXECUTABLE}")
  set(affineoctree_package_destination "${AFFINEOCTREE_PYTHON_DESTINATION}/affineoctree")
endif()

set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(affineoctree_core MODULE CoreModule.cpp NumpyAttributes.cpp)
set_target_properties(affineoctree_core PROPERTIES OUTPUT_NAME _core)
target_link_libraries(affineoctree_core PRIVATE AffineOctreeCore)
install(TARGETS affineoctree_core LIBRARY DESTINATION "${affineoctree_package_destination}")

set(affineoctree_python_files affineoctree/__init__.py affineoctree/_codec.py)
install(FILES ${affineoctree_python_files} DESTINATION "${affineoctree_package_destination}")
if(DEFINED AFFINEOCTREE_PYTHONPATH)
  # The build tree's package folder, importable without installing.
  set_target_properties(affineoctree_core PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${AFFINEOCTREE_PYTHONPATH}/affineoctree")
  foreach(file IN LISTS affineoctree_python_files)
    configure_file("${file}" "${AFFINEOCTREE_PYTHONPATH}/${file}" COPYONLY)
  endforeach()
endif()
