# glint_sweep (issue 5, item 3): the speed-accuracy sweep behind
# docs/ACCURACY.md's "The measured trade". Writes docs/sweep/*.csv; bench/sweep/pareto.gp plots them.
# It starts build/server/glint for the end-to-end HTTP times, with the tests'
# ServerProcess (reused, as glint_bench reuses the conformance test's legacy GL).
add_executable(glint_sweep glint_sweep.cpp ${PROJECT_SOURCE_DIR}/tests/server/server_process.cpp)
target_include_directories(glint_sweep PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(glint_sweep PRIVATE glint_renderer PkgConfig::HTTPLIB)
target_compile_options(glint_sweep PRIVATE ${GLINT_WARNINGS})
target_compile_definitions(glint_sweep PRIVATE GLINT_BINARY_DIR="${PROJECT_BINARY_DIR}")
if(TARGET glint)
  add_dependencies(glint_sweep glint)
endif()

# The tool itself, end to end, in `./setup.sh test`: one run per setting of one
# scene (84 settings, ~5 s). It fails if any setting fails to render or
# validate, or if the server's PNG is not byte for byte the in-process one.
if(BUILD_TESTING)
  add_test(NAME glint_sweep_smoke
           COMMAND glint_sweep --runs 1 --passes 1 --scene spotlight --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  set_tests_properties(glint_sweep_smoke PROPERTIES TIMEOUT 300)
endif()
