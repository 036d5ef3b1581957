# native/: the command-line tool (cli/) and the desktop build of the demo (demo/).
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt")
  add_subdirectory(cli)
endif()
if(FIELDSTAR_BUILD_DEMO AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/demo/CMakeLists.txt")
  add_subdirectory(demo)
endif()
