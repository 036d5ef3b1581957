# fieldstar benchmarks (Google Benchmark). Enabled with -DFIELDSTAR_BUILD_BENCH=ON.
#   fieldstar_bench      field build, A* (4/8-connected, Moving AI queries), APF descent, hybrid
#   fieldstar_peer_astar A* over every query of a Moving AI .scen (used by bench/peers/run)
#   fieldstar_scale      8-connected A* corner to corner on random maps (time + peak memory)
#   fieldstar_core_bench A*, JPS, hybrid and field build, also built as wasm (bench/wasm/run)
#   fieldstar_first_query the same query N times on one planner: the first against its repeats
find_package(benchmark REQUIRED)

add_executable(fieldstar_bench fieldstar_bench.cpp)
target_link_libraries(fieldstar_bench PRIVATE fieldstar::assets fieldstar::io fieldstar::core benchmark::benchmark
                      fieldstar_warnings)

add_executable(fieldstar_peer_astar peers/native_astar.cpp)
target_link_libraries(fieldstar_peer_astar PRIVATE fieldstar::io fieldstar::core fieldstar_warnings)

add_executable(fieldstar_scale scale.cpp)
target_link_libraries(fieldstar_scale PRIVATE fieldstar::core fieldstar_warnings)

add_executable(fieldstar_first_query first_query.cpp)
target_link_libraries(fieldstar_first_query PRIVATE fieldstar::io fieldstar::core fieldstar_warnings)

add_subdirectory(wasm)
