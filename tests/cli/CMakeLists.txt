# tests/cli: runs the built `fieldstar` binary (popen) and checks its documented contract: exit
# codes, JSON fields, batch on a committed .scen, SVG well-formedness, flag validation.
if(NOT TARGET fieldstar_cli)
  message(STATUS "tests/cli: the CLI is not built (FIELDSTAR_BUILD_CLI=OFF): skipped")
  return()
endif()

add_executable(fieldstar_cli_tests main.cpp test_cli.cpp xml_check.cpp)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 false positive inside <regex>, instantiated by Catch2's runner (-O2 + sanitizers).
  set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
endif()
target_link_libraries(fieldstar_cli_tests PRIVATE fieldstar::core fieldstar::io fieldstar::assets Catch2::Catch2
                      nlohmann_json::nlohmann_json fieldstar_warnings)
target_compile_definitions(fieldstar_cli_tests PRIVATE
  FIELDSTAR_CLI_PATH="$<TARGET_FILE:fieldstar_cli>"
  FIELDSTAR_ASSETS_PATH="${FIELDSTAR_ASSETS_DIR}"
  FIELDSTAR_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(fieldstar_cli_tests fieldstar_cli)
catch_discover_tests(fieldstar_cli_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "cli: ")
fieldstar_thread_tests(fieldstar_cli_tests "*batch*")

# A second, independent opinion on the SVG: Python's own XML parser (stdlib, no packages).
find_program(FIELDSTAR_PYTHON3 python3)
if(FIELDSTAR_PYTHON3)
  foreach(case case1 case2)
    add_test(NAME "cli: svg ${case} parses with xml.dom.minidom"
             COMMAND /bin/sh -c "\"$1\" plan --scenario ${case} --format svg | \"$2\" -c \"import sys, xml.dom.minidom as m; d = m.parse(sys.stdin); assert d.documentElement.tagName == 'svg'\""
                     sh $<TARGET_FILE:fieldstar_cli> ${FIELDSTAR_PYTHON3})
  endforeach()
endif()
