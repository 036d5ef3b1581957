# fieldstar_core_bench (bench/wasm/core_bench.cpp): the search core's timings, built natively (from
# bench/CMakeLists.txt) and under emcmake (from the top-level CMakeLists.txt with FIELDSTAR_BUILD_BENCH),
# where it gets the page's flags (fieldstar_wasm_target) and runs under node. bench/wasm/run builds
# both and prints the wasm / native ratios.
add_executable(fieldstar_core_bench core_bench.cpp)
target_link_libraries(fieldstar_core_bench PRIVATE fieldstar::assets fieldstar::io fieldstar::core fieldstar_warnings)
if(EMSCRIPTEN)
  fieldstar_wasm_target(fieldstar_core_bench)
  # NODERAWFS: the program reads assets/maps from the host's file system under node.
  target_link_options(fieldstar_core_bench PRIVATE -sNODERAWFS=1 -sENVIRONMENT=node -sALLOW_MEMORY_GROWTH=1)
endif()
