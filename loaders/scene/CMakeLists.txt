# loaders/scene — TOML scene file (toml++) -> SceneDesc records with source locations.
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
md3r_add_module(md3r_scene SOURCES ${_sources} DEPS md3r_base tomlplusplus::tomlplusplus)
