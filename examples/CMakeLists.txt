# SPDX-License-Identifier: GPL-3.0-or-later
add_compile_options(${HODT_WARNINGS})
# Small programs using the public API; built in CI so that they keep compiling.
add_executable(order_k_basics order_k_basics.cpp)
target_link_libraries(order_k_basics PRIVATE hodt::hodt)
add_executable(custom_measure custom_measure.cpp)
target_link_libraries(custom_measure PRIVATE hodt::hodt)
add_executable(custom_pair_measure custom_pair_measure.cpp)
target_link_libraries(custom_pair_measure PRIVATE hodt::hodt)
add_executable(triangulate triangulate.cpp)
target_link_libraries(triangulate PRIVATE hodt::hodt)
