# A run stopped at its checkpoint and continued gives the uninterrupted run's CSV byte for byte
# (scores, training statistics, g's weights). Run by CTest with -DPROGRAM=<program>
# -DWORK=<scratch folder> -DARGS=<run options, ;-separated>, and optionally
# -DCSV_OPTION=<the program's CSV option, --csv> -DSTEPS=<the whole run, 2000>
# -DPART_STEPS=<the first part, 1000> -DRESUMED_AT=<its last checkpoint, 1000>
# -DINTERVAL=<checkpoint interval, 1000> -DROWS=<rows of the whole run's CSV, 2>.
include(${CMAKE_CURRENT_LIST_DIR}/script_defaults.cmake)
udil_defaults(CSV_OPTION=--csv STEPS=2000 PART_STEPS=1000 RESUMED_AT=1000 INTERVAL=1000 ROWS=2)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(run steps name)
  execute_process(COMMAND "${PROGRAM}" ${ARGS} --steps ${steps} ${CSV_OPTION} "${WORK}/${name}.csv"
                          --checkpoint "${WORK}/${name}.ckpt" --checkpoint-interval ${INTERVAL}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} --steps ${steps} (${name}) failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${STEPS} whole)
run(${PART_STEPS} parts)
run(${STEPS} parts)
if(NOT last_output MATCHES "resumed from .*parts.ckpt at ${RESUMED_AT} env steps")
  message(FATAL_ERROR "the second part did not resume at ${RESUMED_AT}:\n${last_output}")
endif()
file(READ "${WORK}/whole.csv" whole)
file(READ "${WORK}/parts.csv" parts)
if(NOT whole STREQUAL parts)
  message(FATAL_ERROR "the resumed run's CSV differs from the uninterrupted run's:\n${whole}\n---\n${parts}")
endif()
string(REGEX MATCHALL "\n[0-9]+," rows "${whole}")
list(LENGTH rows count)
if(NOT count EQUAL ROWS)
  message(FATAL_ERROR "expected ${ROWS} rows, got ${count}:\n${whole}")
endif()
