# For the cmake -P test scripts: udil_defaults(NAME=VALUE ...) sets each NAME the caller did not
# pass with -D to its VALUE.
macro(udil_defaults)
  foreach(setting ${ARGN})
    string(REPLACE "=" ";" setting "${setting}")
    list(GET setting 0 name)
    list(GET setting 1 default)
    if(NOT DEFINED ${name})
      set(${name} ${default})
    endif()
  endforeach()
endmacro()

# udil_run(name options...) runs ${PROGRAM} ${ARGS} with options and --csv ${WORK}/name.csv, stops
# the script with the program's output if it fails, and leaves its stdout in last_output.
function(udil_run name)
  execute_process(COMMAND "${PROGRAM}" ${ARGS} ${ARGN} --csv "${WORK}/${name}.csv"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} (${name}) failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
