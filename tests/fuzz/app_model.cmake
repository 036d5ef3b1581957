# The page's parsers without SDL, ImGui or GL (web/app: the options of the URL, the command line and
# the JS API, permalinks, scenes and the plan()/load() requests), as an object library for the fuzz
# targets options, permalink and request: fieldstar_fuzz_app_model(NAME) makes NAME from them.
set(FIELDSTAR_APP_MODEL_DIR "${CMAKE_CURRENT_LIST_DIR}/../../web/app")
function(fieldstar_fuzz_app_model name)
  add_library(${name} OBJECT ${FIELDSTAR_APP_MODEL_DIR}/options.cpp ${FIELDSTAR_APP_MODEL_DIR}/permalink.cpp
              ${FIELDSTAR_APP_MODEL_DIR}/scene.cpp ${FIELDSTAR_APP_MODEL_DIR}/algorithms.cpp)
  target_include_directories(${name} PUBLIC ${FIELDSTAR_APP_MODEL_DIR})
  target_link_libraries(${name} PUBLIC fieldstar::core fieldstar::io fieldstar::assets nlohmann_json::nlohmann_json)
endfunction()
