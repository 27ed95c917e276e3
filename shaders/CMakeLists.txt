# Embeds every shaders/*.{vert,frag,glsl,comp} into the binary as text (Tracy's embed step): the generated source
# depends on each file, so editing a shader rebuilds just this library.
file(GLOB FOLDVR_SHADER_FILES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
set(FOLDVR_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${FOLDVR_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${FOLDVR_EMBEDDED_SHADERS} -DSHADER_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${FOLDVR_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders")
add_library(foldvr_shaders STATIC ${FOLDVR_EMBEDDED_SHADERS})
add_library(foldvr::shaders ALIAS foldvr_shaders)
target_include_directories(foldvr_shaders PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
