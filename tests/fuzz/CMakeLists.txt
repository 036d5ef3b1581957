# libFuzzer targets (clang only): the .map, .scen, PGM and scenario readers, the planners on
# small maps decoded from the input, and the page's parsers (options, permalinks, requests). Built by scripts/fuzz into build/fuzz. Two ways in:
#   - from the top level with -DFIELDSTAR_BUILD_FUZZ=ON (the top level adds this folder);
#   - standalone: cmake -S tests/fuzz -B build/fuzz (builds core and io itself).
# Everything (core and io included) is compiled with -fsanitize=fuzzer-no-link and ASan plus
# clang's whole UBSan, float-cast-overflow named explicitly (a double outside int's range cast to
# int: GCC's UBSan does not see it), so libFuzzer sees the coverage of the library code.
# The regular builds replay the committed corpora through the same entry points (replay_main.cpp,
# tests/CMakeLists.txt: ctest "fuzz corpus: NAME").
cmake_minimum_required(VERSION 3.21)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)  # standalone
  project(fieldstar_fuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  get_filename_component(FIELDSTAR_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
  list(APPEND CMAKE_MODULE_PATH "${FIELDSTAR_ROOT}/cmake")
  include(FieldstarDeps)
  add_library(fieldstar_warnings INTERFACE)
  target_compile_options(fieldstar_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
  add_subdirectory("${FIELDSTAR_ROOT}/core" "${CMAKE_BINARY_DIR}/core")
  add_subdirectory("${FIELDSTAR_ROOT}/assets" "${CMAKE_BINARY_DIR}/assets")
endif()

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer); configure with CXX=clang++-14")
endif()

set(FIELDSTAR_FUZZ_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
# The page's parsers (web/app: options, permalinks, scenes, requests) for the targets options,
# permalink and request, with coverage too.
include("${CMAKE_CURRENT_SOURCE_DIR}/app_model.cmake")
fieldstar_fuzz_app_model(fieldstar_fuzz_app_model)
foreach(lib fieldstar_core fieldstar_io fieldstar_fuzz_app_model)
  target_compile_options(${lib} PRIVATE ${FIELDSTAR_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
endforeach()

foreach(target movingai_map movingai_scen pgm costmap scenario planners options permalink request)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/../property")
  target_compile_options(fuzz_${target} PRIVATE ${FIELDSTAR_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE ${FIELDSTAR_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE fieldstar::core fieldstar::io)
  if(target MATCHES "^(options|permalink|request)$")
    target_link_libraries(fuzz_${target} PRIVATE fieldstar_fuzz_app_model)
  endif()
  # build/fuzz/fuzz_NAME in both modes (scripts/fuzz runs them from there).
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
  # The same entry point under the same sanitizers without libFuzzer: the corpus replay and the
  # seeded mutations of scripts/fuzz --ci (replay_main.cpp), identical inputs on every machine.
  add_executable(fuzz_${target}_fixed fuzz_${target}.cpp replay_main.cpp)
  target_include_directories(fuzz_${target}_fixed PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/../property")
  target_compile_options(fuzz_${target}_fixed PRIVATE ${FIELDSTAR_FUZZ_FLAGS})
  target_link_options(fuzz_${target}_fixed PRIVATE ${FIELDSTAR_FUZZ_FLAGS})
  target_link_libraries(fuzz_${target}_fixed PRIVATE fieldstar::core fieldstar::io)
  if(target MATCHES "^(options|permalink|request)$")
    target_link_libraries(fuzz_${target}_fixed PRIVATE fieldstar_fuzz_app_model)
  endif()
  set_target_properties(fuzz_${target}_fixed PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
endforeach()
