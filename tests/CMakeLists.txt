# Test pyramid (docs/architecture.md): unit, verification, integration, regression, benchmark.
# Each tier's GoogleTest files build into one program; every test case is a ctest test with
# the tier as its label. Long verification runs carry the label "long" (CI runs them too).
find_package(GTest REQUIRED)
include(GoogleTest)

function(cabledyn_gtest_tier name label)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${ARGN})
  # The C ABI tests link the shared library: they are programs of their own (unit/capi, and
  # the MoorDyn face's unit/moordyn_face).
  list(FILTER sources EXCLUDE REGEX "/unit/(capi|moordyn_face)/")
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE cabledyn_core GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  cabledyn_set_warnings(${name})
  gtest_discover_tests(${name}
    PROPERTIES LABELS "${label}"
    DISCOVERY_TIMEOUT 60)
endfunction()

cabledyn_gtest_tier(cabledyn_unit_tests unit "${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp")
# The deck tests read the example decks of the shared data copy beside the repository (and skip
# with a message when it is absent).
target_compile_definitions(cabledyn_unit_tests PRIVATE
  CABLEDYN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
cabledyn_gtest_tier(cabledyn_verification_tests verification
  "${CMAKE_CURRENT_SOURCE_DIR}/verification/*_test.cpp")
cabledyn_gtest_tier(cabledyn_regression_tests regression
  "${CMAKE_CURRENT_SOURCE_DIR}/regression/*_test.cpp")

# Allocation counting interposes malloc, so it runs in a program of its own.
cabledyn_gtest_tier(cabledyn_allocation_tests unit
  "${CMAKE_CURRENT_SOURCE_DIR}/allocation/*_test.cpp")

add_subdirectory(unit/capi)
add_subdirectory(unit/moordyn_face)
add_subdirectory(unit/md_c_face)
add_subdirectory(integration)
# The parser fuzzer and the sanitized deck tests (tests/fuzz); off in the normal build.
option(CABLEDYN_BUILD_FUZZERS "Build the deck parser fuzzer and the sanitized deck tests" OFF)
if(CABLEDYN_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(CABLEDYN_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
