# --prune-pool K trains starts 1 .. K-1 to the prune step, each the run of its own seed without
# the prune (their CSVs agree byte for byte), and prints what each adds to the run's prune.
# Run by CTest with -DPROGRAM=<program> -DWORK=<scratch folder> -DARGS=<run options but --seed,
# --steps and the prune's, ;-separated> -DPRUNE_STEP=<env steps to the prune>.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
include(${CMAKE_CURRENT_LIST_DIR}/script_defaults.cmake)
udil_run(pooled --seed 1 --steps 2000 --encoder-prune-step ${PRUNE_STEP} --prune-pool 2)
# Start 1's seed is 1 + 2^32 (candidate_seed).
if(NOT last_output MATCHES "prune pool start 1 \\(seed 4294967297\\): largest \\|W\\| [0-9.]+ at \\(0, [0-9]+\\)")
  message(FATAL_ERROR "no line of pool start 1:\n${last_output}")
endif()
if(last_output MATCHES "prune pool start 2")
  message(FATAL_ERROR "a pool of 2 has one other start:\n${last_output}")
endif()
udil_run(start --seed 4294967297 --steps ${PRUNE_STEP})
file(READ "${WORK}/pooled.pool1.csv" pooled_start)
file(READ "${WORK}/start.csv" start)
if(NOT pooled_start STREQUAL start)
  message(FATAL_ERROR "pool start 1 differs from the run of its seed:\n${pooled_start}\n---\n${start}")
endif()
