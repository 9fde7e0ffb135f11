find_package(box2d CONFIG REQUIRED)
add_executable(walker_benchmark walker_benchmark.cpp)
target_include_directories(walker_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(walker_benchmark PRIVATE udil::udil udil_dev_options box2d::box2d benchmark::benchmark)
