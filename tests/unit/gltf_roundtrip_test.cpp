// Tests for loaders/gltf write_glb → read_gltf: geometry, materials and embedded image bytes survive,
// the output is atomic (no temp files left), and truncated .glb files fail cleanly.
#include <gtest/gtest.h>

#include <fstream>
#include <vector>

#include "loaders/gltf/builtin_props.h"
#include "loaders/gltf/gltf_reader.h"
#include "loaders/gltf/gltf_writer.h"
#include "tests/support/test_data.h"

using namespace md3r;
namespace fs = std::filesystem;

namespace {

GltfScene sample_scene() {
    GltfScene s = make_crate_prop(0.75f);  // primitive 0, material 0, PNG image 0
    GltfImage jpeg;
    jpeg.name = "fake_jpeg";
    jpeg.mime_type = "image/jpeg";
    for (int i = 0; i < 37; ++i) jpeg.encoded.push_back(std::byte(i == 0 ? 0xFF : i == 1 ? 0xD8 : i == 2 ? 0xFF : i * 7));
    s.images.push_back(jpeg);

    GltfMaterial leaves;
    leaves.name = "leaves";
    leaves.base_color_factor = {0.25f, 0.5f, 0.125f, 0.75f};
    leaves.base_color_image = 1;
    leaves.alpha_mode = GltfMaterial::AlphaMode::Mask;
    leaves.alpha_cutoff = 0.3f;
    leaves.double_sided = true;
    leaves.emissive_factor = {0.5f, 0.25f, 1.0f};
    leaves.roughness = 0.4f;
    leaves.metallic = 0.6f;
    s.materials.push_back(leaves);
    GltfMaterial glass;
    glass.name = "glass";
    glass.alpha_mode = GltfMaterial::AlphaMode::Blend;
    s.materials.push_back(glass);

    GltfPrimitive quad;
    quad.name = "quad";
    quad.material = 1;
    quad.positions = {{-1, 2, 0.5f}, {1, 2, 0.5f}, {1, 3.5f, 0.5f}, {-1, 3.5f, 0.5f}};
    quad.normals.assign(4, glm::vec3(0, 0, 1));
    quad.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    s.primitives.push_back(quad);
    GltfPrimitive bare;  // no normals, no uvs, default material
    bare.name = "bare";
    bare.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
    bare.indices = {0, 1, 2};
    s.primitives.push_back(bare);
    return s;
}

}  // namespace

TEST(GltfRoundTrip, WriteGlbThenReadGltfPreservesEverything) {
    const fs::path d = test::scratch_dir("gltf_roundtrip");
    const GltfScene in = sample_scene();
    auto w = write_glb(in, d / "scene.glb");
    ASSERT_TRUE(w.ok()) << w.error().str();
    // Atomic write: only the final file remains.
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);

    Diagnostics diag;
    auto out = read_gltf(d / "scene.glb", GltfLimits{}, diag);
    ASSERT_TRUE(out.ok()) << out.error().str();
    EXPECT_EQ(diag.warning_count(), 0u);

    ASSERT_EQ(out->primitives.size(), in.primitives.size());
    for (size_t i = 0; i < in.primitives.size(); ++i) {
        const GltfPrimitive &a = in.primitives[i], &b = out->primitives[i];
        EXPECT_EQ(b.name, a.name);
        EXPECT_EQ(b.positions, a.positions) << i;
        EXPECT_EQ(b.normals, a.normals) << i;
        EXPECT_EQ(b.uvs, a.uvs) << i;
        EXPECT_EQ(b.indices, a.indices) << i;
        EXPECT_EQ(b.material, a.material) << i;
    }
    ASSERT_EQ(out->materials.size(), in.materials.size());
    for (size_t i = 0; i < in.materials.size(); ++i) {
        const GltfMaterial &a = in.materials[i], &b = out->materials[i];
        EXPECT_EQ(b.name, a.name);
        EXPECT_EQ(b.base_color_factor, a.base_color_factor) << i;
        EXPECT_EQ(b.base_color_image, a.base_color_image) << i;
        EXPECT_EQ(b.alpha_mode, a.alpha_mode) << i;
        EXPECT_FLOAT_EQ(b.alpha_cutoff, a.alpha_cutoff) << i;
        EXPECT_EQ(b.double_sided, a.double_sided) << i;
        EXPECT_EQ(b.emissive_factor, a.emissive_factor) << i;
        EXPECT_FLOAT_EQ(b.roughness, a.roughness) << i;
        EXPECT_FLOAT_EQ(b.metallic, a.metallic) << i;
    }
    ASSERT_EQ(out->images.size(), in.images.size());
    for (size_t i = 0; i < in.images.size(); ++i) {
        EXPECT_EQ(out->images[i].mime_type, in.images[i].mime_type);
        EXPECT_EQ(out->images[i].name, in.images[i].name);
        EXPECT_EQ(out->images[i].encoded, in.images[i].encoded) << i;
    }
}

TEST(GltfRoundTrip, PositionAccessorsCarryMinMax) {
    const fs::path d = test::scratch_dir("gltf_minmax");
    ASSERT_TRUE(write_glb(sample_scene(), d / "s.glb").ok());
    const std::string bytes = test::read_text(d / "s.glb");
    // The quad's bounds, as tinygltf serialises them in the JSON chunk.
    EXPECT_NE(bytes.find(R"("max":[1.0,3.5,0.5])"), std::string::npos);
    EXPECT_NE(bytes.find(R"("min":[-1.0,2.0,0.5])"), std::string::npos);
    EXPECT_NE(bytes.find(R"("mimeType":"image/png")"), std::string::npos);
}

TEST(GltfRoundTrip, RejectsInvalidSceneWithoutWritingAFile) {
    const fs::path d = test::scratch_dir("gltf_write_invalid");
    GltfScene s = sample_scene();
    s.primitives[2].indices = {0, 1, 5};
    auto w = write_glb(s, d / "bad.glb");
    ASSERT_FALSE(w.ok());
    EXPECT_EQ(w.error().str(), "bad.glb: primitive 2 ('bare'): index 5 >= 3 vertices");
    EXPECT_FALSE(fs::exists(d / "bad.glb"));
}

TEST(GltfRoundTrip, TruncatedGlbGivesAnErrorNotACrash) {
    const fs::path d = test::scratch_dir("gltf_truncated");
    ASSERT_TRUE(write_glb(sample_scene(), d / "full.glb").ok());
    const std::string full = test::read_text(d / "full.glb");
    ASSERT_GT(full.size(), 200u);
    std::vector<size_t> cuts = {0, 3, 4, 11, 19, 20, 21, 27, full.size() / 3, full.size() / 2, full.size() - 4,
                                full.size() - 1};
    for (size_t c = 24; c < full.size(); c += 97) cuts.push_back(c);
    for (size_t cut : cuts) {
        std::ofstream(d / "cut.glb", std::ios::binary | std::ios::trunc).write(full.data(), std::streamsize(cut));
        Diagnostics diag;
        auto r = read_gltf(d / "cut.glb", GltfLimits{}, diag);
        EXPECT_FALSE(r.ok()) << "cut at " << cut;
    }
    // The header's length field is what a short file contradicts.
    std::ofstream(d / "cut.glb", std::ios::binary | std::ios::trunc).write(full.data(), std::streamsize(full.size() - 1));
    Diagnostics diag;
    auto r = read_gltf(d / "cut.glb", GltfLimits{}, diag);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "cut.glb: offset 0x8: truncated GLB: header says " + std::to_string(full.size()) +
                                   " bytes, the file has " + std::to_string(full.size() - 1));
}
