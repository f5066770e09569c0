# Runs COMMAND with ARGS; passes when the exit status is STATUS and stdout + stderr contains
# EXPECT literally (not a regular expression: corpus messages hold parentheses and dots).
# A crash shows up as a non-numeric status ("Segmentation fault") and fails.
execute_process(COMMAND ${COMMAND} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 120)
if(NOT "${rc}" STREQUAL "${STATUS}")
  message(FATAL_ERROR "expected exit status ${STATUS}, got '${rc}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT "${EXPECT}" STREQUAL "")
  string(FIND "${out}${err}" "${EXPECT}" at)
  if(at LESS 0)
    message(FATAL_ERROR "output does not contain '${EXPECT}'\nstdout: ${out}\nstderr: ${err}")
  endif()
endif()
if(STATUS EQUAL 1 AND NOT "${err}" MATCHES "polycube: error: ")
  message(FATAL_ERROR "a rejected input must be reported as 'polycube: error: ...'\nstderr: ${err}")
endif()
message(STATUS "exit status ${rc}: ${err}")
