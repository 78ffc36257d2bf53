# `cpack -G DEB` in the build folder makes affineoctree_<version>_<arch>.deb from the install rules,
# under /usr: ParaView (Debian's, in /usr/bin) then loads the plugin at start-up through the
# bin/plugins link (CMake/AffineOctreePluginAutoLoad.cmake), and /usr/bin/python3 and pvpython
# import affineoctree from /usr/lib/python3.X/dist-packages. Install it with
# `apt-get install ./affineoctree_*.deb`; Scripts/test-deb.sh builds, installs, tests and removes it.
set(CPACK_PACKAGE_NAME "affineoctree")
set(CPACK_PACKAGE_VENDOR "AffineOctree")
set(CPACK_PACKAGE_CONTACT "AffineOctree maintainers <affineoctree@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Affine-Octree compression of animated meshes for ParaView, VTK and the command line")
set(CPACK_PACKAGE_DESCRIPTION
  "The ParaView 5.11 plugin (encoder and decoder filters, .aoc reader and writer), loaded at start-up;
the VTK module with its C++ headers and CMake package (find_package(AffineOctree)); the Python
package affineoctree; the command-line tool aoctree.")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_PACKAGE_DIRECTORY "${CMAKE_BINARY_DIR}/packages")
set(CPACK_GENERATOR "DEB")

set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
# dpkg-shlibdeps names the libraries' packages, among them paraview pinned to the exact version
# built against (its shlibs file says so); the Python package also needs ParaView's vtkmodules.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-paraview")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "paraview-dev")

include(CPack)
