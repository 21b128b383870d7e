# Small programs using the public API; built in CI so that they keep compiling.
add_executable(order_k_basics order_k_basics.cpp)
target_link_libraries(order_k_basics PRIVATE hodt::hodt)
