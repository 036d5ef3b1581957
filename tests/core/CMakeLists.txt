add_executable(fieldstar_core_tests
  main.cpp test_grid_field.cpp test_astar.cpp test_jps.cpp test_apf.cpp test_fusion.cpp test_escape.cpp test_io.cpp test_simulation.cpp test_clearance.cpp
  test_incremental.cpp
  test_costs.cpp test_search_space.cpp test_threads.cpp test_parse.cpp png_writer.cpp)
set_source_files_properties(png_writer.cpp PROPERTIES COMPILE_OPTIONS "-w")
target_link_libraries(fieldstar_core_tests PRIVATE fieldstar::core fieldstar::io fieldstar::assets Catch2::Catch2
                      Threads::Threads fieldstar_warnings)
catch_discover_tests(fieldstar_core_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "core: ")
fieldstar_thread_tests(fieldstar_core_tests "[threads],[simulation]")

# The registry's tests register a test-only planner: their own process, out of the loops above.
add_executable(fieldstar_registry_tests main.cpp test_registry.cpp)
target_link_libraries(fieldstar_registry_tests PRIVATE fieldstar::core Catch2::Catch2 fieldstar_warnings)
target_compile_definitions(fieldstar_registry_tests PRIVATE FIELDSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(fieldstar_registry_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "registry: ")
