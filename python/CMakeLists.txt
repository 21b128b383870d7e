# SPDX-License-Identifier: GPL-3.0-or-later
# `import hodt`: the pybind11 module hodt._hodt and the package around it (python/hodt), built
# into BUILD/python/hodt (PYTHONPATH=BUILD/python imports it from the build tree) and installed
# where Debian's Python looks: lib/python3/dist-packages under /usr, lib/python3.X/dist-packages
# under any other prefix (/usr/local). The prefix is read at install time, so that
# `cmake --install BUILD --prefix P` installs under P.
pybind11_add_module(hodt_python MODULE hodt_module.cpp)
set_target_properties(hodt_python PROPERTIES OUTPUT_NAME _hodt
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/hodt)
target_link_libraries(hodt_python PRIVATE hodt::hodt)
target_compile_options(hodt_python PRIVATE -Wall -Wextra)

set(HODT_PYTHON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/hodt/__init__.py
                        ${CMAKE_CURRENT_SOURCE_DIR}/hodt/_errors.py)
add_custom_command(TARGET hodt_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${HODT_PYTHON_SOURCES}
          ${PROJECT_BINARY_DIR}/python/hodt/
  COMMENT "hodt Python package in ${PROJECT_BINARY_DIR}/python/hodt")

set(HODT_PYTHON_VERSION "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
install(CODE "
  if(\"\${CMAKE_INSTALL_PREFIX}\" STREQUAL \"/usr\")
    set(_hodt_py_dir \"lib/python3/dist-packages\")
  else()
    set(_hodt_py_dir \"lib/python${HODT_PYTHON_VERSION}/dist-packages\")
  endif()
  file(INSTALL \"$<TARGET_FILE:hodt_python>\" ${HODT_PYTHON_SOURCES}
       DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${_hodt_py_dir}/hodt\")
")

if(HODT_BUILD_TESTS)
  # pytest from Debian (python3-pytest) on Debian's interpreter, on the module just built.
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;HODT_CLI=$<TARGET_FILE:hodt_cli>;HODT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 900)
endif()
if(HODT_BUILD_TESTS)
  add_test(NAME python_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_python.sh ${PROJECT_BINARY_DIR}
                   ${Python3_EXECUTABLE})
endif()
