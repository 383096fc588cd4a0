# The MoorDyn v2 face of libcabledyn (include/cabledyn/moordyn/): a C99 host written for
# MoorDyn's API, compiled unchanged against the face's headers, compared with the C++ core
# driven the same way (moordyn_face_reference); and the face's GoogleTest cases (state round
# trips, free points, every entry point's error codes). The decks are MoorDyn's own, from the
# shared data copy beside the repository.
set(MOORDYN_DECKS "${PROJECT_SOURCE_DIR}/../shared/moordyn_decks/tests/Mooring")

add_executable(moordyn_face_reference moordyn_face_reference.cpp)
target_link_libraries(moordyn_face_reference PRIVATE cabledyn_core)
cabledyn_set_warnings(moordyn_face_reference)

# The host includes "MoorDyn2.h" as a MoorDyn user does; only the face's folder is on its path.
add_executable(moordyn_host moordyn_host.c)
target_include_directories(moordyn_host PRIVATE "${PROJECT_SOURCE_DIR}/include/cabledyn/moordyn")
target_link_libraries(moordyn_host PRIVATE cabledyn m)
set_target_properties(moordyn_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(moordyn_host PRIVATE -Wall -Wextra -pedantic -Werror)

set(reference "${CMAKE_CURRENT_BINARY_DIR}/moordyn_lines_reference.txt")
add_test(NAME moordyn_face.lines_reference_from_the_core
  COMMAND moordyn_face_reference "${MOORDYN_DECKS}/lines.txt" "${reference}")
set_tests_properties(moordyn_face.lines_reference_from_the_core PROPERTIES
  FIXTURES_SETUP moordyn_lines_reference LABELS unit)
add_test(NAME moordyn_face.c_host_matches_the_core
  COMMAND moordyn_host "${MOORDYN_DECKS}/lines.txt" "${reference}")
set_tests_properties(moordyn_face.c_host_matches_the_core PROPERTIES
  FIXTURES_REQUIRED moordyn_lines_reference LABELS unit)

# A C99 host of a Coupled body (MoorDyn's example/body.txt): the body getters against Step's f
# and the closed-form fairlead positions.
add_executable(moordyn_body_host moordyn_body_host.c)
target_include_directories(moordyn_body_host PRIVATE "${PROJECT_SOURCE_DIR}/include/cabledyn/moordyn")
target_link_libraries(moordyn_body_host PRIVATE cabledyn m)
set_target_properties(moordyn_body_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(moordyn_body_host PRIVATE -Wall -Wextra -pedantic -Werror)
add_test(NAME moordyn_face.c_host_drives_a_coupled_body
  COMMAND moordyn_body_host "${MOORDYN_DECKS}/../../example/body.txt")
set_tests_properties(moordyn_face.c_host_drives_a_coupled_body PROPERTIES LABELS unit)

file(GLOB face_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(cabledyn_moordyn_face_tests ${face_test_sources})
target_link_libraries(cabledyn_moordyn_face_tests PRIVATE cabledyn GTest::gtest GTest::gtest_main)
# support/scratch_dir.hpp: a scratch folder per test process (the body tests write decks).
target_include_directories(cabledyn_moordyn_face_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(cabledyn_moordyn_face_tests PRIVATE MOORDYN_DECKS="${MOORDYN_DECKS}")
cabledyn_set_warnings(cabledyn_moordyn_face_tests)
gtest_discover_tests(cabledyn_moordyn_face_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Checks of the face against the C++ core beside it (the same deck solved by a core Model, the
# core's node-load query, its bending energy): the shared library and the static core library
# side by side, as the C ABI's tests link them.
add_executable(cabledyn_moordyn_face_core_checks
  node_loads_core_check.cpp node_loads_face_check.cpp lines_both_kinds_core_check.cpp)
target_link_libraries(cabledyn_moordyn_face_core_checks PRIVATE cabledyn cabledyn_core GTest::gtest GTest::gtest_main)
target_compile_definitions(cabledyn_moordyn_face_core_checks PRIVATE
  MOORDYN_DECKS="${MOORDYN_DECKS}" CABLEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cabledyn_set_warnings(cabledyn_moordyn_face_core_checks)
gtest_discover_tests(cabledyn_moordyn_face_core_checks PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
