# ctest checks of the arrays and unstructured grids through aoctree (issue 11): .npz round trips
# of every array type within bounds computed independently (field_check.py), the info listing,
# .pvd of .vtu/.vtp output and input, legacy .vtk input, the array options and their errors.
# Included by CMakeLists.txt beside it, whose helpers (aoctree_cli_test, aoctree_cli_failure) it
# uses.
set(field_check "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/field_check.py")
set(field_work "${cli_work}/fields")
file(MAKE_DIRECTORY "${field_work}")

foreach(kind surface grid)
  aoctree_cli_test(fields.make_${kind} SETUP CliFields_${kind}
    COMMAND ${field_check} make-fields "${field_work}/${kind}.npz" ${kind})
  aoctree_cli_test(fields.roundtrip_${kind} SETUP CliFieldsEncoded_${kind} REQUIRES CliFields_${kind}
    COMMAND ${field_check} roundtrip ${cli_tool} "${field_work}/${kind}.npz" "${field_work}/${kind}")
  aoctree_cli_test(fields.info_${kind} REQUIRES CliFieldsEncoded_${kind}
    COMMAND ${field_check} info ${cli_tool} "${field_work}/${kind}.aoc" "${field_work}/${kind}.npz")
  aoctree_cli_test(fields.pvd_${kind} SETUP CliFieldsPvd_${kind} REQUIRES CliFieldsEncoded_${kind}
    COMMAND ${field_check} pvd ${cli_tool} "${field_work}/${kind}.aoc"
      "${field_work}/${kind}_decoded.npz" "${field_work}/${kind}_pvd")
  # The decoded .pvd as input: its values are the first decode's, so they are the reference.
  aoctree_cli_test(fields.pvd_input_${kind} REQUIRES CliFieldsPvd_${kind}
    COMMAND ${field_check} vtk-input ${cli_tool} "${field_work}/${kind}_pvd.pvd"
      "${field_work}/${kind}_decoded.npz" "${field_work}/${kind}_from_pvd")
endforeach()

# Per-array bounds: a tighter relative default, an absolute bound, a lossless and a dropped array.
set(field_options --field-error 1e-5 --array-error temperature=0.25 --lossless-array pressure
  --drop-array contact)
aoctree_cli_test(fields.roundtrip_options SETUP CliFieldsOptions REQUIRES CliFields_grid
  COMMAND ${field_check} roundtrip ${cli_tool} "${field_work}/grid.npz" "${field_work}/options"
    ${field_options})
aoctree_cli_test(fields.info_options REQUIRES CliFieldsOptions
  COMMAND ${field_check} info ${cli_tool} "${field_work}/options.aoc" "${field_work}/grid.npz"
    ${field_options})

aoctree_cli_test(fields.make_legacy SETUP CliFieldsLegacy REQUIRES CliFieldsPvd_grid
  COMMAND ${field_check} make-legacy "${field_work}/grid_pvd.pvd" "${field_work}/legacy")
aoctree_cli_test(fields.legacy_vtk_input REQUIRES CliFieldsLegacy
  COMMAND ${field_check} vtk-input ${cli_tool} "${field_work}/legacy/frame_%04d.vtk"
    "${field_work}/grid_decoded.npz" "${field_work}/from_legacy")

aoctree_cli_test(fields.shared_skfem_plate_impact
  COMMAND ${field_check} roundtrip ${cli_tool} shared:skfem_plate_impact
    "${field_work}/skfem_plate_impact")
set_tests_properties(cli.fields.shared_skfem_plate_impact PROPERTIES SKIP_RETURN_CODE 77)
aoctree_cli_test(fields.help COMMAND ${field_check} help ${cli_tool})

# An array of a type the codec cannot take stops the encoder, naming it and the way out.
aoctree_cli_test(fields.make_unsupported SETUP CliFieldsUnsupported
  COMMAND ${field_check} make-unsupported "${field_work}/unsupported.npz")
aoctree_cli_failure(fields.unsupported_type "'point_half' has type '<f2'" REQUIRES CliFieldsUnsupported
  ARGS --absent "${field_work}/unsupported.aoc"
    -- encode "${field_work}/unsupported.npz" "${field_work}/unsupported.aoc")
aoctree_cli_failure(fields.unsupported_type_hint "--drop-array half" REQUIRES CliFieldsUnsupported
  ARGS --absent "${field_work}/unsupported.aoc"
    -- encode "${field_work}/unsupported.npz" "${field_work}/unsupported.aoc")
aoctree_cli_test(fields.unsupported_dropped REQUIRES CliFieldsUnsupported
  COMMAND ${field_check} roundtrip ${cli_tool} "${field_work}/unsupported.npz"
    "${field_work}/unsupported_dropped" --drop-array half)

# Option errors: one line naming the option and what is wrong.
set(field_encode encode "${field_work}/surface.npz" "${field_work}/bad_options.aoc")
aoctree_cli_failure(fields.field_error_zero "--field-error: 0 is out of range" REQUIRES CliFields_surface
  ARGS -- ${field_encode} --field-error 0)
aoctree_cli_failure(fields.field_error_not_a_number "--field-error: 'much' is not a number"
  REQUIRES CliFields_surface ARGS -- ${field_encode} --field-error much)
aoctree_cli_failure(fields.array_error_no_equals "--array-error: 'temperature' is not NAME=ABS"
  REQUIRES CliFields_surface ARGS -- ${field_encode} --array-error temperature)
aoctree_cli_failure(fields.array_error_negative "must be positive (use --lossless-array temperature"
  REQUIRES CliFields_surface ARGS -- ${field_encode} --array-error temperature=-1)
aoctree_cli_failure(fields.array_named_twice "'temperature' is named twice" REQUIRES CliFields_surface
  ARGS -- ${field_encode} --array-error temperature=1 --lossless-array temperature)
aoctree_cli_failure(fields.drop_array_missing_value "--drop-array needs a value"
  REQUIRES CliFields_surface ARGS -- ${field_encode} --drop-array)
aoctree_cli_failure(fields.array_option_on_decode "unknown option --field-error for 'decode'"
  REQUIRES CliFieldsEncoded_surface
  ARGS -- decode "${field_work}/surface.aoc" "${field_work}/bad.npz" --field-error 1e-2)

# Arrays that appear and disappear mid-series: a warning naming the frame, an intra frame.
aoctree_cli_test(fields.layout_change COMMAND ${field_check} layout-change ${cli_tool} "${field_work}")

# The unstructured-grid simulation of Data/ (Scripts/generate-simulation.py, scikit-fem): tetrahedra,
# point displacement/velocity/von Mises, cell von Mises and material ids.
set(beam "${PROJECT_SOURCE_DIR}/Data/beam_strike.npz")
aoctree_cli_test(fields.roundtrip_beam_strike SETUP CliFieldsBeam
  COMMAND ${field_check} roundtrip ${cli_tool} "${beam}" "${field_work}/beam_strike")
aoctree_cli_test(fields.info_beam_strike REQUIRES CliFieldsBeam
  COMMAND ${field_check} info ${cli_tool} "${field_work}/beam_strike.aoc" "${beam}")
aoctree_cli_test(fields.pvd_beam_strike REQUIRES CliFieldsBeam
  COMMAND ${field_check} pvd ${cli_tool} "${field_work}/beam_strike.aoc"
    "${field_work}/beam_strike_decoded.npz" "${field_work}/beam_strike_pvd")
