# native/demo/: the desktop twin of the browser demo, `fieldstar-demo`, built from the same App
# (web/app/) with Debian's libimgui-dev (libimgui.a holds the SDL2 + OpenGL3 backends) and
# libsdl2-dev. Enabled with -DFIELDSTAR_BUILD_DEMO=ON.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FS_IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(FS_SDL2 REQUIRED IMPORTED_TARGET sdl2)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)

add_library(fieldstar_ui_deps INTERFACE)
target_link_libraries(fieldstar_ui_deps INTERFACE PkgConfig::FS_IMGUI PkgConfig::FS_SDL2 OpenGL::GL ${CMAKE_DL_LIBS})

add_subdirectory(${PROJECT_SOURCE_DIR}/web/app ${CMAKE_CURRENT_BINARY_DIR}/app)

add_executable(fieldstar-demo main.cpp)
target_link_libraries(fieldstar-demo PRIVATE fieldstar_app fieldstar_warnings)
install(TARGETS fieldstar-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
