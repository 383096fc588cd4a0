# A host project as an engineer writes it: find_package(CableDyn), link CableDyn::cabledyn.
cmake_minimum_required(VERSION 3.25)
project(CableDynConsumer LANGUAGES C)
find_package(CableDyn 0.1 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE CableDyn::cabledyn)

# The C99 host of the core ABI (tests/integration/capi/oc3_surge_host.c), warnings as errors.
if(OC3_HOST_SOURCE)
  add_executable(oc3_surge_host "${OC3_HOST_SOURCE}")
  set_target_properties(oc3_surge_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(oc3_surge_host PRIVATE -Wall -Wextra -pedantic -Werror)
  target_link_libraries(oc3_surge_host PRIVATE CableDyn::cabledyn m)
endif()
