# Property tests: seeded random maps with traps, checked against a reference Dijkstra and the
# cross-planner invariants (see docs/robustness.md).
add_executable(fieldstar_property_tests main.cpp test_properties.cpp test_simulation.cpp test_costs.cpp)
target_link_libraries(fieldstar_property_tests PRIVATE fieldstar::core fieldstar::io fieldstar::assets Catch2::Catch2 fieldstar_warnings)
catch_discover_tests(fieldstar_property_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "property: ")
fieldstar_thread_tests(fieldstar_property_tests "[simulation]")
