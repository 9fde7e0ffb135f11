# What the example programs share: command lines (CLI11), drawing (cairo), animations (giflib).
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(GIF REQUIRED)

add_library(udil_examples_common INTERFACE)
target_include_directories(udil_examples_common INTERFACE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(udil_examples_common INTERFACE udil::udil udil_dev_options udil_blas
                      CLI11::CLI11 PkgConfig::CAIRO GIF::GIF)
