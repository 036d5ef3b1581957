# tests/: Catch2 2 (Debian's single header) run by ctest. Each folder is its own executable.
find_package(Catch2 2 REQUIRED)
include(Catch)
foreach(dir core cli ui property)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

# The installed package works for a downstream project (find_package(fieldstar)).
if(NOT FIELDSTAR_SANITIZE)
  add_test(NAME "package: find_package(fieldstar) consumer"
           COMMAND "${CMAKE_COMMAND}" -DBUILD=${CMAKE_BINARY_DIR} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
endif()
