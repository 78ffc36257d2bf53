# The install tree as another project sees it: `cmake --install` into a fresh prefix, then
# Examples/ configured on its own with find_package(AffineOctree) against that prefix, built, and
# its tests run there (the C++ example, VTK Python and pvpython against the installed package
# and plugin). The Debian package is tested by Scripts/test-deb.sh (it installs system-wide).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  # The installed examples would run the instrumented libraries in uninstrumented interpreters;
  # the sanitizer builds check the code, the plain build checks the install.
  message(STATUS "AffineOctree.Install.FindPackage: not in a sanitizer build")
  return()
endif()
add_test(NAME AffineOctree.Install.FindPackage
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIRECTORY=${CMAKE_BINARY_DIR}"
    "-DWORK_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/Temporary"
    "-DEXAMPLES_SOURCE=${PROJECT_SOURCE_DIR}/Examples"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DC_COMPILER=${CMAKE_C_COMPILER}"
    "-DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    "-DPROJECT_VERSION=${PROJECT_VERSION}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestInstalledTree.cmake")
set_tests_properties(AffineOctree.Install.FindPackage PROPERTIES TIMEOUT 600)
