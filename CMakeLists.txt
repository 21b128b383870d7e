# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.20)
project(hodt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

set(_top OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_top ON)
endif()
option(HODT_BUILD_TESTS "Build the test suite" ${_top})
option(HODT_BUILD_BENCH "Build the benchmarks" ${_top})
option(HODT_BUILD_EXAMPLES "Build the examples" ${_top})
option(HODT_WITH_GDAL "Read rasters and write GIS formats through GDAL" ON)
option(HODT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HODT_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; ASan and UBSan)" OFF)
option(HODT_WERROR "Warnings in the project's own code are errors (g++ and clang++)" OFF)

# The warnings of the project's own code: the library, the CLI, the tests, the benchmarks and the
# examples (CGAL, Boost, GTest and the others are system headers, not warned about).
set(HODT_WARNINGS -Wall -Wextra)
if(HODT_WERROR)
  list(APPEND HODT_WARNINGS -Werror)
endif()
# The OrderK build's phase counters (bench/: HODT_BENCH_VERBOSE=1), in a tree of their own: they
# cost a few percent, so product builds leave them out.
option(HODT_PHASE_COUNTERS "Count the time of each phase of the OrderK build" OFF)

# `import hodt` (python/): on by default when Debian's pybind11 and numpy are found, against
# Debian's interpreter (another python3 may come first on PATH, without numpy). Not under the
# sanitizers (an instrumented module would need the runtime preloaded into the interpreter).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
set(_hodt_python_default OFF)
if(NOT HODT_SANITIZE)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy"
                    RESULT_VARIABLE _hodt_numpy OUTPUT_QUIET ERROR_QUIET)
    if(pybind11_FOUND AND _hodt_numpy EQUAL 0)
      set(_hodt_python_default ON)
    endif()
  endif()
endif()
option(HODT_BUILD_PYTHON "Build the Python module (import hodt)" ${_hodt_python_default})

if(HODT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzzing build: everything instrumented for libFuzzer's coverage and the sanitizers; the
# harnesses themselves link libFuzzer (tests/fuzz/CMakeLists.txt).
if(HODT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HODT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)  # oneTBB (libtbb-dev): hodt experiment runs point sets in parallel
if(HODT_WITH_GDAL)
  find_package(GDAL CONFIG REQUIRED)  # libgdal-dev: rasters in, GIS vector layers out
endif()
# COIN-OR CBC over CLP (coinor-libcbc-dev): the exact MILP region solver, only in
# src/solve/region_milp.cpp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)

add_library(hodt
  src/error.cpp
  src/predicates.cpp
  src/delaunay.cpp
  src/domain.cpp
  src/order_k.cpp
  src/order_k/build_full.cpp
  src/order_k/build_restricted.cpp
  src/order_k/phases.cpp
  src/io.cpp
  src/triangulation.cpp
  src/measure.cpp
  src/measure_registry.cpp
  src/threads.cpp
  src/triangulate.cpp
  src/io/triangulation_file.cpp
  src/io/triangulation_writers.cpp
  src/detail/cdt_faces.cpp
  src/solve/chord_graph.cpp
  src/solve/diagonal_oracle.cpp
  src/solve/polygon_dp.cpp
  src/solve/polygon_order_k.cpp
  src/solve/complete_polygon.cpp
  src/solve/local_minima_dp.cpp
  src/solve/max_degree_dp.cpp
  src/solve/pair_dp.cpp
  src/solve/pair_measure.cpp
  src/solve/region_walk.cpp
  src/solve/domain_regions.cpp
  src/solve/domain_fixed_edges.cpp
  src/solve/small_walk_dp.cpp
  src/solve/domain_degree.cpp
  src/solve/domain_minima.cpp
  src/solve/domain_pairs.cpp
  src/solve/solve_domain.cpp
  src/solve/klincsek.cpp
  src/solve/region_milp.cpp
  src/generate.cpp
  src/regions.cpp
  src/io/points.cpp
  src/io/raster.cpp
  src/io/las.cpp
  src/io/mesh_output.cpp
  src/io/vector_output.cpp
  src/terrain/select.cpp
)
add_library(hodt::hodt ALIAS hodt)
# The library is static; the Python module (a shared object) links it.
if(HODT_BUILD_PYTHON)
  set_target_properties(hodt PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
include(GNUInstallDirs)
target_include_directories(hodt PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hodt PRIVATE CGAL::CGAL TBB::tbb nlohmann_json::nlohmann_json PkgConfig::CBC)
target_include_directories(hodt PRIVATE ${PROJECT_SOURCE_DIR}/src)
if(HODT_WITH_GDAL)
  # Only src/io/raster.cpp and src/io/vector_output.cpp include GDAL's headers.
  target_link_libraries(hodt PRIVATE GDAL::GDAL)
  target_compile_definitions(hodt PRIVATE HODT_WITH_GDAL=1)
endif()
target_compile_options(hodt PRIVATE ${HODT_WARNINGS})
if(HODT_PHASE_COUNTERS)  # (on OrderK's files only: the others stay as in a product build)
  set_source_files_properties(src/order_k.cpp src/order_k/build_full.cpp
                              src/order_k/build_restricted.cpp src/order_k/phases.cpp
                              PROPERTIES COMPILE_DEFINITIONS HODT_PHASE_COUNTERS=1)
endif()
# Internal invariants (HODT_ASSERT, and the entry point's check of every result) are on in
# debug builds and wherever HODT_ASSERTS is set (`make build` and `make test` set it, `make
# release` does not), whether or not the tests are built, and in the fuzzing build.
option(HODT_ASSERTS "Check internal invariants and every result (slower)" OFF)
if(HODT_ASSERTS OR HODT_FUZZ)
  target_compile_definitions(hodt PUBLIC HODT_ENABLE_ASSERTS=1)
endif()

add_executable(hodt_cli cli/main.cpp cli/commands.cpp cli/common.cpp cli/output.cpp
  cli/triangulate.cpp cli/generate.cpp cli/triangulation_output.cpp cli/complete.cpp
  cli/experiment.cpp cli/progress.cpp cli/help_text.cpp
  cli/edges.cpp cli/triangles.cpp cli/order.cpp cli/analyze.cpp)
set_target_properties(hodt_cli PROPERTIES OUTPUT_NAME hodt)
target_link_libraries(hodt_cli PRIVATE hodt::hodt CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
target_compile_definitions(hodt_cli PRIVATE HODT_VERSION="${PROJECT_VERSION}")
target_compile_options(hodt_cli PRIVATE ${HODT_WARNINGS})

# `cmake --install BUILD --prefix P` (or `make install`): the `hodt` program, the headers, the
# library and a CMake package, so that another project writes find_package(hodt) and links
# hodt::hodt (tests/consumer is such a project; the test install_consumer builds it).
include(CMakePackageConfigHelpers)
install(TARGETS hodt EXPORT hodtTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS hodt_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/hodt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT hodtTargets NAMESPACE hodt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hodt)
configure_package_config_file(cmake/hodtConfig.cmake.in ${PROJECT_BINARY_DIR}/hodtConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hodt)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hodtConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hodtConfig.cmake ${PROJECT_BINARY_DIR}/hodtConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hodt)

if(HODT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HODT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(HODT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HODT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HODT_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
    find_package(pybind11 CONFIG REQUIRED)
  endif()
  add_subdirectory(python)
endif()
