# The Fortran 2008 module over the core C ABI (cabledyn_capi.f90), built when a Fortran
# compiler is present, and installed as source (a .mod file is compiler-specific) beside the
# C header; and the OpenFAST mooring adapter's logic below OpenFAST's types
# (moordyn/src/cabledyn_md_*.f90, docs/openfast.md). moordyn/ is also the module folder a user puts
# in an OpenFAST tree: its CMakeLists.txt, registry and `module MoorDyn` belong to that build
# and are never added here.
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

add_library(cabledyn_md_core STATIC
  moordyn/src/cabledyn_md_kinematics.f90 moordyn/src/cabledyn_md_deck.f90 moordyn/src/cabledyn_md_core.f90)
set_target_properties(cabledyn_md_core PROPERTIES
  Fortran_MODULE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/modules")
target_link_libraries(cabledyn_md_core PUBLIC cabledyn_fortran)
target_compile_options(cabledyn_md_core PRIVATE -std=f2008 -Wall -Werror)

if(CABLEDYN_BUILD_TESTS)
  # The gfortran host of the OC3 example (registered as a test in tests/integration).
  add_executable(oc3_surge_host_fortran "${PROJECT_SOURCE_DIR}/tests/integration/capi/oc3_surge_host.f90")
  target_link_libraries(oc3_surge_host_fortran PRIVATE cabledyn_fortran)
  target_compile_options(oc3_surge_host_fortran PRIVATE -std=f2008 -Wall -Werror)
  # The checks the three adapter-core tests share (one module, built once).
  add_library(cabledyn_md_test_checks STATIC "${PROJECT_SOURCE_DIR}/tests/integration/openfast_glue/md_test_checks.f90")
  set_target_properties(cabledyn_md_test_checks PROPERTIES
    Fortran_MODULE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/test_modules")
  target_include_directories(cabledyn_md_test_checks INTERFACE "${CMAKE_CURRENT_BINARY_DIR}/test_modules")
  target_compile_options(cabledyn_md_test_checks PRIVATE -std=f2008 -Wall -Werror)
  # OpenFAST's calling sequence replayed on the adapter core (tests/integration/openfast_glue).
  add_executable(md_core_replay_test
    "${PROJECT_SOURCE_DIR}/tests/integration/openfast_glue/md_core_replay_test.f90")
  target_link_libraries(md_core_replay_test PRIVATE cabledyn_md_core cabledyn_md_test_checks)
  # -Wno-(maybe-)uninitialized: gfortran warns on its own array temporaries (__var_N_mmb)
  # of derived types with allocatable components at -O3.
  target_compile_options(md_core_replay_test PRIVATE -std=f2008 -Wall -Werror
    -Wno-uninitialized -Wno-maybe-uninitialized)
  # ServoDyn's cable control through the adapter core against the driver's controlFile route.
  add_executable(md_core_control_test
    "${PROJECT_SOURCE_DIR}/tests/integration/openfast_glue/md_core_control_test.f90")
  target_link_libraries(md_core_control_test PRIVATE cabledyn_md_core cabledyn_md_test_checks)
  target_compile_options(md_core_control_test PRIVATE -std=f2008 -Wall -Werror
    -Wno-uninitialized -Wno-maybe-uninitialized)
  # The host's fluid at the line nodes (OpenFAST's SeaState) through the adapter core.
  add_executable(md_core_fluid_test
    "${PROJECT_SOURCE_DIR}/tests/integration/openfast_glue/md_core_fluid_test.f90")
  target_link_libraries(md_core_fluid_test PRIVATE cabledyn_md_core cabledyn_md_test_checks)
  target_compile_options(md_core_fluid_test PRIVATE -std=f2008 -Wall -Werror
    -Wno-uninitialized -Wno-maybe-uninitialized)
endif()

install(FILES cabledyn_capi.f90 DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/cabledyn")
