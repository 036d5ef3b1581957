# tests/python: pytest (Debian python3-pytest) on the Python module, one ctest entry per file. They
# run the built module (python/) and the built CLI, whose JSON and messages they compare with.
if(NOT TARGET fieldstar_python OR NOT TARGET fieldstar_cli)
  message(STATUS "tests/python: the Python module or the CLI is not built: skipped")
  return()
endif()
execute_process(COMMAND "${FIELDSTAR_PYTHON_EXECUTABLE}" -c "import pytest" RESULT_VARIABLE _fs_pytest OUTPUT_QUIET ERROR_QUIET)
if(NOT _fs_pytest EQUAL 0)
  message(STATUS "tests/python: pytest is missing for ${FIELDSTAR_PYTHON_EXECUTABLE} (Debian: python3-pytest): skipped")
  return()
endif()

file(GLOB _fs_python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(file ${_fs_python_tests})
  get_filename_component(name "${file}" NAME_WE)
  # No bytecode or pytest cache in the source tree; -rs names skips, -x is not used: all failures show.
  add_test(NAME "python: ${name}"
           COMMAND "${FIELDSTAR_PYTHON_EXECUTABLE}" -m pytest -q -rs -p no:cacheprovider "${file}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties("python: ${name}" PROPERTIES ENVIRONMENT
    "FIELDSTAR_PYTHON_DIR=${FIELDSTAR_PYTHON_MODULE_DIR};FIELDSTAR_CLI=$<TARGET_FILE:fieldstar_cli>;FIELDSTAR_ASSETS=${PROJECT_SOURCE_DIR}/assets;PYTHONDONTWRITEBYTECODE=1")
endforeach()
