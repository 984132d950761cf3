# The Python module `springopt` (docs/PYTHON.md): pybind11 over the library, built when
# SPRINGOPT_PYTHON is ON, or AUTO (the default) with the tests on and pybind11, the Python
# headers and numpy found. The interpreter is Debian's /usr/bin/python3 where it exists
# (its numpy and pytest are the Debian packages the tests use), else the first python3.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
if(SPRINGOPT_PYTHON STREQUAL "ON")
  find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
  find_package(pybind11 CONFIG REQUIRED)
else()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(STATUS "springopt: Python module not built (needs pybind11-dev and python3-dev; SPRINGOPT_PYTHON=ON to insist)")
    return()
  endif()
endif()

# The Python the module is built for, for the Debian package's Depends (cmake/springoptPackage.cmake).
set(SPRINGOPT_PYTHON_VERSION "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}" CACHE INTERNAL "")

# The module links the static library into a shared object: its code must be PIC.
set_target_properties(springopt_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(springopt_lib PRIVATE -fno-semantic-interposition)

pybind11_add_module(springopt_python NO_EXTRAS module.cpp py_problem.cpp py_evaluate.cpp py_study.cpp
                    ${PROJECT_SOURCE_DIR}/src/frontend/progress.cpp)
set_target_properties(springopt_python PROPERTIES OUTPUT_NAME springopt
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(springopt_python PRIVATE springopt_lib fmt::fmt)
target_compile_options(springopt_python PRIVATE -Wall -Wextra)
# The stub beside the module, for editors (PEP 561 single-module stub).
add_custom_command(TARGET springopt_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/springopt.pyi
                           ${CMAKE_BINARY_DIR}/python/springopt.pyi)

# Installed with the library: P/lib/python3/dist-packages (Debian's layout) unless
# SPRINGOPT_PYTHON_INSTALL_DIR says otherwise (relative to the prefix).
set(SPRINGOPT_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "where cmake --install puts the Python module")
install(TARGETS springopt_python LIBRARY DESTINATION ${SPRINGOPT_PYTHON_INSTALL_DIR})
install(FILES springopt.pyi DESTINATION ${SPRINGOPT_PYTHON_INSTALL_DIR})

if(SPRINGOPT_BUILD_TESTS)
  # pytest over tests/python (python3-pytest, python3-numpy) with the built module first on
  # the path and the built CLI, which the tests compare the module with. Two ctest entries:
  # the tests pytest marks `slow` (a whole study) get the ctest label slow.
  foreach(kind fast slow)
    set(marker "not slow")
    set(label "")
    if(kind STREQUAL "slow")
      set(marker "slow")
      set(label slow)
    endif()
    add_test(NAME Python.Pytest.${kind}
             COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
                     SPRINGOPT_CLI=$<TARGET_FILE:springopt> SPRINGOPT_SOURCE_DIR=${CMAKE_SOURCE_DIR}
                     PYTHONDONTWRITEBYTECODE=1
                     ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -m "${marker}" ${CMAKE_SOURCE_DIR}/tests/python)
    set_tests_properties(Python.Pytest.${kind} PROPERTIES TIMEOUT 600 LABELS "${label}")
  endforeach()
  add_dependencies(springopt_python springopt)
endif()
