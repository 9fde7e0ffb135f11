# Builds and runs a project that pulls udil in with add_subdirectory.
file(REMOVE_RECURSE ${WORK_DIR})
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/UdilRunChecked.cmake)
udil_run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumers/subdirectory -B ${WORK_DIR}/build
    -G ${GENERATOR} -DUDIL_SOURCE_DIR=${SOURCE_DIR})
udil_run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
udil_run(${WORK_DIR}/build/udil_consumer)
