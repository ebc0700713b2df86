file(GLOB GLINT_PRESETS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/presets/*.json)
glint_embed(OUT_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_presets.cpp FUNCTION embedded_preset FILES ${GLINT_PRESETS})
# The bundled models (api/bundled_models.h): each file with its <name>.json.
file(GLOB GLINT_BUNDLED_MODELS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/presets/models/*.obj ${PROJECT_SOURCE_DIR}/presets/models/*.json)
glint_embed(OUT_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_models.cpp FUNCTION embedded_model FILES ${GLINT_BUNDLED_MODELS})

file(GLOB GLINT_API_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(glint_api STATIC ${GLINT_API_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/embedded_presets.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_models.cpp)
target_include_directories(glint_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glint_api PUBLIC nlohmann_json::nlohmann_json glm::glm)
target_compile_options(glint_api PRIVATE ${GLINT_WARNINGS})
