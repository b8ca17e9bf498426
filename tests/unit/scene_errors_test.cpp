// Tests for loaders/scene error reporting: a table of broken scene files, each with the exact
// located message it must produce, plus "all errors at once" and robustness to mangled input.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "loaders/scene/scene_parser.h"

using namespace md3r;

namespace {

const char* kScene = "/scenes/shot";

std::vector<std::string> errors_of(const std::string& text) {
    std::vector<Error> errs;
    auto r = parse_scene(text, "shot.toml", kScene, &errs);
    std::vector<std::string> out;
    for (const auto& e : errs) out.push_back(e.str());
    if (r.ok()) EXPECT_TRUE(errs.empty());
    else EXPECT_EQ(r.error().str(), out.at(0)) << "returned error must be the first one";
    return out;
}

struct BrokenCase {
    const char* name;
    std::string text;
    std::string first_error;
};

const std::string kCam = "[camera]\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\n";

std::vector<BrokenCase> broken_cases() {
    return {
        {"unknown key with suggestion", "[render]\nspp = 16\nresolutoin = [1, 2]\n" + kCam,
         "shot.toml:3:1: unknown key 'resolutoin' in [render] (did you mean 'resolution'?)"},
        {"unknown key without suggestion", "[ground]\nzzzzzz = 1\n" + kCam,
         "shot.toml:2:1: unknown key 'zzzzzz' in [ground] (valid keys: enabled, height, size, color, shadow_catcher)"},
        {"unknown section", "[rendr]\nspp = 1\n" + kCam, "shot.toml:1:2: unknown section 'rendr' (did you mean 'render'?)"},
        {"section key at the top level", "spp = 4\n" + kCam,
         "shot.toml:1:1: unknown key 'spp' at the top level (did you mean 'spp' in [render]?)"},
        {"type error", "[render]\nspp = \"many\"\n" + kCam, "shot.toml:2:7: render.spp: expected an integer, got a string"},
        {"float for integer", "[render]\nspp = 16.5\n" + kCam,
         "shot.toml:2:7: render.spp: expected an integer, got a floating-point number"},
        {"section of wrong type", "render = 5\n" + kCam, "shot.toml:1:10: render: expected a table ([render]), got an integer"},
        {"range error", "[render]\nspp = 0\n" + kCam, "shot.toml:2:7: render.spp must be >= 1 (got 0)"},
        {"too many cryptomatte levels", "[render]\ncryptomatte = true\ncryptomatte_levels = 17\n" + kCam,
         "shot.toml:3:22: render.cryptomatte_levels must be <= 16 (got 17)"},
        {"open range error", "[render]\nfilter_radius = 0\n" + kCam, "shot.toml:2:17: render.filter_radius must be > 0 (got 0)"},
        {"unknown filter", "[render]\nfilter = \"gaus\"\n" + kCam,
         "shot.toml:2:10: unknown filter 'gaus' (expected box, gaussian, blackman-harris)"},
        {"bad resolution value", "[render]\nresolution = [0, 540]\n" + kCam,
         "shot.toml:2:15: render.resolution width must be >= 1 (got 0)"},
        {"bad resolution shape", "[render]\nresolution = [960, 540, 3]\n" + kCam,
         "shot.toml:2:14: render.resolution: expected [width, height], got 3 elements"},
        {"duplicate character",
         kCam + "[[character]]\nname = \"sergei\"\nmodel = \"sergei\"\n[[character]]\nname = \"sergei\"\nmodel = \"sarge\"\n",
         "shot.toml:8:8: duplicate character name 'sergei' (first defined at shot.toml:4:1)"},
        {"camera with two modes", kCam + "[camera.turntable]\ntarget = [0, 1, 0]\nradius = 3\n",
         "shot.toml:4:9: camera: position/look_at and [camera.turntable] are both given; use exactly one of "
         "position + look_at, [[camera.key]] or [camera.turntable]"},
        {"camera with no mode", "[camera]\nfov = 30\n",
         "shot.toml:1:1: [camera] has no position + look_at, [[camera.key]] or [camera.turntable]; give exactly one"},
        {"no camera at all", "[render]\nspp = 4\n",
         "shot.toml: the scene has no [camera] (give position + look_at, [[camera.key]] or [camera.turntable])"},
        {"look_at names unknown character",
         "[camera]\nposition = [0, 1, 3]\nlook_at = \"sergi:tag_head\"\n[[character]]\nname = \"sergei\"\nmodel = \"sergei\"\n",
         "shot.toml:3:11: camera.look_at names unknown character 'sergi' (did you mean 'sergei'?)"},
        {"turntable target names unknown character", "[camera.turntable]\ntarget = \"bob\"\nradius = 2\n",
         "shot.toml:2:10: camera.turntable.target names unknown character 'bob' (the scene has no [[character]])"},
        {"escaping prop path", kCam + "[[prop]]\nfile = \"../outside/crate.glb\"\n",
         "shot.toml:5:8: prop.file '../outside/crate.glb' leaves the scene folder /scenes/shot (relative paths must "
         "stay inside it; type an absolute path for files elsewhere)"},
        {"escaping environment map", kCam + "[[light]]\ntype = \"environment\"\nmap = \"sky/../../sky.hdr\"\n",
         "shot.toml:6:7: light.map 'sky/../../sky.hdr' leaves the scene folder /scenes/shot (relative paths must "
         "stay inside it; type an absolute path for files elsewhere)"},
        {"escaping asset folder", kCam + "[assets]\ndirs = [\"mods\", \"../baseoa\"]\n",
         "shot.toml:5:17: assets.dirs '../baseoa' leaves the scene folder /scenes/shot (relative paths must stay "
         "inside it; type an absolute path for files elsewhere)"},
        {"key unused by this light type", kCam + "[[light]]\ntype = \"sun\"\ndirection = [0, 1, 0]\nradius = 2\n",
         "shot.toml:7:1: key 'radius' in [[light]] is not used by a sun light (it uses direction, angular_diameter, "
         "intensity, color)"},
        {"unknown light type", kCam + "[[light]]\ntype = \"spot\"\n",
         "shot.toml:5:8: unknown type 'spot' (expected environment, sun, sphere, quad)"},
        {"missing required key", kCam + "[[character]]\nname = \"a\"\n",
         "shot.toml:4:1: [[character]] is missing required key 'model'"},
        {"both with legs", kCam + "[[character]]\nname = \"a\"\nmodel = \"sarge\"\n[[character.track]]\nat = 0\n"
                                   "both = \"BOTH_DEATH1\"\nlegs = \"LEGS_RUN\"\n",
         "shot.toml:9:1: character.track.both drives legs and torso; it cannot be combined with legs/torso"},
        {"bad frame range", "[frames]\nrange = \"1-\"\n" + kCam,
         "shot.toml:2:9: frames.range '1-' is not a frame range (expected \"A-B\" or \"N\", e.g. \"1-48\")"},
        {"reversed frame range", "[frames]\nrange = \"48-1\"\n" + kCam, "shot.toml:2:9: frames.range '48-1': start 48 is after end 1"},
        {"output without frame number", "[frames]\nrange = \"1-48\"\n[output]\npath = \"out/shot.exr\"\n" + kCam,
         "shot.toml:4:8: output.path 'out/shot.exr' has no frame number (#### or %04d) but 48 frames are rendered"},
        {"unknown aov", "[output]\naovs = [\"albedo\", \"normals\"]\n" + kCam,
         "shot.toml:2:19: unknown aov 'normals' (expected albedo, normal, depth, id, motion)"},
        {"material names unknown character", kCam + "[[material]]\ncharacter = \"x\"\nsurface = \"*\"\nroughness = 0.5\n",
         "shot.toml:5:13: material.character names unknown character 'x' (the scene has no [[character]])"},
        {"interpolation without keys", "[camera]\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\ninterpolation = \"linear\"\n",
         "shot.toml:4:1: camera.interpolation is only used with [[camera.key]]"},
        {"camera keys out of order",
         "[camera]\n[[camera.key]]\nframe = 10\nposition = [0, 1, 3]\nlook_at = [0, 0, 0]\n"
         "[[camera.key]]\nframe = 5\nposition = [0, 1, 3]\nlook_at = [0, 0, 0]\n",
         "shot.toml:7:1: camera.key frame 5 is not after the previous key's frame 10 (keys must be in increasing "
         "frame order)"},
        {"vector of wrong length", "[camera]\nposition = [0, 1]\nlook_at = [0, 1, 0]\n",
         "shot.toml:2:12: camera.position: expected 3 numbers [x, y, z], got 2 elements"},
        {"fov and focal length", "[camera]\nfov = 30\nfocal_length = 50\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\n",
         "shot.toml:3:1: camera.fov and camera.focal_length are both given; use one of them"},
        {"TOML syntax error with its line:col", "[render]\nspp = 16\n[camera\nfov = 3\n",
         "shot.toml:3:8: TOML syntax error: Error while parsing table header: expected ']', saw '\\n'"},
    };
}

}  // namespace

TEST(SceneErrors, EachBrokenFileReportsItsExactLocatedMessage) {
    for (const auto& c : broken_cases()) {
        SCOPED_TRACE(c.name);
        auto errs = errors_of(c.text);
        ASSERT_FALSE(errs.empty()) << "scene parsed although it is broken";
        EXPECT_EQ(errs.front(), c.first_error) << format_errors({});
    }
}

TEST(SceneErrors, ReportsEveryErrorOfTheFileAtOnceInFileOrder) {
    const std::string text =
        "[render]\n"                          // 1
        "spp = 0\n"                           // 2
        "filter = \"gaus\"\n"                 // 3
        "resolutoin = [1, 2]\n"               // 4
        "[camera]\n"                          // 5
        "position = [0, 1, 3]\n"              // 6
        "look_at = \"sergi:tag_head\"\n"      // 7
        "fov = \"wide\"\n"                    // 8
        "[[character]]\n"                     // 9
        "name = \"sergei\"\n"                 // 10
        "model = \"sergei\"\n"                // 11
        "[[character.track]]\n"               // 12
        "at = -1\n";                          // 13
    std::vector<Error> all;
    auto r = parse_scene(text, "shot.toml", kScene, &all);
    ASSERT_FALSE(r.ok());
    std::vector<std::string> got;
    for (const auto& e : all) got.push_back(e.str());
    const std::vector<std::string> want = {
        "shot.toml:2:7: render.spp must be >= 1 (got 0)",
        "shot.toml:3:10: unknown filter 'gaus' (expected box, gaussian, blackman-harris)",
        "shot.toml:4:1: unknown key 'resolutoin' in [render] (did you mean 'resolution'?)",
        "shot.toml:7:11: camera.look_at names unknown character 'sergi' (did you mean 'sergei'?)",
        "shot.toml:8:7: camera.fov: expected a number, got a string",
        "shot.toml:12:1: [[character.track]] sets no animation (give legs, torso, or both)",
        "shot.toml:13:6: character.track.at must be >= 0 (got -1)",
    };
    EXPECT_EQ(got, want);
    EXPECT_EQ(r.error().str(), want.front());
    EXPECT_EQ(format_errors(all).substr(0, want[0].size() + 1), want[0] + "\n");
}

TEST(SceneErrors, AbsolutePathsTypedByTheUserMayLeaveTheSceneFolder) {
    auto r = parse_scene(kCam + "[[prop]]\nfile = \"/opt/props/crate.glb\"\n[assets]\nbase = \"/data/baseoa\"\n",
                         "shot.toml", kScene);
    ASSERT_TRUE(r.ok()) << r.error().str();
    EXPECT_EQ(r->props.at(0).file, std::filesystem::path("/opt/props/crate.glb"));
    ASSERT_EQ(r->assets.base.size(), 1u);
    EXPECT_EQ(r->assets.base[0], std::filesystem::path("/data/baseoa"));
}

TEST(SceneErrors, ManyErrorsAreCappedWithACount) {
    std::string text = kCam + "[render]\n";
    for (int i = 0; i < 300; ++i) text += "bogus" + std::to_string(i) + " = 1\n";
    std::vector<Error> all;
    ASSERT_FALSE(parse_scene(text, "shot.toml", kScene, &all).ok());
    ASSERT_EQ(all.size(), 201u);
    EXPECT_EQ(all.back().str(), "shot.toml: 100 more errors not shown");
}

TEST(SceneErrors, MangledInputNeverCrashesAndAlwaysExplains) {
    const std::string good = kCam +
                             "[render]\nresolution = [64, 32]\nspp = 4\n[[character]]\nname = \"s\"\nmodel = \"sergei\"\n"
                             "[[character.track]]\nat = 0\nlegs = \"LEGS_RUN\"\n[[light]]\ntype = \"sun\"\n"
                             "direction = [1, 1, 0]\n";
    ASSERT_TRUE(parse_scene(good, "shot.toml", kScene).ok());
    for (size_t cut = 0; cut < good.size(); ++cut) {
        std::string t = good.substr(0, cut) + "\x01" + good.substr(cut);
        std::vector<Error> all;
        auto r = parse_scene(t, "shot.toml", kScene, &all);
        ASSERT_FALSE(r.ok()) << "control character at " << cut << " accepted";
        EXPECT_FALSE(r.error().message.empty());
        auto truncated = parse_scene(good.substr(0, cut), "shot.toml", kScene);
        if (!truncated.ok()) {
            EXPECT_FALSE(truncated.error().message.empty());
        }
    }
}
