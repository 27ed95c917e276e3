# tests/ mirrors the modules: runtime/, core/, renderer/, cli/. One GoogleTest executable per module, every TEST a ctest case.
find_package(GTest REQUIRED)
include(GoogleTest)

set(FOLDVR_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(FOLDVR_SOURCE_DIR "${PROJECT_SOURCE_DIR}")

function(foldvr_add_test_suite name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE foldvr_warnings GTest::gtest GTest::gtest_main ${ARGN})
  target_compile_definitions(${name} PRIVATE
    FOLDVR_TEST_DATA_DIR="${FOLDVR_TEST_DATA_DIR}" FOLDVR_SOURCE_DIR="${FOLDVR_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# The runtime's suite links the runtime alone: it shows the library needs nothing else.
foldvr_add_test_suite(foldvr_runtime_tests runtime foldvr::runtime)
# docs/integration.md's C example, linked against the runtime alone (the CLI tests run it on an exported package
# and check that no OpenMesh, CGAL, OpenCV or ImGui symbol got in).
add_executable(foldvr_minimal_player ${PROJECT_SOURCE_DIR}/runtime/examples/minimal_player.c)
target_link_libraries(foldvr_minimal_player PRIVATE foldvr::runtime)
set_target_properties(foldvr_minimal_player PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(foldvr_minimal_player PRIVATE -Wall -Wextra $<$<BOOL:${FOLDVR_WERROR}>:-Werror>)
foldvr_add_test_suite(foldvr_core_tests core foldvr::core nlohmann_json::nlohmann_json)
foldvr_add_test_suite(foldvr_renderer_tests renderer foldvr::core foldvr::renderer PkgConfig::EPOXY)
if(FOLDVR_BUILD_EDITOR)
  foldvr_add_test_suite(foldvr_cli_tests cli foldvr::core nlohmann_json::nlohmann_json)
  add_dependencies(foldvr_cli_tests foldvr)
  add_dependencies(foldvr_cli_tests foldvr_minimal_player)
  target_compile_definitions(foldvr_cli_tests PRIVATE FOLDVR_EXECUTABLE="$<TARGET_FILE:foldvr>"
    FOLDVR_MINIMAL_PLAYER="$<TARGET_FILE:foldvr_minimal_player>")
  # The install rules, as an engine meets them: install into a fresh prefix (the foldvr executable included), build
  # and run the C example against it.
  add_test(NAME Install.TheRuntimeInstallsAsAPackageAnEngineBuildsAgainst
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
  set_tests_properties(Install.TheRuntimeInstallsAsAPackageAnEngineBuildsAgainst PROPERTIES TIMEOUT 300)
endif()

add_subdirectory(fuzz)
