# foldvr::runtime: what a VR application needs to play a redirection package (docs/integration.md): the Bezier map,
# the detail-preserving vertex program and its feature buffer, tracking, the faces drawn around the user, the
# package reader, the C API and the GLSL it hands out (embedded here, from shaders/). Only the standard library and
# GLM: no OpenMesh, CGAL, OpenCV, ImGui or GL. The editor's core library builds on it, so both run the same code.
file(GLOB FOLDVR_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# Embeds the GLSL as text: the generated source depends on each shader file, so editing one rebuilds just it.
set(FOLDVR_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
set(FOLDVR_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${FOLDVR_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${FOLDVR_EMBEDDED_SHADERS} -DSHADER_DIR=${FOLDVR_SHADER_DIR}
          -P ${FOLDVR_SHADER_DIR}/embed_shaders.cmake
  DEPENDS ${FOLDVR_SHADER_FILES} ${FOLDVR_SHADER_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders")

# Compiled once, position independent, into both libraries below.
add_library(foldvr_runtime_objects OBJECT ${FOLDVR_RUNTIME_SOURCES} ${FOLDVR_EMBEDDED_SHADERS})
set_target_properties(foldvr_runtime_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(foldvr_runtime_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${FOLDVR_SHADER_DIR})
target_link_libraries(foldvr_runtime_objects PUBLIC glm::glm PRIVATE foldvr_warnings)
target_compile_definitions(foldvr_runtime_objects PUBLIC GLM_FORCE_XYZW_ONLY _USE_MATH_DEFINES)

# The static library: C and C++ (foldvr/*.h), for the editor, the tests and engines that link statically.
add_library(foldvr_runtime STATIC $<TARGET_OBJECTS:foldvr_runtime_objects>)
add_library(foldvr::runtime ALIAS foldvr_runtime)
target_include_directories(foldvr_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(foldvr_runtime PUBLIC glm::glm)
target_compile_definitions(foldvr_runtime PUBLIC GLM_FORCE_XYZW_ONLY _USE_MATH_DEFINES)

# The shared library: the C API only (foldvr_runtime.h). A version script keeps every other symbol local, so the
# C++ inside (and the libstdc++ templates it instantiates) can change without breaking an engine's binary; the
# SONAME changes with the major version.
add_library(foldvr_runtime_shared SHARED $<TARGET_OBJECTS:foldvr_runtime_objects>)
add_library(foldvr::runtime_shared ALIAS foldvr_runtime_shared)
set_target_properties(foldvr_runtime_shared PROPERTIES OUTPUT_NAME foldvr_runtime VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR} LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/c_api.map)
target_link_options(foldvr_runtime_shared PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/c_api.map -Wl,--no-undefined)
target_include_directories(foldvr_runtime_shared INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(foldvr_runtime_shared PRIVATE m)

# Installed as a CMake package (find_package(FoldVRRuntime): foldvr::runtime, static, and foldvr::runtime_shared,
# the C API) and as a pkg-config module (foldvr-runtime), with the headers, the C example and the GLSL
# (docs/integration.md "Building against it").
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set_target_properties(foldvr_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(foldvr_runtime_shared PROPERTIES EXPORT_NAME runtime_shared)
install(TARGETS foldvr_runtime foldvr_runtime_shared EXPORT FoldVRRuntimeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES examples/minimal_player.c DESTINATION ${CMAKE_INSTALL_DATADIR}/foldvr/examples)
set(FOLDVR_RUNTIME_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/FoldVRRuntime)
install(EXPORT FoldVRRuntimeTargets NAMESPACE foldvr:: DESTINATION ${FOLDVR_RUNTIME_CMAKE_DIR})
configure_package_config_file(FoldVRRuntimeConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/FoldVRRuntimeConfig.cmake
                              INSTALL_DESTINATION ${FOLDVR_RUNTIME_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/FoldVRRuntimeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/FoldVRRuntimeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/FoldVRRuntimeConfigVersion.cmake
        DESTINATION ${FOLDVR_RUNTIME_CMAKE_DIR})
# The prefix is found from the .pc file's own place, so the installed tree can move (cmake --install --prefix).
configure_file(foldvr-runtime.pc.in ${CMAKE_CURRENT_BINARY_DIR}/foldvr-runtime.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/foldvr-runtime.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
