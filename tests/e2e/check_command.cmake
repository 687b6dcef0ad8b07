# `flexwave check` and `flexwave print-defaults` end to end (cmake -DEXE=... -P ...):
#   MODE=case:     runs `EXE check CASE`, checks the exit code CODE and that standard output
#                  contains every '|'-separated string of EXPECT.
#   MODE=defaults: writes `EXE print-defaults` to OUT, then `EXE check OUT` must pass: the
#                  template is a valid case whose checks pass.
if(MODE STREQUAL "defaults")
  execute_process(COMMAND "${EXE}" print-defaults RESULT_VARIABLE rc OUTPUT_VARIABLE text)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "print-defaults exit code ${rc}")
  endif()
  file(WRITE "${OUT}" "${text}")
  set(CASE "${OUT}")
  set(CODE 0)
  set(EXPECT "check PASSED|[structure]|generator = \"barge\"")
endif()
execute_process(COMMAND "${EXE}" check "${CASE}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL CODE)
  message(FATAL_ERROR "check ${CASE}: exit code ${rc}, expected ${CODE}\n${out}\n${err}")
endif()
string(REPLACE "|" ";" wanted "${EXPECT}")
foreach(w IN LISTS wanted)
  string(FIND "${out}" "${w}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "check ${CASE}: output does not contain '${w}':\n${out}")
  endif()
endforeach()
message(STATUS "check ${CASE}: exit code ${rc}")
