# ctest checks of `pip install .`: a fresh venv from a Python without VTK (pip_install.py), then the
# numpy API in it (pip_checks.py): round trips and their bound, the same bytes as the aoctree built
# here, the same error messages, the interpreter lock released while coding, the shared sequences.
set(pip_work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(pip_venv "${CMAKE_CURRENT_BINARY_DIR}/venv")
set(pip_in_venv "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/in_venv.py" "${pip_venv}")
set(pip_checks "${CMAKE_CURRENT_SOURCE_DIR}/pip_checks.py")
set(pip_tool "$<TARGET_FILE:aoctree>")

add_test(NAME pip.install
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/pip_install.py"
    "${PROJECT_SOURCE_DIR}" "${pip_venv}")
set_tests_properties(pip.install PROPERTIES FIXTURES_SETUP PipVenv SKIP_RETURN_CODE 77 TIMEOUT 1800)

# aoctree_pip_test(NAME SCRIPT [ARGUMENTS...]): SCRIPT run by the venv's python.
function(aoctree_pip_test name)
  add_test(NAME pip.${name} COMMAND ${pip_in_venv} ${ARGN})
  set_tests_properties(pip.${name} PROPERTIES FIXTURES_REQUIRED PipVenv SKIP_RETURN_CODE 77)
endfunction()

aoctree_pip_test(no_vtk ${pip_checks} no-vtk)
aoctree_pip_test(roundtrip ${pip_checks} roundtrip "${pip_work}/roundtrip")
aoctree_pip_test(same_bytes_as_cli ${pip_checks} same-bytes ${pip_tool} "${pip_work}/same_bytes")
aoctree_pip_test(errors ${pip_checks} errors ${pip_tool} "${pip_work}/errors")
aoctree_pip_test(gil_released ${pip_checks} gil)
foreach(name chicken_crossing cow_elastic dance elephant_gallop horse_collapse horse_gallop
    skfem_plate_impact)
  aoctree_pip_test(shared_${name} ${pip_checks} shared ${pip_tool} ${name} 0.01 "${pip_work}/shared")
endforeach()
aoctree_pip_test(example_numpy_roundtrip "${PROJECT_SOURCE_DIR}/Examples/Python/numpy_roundtrip.py"
  "${pip_work}/example" --no-plot)
aoctree_pip_test(arrays_roundtrip "${CMAKE_CURRENT_SOURCE_DIR}/pip_array_checks.py" roundtrip
  "${pip_work}/arrays")
aoctree_pip_test(arrays_same_bytes_as_cli "${CMAKE_CURRENT_SOURCE_DIR}/pip_array_checks.py" same-bytes
  ${pip_tool} "${pip_work}/arrays_same_bytes")
