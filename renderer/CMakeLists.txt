file(GLOB GLINT_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag)
glint_embed(OUT_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp FUNCTION embedded_shader FILES ${GLINT_SHADERS})

file(GLOB GLINT_RENDERER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(glint_renderer STATIC ${GLINT_RENDERER_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
target_link_libraries(glint_renderer PUBLIC glint_api PRIVATE OpenGL::EGL OpenGL::OpenGL PkgConfig::OIIO PkgConfig::DEFLATE Threads::Threads)
target_compile_options(glint_renderer PRIVATE ${GLINT_WARNINGS})
