cmake_minimum_required(VERSION 3.25)
project(FoldVR VERSION 0.1.0 LANGUAGES C CXX)

# FoldVR: feature-guided path redirection authoring tool. See docs/architecture.md.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FOLDVR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FOLDVR_BUILD_EDITOR "Build the foldvr executable (editor + subcommands)" ON)
option(FOLDVR_WERROR "Treat warnings in FoldVR's own code as errors" OFF)
option(FOLDVR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FOLDVR_SANITIZE)
  # Whole program, so that containers crossing library boundaries are instrumented alike.
  # No recovery: the first finding fails the run (CI), with a stack trace.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

option(FOLDVR_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; docs/robustness.md)" OFF)
if(FOLDVR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FOLDVR_FUZZ needs clang (CC=clang CXX=clang++): libFuzzer is part of clang")
  endif()
  # Coverage instrumentation everywhere, libFuzzer's main only in the fuzz_* targets.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Warnings apply to our targets only (not to third-party headers, which are SYSTEM includes).
add_library(foldvr_warnings INTERFACE)
target_compile_options(foldvr_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter
  $<$<BOOL:${FOLDVR_WERROR}>:-Werror>)

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs quality ximgproc)
find_package(CGAL REQUIRED)
# CONFIG: CGAL ships a FindOpenMesh module that would shadow OpenMesh's own package file.
find_package(OpenMesh CONFIG REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(embree 3 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

add_subdirectory(shaders)
add_subdirectory(runtime)
add_subdirectory(core)
add_subdirectory(renderer)
if(FOLDVR_BUILD_EDITOR)
  add_subdirectory(editor)
endif()
if(FOLDVR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
