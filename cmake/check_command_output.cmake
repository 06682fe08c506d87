# Runs COMMAND with ARGS and checks its exit code and its exact stderr.
execute_process(COMMAND ${COMMAND} ${ARGS} RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL EXPECTED_EXIT)
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECTED_EXIT}; stderr: ${err}")
endif()
if(DEFINED EXPECTED_STDERR AND NOT err STREQUAL EXPECTED_STDERR)
  message(FATAL_ERROR "stderr was\n[${err}]\nexpected\n[${EXPECTED_STDERR}]")
endif()
