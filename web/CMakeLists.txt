# web/: the browser build of the demo (Emscripten, WebGL2). Added by the top-level CMakeLists.txt
# under emcmake. Needs SDL2 built for wasm and the Dear ImGui 1.86 sources, both from Debian's
# source packages (scripts/lib/deps.sh: fs_wasm_sdl2, fs_imgui_src; scripts/demo passes them):
#   -DFIELDSTAR_SDL2_WASM_LIB=.../libSDL2.a  -DFIELDSTAR_SDL2_WASM_INCLUDE=.../include/SDL2
#   -DFIELDSTAR_IMGUI_SRC=.../imgui-1.86+ds
# (or the environment variables FS_SDL2_WASM_LIB, FS_SDL2_WASM_INCLUDE, FS_IMGUI_SRC).
# Without them only the wasm libraries are built (the demo is skipped), so a core-only wasm
# build keeps working. Output: <build>/web/site/{index.html,fieldstar.js,fieldstar.wasm,...}.

foreach(v SDL2_WASM_LIB SDL2_WASM_INCLUDE IMGUI_SRC)
  if(NOT FIELDSTAR_${v} AND DEFINED ENV{FS_${v}})
    set(FIELDSTAR_${v} "$ENV{FS_${v}}")
  endif()
endforeach()
if(FIELDSTAR_SDL2_WASM_LIB AND NOT FIELDSTAR_SDL2_WASM_INCLUDE)
  get_filename_component(_fs_sdl_prefix "${FIELDSTAR_SDL2_WASM_LIB}" DIRECTORY)
  set(FIELDSTAR_SDL2_WASM_INCLUDE "${_fs_sdl_prefix}/../include/SDL2")
endif()
if(NOT FIELDSTAR_SDL2_WASM_LIB OR NOT FIELDSTAR_IMGUI_SRC)
  message(STATUS "web/: browser demo skipped (set FIELDSTAR_SDL2_WASM_LIB and FIELDSTAR_IMGUI_SRC; scripts/demo does)")
  return()
endif()
foreach(f "${FIELDSTAR_SDL2_WASM_LIB}" "${FIELDSTAR_SDL2_WASM_INCLUDE}/SDL.h" "${FIELDSTAR_IMGUI_SRC}/imgui.cpp"
          "${FIELDSTAR_IMGUI_SRC}/backends/imgui_impl_sdl.cpp")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "web/: ${f} does not exist (see scripts/lib/README.md)")
  endif()
endforeach()
set(FIELDSTAR_SDL2_WASM_LIB "${FIELDSTAR_SDL2_WASM_LIB}" CACHE FILEPATH "SDL2 built for wasm (libSDL2.a)")
set(FIELDSTAR_SDL2_WASM_INCLUDE "${FIELDSTAR_SDL2_WASM_INCLUDE}" CACHE PATH "folder holding SDL.h for wasm")
set(FIELDSTAR_IMGUI_SRC "${FIELDSTAR_IMGUI_SRC}" CACHE PATH "Dear ImGui 1.86 sources")

# Compile and link flags (optimisation level, exceptions) come from fieldstar_wasm_target()
# (cmake/FieldstarWasm.cmake), the same for every target here and for core, io and assets.

# SDL2 (never the emscripten SDL2 port flag: it would download from GitHub). The include folder holds SDL.h
# directly and must come first, else <SDL.h> finds emscripten's built-in SDL 1.3 headers.
add_library(fieldstar_sdl2_wasm STATIC IMPORTED)
set_target_properties(fieldstar_sdl2_wasm PROPERTIES
  IMPORTED_LOCATION "${FIELDSTAR_SDL2_WASM_LIB}"
  INTERFACE_INCLUDE_DIRECTORIES "${FIELDSTAR_SDL2_WASM_INCLUDE}")
# JS helpers SDL's audio code calls (a '$' in a link flag gets mangled by make: pass a file).
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/sdl2_js_funcs.json" "[\"$autoResumeAudioContext\", \"$dynCall\"]\n")

# Dear ImGui 1.86 with the SDL2 and OpenGL3 (ES3 = WebGL2) backends. 32-bit draw indices: WebGL2
# has no base-vertex draws, and a long path plus field arrows can pass 64k vertices.
add_library(fieldstar_imgui_wasm STATIC
  ${FIELDSTAR_IMGUI_SRC}/imgui.cpp ${FIELDSTAR_IMGUI_SRC}/imgui_draw.cpp
  ${FIELDSTAR_IMGUI_SRC}/imgui_tables.cpp ${FIELDSTAR_IMGUI_SRC}/imgui_widgets.cpp
  ${FIELDSTAR_IMGUI_SRC}/backends/imgui_impl_sdl.cpp ${FIELDSTAR_IMGUI_SRC}/backends/imgui_impl_opengl3.cpp)
target_include_directories(fieldstar_imgui_wasm SYSTEM PUBLIC ${FIELDSTAR_IMGUI_SRC} ${FIELDSTAR_IMGUI_SRC}/backends)
target_compile_definitions(fieldstar_imgui_wasm PUBLIC IMGUI_IMPL_OPENGL_ES3 "ImDrawIdx=unsigned int")
target_link_libraries(fieldstar_imgui_wasm PUBLIC fieldstar_sdl2_wasm)

add_library(fieldstar_ui_deps INTERFACE)
target_link_libraries(fieldstar_ui_deps INTERFACE fieldstar_imgui_wasm fieldstar_sdl2_wasm)

add_subdirectory(app)

add_executable(fieldstar_web main_wasm.cpp)
target_link_libraries(fieldstar_web PRIVATE fieldstar_app)
fieldstar_wasm_target(fieldstar_imgui_wasm fieldstar_app fieldstar_web)
set_target_properties(fieldstar_web PROPERTIES OUTPUT_NAME fieldstar
                      RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/site")
target_link_options(fieldstar_web PRIVATE
  -sMAX_WEBGL_VERSION=2 -sMIN_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=67108864
  -sENVIRONMENT=web
  # Enable no WebGL extension at context creation: the app and ImGui's OpenGL3 backend use WebGL2
  # core only, and getExtension() on every supported one took 430-480 ms of the start-up in
  # headless Chromium (SwiftShader; docs/performance.md, "start-up").
  -sGL_SUPPORT_AUTOMATIC_ENABLE_EXTENSIONS=0
  -sEXPORTED_FUNCTIONS=_main,_malloc,_free
  -sEXPORTED_RUNTIME_METHODS=UTF8ToString,stringToUTF8,lengthBytesUTF8,HEAPU8
  "-sDEFAULT_LIBRARY_FUNCS_TO_INCLUDE=@${CMAKE_CURRENT_BINARY_DIR}/sdl2_js_funcs.json")

# The page, the custom element for other pages and the embedding example next to fieldstar.js /
# fieldstar.wasm.
set(_fs_site "${CMAKE_CURRENT_BINARY_DIR}/site")
# The element, two ways from one source, with the version of this project written in: the classic
# script (fieldstar-embed.js, <script src>) and the ES module the npm package names as its entry
# (fieldstar-view.js: the same text plus web/package/module-exports.js). Written when CMake runs,
# which it does again when either source changes.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/fieldstar-embed.js" _fs_element)
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/package/module-exports.js" _fs_exports)
string(REPLACE "@FIELDSTAR_VERSION@" "${PROJECT_VERSION}" _fs_element "${_fs_element}")
string(REPLACE "@FIELDSTAR_VERSION@" "${PROJECT_VERSION}" _fs_exports "${_fs_exports}")
set(_fs_gen "${CMAKE_CURRENT_BINARY_DIR}/generated")
file(CONFIGURE OUTPUT "${_fs_gen}/fieldstar-embed.js" CONTENT "${_fs_element}" @ONLY)
file(CONFIGURE OUTPUT "${_fs_gen}/fieldstar-view.js" CONTENT "${_fs_element}\n${_fs_exports}" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${CMAKE_CURRENT_SOURCE_DIR}/fieldstar-embed.js" "${CMAKE_CURRENT_SOURCE_DIR}/package/module-exports.js")
# The explorable guide (web/explained/), served at /explained/.
set(_fs_guide_files index.html guide.css guide.js)
set(_fs_guide_out "")
set(_fs_guide_src "")
foreach(f ${_fs_guide_files})
  list(APPEND _fs_guide_out "${_fs_site}/explained/${f}")
  list(APPEND _fs_guide_src "${CMAKE_CURRENT_SOURCE_DIR}/explained/${f}")
endforeach()
add_custom_command(OUTPUT "${_fs_site}/index.html" "${_fs_site}/embed-example.html" "${_fs_site}/fieldstar-embed.js"
                          "${_fs_site}/fieldstar-view.js" ${_fs_guide_out}
  COMMAND ${CMAKE_COMMAND} -E make_directory "${_fs_site}/explained"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/shell/index.html" "${_fs_site}/index.html"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_fs_gen}/fieldstar-embed.js" "${_fs_site}/fieldstar-embed.js"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_fs_gen}/fieldstar-view.js" "${_fs_site}/fieldstar-view.js"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${PROJECT_SOURCE_DIR}/docs/embed-example.html" "${_fs_site}/embed-example.html"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_fs_guide_src} "${_fs_site}/explained/"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shell/index.html" "${_fs_gen}/fieldstar-embed.js" "${_fs_gen}/fieldstar-view.js"
          "${PROJECT_SOURCE_DIR}/docs/embed-example.html" ${_fs_guide_src}
  COMMENT "web: copying index.html, the element (fieldstar-embed.js, fieldstar-view.js), embed-example.html and the guide")
add_custom_target(fieldstar_web_site ALL DEPENDS "${_fs_site}/index.html" "${_fs_site}/embed-example.html"
                  "${_fs_site}/fieldstar-embed.js" "${_fs_site}/fieldstar-view.js" ${_fs_guide_out})
add_dependencies(fieldstar_web fieldstar_web_site)

# The guide's static figures (its readers without JavaScript, and the posters under the views):
# `fieldstar plan|simulate --format svg` of each view, by the NATIVE CLI given as
# FIELDSTAR_NATIVE_CLI (scripts/demo builds one and passes it; without it there are no figures).
set(FIELDSTAR_NATIVE_CLI "" CACHE FILEPATH "native fieldstar CLI that draws the guide's figures")
set(_fs_figures_stamp "")
if(FIELDSTAR_NATIVE_CLI)
  find_program(FIELDSTAR_PYTHON NAMES python3 REQUIRED)
  set(_fs_figures_stamp "${_fs_site}/explained/figures/.drawn")
  add_custom_command(OUTPUT "${_fs_figures_stamp}"
    COMMAND "${FIELDSTAR_PYTHON}" "${PROJECT_SOURCE_DIR}/scripts/lib/guide_figures.py" --cli "${FIELDSTAR_NATIVE_CLI}"
            --guide "${CMAKE_CURRENT_SOURCE_DIR}/explained/index.html" --out "${_fs_site}/explained/figures"
    COMMAND ${CMAKE_COMMAND} -E touch "${_fs_figures_stamp}"
    DEPENDS "${FIELDSTAR_NATIVE_CLI}" "${CMAKE_CURRENT_SOURCE_DIR}/explained/index.html"
            "${PROJECT_SOURCE_DIR}/scripts/lib/guide_figures.py"
    COMMENT "web: drawing the guide's figures with ${FIELDSTAR_NATIVE_CLI}")
endif()

# Pre-compressed copies next to each file (X.br, brotli 11; X.gz, gzip -9), for servers that send
# them by Accept-Encoding (scripts/lib/serve_site.py, nginx gzip_static/brotli_static): the wasm is
# about a quarter of its size in brotli (docs/performance.md, "start-up"). node runs em++ already.
find_program(FIELDSTAR_NODE NAMES node nodejs REQUIRED)
set(_fs_precompress "${PROJECT_SOURCE_DIR}/scripts/lib/precompress.cjs")
set(_fs_site_files "${_fs_site}/fieldstar.wasm" "${_fs_site}/fieldstar.js" "${_fs_site}/index.html"
                   "${_fs_site}/fieldstar-embed.js" "${_fs_site}/fieldstar-view.js" "${_fs_site}/embed-example.html"
                   ${_fs_guide_out})
add_custom_command(OUTPUT "${_fs_site}/.precompressed"
  COMMAND "${FIELDSTAR_NODE}" "${_fs_precompress}" ${_fs_site_files}
  COMMAND ${CMAKE_COMMAND} -E touch "${_fs_site}/.precompressed"
  DEPENDS fieldstar_web "${_fs_site}/index.html" "${_fs_site}/embed-example.html" "${_fs_site}/fieldstar-embed.js"
          "${_fs_site}/fieldstar-view.js" ${_fs_guide_out} ${_fs_figures_stamp} "${_fs_precompress}"
  COMMENT "web: pre-compressing the site (.br, .gz)")
# scripts/demo builds this target: the page and its pre-compressed copies, never one without the other.
add_custom_target(fieldstar_web_precompressed ALL DEPENDS "${_fs_site}/.precompressed")

# The npm package fieldstar-view (`scripts/demo --pack` builds this target, then runs `npm pack`
# in <build>/web/package/fieldstar-view): the element as the ES-module entry and as the classic
# script, index.d.ts, a README for npm readers, and the site files with their .br/.gz copies.
# The version is the CMake project version (package.json.in). Staged afresh each time.
set(_fs_pkg "${CMAKE_CURRENT_BINARY_DIR}/package/fieldstar-view")
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/package/package.json.in" "${_fs_gen}/package.json" @ONLY)
set(_fs_pkg_site_files "")
foreach(f index.html fieldstar.js fieldstar.wasm fieldstar-view.js fieldstar-embed.js)
  list(APPEND _fs_pkg_site_files "${_fs_site}/${f}")
  foreach(z br gz)
    list(APPEND _fs_pkg_site_files "${_fs_site}/${f}.${z}")
  endforeach()
endforeach()
add_custom_target(fieldstar_web_package
  COMMAND ${CMAKE_COMMAND} -E rm -rf "${_fs_pkg}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${_fs_pkg}"
  COMMAND ${CMAKE_COMMAND} -E copy ${_fs_pkg_site_files} "${_fs_gen}/package.json"
          "${CMAKE_CURRENT_SOURCE_DIR}/package/index.d.ts" "${CMAKE_CURRENT_SOURCE_DIR}/package/README.md" "${_fs_pkg}/"
  COMMENT "web: staging the npm package fieldstar-view in ${_fs_pkg}")
add_dependencies(fieldstar_web_package fieldstar_web_precompressed)
