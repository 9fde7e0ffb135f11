# Installs udil into a scratch prefix, then builds and runs a project that finds it with
# find_package(udil CONFIG REQUIRED).
file(REMOVE_RECURSE ${WORK_DIR})
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/UdilRunChecked.cmake)
udil_run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/udil-build -G ${GENERATOR}
    -DUDIL_BUILD_TESTS=OFF -DUDIL_BUILD_EXAMPLES=OFF -DUDIL_BUILD_BENCHMARKS=OFF
    -DCMAKE_INSTALL_PREFIX=${WORK_DIR}/prefix)
udil_run(${CMAKE_COMMAND} --install ${WORK_DIR}/udil-build)
udil_run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumers/installed -B ${WORK_DIR}/consumer-build
    -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
udil_run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer-build)
udil_run(${WORK_DIR}/consumer-build/udil_consumer)
