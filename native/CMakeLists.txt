# native/: what the command-line tool and the Python module share (run/), the command-line tool
# (cli/) and the desktop build of the demo (demo/).
add_subdirectory(run)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt" AND (FIELDSTAR_BUILD_CLI OR FIELDSTAR_BUILD_DEMO))
  add_subdirectory(cli)
endif()
if(FIELDSTAR_BUILD_DEMO AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/demo/CMakeLists.txt")
  add_subdirectory(demo)
endif()
