# The parser under sanitizers, built apart from the solver (docs/building.md, "Fuzzing"):
# deck/ knows only base/, so its sources are compiled here on their own and neither target
# rebuilds the rest of the core.
#   cabledyn_deck_fuzzer      libFuzzer target over the parser (needs Clang)
#   cabledyn_deck_tests_asan  the deck unit tests under AddressSanitizer + UBSan (ctest label asan)
# Enabled by CABLEDYN_BUILD_FUZZERS (OFF by default); scripts/check builds a separate small
# configuration with Clang (build/fuzz) and runs both.
set(sanitizers -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)

file(GLOB deck_sources CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/cabledyn_core/deck/*.cpp"
  "${PROJECT_SOURCE_DIR}/cabledyn_core/base/errors.cpp"
  "${PROJECT_SOURCE_DIR}/cabledyn_core/base/message_sink.cpp")
add_library(cabledyn_deck_sanitized STATIC ${deck_sources})
target_include_directories(cabledyn_deck_sanitized PUBLIC "${PROJECT_SOURCE_DIR}")
target_compile_features(cabledyn_deck_sanitized PUBLIC cxx_std_20)
target_compile_options(cabledyn_deck_sanitized PUBLIC ${sanitizers})
target_link_options(cabledyn_deck_sanitized PUBLIC -fsanitize=address,undefined)

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(cabledyn_deck_fuzzer deck_parser_fuzzer.cpp)
  target_compile_options(cabledyn_deck_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(cabledyn_deck_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_libraries(cabledyn_deck_fuzzer PRIVATE cabledyn_deck_sanitized)
else()
  message(STATUS "CABLEDYN_BUILD_FUZZERS: the libFuzzer target needs Clang; building the sanitized deck tests only")
endif()

file(GLOB deck_tests CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/unit/deck/*_test.cpp")
add_executable(cabledyn_deck_tests_asan ${deck_tests})
target_link_libraries(cabledyn_deck_tests_asan PRIVATE cabledyn_deck_sanitized GTest::gtest GTest::gtest_main)
target_compile_definitions(cabledyn_deck_tests_asan PRIVATE CABLEDYN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
gtest_discover_tests(cabledyn_deck_tests_asan TEST_PREFIX "asan." PROPERTIES LABELS "asan" DISCOVERY_TIMEOUT 60)
