find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per folder; tests/ mirrors the code.
# Test files that get an executable of their own (see below), not their folder's.
set(GLINT_OWN_EXECUTABLE ${CMAKE_CURRENT_SOURCE_DIR}/renderer/shapes_test.cpp)

function(glint_test_executable name sources)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${GLINT_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLINT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

function(glint_test_folder name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  list(REMOVE_ITEM sources ${GLINT_OWN_EXECUTABLE})
  if(NOT sources)
    return()
  endif()
  glint_test_executable(${name} "${sources}" ${ARGN})
endfunction()

glint_test_folder(api_tests api glint_api)
# Tessellation: ~1,800 parameterized cases, each a CTest process; no GL.
glint_test_executable(shapes_tests ${CMAKE_CURRENT_SOURCE_DIR}/renderer/shapes_test.cpp glint_shapes)
glint_test_folder(renderer_tests renderer glint_renderer OpenGL::EGL OpenGL::OpenGL PkgConfig::OIIO)
glint_test_folder(server_tests server glint_server PkgConfig::HTTPLIB)

# tests/renderer/shapes_reference_test.cpp: tessellate() checked against the
# real freeglut and GLU (Debian: libglut-dev / freeglut3-dev, libglu1-mesa-dev).
# Without them its one test is reported skipped.
find_library(GLINT_GLUT_LIBRARY glut)
find_library(GLINT_GLU_LIBRARY GLU)
find_path(GLINT_GLUT_INCLUDE GL/freeglut.h)
if(TARGET renderer_tests AND GLINT_GLUT_LIBRARY AND GLINT_GLU_LIBRARY AND GLINT_GLUT_INCLUDE)
  target_link_libraries(renderer_tests PRIVATE ${GLINT_GLUT_LIBRARY} ${GLINT_GLU_LIBRARY})
  target_compile_definitions(renderer_tests PRIVATE GLINT_HAVE_GLUT_GLU=1)
else()
  message(STATUS "freeglut or GLU not found: shapes_reference_test is skipped")
endif()
