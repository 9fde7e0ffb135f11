# udil-curves: learning curves over seeds (mean +- s.e. bands) and the final-point table.
add_executable(udil-curves udil_curves.cpp)
target_link_libraries(udil-curves PRIVATE udil_examples_common)
