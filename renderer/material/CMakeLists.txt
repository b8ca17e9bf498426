# renderer/material — see the header comments of the files in this folder for what the module owns.
# The GGX energy tables are generated at build time by table_gen/make_ggx_energy_tables (a host tool
# linked with md3r_core's GGX functions) and compiled into ggx_energy.cpp.
add_executable(make_ggx_energy_tables ${CMAKE_CURRENT_SOURCE_DIR}/table_gen/make_ggx_energy_tables.cpp)
target_link_libraries(make_ggx_energy_tables PRIVATE md3r_core)
set(_tables ${CMAKE_CURRENT_BINARY_DIR}/generated/ggx_energy_tables.inc)
add_custom_command(OUTPUT ${_tables}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND make_ggx_energy_tables ${_tables}
  DEPENDS make_ggx_energy_tables
  COMMENT "Integrating the GGX energy tables")
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
md3r_add_module(md3r_material SOURCES ${_sources} ${_tables} DEPS md3r_base md3r_core md3r_texture)
target_include_directories(md3r_material PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
