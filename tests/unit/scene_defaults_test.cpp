// tests/unit/scene_defaults_test.cpp — the scene defaults have one home, SceneDesc's member
// initialisers (loaders/scene/scene_desc.h): writing any documented default (scene_key_specs, which
// scene_docs_test keeps equal to docs/scene-format.md) into a scene file changes nothing in the
// parsed description.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "loaders/scene/scene_parser.h"

using namespace md3r;

namespace {

constexpr const char* kBase = "[camera]\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\n";

std::ostream& operator<<(std::ostream& o, const vec3& v) { return o << v.x << "," << v.y << "," << v.z; }

// Every scalar setting of the sections whose defaults the key list documents.
std::string describe(const SceneDesc& d) {
    std::ostringstream o;
    o << std::hexfloat;
    const SceneRender& r = d.render;
    o << r.width << " " << r.height << " " << r.spp << " " << r.max_depth << " " << r.light_samples << " " << r.seed
      << " " << r.threads << " " << int(r.filter) << " " << r.filter_radius << " " << int(r.sampler) << " "
      << int(r.bvh_update) << " " << r.transparent_film << " " << r.adaptive << " " << r.noise_threshold << " "
      << r.min_spp << " " << r.denoise << " " << int(r.normal_decode) << " " << r.exposure << " " << r.cryptomatte
      << " " << r.cryptomatte_levels << " " << r.light_groups.size() << "\n";
    const SceneOutput& out = d.output;
    o << out.path << " " << out.preview << " " << out.preview_path << " " << out.aovs.size() << " " << int(out.view) << "\n";
    o << d.frames.start << " " << d.frames.end << " " << d.frames.fps << "\n";
    const SceneCamera& c = d.camera;
    o << int(c.mode) << " " << c.fov_deg << " " << c.focal_length_mm << " " << c.sensor_height_mm << " " << c.aperture
      << " " << c.focus_distance << " " << c.shutter_open << " " << c.shutter_close << " " << c.time_samples << " "
      << c.up << " " << c.position << " " << int(c.interpolation) << "\n";
    const SceneGround& g = d.ground;
    o << g.enabled << " " << g.height << " " << g.size << " " << g.color << " " << g.shadow_catcher << "\n";
    return o.str();
}

bool literal(const std::string& v) {
    if (v.empty()) return false;
    const size_t d = v[0] == '-' ? 1 : 0;  // "-" alone means "no default"
    return v == "true" || v == "false" || v[0] == '"' || v[0] == '[' || (d < v.size() && v[d] >= '0' && v[d] <= '9');
}

}  // namespace

TEST(SceneDefaults, WritingADocumentedDefaultChangesNothing) {
    // Defaults the description spells differently on purpose: sensor_height 0 means "not given"
    // (24 mm where a focal length needs one).
    const std::set<std::string> represented_otherwise = {"camera.sensor_height"};
    const std::set<std::string> sections = {"render", "output", "frames", "camera", "ground"};
    auto base = parse_scene(kBase, "d.toml", "/scenes");
    ASSERT_TRUE(base.ok()) << base.error().str();
    const std::string expected = describe(*base);
    int checked = 0;
    std::string skipped;
    for (const auto& spec : scene_key_specs()) {
        const std::string section = spec.key.substr(0, spec.key.rfind('.'));
        const std::string leaf = spec.key.substr(spec.key.rfind('.') + 1);
        if (!sections.count(section) || !literal(spec.default_value) || represented_otherwise.count(spec.key)) continue;
        const std::string line = leaf + " = " + spec.default_value + "\n";
        const std::string text = section == "camera" ? std::string(kBase) + line : std::string(kBase) + "[" + section + "]\n" + line;
        std::vector<Error> errors;
        auto r = parse_scene(text, "d.toml", "/scenes", &errors);
        if (!r) {  // keys read only in another context (camera.interpolation needs keys)
            skipped += spec.key + ": " + format_errors(errors);
            continue;
        }
        EXPECT_EQ(describe(*r), expected) << "the documented default of " << spec.key << " (" << spec.default_value
                                          << ") is not SceneDesc's";
        ++checked;
    }
    EXPECT_GT(checked, 30);
    EXPECT_LE(std::count(skipped.begin(), skipped.end(), '\n'), 3) << skipped;
}
