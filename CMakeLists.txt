cmake_minimum_required(VERSION 3.21)  # PROJECT_IS_TOP_LEVEL
project(fieldstar VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "APF + A* fusion path planning (after the enhanced hybrid APF/A-star paper)")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FIELDSTAR_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(FIELDSTAR_BUILD_CLI "Build the fieldstar command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(FIELDSTAR_BUILD_DEMO "Build the SDL2 + ImGui demo (native or wasm)" OFF)
option(FIELDSTAR_BUILD_BENCH "Build the Google Benchmark targets" OFF)
option(FIELDSTAR_BUILD_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(FIELDSTAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FIELDSTAR_SANITIZE_UNDEFINED "Build with the whole UndefinedBehaviorSanitizer, float-cast-overflow included (clang)" OFF)
option(FIELDSTAR_SANITIZE_THREAD "Build with ThreadSanitizer (scripts/test --tsan: the tests that plan on several threads)" OFF)
option(FIELDSTAR_WARNINGS_AS_ERRORS "Treat warnings as errors" OFF)
# The Python module (python/): AUTO builds it when pybind11 (Debian pybind11-dev) and numpy are found.
set(FIELDSTAR_BUILD_PYTHON AUTO CACHE STRING "Build the Python module fieldstar: AUTO, ON or OFF")
set_property(CACHE FIELDSTAR_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(FieldstarDeps)
if(EMSCRIPTEN)
  include(FieldstarWasm)  # fieldstar_wasm_target(): the same flags on every wasm target
endif()

if(FIELDSTAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FIELDSTAR_SANITIZE_UNDEFINED)
  # float-cast-overflow (a double outside int's range cast to int) is named: GCC's -fsanitize=undefined
  # leaves it out, and it is the class of bug user numbers cause.
  add_compile_options(-fsanitize=undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=undefined,float-cast-overflow)
endif()

if(FIELDSTAR_SANITIZE_THREAD)
  if(FIELDSTAR_SANITIZE)
    message(FATAL_ERROR "FIELDSTAR_SANITIZE_THREAD and FIELDSTAR_SANITIZE (AddressSanitizer) cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

add_library(fieldstar_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(fieldstar_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
  if(FIELDSTAR_WARNINGS_AS_ERRORS)
    target_compile_options(fieldstar_warnings INTERFACE -Werror)
  endif()
endif()

add_subdirectory(core)
add_subdirectory(assets)
if(EMSCRIPTEN)
  fieldstar_wasm_target(fieldstar_core fieldstar_io fieldstar_assets)  # web/ adds ImGui, the app and the page
  fieldstar_wasm_own_flags(fieldstar_core ${FIELDSTAR_WASM_CORE_FLAGS})
endif()

if(NOT EMSCRIPTEN AND (FIELDSTAR_BUILD_CLI OR FIELDSTAR_BUILD_DEMO OR NOT FIELDSTAR_BUILD_PYTHON STREQUAL "OFF"))
  add_subdirectory(native)
endif()
if(NOT EMSCRIPTEN AND NOT FIELDSTAR_BUILD_PYTHON STREQUAL "OFF" AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt")
  add_subdirectory(python)
endif()
if(EMSCRIPTEN AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/web/CMakeLists.txt")
  add_subdirectory(web)
endif()
if(FIELDSTAR_BUILD_BENCH AND NOT EMSCRIPTEN AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
# Under emcmake only the core benchmark (Google Benchmark is not built for wasm): bench/wasm/run.
if(FIELDSTAR_BUILD_BENCH AND EMSCRIPTEN AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/wasm/CMakeLists.txt")
  add_subdirectory(bench/wasm)
endif()
if(FIELDSTAR_BUILD_TESTS AND NOT EMSCRIPTEN)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FIELDSTAR_BUILD_FUZZ AND NOT EMSCRIPTEN)
  add_subdirectory(tests/fuzz)
endif()

# Package export: find_package(fieldstar) gives fieldstar::core, fieldstar::io, fieldstar::assets.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS fieldstar_core fieldstar_io fieldstar_assets EXPORT fieldstarTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY core/include/ core/io/include/ assets/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT fieldstarTargets NAMESPACE fieldstar:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fieldstar)
configure_package_config_file(cmake/fieldstarConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/fieldstarConfig.cmake"
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fieldstar)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/fieldstarConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/fieldstarConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/fieldstarConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fieldstar)
