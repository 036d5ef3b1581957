# The demo application shared by the browser build (web/) and the desktop build (native/demo/).
# The including directory defines the INTERFACE target `fieldstar_ui_deps`: Dear ImGui 1.86 with
# its SDL2 + OpenGL3 backends, SDL2 and GL (wasm: built from Debian's sources; native: Debian's
# libimgui-dev and libsdl2-dev). app.hpp lists the parts, one file each.
add_library(fieldstar_app STATIC
  app.cpp app_api.cpp algorithms.cpp compare_run.cpp field_image.cpp frame_stats.cpp heat_map.cpp host.cpp
  map_editor.cpp map_view.cpp notices.cpp options.cpp overlays.cpp parameters_panel.cpp permalink.cpp run_controls.cpp scene.cpp
  session.cpp simulation_view.cpp timeline.cpp ui.cpp replay.cpp step_layer.cpp app_media.cpp dropped_file.cpp touch.cpp memory_use.cpp)
target_include_directories(fieldstar_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fieldstar_app
  PUBLIC fieldstar_core fieldstar_io fieldstar_assets fieldstar_ui_deps nlohmann_json::nlohmann_json
  PRIVATE fieldstar_warnings)
target_compile_features(fieldstar_app PUBLIC cxx_std_17)
# state().version: the CMake project version, the one version of the page, the element and the npm package.
target_compile_definitions(fieldstar_app PRIVATE FIELDSTAR_VERSION="${PROJECT_VERSION}")
