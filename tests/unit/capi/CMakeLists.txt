# The C ABI through libcabledyn.so, with the C++ core beside it as the independent path its
# loads are compared with. The OC3-like example is run as a host runs it: its motionFile is
# removed, the host prescribes the surge (docs/capi.md: InitDeck refuses a motionFile).
set(example "${PROJECT_SOURCE_DIR}/examples/oc3_spar_surge/oc3_spar_surge.dat")
file(READ "${example}" deck_text)
string(REGEX REPLACE "\n[^\n]*motionFile[^\n]*" "" deck_text "${deck_text}")
set(CABLEDYN_OC3_HOST_DECK "${CMAKE_CURRENT_BINARY_DIR}/oc3_spar_surge_host.dat" CACHE INTERNAL "")
file(WRITE "${CABLEDYN_OC3_HOST_DECK}" "${deck_text}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${example}")

file(GLOB capi_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(cabledyn_capi_tests ${capi_test_sources})
target_link_libraries(cabledyn_capi_tests PRIVATE cabledyn cabledyn_core GTest::gtest GTest::gtest_main Threads::Threads)
target_include_directories(cabledyn_capi_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(cabledyn_capi_tests PRIVATE
  CABLEDYN_OC3_HOST_DECK="${CABLEDYN_OC3_HOST_DECK}"
  CABLEDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CABLEDYN_SINGLE_CATENARY_DECK="${PROJECT_SOURCE_DIR}/examples/single_catenary/single_catenary.dat")
cabledyn_set_warnings(cabledyn_capi_tests)
gtest_discover_tests(cabledyn_capi_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
