# native/cli: the `fieldstar` command-line tool (plan, batch, bench, scenarios). Its
# contract: command names, JSON fields and exit codes are kept stable.
find_package(CLI11 CONFIG QUIET)
if(NOT TARGET CLI11::CLI11)
  find_path(FIELDSTAR_CLI11_DIR CLI/CLI.hpp PATHS /usr/include REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  set_target_properties(CLI11::CLI11 PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${FIELDSTAR_CLI11_DIR}")
endif()
# stb_image_write (Debian libstb-dev) encodes the SVG heat map as an embedded PNG.
find_path(FIELDSTAR_STB_DIR stb/stb_image_write.h PATHS /usr/include REQUIRED)

add_executable(fieldstar_cli
  src/main.cpp src/common.cpp src/report.cpp src/plan.cpp src/batch.cpp src/bench.cpp src/bench_suite.cpp
  src/scenarios.cpp src/simulate.cpp src/svg.cpp src/png.cpp src/budget.cpp)
set_target_properties(fieldstar_cli PROPERTIES OUTPUT_NAME fieldstar)
target_include_directories(fieldstar_cli PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src" "${FIELDSTAR_STB_DIR}")
target_link_libraries(fieldstar_cli PRIVATE fieldstar::core fieldstar::io fieldstar::assets CLI11::CLI11
                      nlohmann_json::nlohmann_json fieldstar_warnings)
target_compile_definitions(fieldstar_cli PRIVATE FIELDSTAR_VERSION="${PROJECT_VERSION}")
# Third-party single-file implementation: not our warnings to fix.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/png.cpp PROPERTIES COMPILE_OPTIONS "-w")
endif()
include(GNUInstallDirs)
install(TARGETS fieldstar_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
