# Integration tests: the shared library from a C11 host, its exported symbols, the installed
# package as a host project sees it, and the driver's command line.
add_executable(capi_lifecycle_c_test capi_lifecycle_test.c)
target_link_libraries(capi_lifecycle_c_test PRIVATE cabledyn Threads::Threads)
set_target_properties(capi_lifecycle_c_test PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)
add_test(NAME capi.lifecycle_from_c COMMAND capi_lifecycle_c_test)

add_test(NAME capi.exports_only_c_symbols
  COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:cabledyn>
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake")

# The C++ core's loads of the OC3-like example under 600 s of prescribed surge: the reference
# the installed C host (consumer/, capi/oc3_surge_host.c) compares its ABI loads with.
add_executable(oc3_surge_reference capi/oc3_surge_reference.cpp)
target_link_libraries(oc3_surge_reference PRIVATE cabledyn_core)
set(OC3_REFERENCE "${CMAKE_CURRENT_BINARY_DIR}/oc3_surge_reference.txt")
add_test(NAME capi.oc3_surge_reference_from_the_core
  COMMAND oc3_surge_reference "${CABLEDYN_OC3_HOST_DECK}" "${OC3_REFERENCE}")
set_tests_properties(capi.oc3_surge_reference_from_the_core PROPERTIES
  FIXTURES_SETUP oc3_reference LABELS integration)

add_test(NAME install.find_package_and_pkg_config
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
          -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DOC3_HOST_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/capi/oc3_surge_host.c
          -DOC3_DECK=${CABLEDYN_OC3_HOST_DECK}
          -DOC3_REFERENCE=${OC3_REFERENCE}
          -DC_COMPILER=${CMAKE_C_COMPILER}
          "-DCONSUMER_FLAGS=${CMAKE_C_FLAGS}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake")
set_tests_properties(install.find_package_and_pkg_config PROPERTIES FIXTURES_REQUIRED oc3_reference)
if(TARGET oc3_surge_host_fortran)
  add_test(NAME capi.fortran_host_matches_the_core
    COMMAND oc3_surge_host_fortran "${CABLEDYN_OC3_HOST_DECK}" "${OC3_REFERENCE}")
  set_tests_properties(capi.fortran_host_matches_the_core PROPERTIES
    FIXTURES_REQUIRED oc3_reference LABELS integration)
endif()
# The OpenFAST adapter's core under OpenFAST's calling sequence (openfast_glue/, docs/openfast.md).
if(TARGET md_core_replay_test)
  add_test(NAME openfast_glue.core_replays_the_openfast_calling_sequence
    COMMAND md_core_replay_test "${CABLEDYN_OC3_HOST_DECK}")
  set_tests_properties(openfast_glue.core_replays_the_openfast_calling_sequence PROPERTIES LABELS integration)
endif()
if(TARGET md_core_control_test)
  set(md_control_scratch "${CMAKE_CURRENT_BINARY_DIR}/md_core_control")
  file(MAKE_DIRECTORY "${md_control_scratch}")
  add_test(NAME openfast_glue.servodyn_cable_control_matches_the_control_file_route
    COMMAND md_core_control_test $<TARGET_FILE:cabledyn_driver> "${md_control_scratch}")
  set_tests_properties(openfast_glue.servodyn_cable_control_matches_the_control_file_route PROPERTIES
    LABELS integration)
endif()
if(TARGET md_core_fluid_test)
  set(md_fluid_scratch "${CMAKE_CURRENT_BINARY_DIR}/md_core_fluid")
  file(MAKE_DIRECTORY "${md_fluid_scratch}")
  add_test(NAME openfast_glue.host_fluid_at_the_line_nodes
    COMMAND md_core_fluid_test "${md_fluid_scratch}")
  set_tests_properties(openfast_glue.host_fluid_at_the_line_nodes PROPERTIES LABELS integration)
endif()

add_test(NAME driver.version COMMAND cabledyn_driver --version)
set_tests_properties(driver.version PROPERTIES PASS_REGULAR_EXPRESSION "CableDyn  v${PROJECT_VERSION}")
add_test(NAME driver.self_check COMMAND cabledyn_driver --self-check)
set_tests_properties(driver.self_check PROPERTIES PASS_REGULAR_EXPRESSION "self-check: all [0-9]+ checks passed")
add_test(NAME driver.unknown_option_is_refused COMMAND cabledyn_driver --bogus)
set_tests_properties(driver.unknown_option_is_refused PROPERTIES WILL_FAIL TRUE)

set_tests_properties(capi.lifecycle_from_c capi.exports_only_c_symbols
  install.find_package_and_pkg_config driver.version driver.self_check
  driver.unknown_option_is_refused PROPERTIES LABELS integration)

# Decks through the driver. The original CableDyn's published results (its manual's quick start
# and outputs chapter) are the independent reference for the shared decks; shared/ sits beside
# the checkout (CI lays it there too).
set(SHARED_DECKS "${PROJECT_SOURCE_DIR}/../shared/cabledyn_decks/examples")
set(RUN_DIR "${CMAKE_CURRENT_BINARY_DIR}/runs")
file(MAKE_DIRECTORY "${RUN_DIR}")
function(cabledyn_driver_test name workdir exit)
  cmake_parse_arguments(T "" "STDOUT;STDERR;FILE;FILE_MATCH" "ARGS" ${ARGN})
  string(REPLACE ";" "|" joined "${T_ARGS}")
  set(defines -DDRIVER=$<TARGET_FILE:cabledyn_driver> "-DARGS=${joined}" -DWORKDIR=${workdir} -DEXIT=${exit})
  foreach(key STDOUT STDERR FILE FILE_MATCH)
    if(DEFINED T_${key})
      list(APPEND defines "-D${key}=${T_${key}}")
    endif()
  endforeach()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defines} -P "${CMAKE_CURRENT_SOURCE_DIR}/run_driver.cmake")
  set_tests_properties(${name} PROPERTIES LABELS integration)
endfunction()

if(EXISTS "${SHARED_DECKS}")
  cabledyn_driver_test(driver.quickstart_deck_matches_published_results "${SHARED_DECKS}" 0
    ARGS chain_catenary_shallow_30m.dat ${RUN_DIR}/shallow30
    STDOUT "converged run written to .*shallow30.out"
    FILE ${RUN_DIR}/shallow30.out
    FILE_MATCH "# CableDyn driver output \\(static IC; converged=T\\)|0.0000000000000000E\\+000\t 1.4954922E\\+005\t 3.0129121E\\+004\t 7.8586898E\\+001\t-1.3672965E\\+000")
  cabledyn_driver_test(driver.r3_catenary_matches_published_results "${SHARED_DECKS}" 0
    ARGS chain_catenary_r3_100m.dat ${RUN_DIR}/r3_100m
    FILE ${RUN_DIR}/r3_100m.out
    FILE_MATCH " 5.0988032E\\+005\t 1.9241379E\\+005\t 6.7242193E\\+001\t-6.8947041E-001")
  cabledyn_driver_test(driver.spread_matches_published_fairlead_report "${SHARED_DECKS}" 0
    ARGS spread_3line_chain.dat ${RUN_DIR}/spread3
    STDERR "Line 1 fairlead effective tension:  2.43712E\\+006 N|force \\[Fx, Fy, Fz\\]: \\[ 1.35070E\\+006,  0.00000E\\+000, -2.02858E\\+006\\] N|line tangent: inclination=   55.685 deg")
  cabledyn_driver_test(driver.unsupported_feature_is_refused_by_name "${SHARED_DECKS}" 1
    ARGS rod_moored_spar.dat ${RUN_DIR}/rods
    STDERR "CableDyn_DeckDriver: deck line [0-9]+: RODS is not supported yet|ended with exit code 1")
  cabledyn_driver_test(driver.check_accepts_a_deck_needing_later_features "${SHARED_DECKS}" 0
    ARGS check rod_moored_spar.dat
    STDOUT "note: deck line [0-9]+: RODS is not supported yet|is a valid deck")
  # The Gulf of Mexico lazy-wave cable (1024 Hermite elements, about 3 s): the figures are
  # checked against OrcaFlex to 1 % in tests/unit/model/hermite_deck_test.cpp; here the driver's
  # route, files and console (regression guard: the printed digits of this build, which equal the
  # original's printed 9.32017E+003 N and 9.6834389E-002 1/m).
  cabledyn_driver_test(driver.gomex80_power_cable_statics "${SHARED_DECKS}" 0
    ARGS lozon_gomex80_power_cable.dat ${RUN_DIR}/gomex80
    STDERR "EI=0: 0, finite-EI: 1.|Line 1 fairlead effective tension:  9.32017E\\+003 N|finite-EI statics: [0-9]+ continuation stage"
    FILE ${RUN_DIR}/gomex80.out
    FILE_MATCH "static IC; converged=T|Curv1N383\tBendMom1N383|\t 9.3201701E\\+003\t.*\t 9.6834389E-002\t")
  # Its element extrema (.elements.out): every element of the 1024, the peak curvature between
  # nodes at least the nodal peak (checked against OrcaFlex in the verification tier).
  set_tests_properties(driver.gomex80_power_cable_statics PROPERTIES FIXTURES_SETUP gomex80_run)
  add_test(NAME driver.gomex80_writes_its_element_extrema
    COMMAND ${CMAKE_COMMAND} -DFILE=${RUN_DIR}/gomex80.elements.out
      "-DFILE_MATCH=^CableDyn continuous Hermite-element extrema \\(public order End A -> End B\\)\n|\tMaximumXi\n\\(-\\)\t|\n1\t1024\t[^\t]+\t 1.7021500E\\+002\t"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/check_file.cmake")
  set_tests_properties(driver.gomex80_writes_its_element_extrema PROPERTIES
    LABELS integration FIXTURES_REQUIRED gomex80_run)
  cabledyn_driver_test(driver.gomex80_power_cable_heave_runs "${SHARED_DECKS}" 0
    ARGS lozon_gomex80_power_cable_motion.dat ${RUN_DIR}/gomex80_heave
    STDOUT "Dynamic simulation: 720 step|Finite-EI recovery: [0-9]+ interval\\(s\\) subdivided, largest subdivision [0-9]+|Tensile monitor:|converged run written to"
    FILE ${RUN_DIR}/gomex80_heave.out
    FILE_MATCH "finite-EI dynamic; production cubic-Hermite route|\n  3.6000000000000000E\\+001\t")
  cabledyn_driver_test(driver.statics_json_reports_the_quickstart_line "${SHARED_DECKS}" 0
    ARGS statics chain_catenary_shallow_30m.dat --json
    STDOUT "\"schema\": *\"cabledyn-statics-v1\"|\"lines\"|\"tension\": *149549\\.2")
endif()

cabledyn_driver_test(driver.oc3_example_runs_its_surge "${PROJECT_SOURCE_DIR}/examples/oc3_spar_surge" 0
  ARGS oc3_spar_surge.dat ${RUN_DIR}/oc3
  STDOUT "Dynamic simulation: 1200 step\\(s\\)|Progress:  100.0%|Run summary:|converged run written to"
  FILE ${RUN_DIR}/oc3.out
  FILE_MATCH "dynamic; convergence quality|\n  1.2000000000000000E\\+002\t")
# Active line control from a controlFile (docs/line_control.md): the run pays 5 m out, so the
# fairlead tension at 20 s is below its static value (the figures: tests/verification).
cabledyn_driver_test(driver.line_control_example_pays_out "${PROJECT_SOURCE_DIR}/examples/line_control" 0
  ARGS paid_out_chain.dat ${RUN_DIR}/paid_out
  STDOUT "Dynamic simulation: 200 step\\(s\\)|converged run written to"
  FILE ${RUN_DIR}/paid_out.out
  FILE_MATCH "FairTen1|\n  2.0000000000000000E\\+001\t")
cabledyn_driver_test(driver.single_catenary_example_writes_line_files "${PROJECT_SOURCE_DIR}/examples/single_catenary" 0
  ARGS single_catenary.dat ${RUN_DIR}/single
  FILE ${RUN_DIR}/single.Line1.t.out
  FILE_MATCH "Segment\tTension\\(N\\)")
cabledyn_driver_test(driver.missing_output_directory_is_refused "${PROJECT_SOURCE_DIR}/examples/single_catenary" 1
  ARGS single_catenary.dat ${RUN_DIR}/no/such/dir/root
  STDERR "cannot write output files at .* \\(check that the directory exists and is writable\\)")
# FAILURE rows (docs/line_failure.md): the event line on stdout, the run summary's count and the
# record file; the reserve points' channels are valid OUTPUTS.
cabledyn_driver_test(driver.line_failure_is_reported_and_recorded "${CMAKE_CURRENT_SOURCE_DIR}/decks" 0
  ARGS buoy_line_failure.dat ${RUN_DIR}/line_failure
  STDOUT "CableDyn: FAILURE 1 triggered at t = 5.0000 s, detaching line end\\(s\\) onto reserve point 5: line 1 End A from point 4 at tension [ 0-9.E+]+ N \\(FailTime reached\\)|Line failures: 1 of 2 FAILURE row\\(s\\) fired, recorded in .*line_failure.failures.json|converged run written to"
  FILE ${RUN_DIR}/line_failure.failures.json
  FILE_MATCH "\"schema\": \"cabledyn-failures-v1\"|\"rows\": 2|\"id\": 1, \"point\": 4, \"reserve_point\": 5, \"time\": +[0-9.E+-]+, \"trigger\": \"FailTime\", \"ends\": ..\"line\": 1, \"end\": \"A\"")
# A deck named like a result file of the root it is run with.
configure_file("${PROJECT_SOURCE_DIR}/examples/single_catenary/single_catenary.dat" "${RUN_DIR}/case.out" COPYONLY)
cabledyn_driver_test(driver.output_root_may_not_overwrite_the_deck "${RUN_DIR}" 1
  ARGS case.out case
  STDERR "CableDyn_driver: output root \"case\" would overwrite the input deck")
cabledyn_driver_test(driver.unreadable_deck_is_named "${RUN_DIR}" 1
  ARGS no_such_deck.dat ${RUN_DIR}/none
  STDERR "no_such_deck.dat")
cabledyn_driver_test(driver.wrong_argument_count_prints_usage "${RUN_DIR}" 1
  ARGS only_one.dat
  STDERR "usage: cabledyn <deck.dat> <out_root>|ended with exit code 1")
if(EXISTS "${SHARED_DECKS}")
  cabledyn_driver_test(driver.regular_wave_deck_runs "${SHARED_DECKS}" 0
    ARGS dynamic_chain_waves.dat ${RUN_DIR}/chain_waves
    STDOUT "Progress:  100.0%|converged run written to")
endif()
if(EXISTS "${SHARED_DECKS}")
  # Regression guard on the touchdown channel (its value is ours: the suspended length of the
  # 30 m chain, between the 6th and 7th of 46 nodes, ~36 m of 270 m).
  cabledyn_driver_test(driver.touchdown_channels_are_evaluated "${SHARED_DECKS}" 0
    ARGS airy_wave_shallow_chain.dat ${RUN_DIR}/airy_tdp
    FILE ${RUN_DIR}/airy_tdp.out
    FILE_MATCH "TDP1s|\t 3.58[0-9]+E\\+001\n")
endif()
if(EXISTS "${SHARED_DECKS}")
  # Two trains of Hs 3 m and 2 m: the synthesised m0 is exactly (3^2 + 2^2)/16 = 0.8125 m^2.
  cabledyn_driver_test(driver.sea_spectrum_reports_the_discrete_m0 "${SHARED_DECKS}" 0
    ARGS sea chain_two_train_sea.dat --spectrum
    STDOUT "components, m0 = 0.8125 m\\^2")
  cabledyn_driver_test(driver.sea_samples_a_point_over_time "${SHARED_DECKS}" 0
    ARGS sea dynamic_chain_waves.dat --at 0,0,-5 --times 0:2.5:10 --json
    STDOUT "\"columns\"|\"rows\": \\[\\[0.0, 1.0,")
endif()

# The range graph (LINES Outputs flag r) against its own recomputation from the .out rows of
# the same run (range_graph_check.cpp): min/max exact, means to the printed digits.
add_executable(range_graph_check range_graph_check.cpp)
cabledyn_driver_test(driver.range_graph_run "${CMAKE_CURRENT_SOURCE_DIR}/decks" 0
  ARGS range_graph_waves.dat ${RUN_DIR}/range_waves
  FILE ${RUN_DIR}/range_waves.Line1.range.out
  FILE_MATCH "^CableDyn range graph \\(line 1; 51 samples from t = 3.000 s to t = 8.000 s;")
set_tests_properties(driver.range_graph_run PROPERTIES FIXTURES_SETUP range_waves)
add_test(NAME driver.range_graph_matches_the_out_history
  COMMAND range_graph_check ${RUN_DIR}/range_waves.out ${RUN_DIR}/range_waves.Line1.range.out 1 3.0 -50.0)
set_tests_properties(driver.range_graph_matches_the_out_history PROPERTIES
  FIXTURES_REQUIRED range_waves LABELS integration)

# Every shared deck through `cabledyn check` (accepted, or the MoorDyn template named), and
# through a run (it runs, or is refused by name, never a crash or an unnamed error).
set(SHARED_ROOT "${PROJECT_SOURCE_DIR}/../shared")
if(EXISTS "${SHARED_ROOT}/cabledyn_decks" AND EXISTS "${SHARED_ROOT}/moordyn_decks")
  add_test(NAME driver.every_shared_deck_checks_and_runs_or_is_refused_by_name
    COMMAND ${CMAKE_COMMAND} -DDRIVER=$<TARGET_FILE:cabledyn_driver> -DSHARED=${SHARED_ROOT}
            -DRUN_DIR=${RUN_DIR}/shared -P "${CMAKE_CURRENT_SOURCE_DIR}/every_shared_deck.cmake")
  set_tests_properties(driver.every_shared_deck_checks_and_runs_or_is_refused_by_name PROPERTIES
    LABELS integration TIMEOUT 1800)  # ~5 min on a quiet machine; a shared one doubles it
endif()
