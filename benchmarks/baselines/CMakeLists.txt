# Entropic Gromov-Wasserstein coupling time, side by side with POT (run_gw_coupling.sh; see
# docs/benchmarks-baselines.md).
find_package(CLI11 CONFIG REQUIRED)
add_executable(gw_coupling gw_coupling.cpp)
target_link_libraries(gw_coupling PRIVATE udil::udil udil_dev_options udil_blas CLI11::CLI11)
