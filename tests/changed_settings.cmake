# A run continued from its checkpoint under other training settings is refused, leaving its CSV
# and checkpoint as they were; with --allow-changed-settings it continues and lists the change.
# Run by CTest with -DPROGRAM=<program> -DWORK=<scratch folder> -DARGS=<run options, ;-separated>
# -DCHANGE=<the changed option and its value, ;-separated> -DCHANGED=<the setting's name>, and
# optionally -DCSV_OPTION=<the program's CSV option, --csv> -DPART_STEPS=<the first part, which
# must leave a checkpoint, 1000> -DINTERVAL=<checkpoint interval, 1000>.
include(${CMAKE_CURRENT_LIST_DIR}/script_defaults.cmake)
udil_defaults(CSV_OPTION=--csv PART_STEPS=1000 INTERVAL=1000)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(run steps)
  execute_process(COMMAND "${PROGRAM}" ${ARGS} ${ARGN} --steps ${steps} ${CSV_OPTION}
                          "${WORK}/run.csv" --checkpoint "${WORK}/run.ckpt"
                          --checkpoint-interval ${INTERVAL}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(last_rc "${rc}" PARENT_SCOPE)
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()
run(${PART_STEPS})
if(NOT last_rc EQUAL 0)
  message(FATAL_ERROR "the first part failed (${last_rc}):\n${last_output}")
endif()
file(SHA256 "${WORK}/run.csv" csv_before)
file(SHA256 "${WORK}/run.ckpt" checkpoint_before)
math(EXPR longer "2 * ${PART_STEPS}")
run(${longer} ${CHANGE})
if(last_rc EQUAL 0 OR NOT last_output MATCHES "written under other settings \\(${CHANGED}: ")
  message(FATAL_ERROR "a resume with ${CHANGE} was not refused (${last_rc}):\n${last_output}")
endif()
file(SHA256 "${WORK}/run.csv" csv_after)
file(SHA256 "${WORK}/run.ckpt" checkpoint_after)
if(NOT csv_before STREQUAL csv_after OR NOT checkpoint_before STREQUAL checkpoint_after)
  message(FATAL_ERROR "the refused resume changed the run's CSV or checkpoint")
endif()
run(${longer} ${CHANGE} --allow-changed-settings)
if(NOT last_rc EQUAL 0 OR NOT last_output MATCHES "changed setting ${CHANGED}: ")
  message(FATAL_ERROR "the allowed resume failed or did not list the change (${last_rc}):\n${last_output}")
endif()
