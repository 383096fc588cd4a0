# CableDyn's drop-in for OpenFAST's modules/moordyn (docs/openfast.md). It belongs to an
# OpenFAST v5 source tree, in place of that folder; CableDyn's own build never adds it (it
# builds and tests the three cabledyn_md_*.f90 files from openfast_glue/CMakeLists.txt).
if(NOT COMMAND generate_f90_types)
  message(FATAL_ERROR "openfast_glue/moordyn is an OpenFAST module folder: use it in place of "
                      "modules/moordyn in an OpenFAST tree (docs/openfast.md)")
endif()
# MoorDyn_Types.f90 is generated from this folder's registry, so OpenFAST's registry tool
# (built only with GENERATE_TYPES) is needed.
if(NOT GENERATE_TYPES)
  message(FATAL_ERROR "CableDyn's modules/moordyn generates its MoorDyn_Types.f90: configure "
                      "OpenFAST with -DGENERATE_TYPES=ON (docs/openfast.md)")
endif()

# An installed CableDyn (CMAKE_PREFIX_PATH or CableDyn_DIR); its Fortran interface module is
# installed as source beside the C header and compiled here with OpenFAST's compiler.
find_package(CableDyn 0.1 REQUIRED)
get_target_property(cabledyn_include CableDyn::cabledyn INTERFACE_INCLUDE_DIRECTORIES)
find_file(CABLEDYN_CAPI_F90 cabledyn_capi.f90 PATHS ${cabledyn_include} PATH_SUFFIXES cabledyn
          NO_DEFAULT_PATH REQUIRED)

# The types come from this folder's registry through OpenFAST's registry tool at every build;
# the generated file is never committed. The registry sits in src/ as in every OpenFAST module:
# FAST_Registry.txt's `usefrom MoorDyn_Registry.txt` is found through modules/<name>/src.
generate_f90_types(${CMAKE_CURRENT_LIST_DIR}/src/MoorDyn_Registry.txt ${CMAKE_CURRENT_BINARY_DIR}/MoorDyn_Types.f90)

# moordynlib is the name OpenFAST's library links. MoorDyn-F's driver and C-binding targets
# (moordyn_driver for reg_tests, moordyn_c_bind_static for LabVIEW) are not provided.
add_library(moordynlib STATIC
  ${CABLEDYN_CAPI_F90}
  src/cabledyn_md_kinematics.f90
  src/cabledyn_md_deck.f90
  src/cabledyn_md_core.f90
  ${CMAKE_CURRENT_BINARY_DIR}/MoorDyn_Types.f90
  src/MoorDyn.f90)
target_link_libraries(moordynlib seastlib nwtclibs CableDyn::cabledyn)

install(TARGETS moordynlib
  EXPORT "${CMAKE_PROJECT_NAME}Libraries"
  RUNTIME DESTINATION bin
  ARCHIVE DESTINATION lib
  LIBRARY DESTINATION lib)
