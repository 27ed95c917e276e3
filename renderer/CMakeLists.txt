# foldvr::renderer: owns every GL object. OpenGL 4.5 core through libepoxy; headless via EGL (surfaceless).
file(GLOB FOLDVR_RENDERER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(foldvr_renderer STATIC ${FOLDVR_RENDERER_SOURCES})
add_library(foldvr::renderer ALIAS foldvr_renderer)
target_include_directories(foldvr_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(foldvr_renderer PUBLIC foldvr::core PRIVATE foldvr_warnings PkgConfig::EPOXY)
target_include_directories(foldvr_renderer PRIVATE ${PROJECT_SOURCE_DIR}/shaders)  # embedded_shaders.h (the runtime holds the text)
