# tests/: Catch2 2 (Debian's single header) run by ctest. Each folder is its own executable.
find_package(Catch2 2 REQUIRED)  # python/ runs pytest instead
include(Catch)
find_package(Threads REQUIRED)

# The ThreadSanitizer stage (scripts/test --tsan) builds the target fieldstar_thread_tests and runs
# `ctest -L threads`: the tests that plan on several threads (batch --jobs, tests/core/test_threads.cpp)
# and the simulation's. fieldstar_thread_tests(TARGET SPEC) adds TARGET to that build and, in a
# FIELDSTAR_SANITIZE_THREAD build, registers the tests of TARGET that the Catch2 test spec SPEC
# selects again as "threads: ..." with the label "threads". A test that is not Catch2 (a pytest run)
# joins with add_dependencies(fieldstar_thread_tests ITS_TARGET) and the test property LABELS threads.
add_custom_target(fieldstar_thread_tests)
function(fieldstar_thread_tests target spec)
  add_dependencies(fieldstar_thread_tests ${target})
  if(FIELDSTAR_SANITIZE_THREAD)
    catch_discover_tests(${target} TEST_SPEC "${spec}" EXTRA_ARGS --warn NoTests TEST_PREFIX "threads: "
                         PROPERTIES LABELS threads)
  endif()
endfunction()
foreach(dir core cli ui property robustness python)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

# The fuzz targets' committed corpora (tests/fuzz/corpus/NAME) replayed through the same entry
# points by every build: a finding of scripts/fuzz becomes a corpus file and so a regression test.
# The page's parsers (options, permalink, request) come from web/app (fuzz/app_model.cmake).
include(fuzz/app_model.cmake)
fieldstar_fuzz_app_model(fieldstar_fuzz_replay_app_model)
target_link_libraries(fieldstar_fuzz_replay_app_model PRIVATE fieldstar_warnings)
foreach(target movingai_map movingai_scen pgm costmap scenario planners options permalink request)
  add_executable(fieldstar_fuzz_replay_${target} fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
  target_include_directories(fieldstar_fuzz_replay_${target} PRIVATE fuzz property)
  target_link_libraries(fieldstar_fuzz_replay_${target} PRIVATE fieldstar::core fieldstar::io fieldstar_warnings)
  if(target MATCHES "^(options|permalink|request)$")
    target_link_libraries(fieldstar_fuzz_replay_${target} PRIVATE fieldstar_fuzz_replay_app_model)
  endif()
  add_test(NAME "fuzz corpus: ${target}"
           COMMAND fieldstar_fuzz_replay_${target} "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}")
  # A few seeded mutations of the corpus too (the same inputs as the start of scripts/fuzz --ci),
  # so GCC's sanitizers see them as well as clang's.
  set(mutations 3000)
  if(target STREQUAL "planners")
    set(mutations 200)
  elseif(target MATCHES "^(permalink|request)$")  # each input builds a scene (and plans, for request)
    set(mutations 1000)
  endif()
  add_test(NAME "fuzz mutations: ${target}"
           COMMAND fieldstar_fuzz_replay_${target} --mutations ${mutations} --seed 1
                   --artifact "${CMAKE_CURRENT_BINARY_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}")
endforeach()

# The installed package works for a downstream project (find_package(fieldstar)).
if(NOT FIELDSTAR_SANITIZE AND NOT FIELDSTAR_SANITIZE_UNDEFINED)
  add_test(NAME "package: find_package(fieldstar) consumer"
           COMMAND "${CMAKE_COMMAND}" -DBUILD=${CMAKE_BINARY_DIR} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
endif()
