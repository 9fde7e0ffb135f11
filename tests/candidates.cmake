# --candidates K continues the candidate whose D is fooled most, and that run is the single run of
# the winner's seed: the CSVs agree byte for byte. A candidate already trained (candidate 0, as
# the single run of the run's seed under its file names) is continued from its checkpoint.
# Run by CTest with -DPROGRAM=<program> -DWORK=<scratch folder> -DARGS=<run options but --seed,
# ;-separated> -DSEED=<the run's seed> -DCANDIDATES=<K> -DCANDIDATE_STEPS=<each candidate's env
# steps> -DSTEPS=<the whole run>.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
include(${CMAKE_CURRENT_LIST_DIR}/script_defaults.cmake)
udil_run(best --seed ${SEED} --steps ${STEPS} --candidates ${CANDIDATES}
         --candidate-steps ${CANDIDATE_STEPS})
string(REGEX MATCHALL "candidate [0-9]+ \\(seed [0-9]+\\): D accuracy [0-9.]+" lines
       "${last_output}")
list(LENGTH lines count)
if(NOT count EQUAL CANDIDATES)
  message(FATAL_ERROR "expected ${CANDIDATES} candidate lines:\n${last_output}")
endif()
# The lowest accuracy, the first on ties (the printed values are what was compared, to 6 digits:
# equal printed values count as a tie only if the program agrees).
set(best_accuracy 2)
set(accuracies "")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "candidate ([0-9]+) \\(seed ([0-9]+)\\): D accuracy ([0-9.]+)" "\\1;\\2;\\3"
         fields "${line}")
  list(GET fields 0 k)
  list(GET fields 1 seed)
  list(GET fields 2 accuracy)
  list(APPEND accuracies ${accuracy})
  if(accuracy LESS best_accuracy)
    set(best_accuracy ${accuracy})
    set(best_k ${k})
    set(best_seed ${seed})
  endif()
endforeach()
list(REMOVE_DUPLICATES accuracies)
list(LENGTH accuracies distinct)
if(NOT distinct EQUAL CANDIDATES)
  message(FATAL_ERROR "the candidates should differ in D's accuracy:\n${last_output}")
endif()
if(NOT last_output MATCHES "continuing candidate ${best_k}\n")
  message(FATAL_ERROR "expected candidate ${best_k} (accuracy ${best_accuracy}):\n${last_output}")
endif()
if(NOT EXISTS "${WORK}/best.candidate${best_k}.csv")
  message(FATAL_ERROR "no CSV of candidate ${best_k}")
endif()
udil_run(single --seed ${best_seed} --steps ${STEPS})
file(READ "${WORK}/best.csv" best)
file(READ "${WORK}/single.csv" single)
if(NOT best STREQUAL single)
  message(FATAL_ERROR "the chosen run differs from the single run of seed ${best_seed}:\n${best}\n---\n${single}")
endif()
# Candidate 0 is the single run of the run's seed; trained first under its file names, the
# candidates' run takes it from its checkpoint and ends as the uninterrupted one.
execute_process(COMMAND "${PROGRAM}" ${ARGS} --seed ${SEED} --steps ${CANDIDATE_STEPS}
                        --csv "${WORK}/parts.candidate0.csv" --checkpoint "${WORK}/parts.candidate0.ckpt"
                        --checkpoint-interval ${CANDIDATE_STEPS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} (candidate 0 alone) failed (${rc}):\n${out}\n${err}")
endif()
udil_run(parts --seed ${SEED} --steps ${STEPS} --candidates ${CANDIDATES}
         --candidate-steps ${CANDIDATE_STEPS}
    --checkpoint "${WORK}/parts.ckpt" --checkpoint-interval ${CANDIDATE_STEPS})
if(NOT last_output MATCHES "resumed from [^\n]*parts.candidate0.ckpt at ${CANDIDATE_STEPS} env steps")
  message(FATAL_ERROR "candidate 0 was not continued from its checkpoint:\n${last_output}")
endif()
file(READ "${WORK}/parts.csv" parts)
if(NOT parts STREQUAL best)
  message(FATAL_ERROR "with candidate 0 trained first, the run differs:\n${best}\n---\n${parts}")
endif()
