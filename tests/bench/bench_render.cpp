// tests/bench/bench_render.cpp — end-to-end frame cost on a real animated OpenArena character:
// per frame pose + vertex write, BVH commit (refit vs rebuild, K = 1 and 3), and path tracing
// (ms/frame, Mrays/s). Prints one table; report ratios from one run (the machine is shared).
//   bench_render [--frames N] [--res WxH] [--spp N] [--threads N]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "renderer/cli/asset_options.h"
#include "renderer/shot/player_rig.h"
#include "renderer/shot/shot_state.h"
#include "renderer/integrator/render_frame.h"
#include "renderer/light/environment.h"
#include "renderer/light/sun.h"

using namespace md3r;
using Clock = std::chrono::steady_clock;

static double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

int main(int argc, char** argv) {
    int frames = 12, w = 320, h = 240, spp = 4, threads = 0;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--res")) std::sscanf(argv[i + 1], "%dx%d", &w, &h);
        else if (!std::strcmp(argv[i], "--spp")) spp = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    }
    std::printf("sergei LEGS_RUN + TORSO_STAND, %d frames at 24 fps, %dx%d, %d spp, threads %d\n", frames, w, h, spp,
                threads);
    std::printf("| policy | K | pose ms/frame | commit ms/frame | render ms/frame | Mrays/s | refit commits |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (int K : {1, 3}) {
        for (BvhPolicy policy : {BvhPolicy::Rebuild, BvhPolicy::Refit}) {
            auto vfs = cli::mount_assets({});
            if (!vfs) { std::fprintf(stderr, "%s\n", vfs.error().str().c_str()); return 1; }
            ShotState shot(std::move(*vfs));
            PlayerLoadOptions o;
            o.model = "sergei";
            auto c = shot.add_character("s", o, K);
            if (!c) { std::fprintf(stderr, "%s\n", c.error().str().c_str()); return 1; }
            (*c)->rig = [&] {
                CharacterRig r = make_rig((*c)->model, {{AnimId::LEGS_RUN, 0.0, 1.0}}, {{AnimId::TORSO_STAND, 0.0, 1.0}}, {});
                r.parts = (*c)->rig.parts;
                return r;
            }();
            shot.add_ground(SceneGround{});
            if (auto r = shot.build(policy); !r) { std::fprintf(stderr, "%s\n", r.error().str().c_str()); return 1; }
            RenderScene& scene = shot.scene();
            scene.camera.poses = {CameraPose{vec3(1.6f, 1.2f, 2.6f), vec3(0, 0.8f, 0), vec3(0, 1, 0), 40.0f}};
            scene.camera.width = w;
            scene.camera.height = h;
            scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(0.4f)));
            scene.lights.push_back(std::make_shared<SunLight>(glm::normalize(vec3(0.5f, 1, 0.3f)), 0.53f, vec3(2.5f)));
            RenderSettings s;
            s.width = w;
            s.height = h;
            s.spp = spp;
            s.threads = threads;
            s.max_depth = 4;
            double pose_ms = 0, commit_ms = 0, render_ms = 0;
            uint64_t rays = 0;
            int refits = 0;
            for (int f = 0; f <= frames; ++f) {
                std::vector<double> times;
                for (int k = 0; k < K; ++k) times.push_back((f + (K > 1 ? -0.25 + 0.5 * k / (K - 1) : 0.0)) / 24.0 * 1000.0);
                auto t0 = Clock::now();
                for (auto& ch : shot.characters()) update_character_meshes(ch->rig, times, ch->meshes);
                double p = ms_since(t0);
                auto t1 = Clock::now();
                auto r = const_cast<Accel*>(shot.accel())->commit_frame();
                double cm = ms_since(t1);
                if (!r) { std::fprintf(stderr, "%s\n", r.error().str().c_str()); return 1; }
                RenderStats st;
                auto t2 = Clock::now();
                s.frame = f;
                auto img = render_frame(scene, s, nullptr, &st);
                double rm = ms_since(t2);
                if (!img) { std::fprintf(stderr, "%s\n", img.error().str().c_str()); return 1; }
                if (f == 0) continue;  // frame 0 is the initial build
                pose_ms += p;
                commit_ms += cm;
                render_ms += rm;
                rays += st.rays;
                refits += shot.accel()->stats().last_commit_refit;
            }
            std::printf("| %s | %d | %.3f | %.3f | %.1f | %.2f | %d/%d |\n", policy == BvhPolicy::Refit ? "refit" : "rebuild", K,
                        pose_ms / frames, commit_ms / frames, render_ms / frames, rays / (render_ms * 1e3), refits, frames);
        }
    }
    return 0;
}
