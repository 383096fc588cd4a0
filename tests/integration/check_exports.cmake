# Fails unless every dynamic symbol libcabledyn defines is a function of a public header: the
# core ABI (CableDyn_*), the MoorDyn face (include/cabledyn/moordyn/) or the OpenFAST MoorDyn
# C-binding face (MD_C_*, include/cabledyn/moordyn/MoorDyn_C.h).
find_program(NM nm REQUIRED)
execute_process(COMMAND ${NM} -D --defined-only "${LIBRARY}"
  OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${LIBRARY}")
endif()
string(REPLACE "\n" ";" lines "${symbols}")
set(exported 0)
foreach(line IN LISTS lines)
  if(line MATCHES "^[0-9a-fA-F]+ ([A-Za-z]) (.+)$")
    set(name "${CMAKE_MATCH_2}")
    if(name MATCHES "^CABLEDYN_1$")
      continue()  # the version-script node itself
    endif()
    # The core ABI, the MD_C face, then the MoorDyn face (MoorDyn2.h and object headers, v1 MoorDyn.h).
    string(REGEX REPLACE "@@CABLEDYN_1$" "" bare "${name}")
    if(NOT bare MATCHES "^(CableDyn|MoorDyn)_[A-Za-z0-9_]+$" AND NOT bare MATCHES "^MD_C_(Init|UpdateStates|CalcOutput|End|SetWaveFieldData)$" AND NOT bare MATCHES
       "^(MoorDynInit|MoorDynStep|MoorDynClose|externalWaveKinInit|getWaveKinCoordinates|setWaveKin|GetFairTen|GetFASTtens|GetPointPos|GetPointForce|GetNodePos|AllOutput|SetDisableConsole|WaveNumber)$")
      message(FATAL_ERROR "libcabledyn exports a non-ABI symbol: ${name}")
    endif()
    math(EXPR exported "${exported} + 1")
  endif()
endforeach()
if(exported LESS 5)
  message(FATAL_ERROR "libcabledyn exports only ${exported} C ABI symbols")
endif()
message(STATUS "libcabledyn exports ${exported} symbols, all C ABI")
