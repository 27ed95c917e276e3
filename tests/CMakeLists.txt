# tests/ mirrors the modules: core/, renderer/, cli/. One GoogleTest executable per module, every TEST a ctest case.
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

foldvr_add_test_suite(foldvr_core_tests core foldvr::core nlohmann_json::nlohmann_json)
foldvr_add_test_suite(foldvr_renderer_tests renderer foldvr::core foldvr::renderer PkgConfig::EPOXY)
if(FOLDVR_BUILD_EDITOR)
  foldvr_add_test_suite(foldvr_cli_tests cli foldvr::core nlohmann_json::nlohmann_json)
  add_dependencies(foldvr_cli_tests foldvr)
  target_compile_definitions(foldvr_cli_tests PRIVATE FOLDVR_EXECUTABLE="$<TARGET_FILE:foldvr>")
endif()
