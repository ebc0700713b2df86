# Sanitizer and fuzzing builds (CMakePresets.json: asan, fuzz).
#
# GLINT_SANITIZERS: a -fsanitize= list (e.g. "address,undefined") applied to
#   every target, tests included, so a report points into glint's own code.
#   UBSan does not recover: the first report fails the process (and its test).
# GLINT_FUZZ: build the libFuzzer targets in fuzz/ (clang only). The code they
#   reach, glint_api and glint_server, gets libFuzzer's coverage
#   instrumentation (fuzz/CMakeLists.txt); the renderer and the tests do not,
#   so the asan test run is not slowed by it.
set(GLINT_SANITIZERS "" CACHE STRING "-fsanitize= list for every target, e.g. address,undefined")
option(GLINT_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)

if(GLINT_SANITIZERS)
  add_compile_options(-fsanitize=${GLINT_SANITIZERS} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${GLINT_SANITIZERS})
  if(GLINT_SANITIZERS MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

if(GLINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLINT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ (Debian: clang, libclang-rt-14-dev)")
  endif()
endif()
