# SPDX-License-Identifier: GPL-3.0-or-later
add_compile_options(${HODT_WARNINGS})
# Benchmarks: plain programs with fixed seeds, one configuration per process so that peak
# memory (ru_maxrss) belongs to that configuration alone. bench/run.sh drives them and writes
# the tables of bench/RESULTS.md.
# The baseline of every ratio (CGAL's Delaunay triangulation alone), the benchmarks' only CGAL code.
add_library(hodt_bench_util STATIC bench_util.cpp)
target_link_libraries(hodt_bench_util PUBLIC hodt::hodt PRIVATE CGAL::CGAL)
add_executable(hodt_bench_order_k order_k_bench.cpp)
target_link_libraries(hodt_bench_order_k PRIVATE hodt_bench_util hodt::hodt)
add_executable(hodt_bench_polygon polygon_bench.cpp)
target_link_libraries(hodt_bench_polygon PRIVATE hodt_bench_util hodt::hodt)
add_executable(hodt_bench_nd nd_bench.cpp)
target_link_libraries(hodt_bench_nd PRIVATE hodt_bench_util hodt::hodt)
add_executable(hodt_bench_points points_bench.cpp)
target_link_libraries(hodt_bench_points PRIVATE hodt_bench_util hodt::hodt)
add_executable(hodt_bench_delaunay delaunay_bench.cpp)
target_link_libraries(hodt_bench_delaunay PRIVATE hodt_bench_util hodt::hodt)
# A spike of an earlier session (one rotational sweep per point, measured and not kept; see
# RESULTS.md): built only on request.
option(HODT_BUILD_SPIKES "Build the spikes of bench/ (sweep_spike.cpp)" OFF)
if(HODT_BUILD_SPIKES)
  add_executable(hodt_bench_sweep sweep_spike.cpp)
  target_link_libraries(hodt_bench_sweep PRIVATE hodt_bench_util hodt::hodt)
endif()
add_executable(hodt_bench_terrain terrain_bench.cpp)
target_link_libraries(hodt_bench_terrain PRIVATE hodt_bench_util hodt::hodt)
