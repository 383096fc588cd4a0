# Every deck of the shared copy (-DSHARED) through the driver (-DDRIVER):
#   cabledyn check <deck>        must exit 0 (MoorDyn's time_schemes.txt template: exit 1 naming
#                                its placeholder);
#   cabledyn <deck> <RUN_DIR>/x  must exit 0, or 1/2 with a named message ("deck line N: ..." or
#                                "CableDyn_driver: <reason>"), within 600 s: never a crash, a hang
#                                or an unnamed error. (The bound catches hangs; the slowest deck,
#                                lazy_wave_vessel_rao.dat, needs about 185 s of CPU, so 300 s was
#                                exceeded whenever the machine was shared.)
# A deck is a .dat/.txt file with a recognised section header. MoorDyn's test decks run from
# moordyn_decks/tests, the directory its test program runs in (their SeafloorFile is relative
# to it). The outcome of every deck is printed (and written to <RUN_DIR>/summary.txt).
file(MAKE_DIRECTORY "${RUN_DIR}")
file(GLOB_RECURSE candidates "${SHARED}/cabledyn_decks/examples/*" "${SHARED}/moordyn_decks/*")
list(SORT candidates)
set(summary "")
set(failures "")
set(count 0)
foreach(path IN LISTS candidates)
  if(NOT path MATCHES "\\.(dat|txt)$")
    continue()
  endif()
  file(STRINGS "${path}" headers REGEX "---.*(LINE|POINT|OPTIONS|CONNECTION|NODE)")
  if(NOT headers)
    continue()
  endif()
  math(EXPR count "${count} + 1")
  file(RELATIVE_PATH name "${SHARED}" "${path}")
  get_filename_component(folder "${path}" DIRECTORY)
  if(name MATCHES "^moordyn_decks/tests/")
    set(folder "${SHARED}/moordyn_decks/tests")
  endif()
  execute_process(COMMAND "${DRIVER}" check "${path}" WORKING_DIRECTORY "${folder}" TIMEOUT 300
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(name MATCHES "time_schemes.txt$")
    if(NOT code STREQUAL "1" OR NOT err MATCHES "\"@DT@\" is a template placeholder")
      string(APPEND failures "check ${name}: expected the placeholder error, got ${code}: ${err}\n")
    endif()
    string(APPEND summary "${name}: template (check names its @DT@ placeholder; not run)\n")
    continue()
  endif()
  if(NOT code STREQUAL "0")
    string(APPEND failures "check ${name}: exit ${code}\n${err}\n")
  endif()
  string(MAKE_C_IDENTIFIER "${name}" stem)
  execute_process(COMMAND "${DRIVER}" "${path}" "${RUN_DIR}/${stem}" WORKING_DIRECTORY "${folder}" TIMEOUT 600
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(code STREQUAL "0")
    string(APPEND summary "${name}: runs\n")
  elseif(code MATCHES "^[12]$")
    # The reason: the first line naming a deck line or the driver's own message.
    string(REGEX MATCH "(deck line [0-9]+: [^\n]*|CableDyn_driver: [^\n]*)" reason "${err}")
    if(NOT reason OR reason MATCHES "ended with exit code")
      string(APPEND failures "run ${name}: exit ${code} without a named reason\n${err}\n")
    endif()
    string(APPEND summary "${name}: exit ${code}: ${reason}\n")
  else()
    string(APPEND failures "run ${name}: exit '${code}' (a crash, a timeout or a signal)\n${err}\n")
    string(APPEND summary "${name}: FAILED (${code})\n")
  endif()
endforeach()
file(WRITE "${RUN_DIR}/summary.txt" "${summary}")
message(STATUS "${count} shared decks:\n${summary}")
if(count LESS 80)
  string(APPEND failures "only ${count} shared decks found\n")
endif()
if(failures)
  message(FATAL_ERROR "${failures}")
endif()
