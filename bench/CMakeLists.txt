add_compile_options(${HODT_WARNINGS})
# Benchmarks: plain programs with fixed seeds, one configuration per process so that peak
# memory (ru_maxrss) belongs to that configuration alone. bench/run.sh drives them and writes
# the tables of bench/RESULTS.md.
add_executable(hodt_bench_order_k order_k_bench.cpp)
target_link_libraries(hodt_bench_order_k PRIVATE hodt::hodt)
add_executable(hodt_bench_polygon polygon_bench.cpp)
target_link_libraries(hodt_bench_polygon PRIVATE hodt::hodt)
add_executable(hodt_bench_nd nd_bench.cpp)
target_link_libraries(hodt_bench_nd PRIVATE hodt::hodt)
add_executable(hodt_bench_points points_bench.cpp)
target_link_libraries(hodt_bench_points PRIVATE hodt::hodt)
add_executable(hodt_bench_delaunay delaunay_bench.cpp)
target_link_libraries(hodt_bench_delaunay PRIVATE hodt::hodt)
add_executable(hodt_bench_sweep sweep_spike.cpp)
target_link_libraries(hodt_bench_sweep PRIVATE hodt::hodt)
