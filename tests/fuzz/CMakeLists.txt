# tests/fuzz — libFuzzer entry points, one per parser (built only with -DMD3R_FUZZ=ON and clang).
# Configure with -DMD3R_SANITIZE=ON -DMD3R_FUZZ=ON (scripts/fuzz.sh does): the top level then builds
# every module with ASan+UBSan; here the loader modules (the only ones the fuzzers link) also get
# -fsanitize=fuzzer-no-link so libFuzzer sees their coverage, and each fuzzer links
# -fsanitize=fuzzer,address,undefined. The unit tests in the same build dir link the same modules
# (the sanitizer runtime supplies no-op coverage hooks), so scripts/sanitize.sh builds them once.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MD3R_FUZZ=ON needs clang (configure with CC=clang CXX=clang++)")
endif()
if(NOT MD3R_SANITIZE)
  message(WARNING "MD3R_FUZZ=ON without MD3R_SANITIZE=ON: modules are built without ASan/UBSan")
endif()

get_property(_mods GLOBAL PROPERTY MD3R_MODULES)
foreach(m ${_mods})
  get_target_property(_type ${m} TYPE)
  get_target_property(_dir ${m} SOURCE_DIR)
  string(FIND "${_dir}/" "${PROJECT_SOURCE_DIR}/loaders/" _pos)
  if(_type STREQUAL "STATIC_LIBRARY" AND _pos EQUAL 0)
    target_compile_options(${m} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endforeach()
# The one parser outside loaders/: the --frames grammar (renderer/farm/frame_range.cpp).
target_compile_options(md3r_farm PRIVATE -fsanitize=fuzzer-no-link)

# fuzzer name -> the module it exercises
set(_lib_md3 md3r_md3)
set(_lib_animation_cfg md3r_q3)
set(_lib_skin md3r_q3)
set(_lib_shader md3r_q3)
set(_lib_scene md3r_scene)
set(_lib_pk3 md3r_vfs)
set(_lib_image md3r_image)
set(_lib_gltf md3r_gltf)
set(_lib_frame_spec md3r_farm)
set(_fuzzers md3 animation_cfg skin shader scene pk3 image gltf frame_spec)
add_custom_target(md3r_fuzzers)
foreach(f ${_fuzzers})
  add_executable(fuzz_${f} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${f}.cpp)
  target_include_directories(fuzz_${f} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${f} PRIVATE ${_lib_${f}})
  target_compile_options(fuzz_${f} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -g)
  target_link_options(fuzz_${f} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(md3r_fuzzers fuzz_${f})
endforeach()

# make_fuzz_seeds (the unit-test fixtures as seeds) is defined in replay.cmake, for every build.
add_dependencies(md3r_fuzzers make_fuzz_seeds)
