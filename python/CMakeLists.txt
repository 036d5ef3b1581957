# python/: the Python module `fieldstar` (pybind11, Debian pybind11-dev; numpy, python3-numpy).
# FIELDSTAR_BUILD_PYTHON=AUTO builds it when both are found, ON requires them, OFF skips it. The
# module and its stubs (fieldstar.pyi) land in <build>/python, so PYTHONPATH=<build>/python works;
# `cmake --install` puts both into FIELDSTAR_PYTHON_INSTALL_DIR (by default the site-packages
# folder of the prefix that /usr/bin/python3 searches: /usr/local/lib/python3.X/dist-packages).
set(_fs_python_required "")
if(FIELDSTAR_BUILD_PYTHON STREQUAL "ON")
  set(_fs_python_required REQUIRED)
endif()
if(FIELDSTAR_SANITIZE OR FIELDSTAR_SANITIZE_UNDEFINED)
  # A sanitized extension needs the sanitizer runtime preloaded into python: not built there.
  if(_fs_python_required)
    message(FATAL_ERROR "FIELDSTAR_BUILD_PYTHON=ON does not go with the sanitizer builds")
  endif()
  message(STATUS "python: not built under the sanitizers")
  return()
endif()

if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, the one python3-numpy and pybind11-dev serve
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module ${_fs_python_required})
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(_fs_numpy FALSE)
if(Python3_FOUND)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE _fs_numpy_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(_fs_numpy_rc EQUAL 0)
    set(_fs_numpy TRUE)
  endif()
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND OR NOT _fs_numpy)
  set(_fs_why "python3 (${Python3_EXECUTABLE}) ${Python3_FOUND}, pybind11 ${pybind11_FOUND}, numpy ${_fs_numpy}")
  if(_fs_python_required)
    message(FATAL_ERROR "FIELDSTAR_BUILD_PYTHON=ON: missing a dependency: ${_fs_why} (Debian: pybind11-dev python3-numpy)")
  endif()
  message(STATUS "python: the module is not built (${_fs_why}; Debian: pybind11-dev python3-numpy)")
  return()
endif()

pybind11_add_module(fieldstar_python MODULE
  src/module.cpp src/plan.cpp src/simulation.cpp src/convert.cpp src/arrays.cpp src/interrupts.cpp)
set_target_properties(fieldstar_python PROPERTIES OUTPUT_NAME fieldstar LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(fieldstar_python PRIVATE fieldstar::run fieldstar_warnings)
target_compile_definitions(fieldstar_python PRIVATE FIELDSTAR_VERSION="${PROJECT_VERSION}")
# The stubs beside the module, so that the build folder is an importable, typed location.
add_custom_command(TARGET fieldstar_python POST_BUILD
  COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/fieldstar.pyi"
          "${CMAKE_CURRENT_BINARY_DIR}/fieldstar.pyi")

execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import sys; print('%d.%d' % sys.version_info[:2])"
                OUTPUT_VARIABLE _fs_pyver OUTPUT_STRIP_TRAILING_WHITESPACE)
set(FIELDSTAR_PYTHON_INSTALL_DIR "lib/python${_fs_pyver}/dist-packages" CACHE STRING
    "Where cmake --install puts the Python module, relative to the prefix (or absolute)")
install(TARGETS fieldstar_python LIBRARY DESTINATION "${FIELDSTAR_PYTHON_INSTALL_DIR}" COMPONENT python)
install(FILES fieldstar.pyi DESTINATION "${FIELDSTAR_PYTHON_INSTALL_DIR}" COMPONENT python)
set(FIELDSTAR_PYTHON_MODULE_DIR "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)
set(FIELDSTAR_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" PARENT_SCOPE)
