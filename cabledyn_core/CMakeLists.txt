# The solver library. One folder per concern (docs/architecture.md); sources are picked up
# per folder so that adding a file to a folder needs no edit here.
set(CABLEDYN_CORE_FOLDERS base math deck env load object line dynamics statics model io)

set(core_sources)
foreach(folder IN LISTS CABLEDYN_CORE_FOLDERS)
  file(GLOB folder_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  list(APPEND core_sources ${folder_sources})
endforeach()

configure_file(base/version.hpp.in
  "${PROJECT_BINARY_DIR}/generated/cabledyn_core/base/version.hpp" @ONLY)

add_library(cabledyn_core STATIC ${core_sources})
add_library(CableDyn::core ALIAS cabledyn_core)
target_include_directories(cabledyn_core PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>"
  "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>")
target_link_libraries(cabledyn_core PUBLIC Eigen3::Eigen PRIVATE LAPACK::LAPACK ${CABLEDYN_KINSOL_TARGETS})
target_compile_features(cabledyn_core PUBLIC cxx_std_20)
# glibc's vector math library (libmvec, part of libc6-dev) for the wave field's inner loops
# (env/vector_math.cpp: four cos/sin/exp at a time where the CPU has AVX2).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  include(CheckLibraryExists)
  check_library_exists(mvec _ZGVdN4v_cos "" CABLEDYN_HAVE_LIBMVEC)
  if(CABLEDYN_HAVE_LIBMVEC)
    target_compile_definitions(cabledyn_core PRIVATE CABLEDYN_HAVE_LIBMVEC)
    target_link_libraries(cabledyn_core PRIVATE mvec)
  endif()
endif()
# The core is linked into libcabledyn.so; hidden by default so only the C ABI is exported.
set_target_properties(cabledyn_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
cabledyn_set_warnings(cabledyn_core)
