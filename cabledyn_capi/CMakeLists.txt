# libcabledyn.so: the flat C ABI over the core. Only the symbols of the public headers are
# exported (hidden visibility plus a version script).
add_library(cabledyn SHARED
  capi_lifecycle.cpp
  capi_guard.cpp
  capi_session.cpp
  capi_init.cpp
  capi_step.cpp
  capi_queries.cpp
  capi_channels.cpp
  capi_checkpoint.cpp
  capi_control.cpp
  capi_node_fluid.cpp
  # The MoorDyn v2 face (include/cabledyn/moordyn/).
  moordyn_system.cpp
  moordyn_lifecycle.cpp
  moordyn_objects.cpp
  moordyn_lines.cpp
  moordyn_line_setters.cpp
  moordyn_points.cpp
  moordyn_coupled_layout.cpp
  moordyn_bodies_rods.cpp
  moordyn_state.cpp
  moordyn_waves.cpp
  moordyn_v1.cpp
  # The OpenFAST MoorDyn C-binding face (include/cabledyn/moordyn/MoorDyn_C.h).

  md_c_platform.cpp
  md_c_binding.cpp
  md_c_entry.cpp)
add_library(CableDyn::cabledyn ALIAS cabledyn)
target_include_directories(cabledyn PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(cabledyn PRIVATE cabledyn_core Threads::Threads)
set_target_properties(cabledyn PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION 1
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cabledyn.map")
target_compile_definitions(cabledyn PRIVATE CABLEDYN_BUILDING_LIBRARY)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_link_options(cabledyn PRIVATE
    "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cabledyn.map"
    "LINKER:--no-undefined")
endif()
cabledyn_set_warnings(cabledyn)
