cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # Debian ships no CMake config
find_package(nlohmann_json 3.2 REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)      # its CMake config is broken on Debian 12
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # libcrypto: SHA-256 (renderer/sha256.h)
find_package(assimp CONFIG REQUIRED)  # model files (renderer/model_import.h): libassimp-dev 5.2

# Warnings on the project's own targets; errors only where a developer or CI
# asks (the dev preset, ./setup.sh test): a packager's build with another
# compiler or optimizer never fails on a new warning.
option(GLINT_WERROR "Treat warnings as errors on glint's own targets" OFF)
set(GLINT_WARNINGS -Wall -Wextra)
if(GLINT_WERROR)
  list(APPEND GLINT_WARNINGS -Werror)
endif()

include(cmake/sanitizers.cmake)  # GLINT_SANITIZERS, GLINT_FUZZ

include(cmake/embed.cmake)

add_subdirectory(api)
add_subdirectory(renderer)
add_subdirectory(server)

# Benchmarks (docs/PERFORMANCE.md), where Google Benchmark is installed
# (Debian libbenchmark-dev).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
else()
  message(STATUS "Google Benchmark not found: bench/ not built")
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
  add_subdirectory(tests/deploy)
  if(GLINT_SANITIZERS)
    # The sanitizer run's share of the renderer (setup.sh's asan stage): its
    # edges, extremes and fuzz, two files rather than renderer_tests' two
    # dozen (GL conformance and goldens run once, in the dev build). Not
    # registered with CTest: renderer_tests has the same cases.
    find_package(GTest REQUIRED)  # tests/' targets are that folder's
    add_executable(renderer_edge_tests tests/renderer/extremes_test.cpp tests/renderer/render_fuzz_test.cpp)
    target_link_libraries(renderer_edge_tests PRIVATE glint_renderer OpenGL::EGL OpenGL::OpenGL PkgConfig::OIIO
                                                      GTest::gtest_main)
    target_compile_options(renderer_edge_tests PRIVATE ${GLINT_WARNINGS})
    target_compile_definitions(renderer_edge_tests PRIVATE
      GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLINT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  endif()
endif()

# libFuzzer targets (GLINT_FUZZ, clang) or, in other test builds, their
# corpus replayed as regression tests.
if(GLINT_FUZZ OR BUILD_TESTING)
  add_subdirectory(fuzz)
endif()

# The speed-accuracy sweep (README "The measured trade"): no extra dependency.
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/sweep/CMakeLists.txt)
  add_subdirectory(bench/sweep)
endif()
