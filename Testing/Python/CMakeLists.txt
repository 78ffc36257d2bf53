# Python tests: the wrapped package under the distribution's python3, and the plugin in pvpython.
set(affineoctree_python_test_output "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${affineoctree_python_test_output}")
set(affineoctree_python_environment
  "PYTHONPATH=${AFFINEOCTREE_PYTHONPATH}:${PROJECT_SOURCE_DIR}/Examples/Python:${CMAKE_CURRENT_SOURCE_DIR}"
  "PV_PLUGIN_PATH=${AFFINEOCTREE_PLUGIN_DIRECTORY}")

add_test(NAME AffineOctree.Python.Package
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestAffineOctreePython.py"
    "${affineoctree_python_test_output}/python")
set_tests_properties(AffineOctree.Python.Package PROPERTIES
  ENVIRONMENT "${affineoctree_python_environment}")

# Setters that clamp or refuse a value, and writes whose first frame fails.
add_test(NAME AffineOctree.Python.Boundary
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestAffineOctreeBoundary.py"
    "${affineoctree_python_test_output}/boundary")
set_tests_properties(AffineOctree.Python.Boundary PROPERTIES
  ENVIRONMENT "${affineoctree_python_environment}")

# Encoder and decoder filters on multiblock, partitioned and partitioned collection inputs.
add_test(NAME AffineOctree.Python.Composite
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestAffineOctreeComposite.py")
set_tests_properties(AffineOctree.Python.Composite PROPERTIES
  ENVIRONMENT "${affineoctree_python_environment}")

add_test(NAME AffineOctree.ParaView.PluginRoundTrip
  COMMAND "$<TARGET_FILE:ParaView::pvpython>"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestAffineOctreePlugin.py"
    "${AFFINEOCTREE_PLUGIN_FILE}" "${affineoctree_python_test_output}/pvpython")
set_tests_properties(AffineOctree.ParaView.PluginRoundTrip PROPERTIES
  ENVIRONMENT "${affineoctree_python_environment}")

# The properties' documentation, as the plugin's help pages (built by paraview_add_plugin).
add_test(NAME AffineOctree.ParaView.PluginHelp
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestAffineOctreePluginHelp.py"
    "${PROJECT_SOURCE_DIR}/Plugin" "${PROJECT_BINARY_DIR}/Plugin/paraview_help"
    "${AFFINEOCTREE_PLUGIN_FILE}")

# The same round trip on two MPI ranks (the writer walks time collectively; rank 0 writes).
find_program(AFFINEOCTREE_MPIEXEC NAMES mpiexec)
if(AFFINEOCTREE_MPIEXEC)
  add_test(NAME AffineOctree.ParaView.MPIRoundTrip
    COMMAND "${AFFINEOCTREE_MPIEXEC}" --allow-run-as-root -np 2
      "$<TARGET_FILE:ParaView::pvbatch>"
      "${CMAKE_CURRENT_SOURCE_DIR}/TestAffineOctreePlugin.py"
      "${AFFINEOCTREE_PLUGIN_FILE}" "${affineoctree_python_test_output}/mpi")
  set_tests_properties(AffineOctree.ParaView.MPIRoundTrip PROPERTIES
    ENVIRONMENT "${affineoctree_python_environment}")
endif()

# Piece writer and reader: serially (pvpython), then on 2, 3 and 4 ranks, which share 5 partitions
# and 3 * ranks multi-part pieces unevenly.
add_test(NAME AffineOctree.ParaView.Pieces.Serial
  COMMAND "$<TARGET_FILE:ParaView::pvpython>"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestAffineOctreePieces.py"
    "${AFFINEOCTREE_PLUGIN_FILE}" "${affineoctree_python_test_output}/pieces")
set_tests_properties(AffineOctree.ParaView.Pieces.Serial PROPERTIES
  ENVIRONMENT "${affineoctree_python_environment}")
if(AFFINEOCTREE_MPIEXEC)
  foreach(ranks 2 3 4)
    add_test(NAME AffineOctree.ParaView.Pieces.MPI${ranks}
      COMMAND "${AFFINEOCTREE_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${ranks}
        "$<TARGET_FILE:ParaView::pvbatch>" --symmetric
        "${CMAKE_CURRENT_SOURCE_DIR}/TestAffineOctreePieces.py"
        "${AFFINEOCTREE_PLUGIN_FILE}" "${affineoctree_python_test_output}/pieces")
    set_tests_properties(AffineOctree.ParaView.Pieces.MPI${ranks} PROPERTIES
      ENVIRONMENT "${affineoctree_python_environment}")
  endforeach()
endif()

# The encoder filter on a partitioned input on 2 and 3 ranks (5 partitions): each rank encodes its
# own partitions, bit for bit those of a serial encode.
if(AFFINEOCTREE_MPIEXEC)
  foreach(ranks 2 3)
    add_test(NAME AffineOctree.ParaView.CompositeMPI${ranks}
      COMMAND "${AFFINEOCTREE_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${ranks}
        "$<TARGET_FILE:ParaView::pvbatch>" --symmetric
        "${CMAKE_CURRENT_SOURCE_DIR}/TestAffineOctreeCompositeMPI.py")
    set_tests_properties(AffineOctree.ParaView.CompositeMPI${ranks} PROPERTIES
      ENVIRONMENT "${affineoctree_python_environment}")
  endforeach()
endif()

# The command-line tool on a multi-part .pvd, read back with the VTK piece reader.
if(TARGET aoctree)
  add_test(NAME AffineOctree.Python.MultiPartCLI
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestAffineOctreeMultiPartCLI.py"
      "$<TARGET_FILE:aoctree>" "${affineoctree_python_test_output}/multipart_cli")
  set_tests_properties(AffineOctree.Python.MultiPartCLI PROPERTIES
    ENVIRONMENT "${affineoctree_python_environment}")
endif()

# The real GUI renders: it needs a (virtual) display.
find_program(AFFINEOCTREE_XVFB_RUN xvfb-run)
find_program(AFFINEOCTREE_PARAVIEW_GUI paraview)
if(AFFINEOCTREE_XVFB_RUN AND AFFINEOCTREE_PARAVIEW_GUI)
  add_test(NAME AffineOctree.ParaView.GUISmoke
    COMMAND "${CMAKE_COMMAND}"
      "-DXVFB_RUN=${AFFINEOCTREE_XVFB_RUN}"
      "-DPARAVIEW=${AFFINEOCTREE_PARAVIEW_GUI}"
      "-DPARAVIEW_VERSION=${ParaView_VERSION}"
      "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/TestAffineOctreeGUI.py"
      "-DRESULT=${affineoctree_python_test_output}/gui/result.txt"
      "-DOUTPUT=${affineoctree_python_test_output}/gui"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunGUITest.cmake")
  set_tests_properties(AffineOctree.ParaView.GUISmoke PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/Scripts:${PROJECT_SOURCE_DIR}/Examples/Python:${CMAKE_CURRENT_SOURCE_DIR};AOC_GUI_RESULT=${affineoctree_python_test_output}/gui/result.txt;AOC_GUI_OUTPUT=${affineoctree_python_test_output}/gui;AOC_PLUGIN=${AFFINEOCTREE_PLUGIN_FILE}"
    TIMEOUT 400)
endif()
