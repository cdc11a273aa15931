# lucent_embed_files(OUT_VAR OUTPUT_CPP BASE_DIR FILES...)
# Generates a C++ source that holds each file's bytes under its path relative to BASE_DIR, so the lucent
# executable needs no files beside it (shaders, the built-in default scene). Regenerated when a file changes.
function(lucent_embed_files out_var output base_dir)
  set(list_file ${output}.files)
  file(WRITE ${list_file}.tmp "${ARGN}")
  file(COPY_FILE ${list_file}.tmp ${list_file} ONLY_IF_DIFFERENT)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} -DBASE_DIR=${base_dir} -DLIST_FILE=${list_file}
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFilesScript.cmake
    DEPENDS ${ARGN} ${list_file} ${PROJECT_SOURCE_DIR}/cmake/EmbedFilesScript.cmake
    COMMENT "Embedding shaders and the default scene"
    VERBATIM)
  set(${out_var} ${output} PARENT_SCOPE)
endfunction()
