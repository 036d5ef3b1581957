# tests/ui/: UI tests of the demo's App, driven with synthetic SDL events under SDL's offscreen
# video driver (a real OpenGL ES 3 context through EGL/Mesa, no display needed). Built only with
# the demo (-DFIELDSTAR_BUILD_DEMO=ON, which defines fieldstar_app). With the CLI built too, the
# JSON API's answers are compared with `fieldstar plan --format json` for the same queries.
if(NOT TARGET fieldstar_app)
  message(STATUS "tests/ui: skipped (configure with -DFIELDSTAR_BUILD_DEMO=ON)")
  return()
endif()
add_executable(fieldstar_ui_tests ui_tests.cpp)
target_link_libraries(fieldstar_ui_tests PRIVATE fieldstar_app Catch2::Catch2)
target_link_libraries(fieldstar_ui_tests PRIVATE ${CMAKE_DL_LIBS})
if(TARGET fieldstar_cli)
  target_compile_definitions(fieldstar_ui_tests PRIVATE FIELDSTAR_CLI_PATH="$<TARGET_FILE:fieldstar_cli>")
  add_dependencies(fieldstar_ui_tests fieldstar_cli)
endif()
catch_discover_tests(fieldstar_ui_tests
  PROPERTIES ENVIRONMENT "SDL_VIDEODRIVER=offscreen" LABELS ui TIMEOUT 300)
