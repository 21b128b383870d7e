# SPDX-License-Identifier: GPL-3.0-or-later
# A project of its own that uses an installed hodt (the test install_consumer builds and runs
# it against `cmake --install` of the build tree).
cmake_minimum_required(VERSION 3.20)
project(hodt_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(hodt 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hodt::hodt)
