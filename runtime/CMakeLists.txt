# foldvr::runtime: what a VR application needs to play a redirection package (docs/integration.md): the Bezier map,
# the detail-preserving vertex program and its feature buffer, tracking, the faces drawn around the user, the
# package reader and the C API. Only the standard library and GLM (and the embedded GLSL text): no OpenMesh,
# CGAL, OpenCV, ImGui or GL. The editor's core library builds on it, so both run the same code.
file(GLOB FOLDVR_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(foldvr_runtime STATIC ${FOLDVR_RUNTIME_SOURCES})
add_library(foldvr::runtime ALIAS foldvr_runtime)
target_include_directories(foldvr_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(foldvr_runtime PUBLIC glm::glm PRIVATE foldvr_warnings foldvr_shaders)
target_compile_definitions(foldvr_runtime PUBLIC GLM_FORCE_XYZW_ONLY _USE_MATH_DEFINES)
# Position independent, so that an engine plugin (a shared library) can link it.
set_target_properties(foldvr_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(foldvr_shaders PROPERTIES POSITION_INDEPENDENT_CODE ON)
