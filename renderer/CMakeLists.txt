file(GLOB GLINT_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag)
glint_embed(OUT_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp FUNCTION embedded_shader FILES ${GLINT_SHADERS})

# The tessellation needs no GL and no image library: its own library, so its
# (many) tests start in milliseconds instead of loading OIIO's dependencies.
file(GLOB GLINT_SHAPES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shapes*.cpp)
add_library(glint_shapes STATIC ${GLINT_SHAPES_SOURCES})
target_link_libraries(glint_shapes PUBLIC glint_api)
target_compile_options(glint_shapes PRIVATE ${GLINT_WARNINGS})

file(GLOB GLINT_RENDERER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM GLINT_RENDERER_SOURCES ${GLINT_SHAPES_SOURCES})
add_library(glint_renderer STATIC ${GLINT_RENDERER_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
target_link_libraries(glint_renderer PUBLIC glint_api glint_shapes PRIVATE OpenGL::EGL OpenGL::OpenGL PkgConfig::OIIO PkgConfig::DEFLATE OpenSSL::Crypto Threads::Threads assimp::assimp)
target_compile_options(glint_renderer PRIVATE ${GLINT_WARNINGS})
