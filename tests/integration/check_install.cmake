# Installs the build into a scratch prefix, then builds two host programs against it:
# one with find_package(CableDyn) and one with pkg-config, and runs both. CONSUMER_FLAGS are
# the build's own C flags, so a sanitizer build's hosts load the sanitizer runtime first.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}"
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -S "${CONSUMER_SOURCE}" -B "${WORK_DIR}/consumer"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_C_COMPILER=${C_COMPILER}
    -DOC3_HOST_SOURCE=${OC3_HOST_SOURCE}
    "-DCMAKE_C_FLAGS=${CONSUMER_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "find_package(CableDyn) consumer failed to configure:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/consumer"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "find_package(CableDyn) consumer failed to build:\n${out}\n${err}")
endif()
execute_process(COMMAND "${WORK_DIR}/consumer/consumer" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "CableDyn 0.1.0 C-ABI 1")
  message(FATAL_ERROR "find_package(CableDyn) consumer did not run: ${out}")
endif()

# The C99 host of the core ABI: 600 s of the OC3-like example's surge, its fairlead loads
# compared with the C++ core's (capi.oc3_surge_reference_from_the_core) to 1e-12 relative.
execute_process(COMMAND "${WORK_DIR}/consumer/oc3_surge_host" "${OC3_DECK}" "${OC3_REFERENCE}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "largest relative fairlead-load difference")
  message(FATAL_ERROR "the installed C host of the OC3 example failed:\n${out}\n${err}")
endif()

find_program(PKG_CONFIG pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} "${prefix}/lib/pkgconfig:${prefix}/lib64/pkgconfig")
file(GLOB pc_dirs "${prefix}/lib*/pkgconfig" "${prefix}/lib/*/pkgconfig")
foreach(dir IN LISTS pc_dirs)
  set(ENV{PKG_CONFIG_PATH} "${dir}:$ENV{PKG_CONFIG_PATH}")
endforeach()
execute_process(COMMAND ${PKG_CONFIG} --cflags --libs cabledyn
  OUTPUT_VARIABLE flags RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config does not know cabledyn")
endif()
separate_arguments(flag_list UNIX_COMMAND "${CONSUMER_FLAGS} ${flags}")
string(REGEX MATCH "-L([^ ]+)" _ "${flags}")
set(libdir "${CMAKE_MATCH_1}")
execute_process(COMMAND ${C_COMPILER} -std=c11 "${CONSUMER_SOURCE}/consumer.c" ${flag_list}
    "-Wl,-rpath,${libdir}" -o "${WORK_DIR}/pc_consumer"
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config consumer failed to build: ${err}")
endif()
execute_process(COMMAND "${WORK_DIR}/pc_consumer" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "CableDyn 0.1.0 C-ABI 1")
  message(FATAL_ERROR "pkg-config consumer did not run: ${out}")
endif()
message(STATUS "installed package works through find_package and pkg-config")
