# An engine's build against an installed FoldVR runtime (tests/install/check_install.cmake configures it against
# the prefix it installed to): find the package, build the C example, nothing from the source tree.
cmake_minimum_required(VERSION 3.25)
project(FoldVRInstallCheck LANGUAGES C CXX)
find_package(FoldVRRuntime 0.1 REQUIRED CONFIG)
add_executable(player ${FOLDVR_EXAMPLE})
target_link_libraries(player PRIVATE foldvr::runtime)
set_target_properties(player PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
# The same example on the shared library, the C API only.
add_executable(player_shared ${FOLDVR_EXAMPLE})
target_link_libraries(player_shared PRIVATE foldvr::runtime_shared m)  # the example calls libm itself
set_target_properties(player_shared PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
