// loaders/scene/light_groups.cpp — light group names: which exist, in which order, and their checks.
#include <algorithm>
#include <cctype>

#include "loaders/scene/scene_sections.h"
#include "loaders/scene/suggest.h"

namespace md3r {

namespace {

struct GroupRef {
    const SceneName* name;
    const char* key;  // "light.group" / "material.group"
};

// Every group reference of the scene (lights first, then materials), in file order.
std::vector<GroupRef> group_references(const SceneDesc& scene) {
    std::vector<GroupRef> out;
    for (const auto& l : scene.lights)
        if (l.group) out.push_back({&*l.group, "light.group"});
    for (const auto& m : scene.materials)
        if (m.group) out.push_back({&*m.group, "material.group"});
    return out;
}

void add_unique(std::vector<std::string>& names, const std::string& n) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
}

}  // namespace

std::vector<std::string> scene_light_groups(const SceneDesc& scene) {
    const auto refs = group_references(scene);
    if (refs.empty() && scene.render.light_groups.empty()) return {};
    std::vector<std::string> names = {"default"};
    for (const auto& g : scene.render.light_groups) add_unique(names, g.name);
    for (const GroupRef& r : refs) add_unique(names, r.name->name);
    return names;
}

namespace scene_detail {

namespace {

bool valid_group_name(const std::string& n) {
    if (n.empty() || n.size() > 32) return false;
    return std::all_of(n.begin(), n.end(), [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
}

void check_name(const SceneName& g, const char* what, ParseCtx& ctx) {
    if (!valid_group_name(g.name))
        ctx.error(g.loc, std::string(what) + " '" + g.name +
                             "' is not a light group name (1..32 letters, digits, '_' or '-'; it becomes the channel "
                             "name lightgroup_<group>.R)");
}

}  // namespace

void check_light_groups(const SceneDesc& scene, ParseCtx& ctx) {
    std::vector<std::string> declared, named;  // named: the groups besides "default", in AOV order
    auto add_named = [&](const SceneName& g, const std::string& key) {
        if (g.name == "default") return;
        const size_t before = named.size();
        add_unique(named, g.name);
        if (named.size() > before && named.size() == kMaxSceneLightGroups + 1)  // reported once
            ctx.error(g.loc, key + " '" + g.name + "': more than " + std::to_string(kMaxSceneLightGroups) +
                                 " light groups besides 'default'");
    };
    for (const auto& g : scene.render.light_groups) {
        check_name(g, "render.light_groups", ctx);
        if (std::find(declared.begin(), declared.end(), g.name) != declared.end())
            ctx.error(g.loc, "render.light_groups lists '" + g.name + "' twice");
        declared.push_back(g.name);
        add_named(g, "render.light_groups");
    }
    for (const GroupRef& r : group_references(scene)) {
        const SceneName& g = *r.name;
        check_name(g, r.key, ctx);
        if (!declared.empty() && g.name != "default" &&
            std::find(declared.begin(), declared.end(), g.name) == declared.end()) {
            std::string msg = std::string(r.key) + ": unknown light group '" + g.name + "'";
            if (auto s = closest_name(g.name, declared)) msg += " (did you mean '" + *s + "'?)";
            std::string list;
            for (const auto& d : declared) list += (list.empty() ? "" : ", ") + d;
            ctx.error(g.loc, msg + "; render.light_groups declares: " + list);
            continue;
        }
        add_named(g, r.key);
    }
}

void check_aov_memory(const SceneDesc& scene, ParseCtx& ctx) {
    const SceneRender& r = scene.render;
    const uint64_t crypto = r.cryptomatte ? static_cast<uint64_t>(r.cryptomatte_levels) * kCryptoBytesPerLevel : 0;
    const uint64_t groups = scene_light_groups(scene).size() * kLightGroupBytes;
    const uint64_t pixels = static_cast<uint64_t>(r.width) * static_cast<uint64_t>(r.height);
    const uint64_t mib = pixels * (crypto + groups) >> 20;
    if (mib <= kMaxAovMiB) return;
    ctx.error(r.loc, "render.resolution " + std::to_string(r.width) + "x" + std::to_string(r.height) + " with " +
                         (crypto ? std::to_string(r.cryptomatte_levels) + " Cryptomatte levels" : std::string("no Cryptomatte")) +
                         " and " + std::to_string(scene_light_groups(scene).size()) + " light groups needs " +
                         std::to_string(mib) + " MiB of AOV memory, more than the limit of " + std::to_string(kMaxAovMiB) +
                         " MiB; lower render.cryptomatte_levels, the groups or the resolution");
}

}  // namespace scene_detail
}  // namespace md3r
