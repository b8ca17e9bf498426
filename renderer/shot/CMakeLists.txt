# renderer/shot — see the header comments of the files in this folder for what the module owns.
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
md3r_add_module(md3r_shot SOURCES ${_sources} DEPS md3r_base md3r_vfs md3r_q3 md3r_anim md3r_image md3r_gltf md3r_core md3r_integrator md3r_light md3r_texture md3r_camera md3r_scene md3r_denoise)
