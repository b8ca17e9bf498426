# tests/fuzz/replay.cmake — ctest replays of the committed fuzz inputs, in every build (GCC Release,
# the sanitizer build too): one driver per fuzzer, tests/fuzz/replay_main.cpp linked with that
# fuzzer's unchanged tests/fuzz/fuzz_<name>.cpp (no libFuzzer), run over tests/fuzz/corpus/<name>/
# (seeds and every input that ever crashed, hung or exhausted memory) and tests/fuzz/seeds/<name>/.
# Also builds make_fuzz_seeds (the unit-test fixtures as seeds; scripts/fuzz.sh runs it).
set(_fz ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
set(_replay_lib_md3 md3r_md3)
set(_replay_lib_animation_cfg md3r_q3)
set(_replay_lib_skin md3r_q3)
set(_replay_lib_shader md3r_q3)
set(_replay_lib_scene md3r_scene)
set(_replay_lib_pk3 md3r_vfs)
set(_replay_lib_image md3r_image)
set(_replay_lib_gltf md3r_gltf)
set(_replay_lib_frame_spec md3r_farm)
foreach(f md3 animation_cfg skin shader scene pk3 image gltf frame_spec)
  add_executable(fuzz_replay_${f} ${_fz}/replay_main.cpp ${_fz}/replay_alloc_guard.cpp ${_fz}/fuzz_${f}.cpp)
  target_include_directories(fuzz_replay_${f} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_replay_${f} PRIVATE ${_replay_lib_${f}})
  set(_dirs ${_fz}/corpus/${f})
  if(EXISTS ${_fz}/seeds/${f})
    list(APPEND _dirs ${_fz}/seeds/${f})
  endif()
  add_test(NAME fuzz.replay.${f} COMMAND fuzz_replay_${f} --max-seconds 10 --max-rss-mb 2048 --max-alloc-mb 256 ${_dirs})
  set_tests_properties(fuzz.replay.${f} PROPERTIES LABELS "fuzz;replay" TIMEOUT 300)
endforeach()
# As in scripts/fuzz.sh: OIIO 2.4 keeps an error string per failed ImageInput that LSan reports at exit.
set_tests_properties(fuzz.replay.image PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")

add_executable(make_fuzz_seeds ${_fz}/make_fuzz_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE md3r_test_support)
