// renderer/cli/cmd_preview.cpp — `md3render preview PLAYER ... --out x.exr`: a framed
// three-quarter view of one character on a ground under a default sky and sun, so a first
// picture needs no scene file.
#include <cmath>
#include <iostream>

#include "renderer/cli/asset_options.h"
#include "renderer/cli/command_registry.h"
#include "renderer/cli/frame_writer.h"
#include "renderer/cli/shot_state.h"
#include "renderer/cli/warnings.h"
#include "renderer/farm/batch_runner.h"
#include "renderer/integrator/render_frame.h"

namespace md3r::cli {

namespace {

struct PreviewArgs {
    std::string player, skin, team = "default", weapon;
    int lod = 0;
    std::string legs = "LEGS_IDLE", torso = "TORSO_STAND";
    double time = 0.0;
    int spp = 64;
    std::string res = "640x480";
    int threads = 0;
    float exposure = 0.0f;
    bool verbose = false;
    std::string out;
    AssetOptions assets;
};

int run_preview(const PreviewArgs& a) {
    int w = 0, h = 0;
    if (auto r = parse_resolution(a.res, w, h); !r) { std::cerr << "md3render preview: --res: " << r.error().str() << "\n"; return kExitUsage; }
    if (a.spp < 1) { std::cerr << "md3render preview: --spp must be >= 1\n"; return kExitUsage; }
    auto legs = parse_channel_anim(a.legs, true);
    if (!legs) { std::cerr << "md3render preview: --legs: " << legs.error().str() << "\n"; return kExitUsage; }
    auto torso = parse_channel_anim(a.torso, false);
    if (!torso) { std::cerr << "md3render preview: --torso: " << torso.error().str() << "\n"; return kExitUsage; }
    FrameOutputs out;
    out.exr = a.out;
    out.preview = std::filesystem::path(a.out).replace_extension(".png");
    out.exposure = a.exposure;
    if (auto r = check_output_folders({out.exr, out.preview}); !r) {  // before loading and rendering
        std::cerr << "md3render preview: " << r.error().str() << "\n";
        return r.error().transient() ? kExitTransient : kExitRenderError;
    }
    auto vfs = mount_assets(a.assets);
    if (!vfs) { std::cerr << "md3render preview: " << vfs.error().str() << "\n"; return kExitUsage; }

    ShotState shot(std::move(*vfs));
    PlayerLoadOptions o;
    o.model = a.player;
    o.skin = a.skin;
    o.team = a.team;
    o.weapon = a.weapon;
    o.lod = a.lod;
    auto ch = shot.add_character("player", o, 1);
    if (!ch) { std::cerr << "md3render preview: " << ch.error().str() << "\n"; return kExitUsage; }
    ShotCharacter& c = **ch;
    c.rig.legs = make_rig(c.model, {{*legs, 0.0, 1.0}}, {}, {}).legs;
    c.rig.torso = make_rig(c.model, {}, {{*torso, 0.0, 1.0}}, {}).torso;
    print_warnings(shot.diagnostics(), std::cerr, a.verbose);  // e.g. a weapon drawn with the default shader
    shot.add_ground(SceneGround{});
    if (auto r = shot.build(BvhPolicy::Auto); !r) { std::cerr << "md3render preview: " << r.error().str() << "\n"; return kExitRenderError; }
    const double t_ms[1] = {a.time * 1000.0};
    if (auto r = shot.update(t_ms); !r) { std::cerr << "md3render preview: " << r.error().str() << "\n"; return kExitRenderError; }

    // Frame the character: three-quarter view from its front-left, slightly above.
    vec3 lo, hi;
    shot.character_bounds(lo, hi);
    vec3 centre = 0.5f * (lo + hi);
    float radius = 0.5f * glm::length(hi - lo);
    const float fov = 35.0f;
    float dist = radius / std::sin(glm::radians(fov) * 0.5f) * 1.05f;
    vec3 dir = glm::normalize(vec3(std::sin(glm::radians(35.0f)), 0.25f, std::cos(glm::radians(35.0f))));
    RenderScene& scene = shot.scene();
    scene.camera.poses = {CameraPose{centre + dir * dist, centre, vec3(0, 1, 0), fov}};
    scene.camera.width = w;
    scene.camera.height = h;
    scene.camera.focus_distance = dist;
    shot.add_default_lights();

    RenderSettings s;
    s.width = w;
    s.height = h;
    s.spp = a.spp;
    s.threads = a.threads;
    RenderStats stats;
    auto img = render_frame(scene, s, nullptr, &stats);
    if (!img) { std::cerr << "md3render preview: " << img.error().str() << "\n"; return kExitRenderError; }
    if (auto r = write_frame_outputs(*img, out); !r) { std::cerr << "md3render preview: " << r.error().str() << "\n"; return kExitRenderError; }
    std::cout << "wrote " << out.exr.string() << " and " << out.preview.string() << ": " << w << "x" << h << ", "
              << a.spp << " spp, " << stats.seconds << " s, " << stats.mrays_per_second() << " Mrays/s" << std::endl;
    return kExitOk;
}

}  // namespace

void add_preview_command(CLI::App& root, std::vector<Command>& out) {
    auto args = std::make_shared<PreviewArgs>();
    CLI::App* sub = root.add_subcommand("preview", "render a framed view of one character (no scene file needed)");
    sub->add_option("player", args->player, "player model (sergei, or sergei/blue)")->required();
    sub->add_option("--skin", args->skin, "skin name");
    sub->add_option("--team", args->team, "default, red or blue");
    sub->add_option("--weapon", args->weapon, "weapon folder under models/weapons2");
    sub->add_option("--legs", args->legs, "legs animation (default LEGS_IDLE)");
    sub->add_option("--torso", args->torso, "torso animation (default TORSO_STAND)");
    sub->add_option("--time", args->time, "seconds since the animations started");
    sub->add_option("--spp", args->spp, "samples per pixel (default 64)");
    sub->add_option("--res", args->res, "resolution WxH (default 640x480)");
    sub->add_option("--threads", args->threads, "worker threads (0 = all)");
    sub->add_option("--exposure", args->exposure, "preview exposure in stops");
    sub->add_option("--out,-o", args->out, "output .exr (a .png preview is written beside it)")->required();
    sub->add_option("--lod", args->lod, "level of detail: 0 full (default), 1, 2 (the _1 / _2 MD3s)")->check(CLI::Range(0, 2));
    sub->add_flag("-v,--verbose", args->verbose, "every loader warning in full (else notes on stock model data are summarised)");
    add_asset_options(*sub, args->assets);
    out.push_back({sub, [args] { return run_preview(*args); }});
}

}  // namespace md3r::cli
