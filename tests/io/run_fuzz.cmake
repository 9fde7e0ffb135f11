# Builds the libFuzzer target with clang in its own build tree and runs it for a bounded number of
# inputs, starting from the numpy-written files in tests/io/data. Fails when the build fails or the
# fuzzer finds a crash (the input is kept as WORK_DIR/crash-*).
# Arguments: CLANGXX, SOURCE_DIR (tests/io/fuzz), INCLUDE_DIR, SEEDS, WORK_DIR, GENERATOR, RUNS, MAX_SECONDS.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/UdilRunChecked.cmake)
udil_run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_CXX_COMPILER=${CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUDIL_INCLUDE_DIR=${INCLUDE_DIR})
udil_run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
# A fresh corpus each run, so the run's length does not grow with earlier runs.
file(REMOVE_RECURSE ${WORK_DIR}/corpus)
file(MAKE_DIRECTORY ${WORK_DIR}/corpus)
udil_run(${WORK_DIR}/build/fuzz_demonstrations -seed=1 -runs=${RUNS} -max_total_time=${MAX_SECONDS}
    -max_len=4096 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${WORK_DIR}/
    ${WORK_DIR}/corpus ${SEEDS})
