// loaders/gltf/gltf_mesh.h — plain data shared by the glTF writer and reader (no tinygltf types).
//
// A GltfScene is a flat list of triangle primitives (already in the scene root's space, glTF's
// +Y up metres, indices counter-clockwise = front), their materials, and the images the materials
// reference, kept ENCODED (PNG/JPEG bytes): the renderer decodes them through OIIO elsewhere.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace md3r {

struct GltfImage {
    std::string name;
    std::string mime_type;           // "image/png" or "image/jpeg"
    std::vector<std::byte> encoded;  // the file bytes, never decoded here
};

struct GltfMaterial {
    enum class AlphaMode { Opaque, Mask, Blend };

    std::string name;
    glm::vec4 base_color_factor{1.0f};  // linear RGBA
    int base_color_image = -1;          // index into GltfScene::images (an sRGB texture), -1 = none
    AlphaMode alpha_mode = AlphaMode::Opaque;
    float alpha_cutoff = 0.5f;          // used with AlphaMode::Mask
    bool double_sided = false;
    glm::vec3 emissive_factor{0.0f};
    float roughness = 1.0f;
    float metallic = 0.0f;
};

struct GltfPrimitive {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // empty, or one per position (unit length)
    std::vector<glm::vec2> uvs;      // empty, or one per position (glTF convention: v = 0 at the top)
    std::vector<uint32_t> indices;   // triangles, counter-clockwise = front face
    int material = -1;               // index into GltfScene::materials, -1 = default material
    std::string name;
};

struct GltfScene {
    std::vector<GltfPrimitive> primitives;
    std::vector<GltfMaterial> materials;
    std::vector<GltfImage> images;
};

}  // namespace md3r
