file(GLOB _cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM _cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
md3r_add_module(md3r_cli SOURCES ${_cli_sources} DEPS md3r_base md3r_vfs md3r_q3 md3r_image md3r_gltf md3r_core md3r_output md3r_scene md3r_farm md3r_denoise md3r_shot CLI11::CLI11)
add_executable(md3render main.cpp)
target_link_libraries(md3render PRIVATE md3r_cli)

# CLI11 is header-only and every command file includes it: compile it once.
target_precompile_headers(md3r_cli PRIVATE <CLI/CLI.hpp>)
