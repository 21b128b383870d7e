# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer harnesses (HODT_FUZZ=ON, clang): one program fuzz_NAME per NAME.cpp here, linked
# with libFuzzer; the library is instrumented by the top-level HODT_FUZZ flags.
# tests/fuzz/run.sh runs them (make fuzz, .ci/run). A new input surface is a NAME.cpp here and
# a line of tests/fuzz/harnesses.
file(GLOB HODT_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT HODT_WITH_GDAL)  # the raster reader is GDAL's
  list(REMOVE_ITEM HODT_FUZZ_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/read_raster.cpp)
endif()
add_custom_target(hodt_fuzzers)
foreach(src ${HODT_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(fuzz_${name} ${src})
  target_link_libraries(fuzz_${name} PRIVATE hodt::hodt)
  target_compile_options(fuzz_${name} PRIVATE ${HODT_WARNINGS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(hodt_fuzzers fuzz_${name})
endforeach()
if(HODT_WITH_GDAL)
  target_link_libraries(fuzz_read_raster PRIVATE GDAL::GDAL)  # its in-memory files
endif()
