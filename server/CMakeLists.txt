# glint_server: the HTTP service and CLI as a library (so tests can link it);
# glint: the executable, main.cpp only.
file(GLOB GLINT_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM GLINT_SERVER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(glint_server STATIC ${GLINT_SERVER_SOURCES})
target_link_libraries(glint_server PUBLIC glint_renderer PkgConfig::HTTPLIB Threads::Threads)
target_compile_options(glint_server PRIVATE ${GLINT_WARNINGS})
# server/version.h: the one version, project(glint VERSION ...).
target_compile_definitions(glint_server PUBLIC GLINT_VERSION="${PROJECT_VERSION}")

add_executable(glint ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(glint PRIVATE glint_server)
target_compile_options(glint PRIVATE ${GLINT_WARNINGS})
