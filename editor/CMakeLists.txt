# The foldvr executable: the editor (no subcommand) and the headless subcommands, over the same core API.
include(GNUInstallDirs)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB FOLDVR_EDITOR_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/gui/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/gui/tools/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/services/*.cpp)
add_executable(foldvr ${FOLDVR_EDITOR_SOURCES})
target_include_directories(foldvr PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(foldvr SYSTEM PRIVATE /usr/include/imgui/backends)
target_link_libraries(foldvr PRIVATE foldvr_warnings foldvr::core foldvr::renderer glfw PkgConfig::IMGUI PkgConfig::EPOXY
  ${CMAKE_DL_LIBS})
set_target_properties(foldvr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS foldvr RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
