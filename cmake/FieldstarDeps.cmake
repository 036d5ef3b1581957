# Finds the header-only dependencies, natively and under Emscripten (whose sysroot hides
# /usr/include from find_package): falls back to Debian's include folders.
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  find_path(FIELDSTAR_EIGEN_DIR Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  add_library(Eigen3::Eigen INTERFACE IMPORTED)
  set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${FIELDSTAR_EIGEN_DIR}")
endif()

find_package(nlohmann_json 3 QUIET)
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_path(FIELDSTAR_JSON_DIR nlohmann/json.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  # Only the nlohmann folder, not all of /usr/include (that would shadow emscripten's libc).
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/deps-include")
  if(NOT EXISTS "${CMAKE_BINARY_DIR}/deps-include/nlohmann")
    file(CREATE_LINK "${FIELDSTAR_JSON_DIR}/nlohmann" "${CMAKE_BINARY_DIR}/deps-include/nlohmann" SYMBOLIC)
  endif()
  add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
  set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_BINARY_DIR}/deps-include")
endif()
