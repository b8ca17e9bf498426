// renderer/shot/shot_props.cpp — a scene's glTF props as static meshes: node transforms baked into
// world positions and normals, glTF materials → Material (base colour texture, cut-out, blend).
#include "loaders/gltf/gltf_reader.h"
#include "loaders/image/image_reader.h"
#include "renderer/shot/build_steps.h"
#include "renderer/shot/object_ids.h"
#include "renderer/texture/texture.h"

namespace md3r {

namespace {

Material material_from_gltf(const GltfScene& g, int index, ShotState& state, const AlphaMask** mask) {
    Material m;
    if (index < 0 || index >= static_cast<int>(g.materials.size())) return m;
    const GltfMaterial& gm = g.materials[index];
    m.base_factor = vec3(gm.base_color_factor);
    m.roughness = gm.roughness;
    m.two_sided = gm.double_sided;
    m.emission = gm.emissive_factor;
    if (gm.base_color_image >= 0 && gm.base_color_image < static_cast<int>(g.images.size())) {
        const GltfImage& gi = g.images[gm.base_color_image];
        std::string name = gi.name + (gi.mime_type == "image/jpeg" ? ".jpg" : ".png");
        auto img = decode_image(gi.encoded, name);
        if (img && state.reserve_texture_pixels(*img)) {
            m.base = Texture::create(*img);
            if (gm.alpha_mode == GltfMaterial::AlphaMode::Mask) {
                *mask = state.own_mask(std::make_unique<AlphaMask>(make_alpha_mask(*img, AlphaMask::Func::GE128)));
                m.kind = Material::Cutout;
                m.alpha_cutoff = gm.alpha_cutoff;
            }
        } else if (!img) {
            state.diagnostics().warn({}, img.error().str());
        }
    }
    if (gm.alpha_mode == GltfMaterial::AlphaMode::Blend) m.kind = Material::Translucent;
    return m;
}

mat4 prop_matrix(const SceneProp& p) {
    mat4 m = glm::translate(mat4(1.0f), p.position);
    m = glm::rotate(m, glm::radians(p.rotation_deg.y), vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(p.rotation_deg.x), vec3(1, 0, 0));
    m = glm::rotate(m, glm::radians(p.rotation_deg.z), vec3(0, 0, 1));
    return glm::scale(m, p.scale);
}

// One glTF primitive in world space (winding flipped under a mirroring transform).
std::unique_ptr<TriangleMesh> prop_mesh(const GltfPrimitive& prim, const mat4& m) {
    const mat3 nm = glm::transpose(glm::inverse(mat3(m)));
    auto mesh = std::make_unique<TriangleMesh>();
    const bool has_n = prim.normals.size() == prim.positions.size();
    mesh->allocate(static_cast<uint32_t>(prim.positions.size()), 1, has_n);
    for (size_t i = 0; i < prim.positions.size(); ++i) {
        mesh->set_position(0, static_cast<uint32_t>(i), vec3(m * vec4(prim.positions[i], 1.0f)));
        if (has_n) mesh->normals[0][i] = glm::normalize(nm * prim.normals[i]);
    }
    if (glm::determinant(mat3(m)) < 0.0f) {
        std::vector<uint32_t> idx = prim.indices;
        for (size_t t = 0; t + 2 < idx.size(); t += 3) std::swap(idx[t + 1], idx[t + 2]);
        mesh->indices = idx;
    } else {
        mesh->indices = prim.indices;
    }
    if (prim.uvs.size() == prim.positions.size()) mesh->uvs = prim.uvs;
    return mesh;
}

}  // namespace

void add_props(const SceneDesc& desc, ShotState& state, std::vector<Error>& errors) {
    for (const SceneProp& p : desc.props) {
        Diagnostics d;
        auto g = read_gltf(p.file, GltfLimits{}, d);
        state.diagnostics().append(d);  // the prop's warnings (skipped primitives, dropped normals, ...)
        if (!g) { errors.push_back(located(p.loc, g.error().str())); continue; }
        const mat4 m = prop_matrix(p);
        const std::string object = state.mattes().prop_object(p.file.stem().string());
        for (const GltfPrimitive& prim : g->primitives) {
            if (prim.indices.empty() || prim.positions.empty()) continue;
            auto mesh = prop_mesh(prim, m);
            const AlphaMask* mask = nullptr;
            Material mat = material_from_gltf(*g, prim.material, state, &mask);
            if (mask && mesh->uvs.empty()) { mask = nullptr; mat.kind = Material::Opaque; }
            mesh->alpha = mask;
            mesh->object_id = ObjectIds::kProps;
            const int mi = prim.material;
            const bool named = mi >= 0 && mi < static_cast<int>(g->materials.size()) && !g->materials[mi].name.empty();
            state.mattes().assign(*mesh, object,
                                  named ? g->materials[mi].name : p.file.stem().string() + "/material" + std::to_string(mi),
                                  p.file.filename().string());
            state.add_static_mesh(std::move(mesh), std::move(mat));
        }
    }
}

}  // namespace md3r
