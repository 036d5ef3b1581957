# tests/ui/: UI tests of the demo's App, driven with synthetic SDL events under SDL's offscreen
# video driver (a real OpenGL ES 3 context through EGL/Mesa, no display needed). Built only with
# the demo (-DFIELDSTAR_BUILD_DEMO=ON, which defines fieldstar_app). With the CLI built too, the
# JSON API's answers are compared with `fieldstar plan --format json` for the same queries.
if(NOT TARGET fieldstar_app)
  message(STATUS "tests/ui: skipped (configure with -DFIELDSTAR_BUILD_DEMO=ON)")
  return()
endif()
# One file per part of the demo; ui_harness.hpp is their shared fixture.
add_executable(fieldstar_ui_tests ui_main.cpp ui_options.cpp ui_run.cpp ui_compare.cpp ui_api.cpp ui_permalink.cpp
  ui_simulate.cpp ui_timeline.cpp ui_layers.cpp ui_input.cpp ui_costs.cpp ui_layout.cpp ui_faults.cpp)
target_link_libraries(fieldstar_ui_tests PRIVATE fieldstar_app Catch2::Catch2)
# Every part includes ui_harness.hpp (the App, Dear ImGui, Catch2, JSON): parsed once for all of
# them. Catch2's main is built without it (CATCH_CONFIG_MAIN must come before catch.hpp).
target_precompile_headers(fieldstar_ui_tests PRIVATE ui_harness.hpp)
set_source_files_properties(ui_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_link_libraries(fieldstar_ui_tests PRIVATE ${CMAKE_DL_LIBS})
if(TARGET fieldstar_cli)
  target_compile_definitions(fieldstar_ui_tests PRIVATE FIELDSTAR_CLI_PATH="$<TARGET_FILE:fieldstar_cli>"
                             FIELDSTAR_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_dependencies(fieldstar_ui_tests fieldstar_cli)
endif()
catch_discover_tests(fieldstar_ui_tests EXTRA_ARGS --warn NoTests
  PROPERTIES ENVIRONMENT "SDL_VIDEODRIVER=offscreen" LABELS ui TIMEOUT 300)

# The desktop program opens a page's permalink (format version 1, docs/embedding.md "Permalinks").
# Under the sanitizers its exit unloads Mesa, whose process-long allocations LeakSanitizer then
# reports from an unknown module; the App's own leaks are checked by fieldstar_ui_tests (which
# pins the GL drivers), so leak checking is off for these two runs of the program.
set(FIELDSTAR_DEMO_TEST_ENV "SDL_VIDEODRIVER=offscreen" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
# The fixed link: case1, A* with connectivity 4, a start and a goal, two layers and three cells flipped (Case I
# has 10766 blocked cells; the three were free).
if(TARGET fieldstar-demo)
  add_test(NAME "demo: --permalink opens the state of a page's link"
           COMMAND fieldstar-demo --size 640x480 --until-finished --state --permalink
                   "index.html#s=AVNzY2VuYXJpbz1jYXNlMSZhbGdvPWFzdGFyJnN0YXJ0PTYwLDMwMCZnb2FsPTM5MCw2MCZsYXllcnM9dG90YWwscGF0aCZjb25uZWN0aXZpdHk9NAHMA-gCA_joAgPlpAc")
  set_tests_properties("demo: --permalink opens the state of a page's link" PROPERTIES
    ENVIRONMENT "${FIELDSTAR_DEMO_TEST_ENV}" LABELS ui TIMEOUT 300
    PASS_REGULAR_EXPRESSION "\"scenario\":\"case1\".*\"algo\":\"astar\".*\"layers\":\"total,path\",\"notices\":\\[\\],\"map\":{\"width\":460,\"height\":360,\"blocked\":10769,.*\"start\":\\[60,300\\],\"goal\":\\[390,60\\],\"parameters\":{.*\"connectivity\":\"4\"")
  add_test(NAME "demo: --permalink with a bad link says so and opens the defaults"
           COMMAND fieldstar-demo --size 640x480 --frames 3 --state --permalink "index.html#s=@@@")
  set_tests_properties("demo: --permalink with a bad link says so and opens the defaults" PROPERTIES
    ENVIRONMENT "${FIELDSTAR_DEMO_TEST_ENV}" LABELS ui TIMEOUT 300
    PASS_REGULAR_EXPRESSION "\"scenario\":\"case2\".*\"notices\":\\[\"permalink: character 1 is not base64url; the link is ignored\"\\]")
endif()
