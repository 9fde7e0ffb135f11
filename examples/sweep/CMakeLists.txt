# The sweep arena (X-Magical-style SweepToTop on Box2D) and the udil-sweep program.
find_package(box2d CONFIG REQUIRED)

# The environment headers: link this to include "sweep/environment.hpp" and friends.
add_library(udil_sweep INTERFACE)
target_include_directories(udil_sweep INTERFACE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(udil_sweep INTERFACE udil::udil box2d::box2d)

add_executable(udil-sweep udil_sweep.cpp)
target_link_libraries(udil-sweep PRIVATE udil_sweep udil_examples_common)
