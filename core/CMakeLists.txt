# fieldstar::core: grid, field and planners. No SDL, ImGui, GL or file-system dependency.
add_library(fieldstar_core STATIC
  src/basins.cpp src/big_alloc.cpp src/common.cpp src/events.cpp src/grid.cpp src/field.cpp src/astar.cpp src/jps.cpp src/memory.cpp src/registry.cpp
  src/apf.cpp src/modified_astar.cpp src/fusion.cpp src/params.cpp src/path.cpp src/world.cpp src/simulation.cpp src/dstar_lite.cpp src/space_time.cpp src/clearance.cpp src/generate.cpp src/colormap.cpp src/costs.cpp src/search_space.cpp src/shorten.cpp
  src/parse.cpp)
add_library(fieldstar::core ALIAS fieldstar_core)
# The field build's sqrt per cell vectorises only when sqrt need not set errno (nothing reads it).
if(NOT MSVC)
  set_source_files_properties(src/field.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
endif()
set_target_properties(fieldstar_core PROPERTIES EXPORT_NAME core OUTPUT_NAME fieldstar_core POSITION_INDEPENDENT_CODE ON)
target_include_directories(fieldstar_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(fieldstar_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:fieldstar_warnings>)
target_compile_features(fieldstar_core PUBLIC cxx_std_17)

# fieldstar::io: readers for Moving AI maps and scenarios, PGM images and scenario JSON files, and
# the one JSON writer of a run (run_json.hpp, whose interface is nlohmann::json: a PUBLIC dependency).
add_library(fieldstar_io STATIC io/src/movingai.cpp io/src/pgm.cpp io/src/scenario.cpp io/src/files.cpp
  io/src/json.cpp io/src/run_json.cpp io/src/svg.cpp io/src/svg_png.cpp io/src/costmap.cpp)
add_library(fieldstar::io ALIAS fieldstar_io)
set_target_properties(fieldstar_io PROPERTIES EXPORT_NAME io OUTPUT_NAME fieldstar_io POSITION_INDEPENDENT_CODE ON)
target_include_directories(fieldstar_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/io/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(fieldstar_io PUBLIC fieldstar_core nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:fieldstar_warnings>)
# The SVG figure (io/src/svg.cpp) embeds its heat map as a PNG: stb_image_write (Debian libstb-dev,
# header-only); PNG cost maps and dropped .png maps are decoded with stb_image. The headers are copied into the
# build tree: under emcmake, /usr/include itself must not be on the include path (its C library
# headers are the host's). Third-party single-file implementations: not our warnings to fix.
add_library(fieldstar_stb INTERFACE)
foreach(_fs_stb stb_image_write.h stb_image.h)
  find_file(FIELDSTAR_STB_${_fs_stb} ${_fs_stb} PATHS /usr/include/stb REQUIRED NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
  configure_file("${FIELDSTAR_STB_${_fs_stb}}" "${CMAKE_CURRENT_BINARY_DIR}/stb/stb/${_fs_stb}" COPYONLY)
endforeach()
target_include_directories(fieldstar_stb SYSTEM INTERFACE "${CMAKE_CURRENT_BINARY_DIR}/stb")
target_link_libraries(fieldstar_io PRIVATE $<BUILD_INTERFACE:fieldstar_stb>)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # stb passes a null pointer with a zero length to memcpy on an empty PNG chunk (harmless, but
  # UBSan's nonnull-attribute check aborts on it): that one check is off for its two files.
  set_source_files_properties(io/src/svg_png.cpp io/src/costmap.cpp PROPERTIES COMPILE_OPTIONS "-w;-fno-sanitize=nonnull-attribute")
endif()
