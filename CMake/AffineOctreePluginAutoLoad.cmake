# Lets an installed ParaView load the plugin at start-up, with no PV_PLUGIN_PATH and no trip
# through the plugin manager.
#
# ParaView 5.11 loads, at the start of paraview, pvpython, pvbatch, pvserver and of
# `paraview.simple` in a plain python3, every plugin in the folder `plugins` beside the executable
# (vtkPVPluginLoader's search path: PV_PLUGIN_PATH, then <executable folder>/plugins; a
# sub-folder NAME counts when it holds NAME.so). Debian's build has no other start-up list: its
# paraview.plugins.xml is read by no one, since no paraview.conf sits beside /usr/bin/paraview,
# and a paraview.conf would be one file that every plugin package wants to own, which python3 does
# not read. So the install puts a link bin/plugins/AffineOctree -> the plugin's folder. It takes
# effect where the prefix is ParaView's own (/usr for Debian's ParaView, which is where the .deb
# installs); under any other prefix, point PV_PLUGIN_PATH at the plugin's folder.
set(affineoctree_autoload_link "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/autoload/AffineOctree")
file(RELATIVE_PATH affineoctree_autoload_target
  "/prefix/${CMAKE_INSTALL_BINDIR}/plugins" "/prefix/${AFFINEOCTREE_PLUGIN_DESTINATION}")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/autoload")
file(CREATE_LINK "${affineoctree_autoload_target}" "${affineoctree_autoload_link}" SYMBOLIC)
install(FILES "${affineoctree_autoload_link}" DESTINATION "${CMAKE_INSTALL_BINDIR}/plugins")
