# SPDX-License-Identifier: GPL-3.0-or-later
add_compile_options(${HODT_WARNINGS})
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

# Unit, property and reference tests: every tests/*_test.cpp and the brute-force references.
file(GLOB HODT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB HODT_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_executable(hodt_tests ${HODT_TEST_SOURCES} ${HODT_REFERENCE_SOURCES})
target_include_directories(hodt_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hodt_tests PRIVATE hodt::hodt GTest::gtest_main gmpxx gmp
                      nlohmann_json::nlohmann_json)
target_compile_definitions(hodt_tests PRIVATE
  HODT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HODT_CLI_PATH="$<TARGET_FILE:hodt_cli>")
add_dependencies(hodt_tests hodt_cli)
gtest_discover_tests(hodt_tests DISCOVERY_TIMEOUT 60)

# The installed package used by a project of its own (not under the sanitizers: an
# instrumented static library needs the consumer built with the same flags).
if(NOT HODT_SANITIZE)
  add_test(NAME install_consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
endif()

# The terrain tests (rasters made and GIS outputs read back with GDAL): their own program, so
# that the others build without GDAL's flags.
if(HODT_WITH_GDAL)
  add_executable(hodt_terrain_tests terrain/terrain_test.cpp terrain/terrain_cli_test.cpp)
  target_include_directories(hodt_terrain_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(hodt_terrain_tests PRIVATE hodt::hodt GTest::gtest_main GDAL::GDAL
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(hodt_terrain_tests PRIVATE
    HODT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HODT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HODT_CLI_PATH="$<TARGET_FILE:hodt_cli>")
  add_dependencies(hodt_terrain_tests hodt_cli)
  gtest_discover_tests(hodt_terrain_tests DISCOVERY_TIMEOUT 60)
endif()
