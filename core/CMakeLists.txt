# foldvr::core: the scene, navigation mesh, project and every algorithm of the pipeline. No GL, GLFW or ImGui.
# Sources are globbed so that each algorithm can live in its own file; CONFIGURE_DEPENDS re-globs on build.
file(GLOB_RECURSE FOLDVR_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(foldvr_core STATIC ${FOLDVR_CORE_SOURCES})
add_library(foldvr::core ALIAS foldvr_core)
target_include_directories(foldvr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Private headers live beside their sources; a domain that needs another's names its folder ("navmesh/skeleton.h").
target_include_directories(foldvr_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Heavy dependencies (CGAL, OpenCV, tinygltf, OpenMesh internals) stay PRIVATE: they are included only by the few
# .cpp files that need them, never by public headers, so they do not slow every translation unit down.
target_link_libraries(foldvr_core
  PUBLIC foldvr::runtime glm::glm Threads::Threads
  PRIVATE foldvr_warnings Eigen3::Eigen nlohmann_json::nlohmann_json CGAL::CGAL OpenMeshCore TinyGLTF::TinyGLTF embree
          ${OpenCV_LIBS})
target_include_directories(foldvr_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(foldvr_core PUBLIC GLM_FORCE_XYZW_ONLY _USE_MATH_DEFINES)
