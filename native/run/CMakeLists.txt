# native/run: fieldstar::run, a `plan` or `simulate` run from flag texts, scenario names and files
# with the CLI's checks and messages; the CLI and the Python module (python/) both link it.
add_library(fieldstar_run STATIC src/inputs.cpp src/plan.cpp src/simulate.cpp)
add_library(fieldstar::run ALIAS fieldstar_run)
set_target_properties(fieldstar_run PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the Python module too
target_include_directories(fieldstar_run PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(fieldstar_run PUBLIC fieldstar::core fieldstar::io fieldstar::assets PRIVATE fieldstar_warnings)
