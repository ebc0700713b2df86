# Embeds text files (GLSL, preset scenes) into the binary as raw string
# literals, at build time, so that editing one rebuilds it (like Filament's
# shaders/CMakeLists.txt).
#
# glint_embed(OUT_CPP file.cpp FUNCTION embedded_shader FILES a.vert b.frag)
# generates a .cpp defining
#   std::string_view glint::embedded_shader(std::string_view name);  // throws std::out_of_range
#   std::vector<std::string_view> glint::embedded_shader_names();
function(glint_embed)
  cmake_parse_arguments(ARG "" "OUT_CPP;FUNCTION" "FILES" ${ARGN})
  add_custom_command(
    OUTPUT ${ARG_OUT_CPP}
    COMMAND ${CMAKE_COMMAND} -DOUT=${ARG_OUT_CPP} -DFUNCTION=${ARG_FUNCTION} "-DFILES=${ARG_FILES}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_run.cmake
    DEPENDS ${ARG_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_run.cmake
    COMMENT "Embedding ${ARG_FUNCTION} files"
    VERBATIM)
endfunction()
