# tests/bench — bench_bvh: per-frame BVH commit time and incoherent-ray throughput through
# md3r::Accel for refit vs rebuild vs motion blur (results: docs/decisions/bvh-update.md).
add_executable(bench_bvh bench_bvh.cpp bench_character.cpp)
target_link_libraries(bench_bvh PRIVATE md3r_accel TBB::tbb)

# bench_render: pose + commit + render per frame on a real OpenArena character (needs the data).
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE md3r_cli)

# bench_denoise: RMSE against a reference, cost and flicker of the denoiser (docs/decisions/denoiser.md).
add_executable(bench_denoise bench_denoise.cpp)
target_link_libraries(bench_denoise PRIVATE md3r_denoise md3r_output)

# bench_limit: replays an MD3R_RECORD_RAYS recording on bare Embree (1/4/8/16-wide, 1M streams),
# one thread, against md3render's own ray rate (tests/bench/bench_limit.sh, docs/performance.md).
add_executable(bench_limit bench_limit.cpp)
target_link_libraries(bench_limit PRIVATE md3r_accel)

# bench_flicker: frame-to-frame flicker on the static ground of a moving shot, from two seeds'
# renders of the sequence (tests/bench/bench_flicker.sh, docs/denoiser.md).
add_executable(bench_flicker bench_flicker.cpp)
target_link_libraries(bench_flicker PRIVATE md3r_farm md3r_output)
