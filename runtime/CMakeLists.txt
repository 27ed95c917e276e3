# foldvr::runtime: what a VR application needs to play a redirection package (docs/integration.md): the Bezier map,
# the detail-preserving vertex program and its feature buffer, tracking, the faces drawn around the user, the
# package reader and the C API. Only the standard library and GLM (and the embedded GLSL text): no OpenMesh,
# CGAL, OpenCV, ImGui or GL. The editor's core library builds on it, so both run the same code.
file(GLOB FOLDVR_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(foldvr_runtime STATIC ${FOLDVR_RUNTIME_SOURCES})
add_library(foldvr::runtime ALIAS foldvr_runtime)
target_include_directories(foldvr_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(foldvr_runtime PUBLIC glm::glm PRIVATE $<BUILD_INTERFACE:foldvr_warnings> foldvr_shaders)
target_compile_definitions(foldvr_runtime PUBLIC GLM_FORCE_XYZW_ONLY _USE_MATH_DEFINES)
# Position independent, so that an engine plugin (a shared library) can link it.
set_target_properties(foldvr_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(foldvr_shaders PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Installed as a CMake package (find_package(FoldVRRuntime), target foldvr::runtime): the static library with the
# embedded GLSL it links, the C and C++ headers, and the C example (docs/integration.md "Building against it").
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set_target_properties(foldvr_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(foldvr_shaders PROPERTIES EXPORT_NAME shaders)
install(TARGETS foldvr_runtime foldvr_shaders EXPORT FoldVRRuntimeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES examples/minimal_player.c DESTINATION ${CMAKE_INSTALL_DATADIR}/foldvr/examples)
set(FOLDVR_RUNTIME_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/FoldVRRuntime)
install(EXPORT FoldVRRuntimeTargets NAMESPACE foldvr:: DESTINATION ${FOLDVR_RUNTIME_CMAKE_DIR})
configure_package_config_file(FoldVRRuntimeConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/FoldVRRuntimeConfig.cmake
                              INSTALL_DESTINATION ${FOLDVR_RUNTIME_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/FoldVRRuntimeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/FoldVRRuntimeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/FoldVRRuntimeConfigVersion.cmake
        DESTINATION ${FOLDVR_RUNTIME_CMAKE_DIR})
