# tests/robustness: every bad input the readers, the planners and the CLI must survive (deep JSON,
# numbers far outside int, headers that ask for more than the data has, files that are not regular
# files, the memory budget, the APF iteration bound), as deterministic tests. Memory is asserted
# through the allocations the code makes (alloc_meter.cpp counts them), never through timing.
add_executable(fieldstar_robustness_tests main.cpp alloc_meter.cpp test_inputs.cpp test_budget.cpp)
target_link_libraries(fieldstar_robustness_tests PRIVATE fieldstar::core fieldstar::io fieldstar::assets
                      Catch2::Catch2 fieldstar_warnings)
if(TARGET fieldstar_cli)
  target_sources(fieldstar_robustness_tests PRIVATE test_cli_inputs.cpp)
  target_compile_definitions(fieldstar_robustness_tests PRIVATE FIELDSTAR_CLI_PATH="$<TARGET_FILE:fieldstar_cli>")
  add_dependencies(fieldstar_robustness_tests fieldstar_cli)
endif()
target_compile_definitions(fieldstar_robustness_tests PRIVATE FIELDSTAR_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 false positive inside <regex>, instantiated by Catch2's runner (as in tests/cli).
  set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
endif()
catch_discover_tests(fieldstar_robustness_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "robustness: ")
