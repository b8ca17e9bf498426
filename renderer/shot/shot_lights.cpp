// renderer/shot/shot_lights.cpp — a scene's [[light]] records as lights (environment maps decoded
// here), with their ray visibility and light group; the default sky and sun when there are none.
#include <algorithm>

#include "loaders/image/image_reader.h"
#include "renderer/light/area_lights.h"
#include "renderer/light/environment.h"
#include "renderer/light/sun.h"
#include "renderer/shot/build_steps.h"

namespace md3r {

namespace {

std::shared_ptr<Light> environment_light(const SceneLight& l, ShotState& state, std::vector<Error>& errors) {
    if (!l.map) return std::make_shared<ConstantEnvironment>(l.color * l.intensity);
    auto img = read_image_file(*l.map);
    if (!img) {
        errors.push_back(located(l.loc, img.error().str()));
        return nullptr;
    }
    if (img->nonfinite_values > 0)
        state.diagnostics().warn(SourceLoc{l.map->string()}, "environment map: " + std::to_string(img->nonfinite_values) +
                                                                  " NaN/Inf channel values are treated as 0 (black)");
    return std::make_shared<EnvironmentMap>(*img, l.rotation_deg, l.intensity);
}

std::shared_ptr<Light> make_light(const SceneLight& l, ShotState& state, std::vector<Error>& errors) {
    const vec3 rad = l.color * l.intensity;
    switch (l.type) {
        case SceneLightType::Environment: return environment_light(l, state, errors);
        case SceneLightType::Sun:
            return std::make_shared<SunLight>(glm::normalize(l.direction), l.angular_diameter_deg, rad);
        case SceneLightType::Sphere: return std::make_shared<SphereLight>(l.position, l.radius, rad);
        case SceneLightType::Quad: return std::make_shared<QuadLight>(l.position, l.u, l.v, rad);
    }
    return nullptr;
}

}  // namespace

uint8_t group_index(const std::vector<std::string>& groups, const std::optional<SceneName>& group) {
    if (!group) return 0;
    const auto it = std::find(groups.begin(), groups.end(), group->name);
    return it == groups.end() ? 0 : static_cast<uint8_t>(it - groups.begin());
}

void add_lights(const SceneDesc& desc, ShotState& state, std::vector<Error>& errors) {
    if (desc.lights.empty()) {
        state.add_default_lights();
        return;
    }
    RenderScene& scene = state.scene();
    for (const SceneLight& l : desc.lights) {
        std::shared_ptr<Light> light = make_light(l, state, errors);
        if (!light) continue;
        light->visibility = LightVisibility{l.camera, l.shadow, l.diffuse, l.specular};
        light->group = group_index(scene.light_groups, l.group);
        scene.lights.push_back(std::move(light));
    }
}

}  // namespace md3r
