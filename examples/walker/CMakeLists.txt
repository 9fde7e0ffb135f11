# The planar walker family (hopper, walker, cheetah) on Box2D, and the udil-walker program.
find_package(box2d CONFIG REQUIRED)

# The environment headers: anyone can link this to include "walker/environment.hpp".
add_library(udil_walker INTERFACE)
target_include_directories(udil_walker INTERFACE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(udil_walker INTERFACE udil::udil box2d::box2d)

add_executable(udil-walker udil_walker.cpp)
target_link_libraries(udil-walker PRIVATE udil_walker udil_examples_common)
