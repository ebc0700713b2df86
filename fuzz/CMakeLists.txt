# Fuzz targets (README "Sanitizers and fuzzing"). Each target is one
# LLVMFuzzerTestOneInput. With GLINT_FUZZ (the asan and fuzz presets, clang)
# it links libFuzzer: fuzz_scene, fuzz_http. In every other build it links
# replay_main.cpp instead, and CTest replays the committed corpus (seeds and
# every finding) through it, so a fixed finding stays fixed under g++ too.
set(GLINT_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
if(GLINT_FUZZ)
  # Coverage feedback from the code the fuzzers reach (not the renderer's).
  target_compile_options(glint_api PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(glint_server PRIVATE -fsanitize=fuzzer-no-link)
endif()

# glint_fuzz(target source corpus_subdir libraries...)
function(glint_fuzz name source corpus_dir)
  if(GLINT_FUZZ)
    add_executable(${name} ${source})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set(replay_args -runs=0)  # libFuzzer: run each input once, then exit
  else()
    add_executable(${name} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    set(replay_args)
  endif()
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE ${GLINT_WARNINGS})
  if(BUILD_TESTING)
    add_test(NAME ${name}_corpus COMMAND ${name} ${replay_args} ${GLINT_FUZZ_CORPUS}/${corpus_dir})
    set_tests_properties(${name}_corpus PROPERTIES TIMEOUT 300)
  endif()
endfunction()

glint_fuzz(fuzz_scene scene_fuzz.cpp scene glint_api)

# The dictionary, generated from the scene's JSON Schema and checked.
add_executable(fuzz_make_dict make_dict.cpp)
target_link_libraries(fuzz_make_dict PRIVATE glint_api)
target_compile_options(fuzz_make_dict PRIVATE ${GLINT_WARNINGS})
if(BUILD_TESTING)
  add_test(NAME fuzz_dict_current
           COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:fuzz_make_dict>
                   -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/scene.dict -P ${CMAKE_CURRENT_SOURCE_DIR}/check_dict.cmake)
endif()

glint_fuzz(fuzz_http http_fuzz.cpp http glint_server)
target_compile_definitions(fuzz_http PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
