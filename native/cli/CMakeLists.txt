# native/cli: the `fieldstar` command-line tool (plan, batch, bench, scenarios). Its
# contract: command names, JSON fields and exit codes are kept stable.
find_package(CLI11 CONFIG QUIET)
if(NOT TARGET CLI11::CLI11)
  find_path(FIELDSTAR_CLI11_DIR CLI/CLI.hpp PATHS /usr/include REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  set_target_properties(CLI11::CLI11 PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${FIELDSTAR_CLI11_DIR}")
endif()

add_executable(fieldstar_cli
  src/main.cpp src/common.cpp src/report.cpp src/plan.cpp src/batch.cpp src/bench.cpp src/bench_suite.cpp src/bench_dynamic.cpp
  src/scenarios.cpp src/simulate.cpp src/flags.cpp)
set_target_properties(fieldstar_cli PROPERTIES OUTPUT_NAME fieldstar)
target_include_directories(fieldstar_cli PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(fieldstar_cli PRIVATE fieldstar::core fieldstar::io fieldstar::assets fieldstar::run CLI11::CLI11
                      nlohmann_json::nlohmann_json fieldstar_warnings)
target_compile_definitions(fieldstar_cli PRIVATE FIELDSTAR_VERSION="${PROJECT_VERSION}")
include(GNUInstallDirs)
install(TARGETS fieldstar_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
