# ctest checks of the aoctree command-line tool: round trips of the generated sample through every
# input and output format, the info report, clean failures on bad input, and (when ../shared/data
# or $AOC_SHARED_DATA is there) the Chicken sequence with the independent evaluate.py.
set(cli_work "${CMAKE_CURRENT_BINARY_DIR}/work")
file(MAKE_DIRECTORY "${cli_work}")
set(cli_check "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/cli_check.py")
set(cli_tool "$<TARGET_FILE:aoctree>")
set(cli_sample "${cli_work}/sample_wave.npz")
set(cli_me 0.01)

# aoctree_cli_test(NAME [SETUP fixture] [REQUIRES fixture...] COMMAND ...)
function(aoctree_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SETUP" "REQUIRES;COMMAND")
  add_test(NAME cli.${name} COMMAND ${arg_COMMAND} WORKING_DIRECTORY "${cli_work}")
  set_tests_properties(cli.${name} PROPERTIES LABELS "CLI" TIMEOUT 600)
  if(arg_SETUP)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP "${arg_SETUP}")
  endif()
  if(arg_REQUIRES)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "${arg_REQUIRES}")
  endif()
endfunction()

# aoctree_cli_failure(NAME "expected words of the reason" [REQUIRES ...] CHECK ... -- ARGS...)
function(aoctree_cli_failure name reason)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "REQUIRES;ARGS")
  aoctree_cli_test(failure.${name} REQUIRES ${arg_REQUIRES}
    COMMAND ${cli_check} fails ${cli_tool} "${reason}" ${arg_ARGS})
endfunction()

aoctree_cli_test(make_sample SETUP CliSample
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Scripts/make_sample.py"
    --output "${cli_sample}" --frames 40 --pvd "${cli_work}/series")
aoctree_cli_test(encode SETUP CliEncoded REQUIRES CliSample
  COMMAND ${cli_tool} encode "${cli_sample}" "${cli_work}/sample.aoc" --max-error ${cli_me} --force
    --stats-json "${cli_work}/encode.json")
aoctree_cli_test(decode_npz SETUP CliDecoded REQUIRES CliEncoded
  COMMAND ${cli_tool} decode "${cli_work}/sample.aoc" "${cli_work}/decoded.npz" --force)
aoctree_cli_test(decode_pvd SETUP CliDecoded REQUIRES CliEncoded
  COMMAND ${cli_tool} decode "${cli_work}/sample.aoc" "${cli_work}/decoded.pvd" --force)
aoctree_cli_test(bound_npz REQUIRES CliSample CliDecoded
  COMMAND ${cli_check} bound "${cli_sample}" "${cli_work}/decoded.npz" ${cli_me} "${cli_work}/sample.aoc")
aoctree_cli_test(bound_pvd REQUIRES CliSample CliDecoded
  COMMAND ${cli_check} bound "${cli_sample}" "${cli_work}/decoded.pvd" ${cli_me})
aoctree_cli_test(npz_equals_pvd REQUIRES CliDecoded
  COMMAND ${cli_check} same-positions "${cli_work}/decoded.npz" "${cli_work}/decoded.pvd")
aoctree_cli_test(times_npz REQUIRES CliSample CliDecoded
  COMMAND ${cli_check} times "${cli_sample}" "${cli_work}/decoded.npz")
aoctree_cli_test(times_pvd REQUIRES CliSample CliDecoded
  COMMAND ${cli_check} times "${cli_sample}" "${cli_work}/decoded.pvd")
aoctree_cli_test(info REQUIRES CliSample CliEncoded
  COMMAND ${cli_check} info ${cli_tool} "${cli_work}/sample.aoc" "${cli_sample}" ${cli_me}
    "${cli_work}/encode.json")
aoctree_cli_test(encode_paper SETUP CliEncodedPaper REQUIRES CliSample
  COMMAND ${cli_tool} encode "${cli_sample}" "${cli_work}/sample_paper.aoc" --max-error ${cli_me}
    --mode paper --force --stats-json "${cli_work}/encode_paper.json")
aoctree_cli_test(info_paper REQUIRES CliSample CliEncodedPaper
  COMMAND ${cli_check} info ${cli_tool} "${cli_work}/sample_paper.aoc" "${cli_sample}" ${cli_me}
    "${cli_work}/encode_paper.json")

# The .pvd series carries the same float32 points and times as the .npz: the files must match.
aoctree_cli_test(encode_pvd SETUP CliEncodedPvd REQUIRES CliSample
  COMMAND ${cli_tool} encode "${cli_work}/series/sample_wave.pvd" "${cli_work}/from_pvd.aoc"
    --max-error ${cli_me} --force)
aoctree_cli_test(pvd_input_equals_npz_input REQUIRES CliEncoded CliEncodedPvd
  COMMAND "${CMAKE_COMMAND}" -E compare_files "${cli_work}/sample.aoc" "${cli_work}/from_pvd.aoc")
aoctree_cli_test(roundtrip_pattern REQUIRES CliSample
  COMMAND ${cli_check} roundtrip ${cli_tool} "${cli_work}/series/sample_wave_%04d.vtp" "${cli_sample}"
    ${cli_me} "${cli_work}/from_pattern")
aoctree_cli_test(roundtrip_folder REQUIRES CliSample
  COMMAND ${cli_check} roundtrip ${cli_tool} "${cli_work}/series" "${cli_sample}" ${cli_me}
    "${cli_work}/from_folder")
aoctree_cli_test(unordered_times REQUIRES CliSample
  COMMAND ${cli_check} unordered-times ${cli_tool} "${cli_sample}" "${cli_work}" ${cli_me})
aoctree_cli_test(roundtrip_predictive REQUIRES CliSample
  COMMAND ${cli_check} roundtrip ${cli_tool} "${cli_sample}" "${cli_sample}" ${cli_me}
    "${cli_work}/predictive" --mode predictive)
aoctree_cli_test(roundtrip_keyframes_12_bits REQUIRES CliSample
  COMMAND ${cli_check} roundtrip ${cli_tool} "${cli_sample}" "${cli_sample}" 0.005
    "${cli_work}/keyframes" --keyframe-interval 7 --bits 12)

aoctree_cli_test(make_damaged SETUP CliDamaged REQUIRES CliEncoded
  COMMAND ${cli_check} damage "${cli_work}/sample.aoc" "${cli_work}/truncated.aoc" truncate)
aoctree_cli_test(make_garbage SETUP CliDamaged REQUIRES CliEncoded
  COMMAND ${cli_check} damage "${cli_work}/sample.aoc" "${cli_work}/garbage.aoc" garbage)
aoctree_cli_test(make_bad_npz SETUP CliBadNpz
  COMMAND ${cli_check} make-bad-npz "${cli_work}/bad_vertices.npz" vertices)
aoctree_cli_test(make_wide_id_npz SETUP CliBadNpz
  COMMAND ${cli_check} make-bad-npz "${cli_work}/wide_id.npz" wide-id)
aoctree_cli_test(make_nan_npz SETUP CliBadNpz
  COMMAND ${cli_check} make-bad-npz "${cli_work}/nan.npz" nan)
aoctree_cli_test(make_empty_npz SETUP CliBadNpz
  COMMAND ${cli_check} make-bad-npz "${cli_work}/empty.npz" empty)
aoctree_cli_test(make_crc_npz SETUP CliBadNpz
  COMMAND ${cli_check} make-bad-npz "${cli_work}/bad_crc.npz" crc)
aoctree_cli_test(make_garbage_npz SETUP CliBadNpz REQUIRES CliSample
  COMMAND ${cli_check} damage "${cli_sample}" "${cli_work}/garbage.npz" garbage)
aoctree_cli_test(make_existing SETUP CliExisting
  COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_CURRENT_SOURCE_DIR}/cli_check.py" "${cli_work}/existing.aoc")
aoctree_cli_test(make_garbage_vtp SETUP CliGarbageVtp
  COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_CURRENT_SOURCE_DIR}/cli_check.py" "${cli_work}/garbage.vtp")

# Lossless: --lossless (ME 0) gives back the sample's floats exactly; the paper mode refuses ME 0.
aoctree_cli_test(encode_lossless SETUP CliEncodedLossless REQUIRES CliSample
  COMMAND ${cli_tool} encode "${cli_sample}" "${cli_work}/sample_lossless.aoc" --lossless --force)
aoctree_cli_test(decode_lossless SETUP CliDecodedLossless REQUIRES CliEncodedLossless
  COMMAND ${cli_tool} decode "${cli_work}/sample_lossless.aoc" "${cli_work}/decoded_lossless.npz"
    --force)
aoctree_cli_test(lossless_exact REQUIRES CliSample CliDecodedLossless
  COMMAND ${cli_check} same-positions "${cli_sample}" "${cli_work}/decoded_lossless.npz")
aoctree_cli_failure(lossless_paper "needs the predictive mode" REQUIRES CliSample
  ARGS --absent "${cli_work}/lossless_paper.aoc"
    -- encode "${cli_sample}" "${cli_work}/lossless_paper.aoc" --max-error 0 --mode paper)
aoctree_cli_failure(missing_input "no such file"
  ARGS --absent "${cli_work}/missing.aoc" -- encode "${cli_work}/missing.npz" "${cli_work}/missing.aoc")
aoctree_cli_failure(missing_aoc "no such file"
  ARGS -- decode "${cli_work}/missing.aoc" "${cli_work}/missing_decoded.npz")
aoctree_cli_failure(truncated_aoc "damaged" REQUIRES CliDamaged
  ARGS --absent "${cli_work}/truncated.npz" --clean "${cli_work}"
    -- decode "${cli_work}/truncated.aoc" "${cli_work}/truncated.npz")
aoctree_cli_failure(truncated_aoc_info "damaged" REQUIRES CliDamaged
  ARGS -- info "${cli_work}/truncated.aoc")
aoctree_cli_failure(garbage_aoc "magic" REQUIRES CliDamaged
  ARGS --absent "${cli_work}/garbage.pvd" -- decode "${cli_work}/garbage.aoc" "${cli_work}/garbage.pvd")
aoctree_cli_failure(existing_output "--force" REQUIRES CliSample CliExisting
  ARGS --unchanged "${cli_work}/existing.aoc" -- encode "${cli_sample}" "${cli_work}/existing.aoc")
aoctree_cli_failure(max_error_negative "--max-error" REQUIRES CliSample
  ARGS -- encode "${cli_sample}" "${cli_work}/bad_me.aoc" --max-error -0.5)
aoctree_cli_failure(max_error_not_a_number "--max-error" REQUIRES CliSample
  ARGS -- encode "${cli_sample}" "${cli_work}/bad_me.aoc" --max-error one)
aoctree_cli_failure(bits_out_of_range "--bits" REQUIRES CliSample
  ARGS -- encode "${cli_sample}" "${cli_work}/bad_bits.aoc" --bits 99)
aoctree_cli_failure(wrong_output_extension "must end in .aoc" REQUIRES CliSample
  ARGS -- encode "${cli_sample}" "${cli_work}/sample.txt")
aoctree_cli_failure(inconsistent_vertex_count "inconsistent vertex count" REQUIRES CliBadNpz
  ARGS --absent "${cli_work}/bad_vertices.aoc" --clean "${cli_work}"
    -- encode "${cli_work}/bad_vertices.npz" "${cli_work}/bad_vertices.aoc")
aoctree_cli_failure(vertex_id_past_32_bits
  "wide_id.npz: 'faces' holds 2147483648, beyond the 2^31 - 1 points and connectivity entries a mesh may have"
  REQUIRES CliBadNpz
  ARGS --absent "${cli_work}/wide_id.aoc" -- encode "${cli_work}/wide_id.npz" "${cli_work}/wide_id.aoc")
aoctree_cli_failure(empty_input "empty input" REQUIRES CliBadNpz
  ARGS --absent "${cli_work}/empty.aoc" -- encode "${cli_work}/empty.npz" "${cli_work}/empty.aoc")
aoctree_cli_failure(garbage_npz "not a zip" REQUIRES CliBadNpz
  ARGS --absent "${cli_work}/garbage_npz.aoc" -- encode "${cli_work}/garbage.npz" "${cli_work}/garbage_npz.aoc")
aoctree_cli_failure(npz_crc_mismatch "CRC" REQUIRES CliBadNpz
  ARGS --absent "${cli_work}/bad_crc.aoc" -- encode "${cli_work}/bad_crc.npz" "${cli_work}/bad_crc.aoc")
aoctree_cli_failure(unsupported_input "unsupported input extension"
  ARGS -- encode "${CMAKE_CURRENT_SOURCE_DIR}/cli_check.py" "${cli_work}/unsupported.aoc")
aoctree_cli_failure(garbage_vtp "cannot read" REQUIRES CliGarbageVtp
  ARGS --absent "${cli_work}/garbage_vtp.aoc" -- encode "${cli_work}/garbage.vtp" "${cli_work}/garbage_vtp.aoc")
aoctree_cli_failure(nan_coordinate "frame 2" REQUIRES CliBadNpz
  ARGS --absent "${cli_work}/nan.aoc" --clean "${cli_work}"
    -- encode "${cli_work}/nan.npz" "${cli_work}/nan.aoc")

aoctree_cli_test(shared_chicken_crossing
  COMMAND ${cli_check} shared-data ${cli_tool} chicken_crossing ${cli_me} "${cli_work}/shared")
set_tests_properties(cli.shared_chicken_crossing PROPERTIES SKIP_RETURN_CODE 77)
# Its 'faces' array is Fortran-ordered, as numpy writes transposed arrays.
aoctree_cli_test(shared_skfem_plate_impact
  COMMAND ${cli_check} shared-data ${cli_tool} skfem_plate_impact ${cli_me} "${cli_work}/shared")
set_tests_properties(cli.shared_skfem_plate_impact PROPERTIES SKIP_RETURN_CODE 77)
aoctree_cli_test(varying_vertex_count
  COMMAND ${cli_check} varying-vertex-count ${cli_tool} "${cli_work}")

# Files in and out: every .npz layout numpy writes, compressed .npz output, the .vtp writer's
# settings, the VTK formats module loaded only for them, the faces key, the counts' wording, progress on terminals, permissions under the
# umask, cleanup after signals and of stale temporaries, full disks.
foreach(layout fortran fortran-compressed big-endian int64-faces zip64)
  aoctree_cli_test(npz_layout_${layout} REQUIRES CliSample
    COMMAND ${cli_check} npz-layout ${cli_tool} "${cli_sample}" "${cli_work}" ${cli_me} ${layout})
endforeach()
aoctree_cli_test(npz_compressed_output REQUIRES CliEncoded
  COMMAND ${cli_check} compressed-npz-output ${cli_tool} "${cli_work}/sample.aoc" "${cli_work}")
aoctree_cli_test(pvd_raw_appended_parallel REQUIRES CliEncoded
  COMMAND ${cli_check} pvd-output ${cli_tool} "${cli_work}/sample.aoc" "${cli_work}")
aoctree_cli_test(vtk_module_loaded_only_for_vtk_formats REQUIRES CliSample CliEncoded
  COMMAND ${cli_check} vtk-module ${cli_tool} "${cli_work}/sample.aoc"
    "${cli_work}/series/sample_wave.pvd" "${cli_work}")
aoctree_cli_test(npz_faces_key_without_faces
  COMMAND ${cli_check} no-faces ${cli_tool} "${cli_work}")
aoctree_cli_test(counts_wording REQUIRES CliSample
  COMMAND ${cli_check} counts-wording ${cli_tool} "${cli_sample}" "${cli_work}")
aoctree_cli_test(progress_on_terminal REQUIRES CliSample CliEncoded
  COMMAND ${cli_check} progress ${cli_tool} "${cli_work}/sample.aoc" "${cli_work}")
foreach(umask 022 027)
  aoctree_cli_test(permissions_umask_${umask} REQUIRES CliEncoded
    COMMAND ${cli_check} permissions ${cli_tool} "${cli_work}/sample.aoc" "${cli_work}" ${umask})
endforeach()
foreach(signal SIGTERM SIGINT)
  foreach(kind npz pvd)
    aoctree_cli_test(killed_${signal}_${kind} REQUIRES CliEncoded
      COMMAND ${cli_check} killed ${cli_tool} "${cli_work}" ${signal} ${kind})
    # They share the generated killable.aoc.
    set_tests_properties(cli.killed_${signal}_${kind} PROPERTIES RESOURCE_LOCK CliKillable)
  endforeach()
endforeach()
aoctree_cli_test(stale_temporaries REQUIRES CliEncoded
  COMMAND ${cli_check} stale-temporaries ${cli_tool} "${cli_work}/sample.aoc" "${cli_work}")
foreach(kind npz pvd)
  aoctree_cli_test(disk_full_${kind} REQUIRES CliEncoded
    COMMAND ${cli_check} disk-full ${cli_tool} "${cli_work}/sample.aoc" "${cli_work}" ${kind})
  set_tests_properties(cli.disk_full_${kind} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
include("${CMAKE_CURRENT_SOURCE_DIR}/FieldTests.cmake")
