# glint_server: the HTTP service and CLI as a library (so tests can link it);
# glint: the executable, main.cpp only.
file(GLOB GLINT_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM GLINT_SERVER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli_render.cpp)
add_library(glint_server STATIC ${GLINT_SERVER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/cli_render.cpp)
target_link_libraries(glint_server PUBLIC glint_renderer PkgConfig::HTTPLIB Threads::Threads)
target_compile_options(glint_server PRIVATE ${GLINT_WARNINGS})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(glint ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  target_link_libraries(glint PRIVATE glint_server)
  target_compile_options(glint PRIVATE ${GLINT_WARNINGS})
endif()
