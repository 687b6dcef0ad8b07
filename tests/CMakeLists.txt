find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers: approximate comparison, convergence tables, small mesh factories.
file(GLOB support_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(flexwave_test_support STATIC ${support_srcs})
target_include_directories(flexwave_test_support PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src
  ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexwave_test_support PUBLIC flexwave_commands flexwave_pipeline flexwave_transfer GTest::gtest GTest::gmock)
# The two paths are private to support/TestSupport.cpp (source_dir(), build_output_dir()): the
# test sources compile to the same command line in every checkout (ccache hits across clones).
target_compile_definitions(flexwave_test_support PRIVATE
  FLEXWAVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  FLEXWAVE_BINARY_DIR="${CMAKE_BINARY_DIR}")

# flexwave_test_group(NAME DIR LABEL): every .cpp in DIR becomes one gtest executable whose tests
# carry LABEL (unit: fast, also run under the sanitizers; verification: against published numbers;
# reference: against another program run here, e.g. CalculiX).
function(flexwave_test_group name dir label)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE flexwave_test_support GTest::gtest_main)
  add_dependencies(${name} flexwave)
  set(sanitizer_env "")
  if(FLEXWAVE_SANITIZE)  # third-party leaks at exit (fontconfig, OSMesa): tests/lsan.supp
    set(sanitizer_env ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ${sanitizer_env} DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()

flexwave_test_group(flexwave_unit_tests unit unit)
flexwave_test_group(flexwave_verification_tests verification verification)
flexwave_test_group(flexwave_reference_tests reference reference)

# flexwave_e2e_test(NAME [CODE code] EXPECT regex... COMMAND exe arg...): an end-to-end test that
# runs the command through e2e/expect_output.cmake, which requires the exit code CODE (0 when not
# given) and every regex in the command's output (PASS_REGULAR_EXPRESSION alone would ignore the
# exit code). exe `flexwave` is the built executable.
function(flexwave_e2e_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "CODE" "EXPECT;COMMAND")
  if(NOT DEFINED arg_CODE)
    set(arg_CODE 0)
  endif()
  list(POP_FRONT arg_COMMAND exe)
  if(exe STREQUAL "flexwave")
    set(exe $<TARGET_FILE:flexwave>)
  endif()
  list(JOIN arg_COMMAND "|" args)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=${exe} "-DARGS=${args}" -DCODE=${arg_CODE} "-DEXPECT=${arg_EXPECT}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/expect_output.cmake)
endfunction()

# End-to-end: the command line on the embedded default case.
add_test(NAME e2e.modes_default_case
  COMMAND flexwave modes --out ${CMAKE_BINARY_DIR}/test-out/barge-modes)
set_tests_properties(e2e.modes_default_case PROPERTIES LABELS "e2e;slow" TIMEOUT 600)
# The run's summary carries the key numbers (mass, CoG, frequencies) and the equilibrium passed.
add_test(NAME e2e.summary_default_case
  COMMAND ${CMAKE_COMMAND} -DSUMMARY=${CMAKE_BINARY_DIR}/test-out/barge-modes/summary.json
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_summary.cmake)
set_tests_properties(e2e.summary_default_case PROPERTIES LABELS "e2e" DEPENDS e2e.modes_default_case)
# Bad input through the command line: exit code 2 and a message naming the file.
flexwave_e2e_test(e2e.bad_case_exit_code CODE 2
  EXPECT "bad_unknown_key.toml:[0-9]+: \\[structure\\] key 'lenght' is unknown"
  COMMAND flexwave modes ${CMAKE_CURRENT_SOURCE_DIR}/e2e/bad_unknown_key.toml)
set_tests_properties(e2e.bad_case_exit_code PROPERTIES LABELS "e2e")
# Command-line mistakes: exit code 2 (bad input, as the README says) and the unknown command or
# option named with the nearest valid one; no command at all; --help still exits 0.
flexwave_e2e_test(e2e.cli_unknown_command CODE 2
  EXPECT "unknown command 'solve' \\(the commands: run, modes" COMMAND flexwave solve)
flexwave_e2e_test(e2e.cli_misspelt_command CODE 2
  EXPECT "unknown command 'hydrostatic'; did you mean 'hydrostatics'\\?" COMMAND flexwave hydrostatic)
flexwave_e2e_test(e2e.cli_unknown_option CODE 2
  EXPECT "unknown option '--outt' of 'flexwave run'; did you mean '--out'\\?"
  COMMAND flexwave run --outt x)
flexwave_e2e_test(e2e.cli_no_command CODE 2 EXPECT "A subcommand is required" COMMAND flexwave)
flexwave_e2e_test(e2e.cli_option_without_value CODE 2
  EXPECT "--period: 1 required FLOAT missing" COMMAND flexwave render --period)
flexwave_e2e_test(e2e.cli_help CODE 0 EXPECT "Subcommands:" COMMAND flexwave --help)
set_tests_properties(e2e.cli_unknown_command e2e.cli_misspelt_command e2e.cli_unknown_option
  e2e.cli_no_command e2e.cli_option_without_value e2e.cli_help PROPERTIES LABELS "e2e")
# Every case directory runs (rigid ones are quick; the cylinder is a full shell model).
foreach(case box halfcylinder hemisphere cylinder)
  flexwave_e2e_test(e2e.modes_${case} EXPECT "weight/buoyancy: .*PASSED"
    COMMAND flexwave modes ${CMAKE_SOURCE_DIR}/cases/${case} --quiet --out ${CMAKE_BINARY_DIR}/test-out/${case})
  set_tests_properties(e2e.modes_${case} PROPERTIES LABELS "e2e" TIMEOUT 600)
endforeach()
set_tests_properties(e2e.modes_cylinder PROPERTIES LABELS "e2e;slow")
# `flexwave hydro`: rigid-body hydrodynamics of the hemisphere case (324 panels, 13 periods, a few
# seconds), then summary.json and the CSV headers and sizes.
flexwave_e2e_test(e2e.hydro_hemisphere EXPECT "equilibrium PASSED"
  COMMAND flexwave hydro ${CMAKE_SOURCE_DIR}/cases/hemisphere --quiet
          --out ${CMAKE_BINARY_DIR}/test-out/hydro-hemisphere)
set_tests_properties(e2e.hydro_hemisphere PROPERTIES LABELS "e2e;hydro" TIMEOUT 300)
add_test(NAME e2e.hydro_hemisphere_outputs
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_BINARY_DIR}/test-out/hydro-hemisphere/hydro
          -DPANELS=432 -DPERIODS=13 -DHEADINGS=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_hydro.cmake)
set_tests_properties(e2e.hydro_hemisphere_outputs PROPERTIES LABELS "e2e;hydro"
  DEPENDS e2e.hydro_hemisphere)
# Bad periods through `flexwave hydro`: exit code 2 and a message naming the file and the key.
add_test(NAME e2e.hydro_negative_period
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:flexwave>
          "-DARGS=hydro|${CMAKE_CURRENT_SOURCE_DIR}/e2e/bad_negative_period.toml" -DCODE=2
          "-DMESSAGE=bad_negative_period.toml:19: [waves] key 'periods' has the value -6, out of range"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/expect_failure.cmake)
add_test(NAME e2e.hydro_zero_period
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:flexwave>
          "-DARGS=hydro|${CMAKE_CURRENT_SOURCE_DIR}/e2e/bad_zero_period.toml" -DCODE=2
          "-DMESSAGE=bad_zero_period.toml:19: [waves.periods] key 'start' = 0 is out of range"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/expect_failure.cmake)
set_tests_properties(e2e.hydro_negative_period e2e.hydro_zero_period PROPERTIES LABELS "e2e;hydro")
# `flexwave hydrostatics`: the barge at a coarse mesh (static equilibrium, K^p + K^g on its ten
# modes), then summary.json's checks and the CSV sizes; a heavier barge is an input error naming
# weight and buoyancy, accepted with [hydrostatics] accept_imbalance.
add_test(NAME e2e.hydrostatics_barge
  COMMAND flexwave hydrostatics ${CMAKE_CURRENT_SOURCE_DIR}/e2e/hydrostatics_barge.toml --quiet
          --out ${CMAKE_BINARY_DIR}/test-out/hydrostatics-barge)
set_tests_properties(e2e.hydrostatics_barge PROPERTIES LABELS "e2e;hydrostatics" TIMEOUT 600)
add_test(NAME e2e.hydrostatics_barge_outputs
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_BINARY_DIR}/test-out/hydrostatics-barge/hydrostatics
          -DMODES=10 -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_hydrostatics.cmake)
set_tests_properties(e2e.hydrostatics_barge_outputs PROPERTIES LABELS "e2e;hydrostatics"
  DEPENDS e2e.hydrostatics_barge)
add_test(NAME e2e.hydrostatics_imbalance
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:flexwave>
          "-DARGS=hydrostatics|${CMAKE_CURRENT_SOURCE_DIR}/e2e/bad_hydrostatics_imbalance.toml|--out|${CMAKE_BINARY_DIR}/test-out/hydrostatics-heavy" -DCODE=2
          "-DMESSAGE=bad_hydrostatics_imbalance.toml: weight m g = "
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/expect_failure.cmake)
add_test(NAME e2e.hydrostatics_imbalance_accepted
  COMMAND flexwave hydrostatics ${CMAKE_CURRENT_SOURCE_DIR}/e2e/hydrostatics_imbalance_accepted.toml
          --quiet --out ${CMAKE_BINARY_DIR}/test-out/hydrostatics-heavy-accepted)
set_tests_properties(e2e.hydrostatics_imbalance e2e.hydrostatics_imbalance_accepted PROPERTIES
  LABELS "e2e;hydrostatics" TIMEOUT 600)
# The formulation key: Riggs's (6.7) + (6.8) runs and is named in the summary.
flexwave_e2e_test(e2e.hydrostatics_riggs EXPECT "flexwave hydrostatics: barge_riggs \\(riggs\\)"
  COMMAND flexwave hydrostatics ${CMAKE_CURRENT_SOURCE_DIR}/e2e/hydrostatics_barge_riggs.toml
          --quiet --out ${CMAKE_BINARY_DIR}/test-out/hydrostatics-riggs)
set_tests_properties(e2e.hydrostatics_riggs PROPERTIES LABELS "e2e;hydrostatics" TIMEOUT 600)
# `flexwave render`: a pressure-contour image of the hemisphere case at one period (a few seconds,
# no GPU or display: OSMesa), and a bad field name through the command line.
flexwave_e2e_test(e2e.render_hemisphere
  EXPECT "images/pressure_total_real_T10_h0.png \\(range -[0-9.]+ \\.\\. [0-9.]+ kPa per m\\)"
  COMMAND flexwave render ${CMAKE_SOURCE_DIR}/cases/hemisphere --field total --part real
          --period 10 --heading 0 --quiet --out ${CMAKE_BINARY_DIR}/test-out/render-hemisphere)
set_tests_properties(e2e.render_hemisphere PROPERTIES LABELS "e2e;render" TIMEOUT 300)
# ... on both meshes: the fluid panels beside the wetted structural mesh (the response stage at the
# one period, all modes).
flexwave_e2e_test(e2e.render_hemisphere_both
  EXPECT "images/pressure_total_imag_T10_h0.png \\(range -[0-9.]+ \\.\\. [0-9.]+ kPa per m\\)"
  COMMAND flexwave render ${CMAKE_SOURCE_DIR}/cases/hemisphere --field total --part imag
          --period 10 --heading 0 --mesh both --quiet --out ${CMAKE_BINARY_DIR}/test-out/render-hemisphere)
set_tests_properties(e2e.render_hemisphere_both PROPERTIES LABELS "e2e;render" TIMEOUT 300)
add_test(NAME e2e.render_bad_field
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:flexwave>
          "-DARGS=render|${CMAKE_SOURCE_DIR}/cases/hemisphere|--field|velocity" -DCODE=2
          "-DMESSAGE=flexwave render --field: 'velocity' is not a field"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/expect_failure.cmake)
set_tests_properties(e2e.render_bad_field PROPERTIES LABELS "e2e;render")
# `flexwave hydro` also plots the RAOs: PNG and SVG per mode that moves (heave does).
flexwave_e2e_test(e2e.hydro_hemisphere_plots EXPECT "<svg[^>]*width=\"900pt\""
  COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_BINARY_DIR}/test-out/hydro-hemisphere/plots/rao_heave.svg)
set_tests_properties(e2e.hydro_hemisphere_plots PROPERTIES LABELS "e2e;hydro;render"
  DEPENDS e2e.hydro_hemisphere)
# `flexwave run` on a rigid case through the command line: the response tables of both paths, and
# the case's [render] image (the total pressure on the fluid mesh beside the structural mesh)
# listed at the end of the run.
flexwave_e2e_test(e2e.run_box EXPECT "results in" "image .*images/pressure_total_real_T10_h30.png"
  COMMAND flexwave run ${CMAKE_SOURCE_DIR}/cases/box --quiet --out ${CMAKE_BINARY_DIR}/test-out/box-run)
set_tests_properties(e2e.run_box PROPERTIES LABELS "e2e" TIMEOUT 600)
add_test(NAME e2e.run_box_outputs
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_BINARY_DIR}/test-out/box-run/response
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_response.cmake)
set_tests_properties(e2e.run_box_outputs PROPERTIES LABELS "e2e" DEPENDS e2e.run_box)
# ... the image itself, and the ParaView files of the total pressure.
add_test(NAME e2e.run_box_images
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_BINARY_DIR}/test-out/box-run/images
          -DFILES=pressure_total_real_T10_h30.png -DWIDTH=900 -DHEIGHT=500
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_images.cmake)
flexwave_e2e_test(e2e.run_box_fields EXPECT "file=\"fields/pressure_structure_h30_T10.vtu\""
  COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_BINARY_DIR}/test-out/box-run/response/pressure_structure_h30.pvd)
set_tests_properties(e2e.run_box_images e2e.run_box_fields PROPERTIES LABELS "e2e;render"
  DEPENDS e2e.run_box)
# `flexwave transfer` on the box: every pressure method, the generalized forces on both meshes.
flexwave_e2e_test(e2e.transfer_box
  EXPECT "GF-S  structural vs fluid generalized forces: worst 0.000 %"
  COMMAND flexwave transfer ${CMAKE_SOURCE_DIR}/cases/box --quiet --out ${CMAKE_BINARY_DIR}/test-out/box-transfer)
set_tests_properties(e2e.transfer_box PROPERTIES LABELS "e2e" TIMEOUT 600)
add_test(NAME e2e.transfer_box_outputs
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_BINARY_DIR}/test-out/box-transfer/transfer
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_transfer.cmake)
set_tests_properties(e2e.transfer_box_outputs PROPERTIES LABELS "e2e" DEPENDS e2e.transfer_box)

# `flexwave check` (cli/commands/CheckCommand.hpp): every case directory passes and prints its
# checks and effective settings; an overweight box fails with exit code 1; the template of
# `flexwave print-defaults` is a case that passes.
foreach(case box box_imported halfcylinder hemisphere barge cylinder)
  add_test(NAME e2e.check_${case}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:flexwave> -DMODE=case
            -DCASE=${CMAKE_SOURCE_DIR}/cases/${case} -DCODE=0
            "-DEXPECT=check PASSED|ok: fluid mesh: normals out of the body|ok: equilibrium: |wetted structural nodes on|[smoothing]|lid = true"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_command.cmake)
  set_tests_properties(e2e.check_${case} PROPERTIES LABELS "e2e;check" TIMEOUT 300)
endforeach()
add_test(NAME e2e.check_imbalance
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:flexwave> -DMODE=case
          -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/e2e/bad_check_overweight.toml -DCODE=1
          "-DEXPECT=error: equilibrium: |check FAILED"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_command.cmake)
add_test(NAME e2e.print_defaults
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:flexwave> -DMODE=defaults
          -DOUT=${CMAKE_BINARY_DIR}/test-out/print-defaults.toml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_command.cmake)
set_tests_properties(e2e.check_imbalance e2e.print_defaults PROPERTIES LABELS "e2e;check"
  TIMEOUT 300)
# The imported-files box through `flexwave hydro` (the numbers against cases/box are compared in
# tests/unit/test_imported_case.cpp).
flexwave_e2e_test(e2e.hydro_box_imported EXPECT "equilibrium PASSED"
  COMMAND flexwave hydro ${CMAKE_SOURCE_DIR}/cases/box_imported --quiet
          --out ${CMAKE_BINARY_DIR}/test-out/hydro-box-imported)
set_tests_properties(e2e.hydro_box_imported PROPERTIES LABELS "e2e;hydro" TIMEOUT 300)
# The imported box through the transfer: the [[patches]] extents give the generator's box domain.
flexwave_e2e_test(e2e.transfer_box_imported EXPECT "LF-S  structural vs fluid generalized forces"
  COMMAND flexwave transfer ${CMAKE_SOURCE_DIR}/cases/box_imported --quiet
          --out ${CMAKE_BINARY_DIR}/test-out/transfer-box-imported)
set_tests_properties(e2e.transfer_box_imported PROPERTIES LABELS "e2e" TIMEOUT 300)
# WAMIT and NetCDF files (issue 8 item 3): `flexwave hydro` on the hemisphere (rigid) and `flexwave
# run` on the box write them beside their CSV tables.
add_test(NAME e2e.hydro_hemisphere_exports
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_BINARY_DIR}/test-out/hydro-hemisphere/hydro -DNAME=hemisphere
          "-DEXTS=out;1;2;3;4;hst;mmx;cfg" -DNC=hemisphere.nc -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_exports.cmake)
set_tests_properties(e2e.hydro_hemisphere_exports PROPERTIES LABELS "e2e;hydro;formats"
  DEPENDS e2e.hydro_hemisphere)
add_test(NAME e2e.run_box_exports
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_BINARY_DIR}/test-out/box-run/response -DNAME=box
          "-DEXTS=out;1;2;3;4;hst;mmx;cfg" -DNC=box.nc -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_exports.cmake)
set_tests_properties(e2e.run_box_exports PROPERTIES LABELS "e2e;formats" DEPENDS e2e.run_box)
# `flexwave compare` (issue 8 item 4): the hemisphere's hydro results against Hulme's heave A and
# B (cases/hemisphere/reference/hulme_heave.csv), the 14 tabulated K a inside the case's periods.
# At Hulme's own periods (tests/e2e/hemisphere_hulme_periods.toml, no interpolation) A and B are
# within 0.5 % (0.43 % and 0.48 % measured, docs VERIFICATION.md); on the case's 1-s grid the cubic
# interpolation of ours to Hulme's K a adds up to 0.15 % to B at K a = 4 (T = 6.73 s, between our
# last two periods, where B falls by a factor 2.4): A within 0.5 %, B within 0.7 %.
flexwave_e2e_test(e2e.compare_hemisphere EXPECT "reference values outside our periods"
  COMMAND flexwave compare ${CMAKE_SOURCE_DIR}/cases/hemisphere
          --reference ${CMAKE_SOURCE_DIR}/cases/hemisphere/reference/hulme_heave.csv --quiet
          --out ${CMAKE_BINARY_DIR}/test-out/hydro-hemisphere)
set_tests_properties(e2e.compare_hemisphere PROPERTIES LABELS "e2e;hydro;formats"
  DEPENDS e2e.hydro_hemisphere)
add_test(NAME e2e.compare_hemisphere_table
  COMMAND ${CMAKE_COMMAND} -DFILE=${CMAKE_BINARY_DIR}/test-out/hydro-hemisphere/compare/differences.csv
          "-DROWS=added_mass:3-3:0.005;damping:3-3:0.007" -DMIN_POINTS=14
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_compare.cmake)
set_tests_properties(e2e.compare_hemisphere_table PROPERTIES LABELS "e2e;hydro;formats"
  DEPENDS e2e.compare_hemisphere)
flexwave_e2e_test(e2e.compare_hemisphere_plot EXPECT "<svg"
  COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_BINARY_DIR}/test-out/hydro-hemisphere/compare/plots/added_mass_3-3.svg)
set_tests_properties(e2e.compare_hemisphere_plot PROPERTIES LABELS "e2e;hydro;formats"
  DEPENDS e2e.compare_hemisphere)
flexwave_e2e_test(e2e.hydro_hulme_periods EXPECT "equilibrium PASSED"
  COMMAND flexwave hydro ${CMAKE_CURRENT_SOURCE_DIR}/e2e/hemisphere_hulme_periods.toml --quiet
          --out ${CMAKE_BINARY_DIR}/test-out/hydro-hulme-periods)
set_tests_properties(e2e.hydro_hulme_periods PROPERTIES LABELS "e2e;hydro;formats" TIMEOUT 300)
add_test(NAME e2e.compare_hulme_periods
  COMMAND flexwave compare ${CMAKE_CURRENT_SOURCE_DIR}/e2e/hemisphere_hulme_periods.toml
          --reference ${CMAKE_SOURCE_DIR}/cases/hemisphere/reference/hulme_heave.csv --quiet
          --out ${CMAKE_BINARY_DIR}/test-out/hydro-hulme-periods)
set_tests_properties(e2e.compare_hulme_periods PROPERTIES LABELS "e2e;hydro;formats"
  DEPENDS e2e.hydro_hulme_periods)
add_test(NAME e2e.compare_hulme_periods_table
  COMMAND ${CMAKE_COMMAND}
          -DFILE=${CMAKE_BINARY_DIR}/test-out/hydro-hulme-periods/compare/differences.csv
          "-DROWS=added_mass:3-3:0.005;damping:3-3:0.005" -DMIN_POINTS=14
          -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_compare.cmake)
set_tests_properties(e2e.compare_hulme_periods_table PROPERTIES LABELS "e2e;hydro;formats"
  DEPENDS e2e.compare_hulme_periods)
# A WAMIT reference: the hemisphere's own WAMIT files (about the CG, XBODY read from the .out and
# moved back to the origin) against its CSV tables (about the origin) agree to their printed
# digits, rigid-mode terms that the move changes included (A15, B15, the pitch exciting moment,
# the surge and pitch RAOs). A55 and B55 agree to 1e-5 only: about the hemisphere's centre they are
# nearly zero (normals through the centre), the difference of CG-based terms 10^5 larger.
add_test(NAME e2e.hydro_hemisphere_self
  COMMAND flexwave hydro ${CMAKE_SOURCE_DIR}/cases/hemisphere --quiet
          --out ${CMAKE_BINARY_DIR}/test-out/hydro-hemisphere-self)
set_tests_properties(e2e.hydro_hemisphere_self PROPERTIES LABELS "e2e;hydro;formats" TIMEOUT 300)
flexwave_e2e_test(e2e.compare_hemisphere_own_wamit EXPECT "rigid modes moved to the origin"
  COMMAND flexwave compare ${CMAKE_SOURCE_DIR}/cases/hemisphere
          --reference ${CMAKE_BINARY_DIR}/test-out/hydro-hemisphere-self/hydro/wamit/hemisphere.3
          --out ${CMAKE_BINARY_DIR}/test-out/hydro-hemisphere-self)
set_tests_properties(e2e.compare_hemisphere_own_wamit PROPERTIES LABELS "e2e;hydro;formats"
  DEPENDS e2e.hydro_hemisphere_self)
add_test(NAME e2e.compare_hemisphere_own_wamit_table
  COMMAND ${CMAKE_COMMAND}
          -DFILE=${CMAKE_BINARY_DIR}/test-out/hydro-hemisphere-self/compare/differences.csv
          "-DROWS=added_mass:3-3:1e-6;added_mass:1-5:1e-6;damping:1-5:1e-6;excitation:5:1e-6:0;rao:1:1e-6:0;rao:5:1e-6:0"
          -DMIN_POINTS=13 -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/check_compare.cmake)
set_tests_properties(e2e.compare_hemisphere_own_wamit_table PROPERTIES LABELS "e2e;hydro;formats"
  DEPENDS e2e.compare_hemisphere_own_wamit)
# Without results: a clear error naming the command to run.
add_test(NAME e2e.compare_without_results
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:flexwave>
          "-DARGS=compare|${CMAKE_SOURCE_DIR}/cases/box|--reference|${CMAKE_SOURCE_DIR}/cases/hemisphere/reference/hulme_heave.csv|--out|${CMAKE_BINARY_DIR}/test-out/compare-empty" -DCODE=2
          "-DMESSAGE=run `flexwave hydro" -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/expect_failure.cmake)
set_tests_properties(e2e.compare_without_results PROPERTIES LABELS "e2e;formats")
