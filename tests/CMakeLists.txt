# tests/: Catch2 2 (Debian's single header) run by ctest. Each folder is its own executable.
find_package(Catch2 2 REQUIRED)
include(Catch)
foreach(dir core cli ui property)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
