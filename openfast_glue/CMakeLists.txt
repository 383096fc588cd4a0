# The Fortran 2008 module over the core C ABI (cabledyn_capi.f90), built when a Fortran
# compiler is present, and installed as source (a .mod file is compiler-specific) beside the
# C header. The OpenFAST-facing binding arrives with its issue.
include(CheckLanguage)
check_language(Fortran)
if(NOT CMAKE_Fortran_COMPILER)
  message(STATUS "No Fortran compiler: the Fortran module and its host test are skipped")
  return()
endif()
enable_language(Fortran)

add_library(cabledyn_fortran STATIC cabledyn_capi.f90)
set_target_properties(cabledyn_fortran PROPERTIES
  Fortran_MODULE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/modules")
target_include_directories(cabledyn_fortran PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/modules")
target_link_libraries(cabledyn_fortran PUBLIC cabledyn)
target_compile_options(cabledyn_fortran PRIVATE -std=f2008 -Wall)

if(CABLEDYN_BUILD_TESTS)
  # The gfortran host of the OC3 example (registered as a test in tests/integration).
  add_executable(oc3_surge_host_fortran "${PROJECT_SOURCE_DIR}/tests/integration/capi/oc3_surge_host.f90")
  target_link_libraries(oc3_surge_host_fortran PRIVATE cabledyn_fortran)
  target_compile_options(oc3_surge_host_fortran PRIVATE -std=f2008 -Wall -Werror)
endif()

install(FILES cabledyn_capi.f90 DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/cabledyn")
