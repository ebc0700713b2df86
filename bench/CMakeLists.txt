# Benchmarks (docs/PERFORMANCE.md): Google Benchmark (Debian libbenchmark-dev).
# glint_bench: specialized vs uber programs, glint vs Mesa's legacy
# fixed-function pipeline, render / readback / encode by size.
# glint_first_request: one cold process's first request, with and without
# Renderer::warm_up(). http_bench.py drives `glint serve`.
add_executable(glint_bench render_bench.cpp bench_scenes.cpp
  ${PROJECT_SOURCE_DIR}/tests/renderer/legacy_gl.cpp)  # the conformance test's reference, reused
target_include_directories(glint_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(glint_bench PRIVATE glint_renderer benchmark::benchmark OpenGL::EGL OpenGL::OpenGL)
target_compile_options(glint_bench PRIVATE ${GLINT_WARNINGS})
target_compile_definitions(glint_bench PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(glint_first_request first_request.cpp)
target_link_libraries(glint_first_request PRIVATE glint_renderer)
target_compile_options(glint_first_request PRIVATE ${GLINT_WARNINGS})

# glint_encode_bench: PNG encoders and levels, side by side (docs/PERFORMANCE.md).
add_executable(glint_encode_bench encode_bench.cpp)
target_link_libraries(glint_encode_bench PRIVATE glint_renderer benchmark::benchmark)
target_compile_options(glint_encode_bench PRIVATE ${GLINT_WARNINGS})

# glint_parse_bench: parse + validation cost per KiB of hostile bodies (docs/RELIABILITY.md).
add_executable(glint_parse_bench parse_bench.cpp)
target_include_directories(glint_parse_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(glint_parse_bench PRIVATE glint_api benchmark::benchmark)
target_compile_options(glint_parse_bench PRIVATE ${GLINT_WARNINGS})
