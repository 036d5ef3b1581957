# The compile and link flags of every WebAssembly target, set on each target (fieldstar_wasm_target)
# rather than through directory-scoped variables, so core, io, assets, Dear ImGui, the app and the
# page are built alike:
#   - one optimisation level, FIELDSTAR_WASM_OPTIMIZE (default -O2: what was verified with Debian's
#     emscripten 3.1.6; emcmake's Release default would be -O3, and -Os / -Oz trade speed for size),
#     and on top of it for the search core alone FIELDSTAR_WASM_CORE_FLAGS (-O3 -msimd128);
#   - C++ exceptions everywhere: the core's parameter checks and the readers throw, the app
#     catches; code built without them would abort on a throw passing through it.
#     FIELDSTAR_WASM_EXCEPTIONS picks how: "wasm" (default, -fwasm-exceptions: the WebAssembly
#     exception-handling instructions, Chrome 95+, Firefox 100+, Safari 15.2+) or "js"
#     (-fexceptions: every call that may throw goes through a JavaScript invoke_* wrapper, which
#     makes the module larger and slower; docs/performance.md, "start-up").
# Included by the top-level CMakeLists.txt under emcmake, before any target is made.
set(FIELDSTAR_WASM_OPTIMIZE "-O2" CACHE STRING "optimisation flag of every wasm target (-O2, -O3, -Os, -Oz)")
set_property(CACHE FIELDSTAR_WASM_OPTIMIZE PROPERTY STRINGS -O0 -O1 -O2 -O3 -Os -Oz)

# The build-type flags keep only their defines: the level comes from the targets.
foreach(lang C CXX)
  foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
    string(REGEX REPLACE "(^| )-O[0-9sz]( |$)" " " CMAKE_${lang}_FLAGS_${config} "${CMAKE_${lang}_FLAGS_${config}}")
  endforeach()
endforeach()

set(FIELDSTAR_WASM_EXCEPTIONS "wasm" CACHE STRING "C++ exceptions in wasm: wasm (-fwasm-exceptions) or js (-fexceptions)")
set_property(CACHE FIELDSTAR_WASM_EXCEPTIONS PROPERTY STRINGS wasm js)
if(FIELDSTAR_WASM_EXCEPTIONS STREQUAL "wasm")
  set(_fs_exceptions_flag -fwasm-exceptions)
elseif(FIELDSTAR_WASM_EXCEPTIONS STREQUAL "js")
  set(_fs_exceptions_flag -fexceptions)
else()
  message(FATAL_ERROR "FIELDSTAR_WASM_EXCEPTIONS is '${FIELDSTAR_WASM_EXCEPTIONS}': use wasm or js")
endif()

# Further flags on every wasm target, compile and link alike (a ;-list, e.g. "-msimd128;-flto"):
# bench/wasm/run --flags compares them against native.
set(FIELDSTAR_WASM_FLAGS "" CACHE STRING "further compile and link flags of every wasm target (a ;-list)")

# The search core's own compile flags, after the level above (so a level here wins): -O3 and wasm
# SIMD bring JPS's scans and the field's per-cell loops from about 1.6x native to 1.2-1.3x
# (docs/performance.md, "wasm and native") for 17 KB (4 KB compressed); ImGui and the app keep the level above.
# SIMD needs Chrome 91+, Firefox 89+, Safari 16.4+; an empty value builds the core like the rest.
set(FIELDSTAR_WASM_CORE_FLAGS "-O3;-msimd128" CACHE STRING "further compile flags of the wasm core library (a ;-list)")

add_library(fieldstar_wasm_options INTERFACE)
target_compile_options(fieldstar_wasm_options INTERFACE
  $<$<NOT:$<CONFIG:Debug>>:${FIELDSTAR_WASM_OPTIMIZE}> ${_fs_exceptions_flag} ${FIELDSTAR_WASM_FLAGS}
  "$<$<NOT:$<CONFIG:Debug>>:$<TARGET_PROPERTY:FIELDSTAR_WASM_OWN_FLAGS>>")
# The link step optimises (binaryen) and must know how exceptions are caught.
target_link_options(fieldstar_wasm_options INTERFACE
  $<$<NOT:$<CONFIG:Debug>>:${FIELDSTAR_WASM_OPTIMIZE}> ${_fs_exceptions_flag} ${FIELDSTAR_WASM_FLAGS})

# fieldstar_wasm_target(T...): T gets the wasm flags (build tree only; never part of the export).
function(fieldstar_wasm_target)
  foreach(t IN LISTS ARGN)
    target_link_libraries(${t} PRIVATE $<BUILD_INTERFACE:fieldstar_wasm_options>)
  endforeach()
endfunction()

# fieldstar_wasm_own_flags(T FLAG...): compile flags of T alone, placed after the shared ones.
function(fieldstar_wasm_own_flags target)
  set_property(TARGET ${target} APPEND PROPERTY FIELDSTAR_WASM_OWN_FLAGS ${ARGN})
endfunction()
