# The GLSL of FoldVR. The runtime library embeds every shaders/*.{vert,frag,glsl,comp} as text (runtime/CMakeLists.txt,
# embed_shaders.cmake) and the renderer reads them from it (embeddedShader), so a shader lives in one place. The
# files engines include in their own programs are also installed as text (docs/integration.md).
include(GNUInstallDirs)
file(GLOB FOLDVR_SHADER_FILES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
set(FOLDVR_SHADER_FILES ${FOLDVR_SHADER_FILES} PARENT_SCOPE)
install(FILES ${FOLDVR_SHADER_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/foldvr/shaders)
