# glint_sweep (issue 5, item 3): the speed-accuracy sweep behind the README's
# "The measured trade". Writes docs/sweep/*.csv; bench/sweep/pareto.gp plots them.
add_executable(glint_sweep glint_sweep.cpp)
target_include_directories(glint_sweep PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(glint_sweep PRIVATE glint_renderer)
target_compile_options(glint_sweep PRIVATE ${GLINT_WARNINGS})
