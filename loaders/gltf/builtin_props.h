// loaders/gltf/builtin_props.h — small procedurally built glTF props for the example scenes.
//
// md3render can write these with write_glb (e.g. scenes/crate.glb) on demand, so no binary asset
// has to live in the repository.
#pragma once

#include "loaders/gltf/gltf_mesh.h"

namespace md3r {

// Checker texture used by the crate: `size`×`size` pixels, `cells`×`cells` squares, RGB8.
inline constexpr int kCrateTextureSize = 64;
inline constexpr int kCrateTextureCells = 8;
glm::u8vec3 crate_checker_texel(int x, int y);

// An axis-aligned cube of edge `size` metres standing on y = 0, centred on x = z = 0: 6 faces x
// 4 vertices with outward normals and per-face 0..1 uvs, CCW-front triangles, one material
// ("crate", rough dielectric) textured with a PNG-encoded checker (images[0]).
GltfScene make_crate_prop(float size);

}  // namespace md3r
