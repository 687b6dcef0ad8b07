# Runs EXE with ARGS (separated by '|') and requires its exit code to be CODE (0 when not given)
# and every regular expression of the list EXPECT (';'-separated, CMake regex syntax, as ctest's
# PASS_REGULAR_EXPRESSION) to match its standard output and error together; on failure it prints
# the output. ctest's PASS_REGULAR_EXPRESSION alone ignores the exit code, hence this script:
#   cmake -DEXE=flexwave "-DARGS=modes|case" -DCODE=0 "-DEXPECT=re1;re2" -P expect_output.cmake
if(NOT DEFINED CODE)
  set(CODE 0)
endif()
if(NOT EXPECT)
  message(FATAL_ERROR "expect_output.cmake: no EXPECT regular expression given")
endif()
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND "${EXE}" ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
set(command "${EXE} ${args}")
string(REPLACE ";" " " command "${command}")
if(NOT rc STREQUAL CODE)
  message(FATAL_ERROR "${command}\nexit code ${rc}, expected ${CODE}; output:\n${out}")
endif()
foreach(regex IN LISTS EXPECT)
  if(NOT out MATCHES "${regex}")
    message(FATAL_ERROR "${command}\noutput does not match '${regex}'; output:\n${out}")
  endif()
endforeach()
message(STATUS "${command}\nexit code ${rc}; output:\n${out}")
