# OpenFAST's MoorDyn C-binding face (MD_C_*) from a C99 host, against the core C ABI driven
# with the same motion (docs/capi.md "The OpenFAST MoorDyn C binding"). One program, one ctest
# case per scenario; the host deck is the OC3-like example without its motionFile
# (tests/unit/capi), the example itself is the refused one.
add_executable(md_c_face_test md_c_face_test.c)
target_link_libraries(md_c_face_test PRIVATE cabledyn m)
set_target_properties(md_c_face_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(md_c_face_test PRIVATE -Wall -Wextra -pedantic -Werror)
endif()
set(md_c_example "${PROJECT_SOURCE_DIR}/examples/oc3_spar_surge/oc3_spar_surge.dat")
foreach(case surge_matches_core_abi rotation_matches_core_abi correction_is_bit_identical interp_orders
             deck_path_and_text soft_nonconvergence_warns bad_calls wave_field_handover)
  add_test(NAME md_c_face.${case}
    COMMAND md_c_face_test ${case} "${CABLEDYN_OC3_HOST_DECK}" "${md_c_example}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(md_c_face.${case} PROPERTIES LABELS unit)
endforeach()
