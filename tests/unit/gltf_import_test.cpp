// Tests for loaders/gltf read_gltf on hand-written .gltf files: node hierarchy flattening,
// mirroring transforms, index types, URI sandboxing, accessor/bufferView bounds, limits.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "loaders/gltf/gltf_reader.h"
#include "tests/support/test_data.h"

using namespace md3r;
namespace fs = std::filesystem;

namespace {

// Little-endian byte builder for .bin files.
struct Bin {
    std::vector<unsigned char> bytes;
    void f32(float v) { unsigned char b[4]; std::memcpy(b, &v, 4); bytes.insert(bytes.end(), b, b + 4); }
    void vec3(float x, float y, float z) { f32(x); f32(y); f32(z); }
    void u16(uint16_t v) { bytes.push_back(uint8_t(v)); bytes.push_back(uint8_t(v >> 8)); }
    void u8(uint8_t v) { bytes.push_back(v); }
    void pad4() { while (bytes.size() % 4) bytes.push_back(0); }
};

void write_file(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}
void write_file(const fs::path& p, const std::vector<unsigned char>& b) {
    std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

// One triangle (0,0,0) (1,0,0) (0,1,0), normal +Z, uint16 indices 0 1 2: bin layout
// [0,36) positions, [36,72) normals, [72,78) indices (+2 pad).
Bin triangle_bin() {
    Bin b;
    b.vec3(0, 0, 0); b.vec3(1, 0, 0); b.vec3(0, 1, 0);
    b.vec3(0, 0, 1); b.vec3(0, 0, 1); b.vec3(0, 0, 1);
    b.u16(0); b.u16(1); b.u16(2);
    b.pad4();
    return b;
}

// glTF JSON for triangle_bin() with the given "nodes"/"scenes" text and buffer uri.
std::string triangle_gltf(const std::string& nodes, const std::string& uri = "tri.bin",
                          const std::string& position_count = "3", const std::string& mode = "4") {
    return R"({"asset":{"version":"2.0"},
  "buffers":[{"uri":")" + uri + R"(","byteLength":80}],
  "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},
                 {"buffer":0,"byteOffset":36,"byteLength":36},
                 {"buffer":0,"byteOffset":72,"byteLength":6}],
  "accessors":[{"bufferView":0,"componentType":5126,"count":)" + position_count + R"(,"type":"VEC3"},
               {"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"},
               {"bufferView":2,"componentType":5123,"count":3,"type":"SCALAR"}],
  "meshes":[{"name":"tri","primitives":[{"attributes":{"POSITION":0,"NORMAL":1},"indices":2,"mode":)" + mode + R"(}]}],
  )" + nodes + "}";
}

fs::path write_triangle_scene(const std::string& dir, const std::string& nodes) {
    fs::path d = test::scratch_dir(dir);
    write_file(d / "tri.bin", triangle_bin().bytes);
    write_file(d / "prop.gltf", triangle_gltf(nodes));
    return d / "prop.gltf";
}

void expect_vec3(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

}  // namespace

TEST(GltfImport, FlattensParentTrsAndChildTranslationToWorldPositions) {
    // Parent: T(1,2,3) · R(90° about +Y) · S(2); child: T(0,0,1). By hand, p → R(2·(p + (0,0,1))) + (1,2,3)
    // with R(x,y,z) = (z, y, -x): (0,0,0)→(3,2,3), (1,0,0)→(3,2,1), (0,1,0)→(3,4,3); normal +Z → +X.
    const double s = std::sqrt(0.5);
    const std::string nodes = R"("scene":0,"scenes":[{"nodes":[0]}],
      "nodes":[{"translation":[1,2,3],"rotation":[0,)" + std::to_string(s) + "," + "0," + std::to_string(s) +
                              R"(],"scale":[2,2,2],"children":[1]},
               {"translation":[0,0,1],"mesh":0}])";
    Diagnostics diag;
    auto scene = read_gltf(write_triangle_scene("gltf_hierarchy", nodes), GltfLimits{}, diag);
    ASSERT_TRUE(scene.ok()) << scene.error().str();
    ASSERT_EQ(scene->primitives.size(), 1u);
    const GltfPrimitive& p = scene->primitives[0];
    ASSERT_EQ(p.positions.size(), 3u);
    expect_vec3(p.positions[0], {3, 2, 3});
    expect_vec3(p.positions[1], {3, 2, 1});
    expect_vec3(p.positions[2], {3, 4, 3});
    ASSERT_EQ(p.normals.size(), 3u);
    for (const auto& n : p.normals) expect_vec3(n, {1, 0, 0});
    EXPECT_EQ(p.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(diag.warning_count(), 0u);
}

TEST(GltfImport, AppliesColumnMajorNodeMatrix) {
    // matrix = translation (5,0,0) with a non-uniform scale (1,3,1): column-major, last column first 3 = T.
    const std::string nodes = R"("scenes":[{"nodes":[0]}],
      "nodes":[{"matrix":[1,0,0,0, 0,3,0,0, 0,0,1,0, 5,0,0,1],"mesh":0}])";
    Diagnostics diag;
    auto scene = read_gltf(write_triangle_scene("gltf_matrix", nodes), GltfLimits{}, diag);
    ASSERT_TRUE(scene.ok()) << scene.error().str();
    const GltfPrimitive& p = scene->primitives.at(0);
    expect_vec3(p.positions[1], {6, 0, 0});
    expect_vec3(p.positions[2], {5, 3, 0});
}

TEST(GltfImport, NegativeScaleMirrorsAndFlipsWinding) {
    const std::string nodes = R"("scenes":[{"nodes":[0]}],"nodes":[{"scale":[-1,1,1],"mesh":0}])";
    Diagnostics diag;
    auto scene = read_gltf(write_triangle_scene("gltf_mirror", nodes), GltfLimits{}, diag);
    ASSERT_TRUE(scene.ok()) << scene.error().str();
    const GltfPrimitive& p = scene->primitives.at(0);
    expect_vec3(p.positions[1], {-1, 0, 0});
    EXPECT_EQ(p.indices, (std::vector<uint32_t>{0, 2, 1}));
    // The front face (CCW) still faces the shading normal: geometric normal · normal > 0.
    const glm::vec3 a = p.positions[p.indices[0]], b = p.positions[p.indices[1]], c = p.positions[p.indices[2]];
    const glm::vec3 g = glm::cross(b - a, c - a);
    EXPECT_GT(glm::dot(g, p.normals[0]), 0.0f);
    expect_vec3(p.normals[0], {0, 0, 1});
}

TEST(GltfImport, ReadsUint8IndicesAndNonIndexedPrimitivesAndLeavesMissingNormalsEmpty) {
    fs::path d = test::scratch_dir("gltf_index_types");
    Bin b;
    b.vec3(0, 0, 0); b.vec3(1, 0, 0); b.vec3(0, 1, 0); b.vec3(1, 1, 0);  // 48 bytes
    b.u8(0); b.u8(1); b.u8(3); b.u8(0); b.u8(3); b.u8(2);                // 6 bytes
    b.pad4();
    write_file(d / "quad.bin", b.bytes);
    write_file(d / "quad.gltf", std::string(R"({"asset":{"version":"2.0"},
      "buffers":[{"uri":"quad.bin","byteLength":56}],
      "bufferViews":[{"buffer":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":6}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
                   {"bufferView":1,"componentType":5121,"count":6,"type":"SCALAR"},
                   {"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1},{"attributes":{"POSITION":2}}]}],
      "scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}]})"));
    Diagnostics diag;
    auto scene = read_gltf(d / "quad.gltf", GltfLimits{}, diag);
    ASSERT_TRUE(scene.ok()) << scene.error().str();
    ASSERT_EQ(scene->primitives.size(), 2u);
    EXPECT_EQ(scene->primitives[0].indices, (std::vector<uint32_t>{0, 1, 3, 0, 3, 2}));
    EXPECT_TRUE(scene->primitives[0].normals.empty());
    EXPECT_EQ(scene->primitives[1].indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(scene->primitives[1].positions.size(), 3u);
}

TEST(GltfImport, SkipsNonTrianglePrimitivesWithAWarning) {
    fs::path d = test::scratch_dir("gltf_lines");
    write_file(d / "tri.bin", triangle_bin().bytes);
    write_file(d / "prop.gltf", triangle_gltf(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}])", "tri.bin", "3", "1"));
    Diagnostics diag;
    auto scene = read_gltf(d / "prop.gltf", GltfLimits{}, diag);
    ASSERT_TRUE(scene.ok()) << scene.error().str();
    EXPECT_TRUE(scene->primitives.empty());
    EXPECT_TRUE(diag.contains("primitive mode 1 is not triangles")) << diag.items().size();
}

TEST(GltfImport, RefusesBufferUriThatEscapesTheSceneFolder) {
    fs::path root = test::scratch_dir("gltf_escape");
    fs::create_directories(root / "scene");
    write_file(root / "outside.bin", triangle_bin().bytes);  // exists, so only the sandbox can refuse it
    write_file(root / "scene" / "prop.gltf", triangle_gltf(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}])",
                                                           "../outside.bin"));
    Diagnostics diag;
    auto scene = read_gltf(root / "scene" / "prop.gltf", GltfLimits{}, diag);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().str(), "prop.gltf: buffer uri '../outside.bin' escapes the scene folder");
}

TEST(GltfImport, RefusesAbsoluteEncodedDotDotAndSymlinkedUris) {
    fs::path root = test::scratch_dir("gltf_escape_variants");
    fs::create_directories(root / "scene");
    write_file(root / "outside.bin", triangle_bin().bytes);
    fs::create_symlink(root / "outside.bin", root / "scene" / "link.bin");
    const std::string nodes = R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}])";
    for (const std::string& uri : {(root / "outside.bin").string(), std::string("%2e%2e/outside.bin"),
                                  std::string("sub/../../outside.bin"), std::string("link.bin"),
                                  std::string("file:///etc/passwd")}) {
        write_file(root / "scene" / "prop.gltf", triangle_gltf(nodes, uri));
        Diagnostics diag;
        auto scene = read_gltf(root / "scene" / "prop.gltf", GltfLimits{}, diag);
        ASSERT_FALSE(scene.ok()) << uri;
        EXPECT_EQ(scene.error().str(), "prop.gltf: buffer uri '" + uri + "' escapes the scene folder");
    }
}

TEST(GltfImport, RefusesImageUriThatEscapesTheSceneFolder) {
    fs::path d = test::scratch_dir("gltf_image_escape");
    write_file(d / "tri.bin", triangle_bin().bytes);
    std::string json = triangle_gltf(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
        "images":[{"uri":"../../etc/passwd"}])");
    write_file(d / "prop.gltf", json);
    Diagnostics diag;
    auto scene = read_gltf(d / "prop.gltf", GltfLimits{}, diag);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().str(), "prop.gltf: image uri '../../etc/passwd' escapes the scene folder");
}

TEST(GltfImport, RefusesAccessorCountBeyondItsBufferView) {
    fs::path d = test::scratch_dir("gltf_accessor_overrun");
    write_file(d / "tri.bin", triangle_bin().bytes);
    write_file(d / "prop.gltf", triangle_gltf(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}])", "tri.bin", "4"));
    Diagnostics diag;
    auto scene = read_gltf(d / "prop.gltf", GltfLimits{}, diag);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().str(), "prop.gltf: accessor 0 (POSITION): 4 elements need 48 bytes but its bufferView has 36");
}

TEST(GltfImport, RefusesBufferViewBeyondItsBuffer) {
    fs::path d = test::scratch_dir("gltf_view_overrun");
    write_file(d / "tri.bin", triangle_bin().bytes);
    std::string json = triangle_gltf(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}])");
    json.replace(json.find(R"("byteOffset":72,"byteLength":6)"), 30, R"("byteOffset":72,"byteLength":9)");
    write_file(d / "prop.gltf", json);
    Diagnostics diag;
    auto scene = read_gltf(d / "prop.gltf", GltfLimits{}, diag);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().str(), "prop.gltf: bufferView 2 (bytes 72..81) exceeds buffer 0 (80 bytes)");
}

TEST(GltfImport, RefusesIndexOutOfRange) {
    fs::path d = test::scratch_dir("gltf_bad_index");
    Bin b = triangle_bin();
    b.bytes[76] = 7;  // third index (uint16 at 72 + 4) = 7
    write_file(d / "tri.bin", b.bytes);
    write_file(d / "prop.gltf", triangle_gltf(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}])"));
    Diagnostics diag;
    auto scene = read_gltf(d / "prop.gltf", GltfLimits{}, diag);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().str(), "prop.gltf: accessor 2 (indices): index 7 >= 3 vertices");
}

TEST(GltfImport, EnforcesVertexAndFileSizeLimits) {
    const fs::path file = write_triangle_scene("gltf_limits", R"("scenes":[{"nodes":[0,1]}],
        "nodes":[{"mesh":0},{"mesh":0}])");
    Diagnostics diag;
    GltfLimits limits;
    limits.max_vertices = 5;  // two instances of a 3-vertex mesh
    auto scene = read_gltf(file, limits, diag);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().str(), "prop.gltf: more than 5 vertices (limit)");

    GltfLimits small;
    small.max_file_bytes = fs::file_size(file) + 10;  // the .gltf fits, its 80-byte .bin does not
    auto scene2 = read_gltf(file, small, diag);
    ASSERT_FALSE(scene2.ok());
    EXPECT_NE(scene2.error().str().find("exceeds the remaining size limit of 10 bytes"), std::string::npos)
        << scene2.error().str();
}

TEST(GltfImport, EnforcesTheTriangleLimitOverInstances) {
    const fs::path file = write_triangle_scene("gltf_tri_limit", R"("scenes":[{"nodes":[0,1]}],
        "nodes":[{"mesh":0},{"mesh":0}])");
    Diagnostics diag;
    GltfLimits limits;
    limits.max_triangles = 1;  // two instances of a 1-triangle mesh
    auto scene = read_gltf(file, limits, diag);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().str(), "prop.gltf: more than 1 triangles (limit)");
    limits.max_triangles = 2;
    auto ok = read_gltf(file, limits, diag);
    ASSERT_TRUE(ok.ok()) << ok.error().str();
}

TEST(GltfImport, IgnoresNodeCycles) {
    const fs::path file = write_triangle_scene("gltf_cycle", R"("scenes":[{"nodes":[0]}],
        "nodes":[{"mesh":0,"children":[1]},{"children":[0]}])");
    Diagnostics diag;
    auto scene = read_gltf(file, GltfLimits{}, diag);
    ASSERT_TRUE(scene.ok()) << scene.error().str();
    EXPECT_EQ(scene->primitives.size(), 1u);
    EXPECT_TRUE(diag.contains("reached twice"));
}

TEST(GltfImport, RejectsMalformedJsonWithOffset) {
    fs::path d = test::scratch_dir("gltf_bad_json");
    write_file(d / "prop.gltf", std::string(R"({"asset":{"version":"2.0"},"buffers":[})"));
    Diagnostics diag;
    auto scene = read_gltf(d / "prop.gltf", GltfLimits{}, diag);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().str(), "prop.gltf: offset 0x26: invalid JSON: unexpected character");
}

TEST(GltfImport, KeepsExternalImageBytesAndReadsDataUriBuffersAndMaterials) {
    fs::path d = test::scratch_dir("gltf_external_image");
    fs::create_directories(d / "tex");
    std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 1, 2, 3, 4, 5};  // bytes are kept, not decoded
    write_file(d / "tex" / "wood.png", png);
    // The triangle's buffer inline as base64.
    const std::vector<unsigned char> bin = triangle_bin().bytes;
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string b64;
    for (size_t i = 0; i < bin.size(); i += 3) {
        uint32_t v = uint32_t(bin[i]) << 16 | (i + 1 < bin.size() ? uint32_t(bin[i + 1]) << 8 : 0) |
                     (i + 2 < bin.size() ? uint32_t(bin[i + 2]) : 0);
        b64 += k[(v >> 18) & 63];
        b64 += k[(v >> 12) & 63];
        b64 += i + 1 < bin.size() ? k[(v >> 6) & 63] : '=';
        b64 += i + 2 < bin.size() ? k[v & 63] : '=';
    }
    std::string json = triangle_gltf(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
        "images":[{"uri":"tex/wood.png"}],"textures":[{"source":0}],
        "materials":[{"name":"wood","pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,1],
          "baseColorTexture":{"index":0},"roughnessFactor":0.7,"metallicFactor":0.1},
          "alphaMode":"MASK","alphaCutoff":0.2,"doubleSided":true,"emissiveFactor":[1,0.5,0]}])",
                                     "data:application/octet-stream;base64," + b64);
    json.replace(json.find(R"("mode":4})"), 9, R"("mode":4,"material":0})");
    write_file(d / "prop.gltf", json);
    Diagnostics diag;
    auto scene = read_gltf(d / "prop.gltf", GltfLimits{}, diag);
    ASSERT_TRUE(scene.ok()) << scene.error().str();
    ASSERT_EQ(scene->images.size(), 1u);
    EXPECT_EQ(scene->images[0].mime_type, "image/png");
    ASSERT_EQ(scene->images[0].encoded.size(), png.size());
    EXPECT_EQ(std::memcmp(scene->images[0].encoded.data(), png.data(), png.size()), 0);
    ASSERT_EQ(scene->materials.size(), 1u);
    const GltfMaterial& m = scene->materials[0];
    EXPECT_EQ(m.name, "wood");
    EXPECT_EQ(m.base_color_factor, glm::vec4(0.5f, 0.25f, 1, 1));
    EXPECT_EQ(m.base_color_image, 0);
    EXPECT_FLOAT_EQ(m.roughness, 0.7f);
    EXPECT_FLOAT_EQ(m.metallic, 0.1f);
    EXPECT_EQ(m.alpha_mode, GltfMaterial::AlphaMode::Mask);
    EXPECT_FLOAT_EQ(m.alpha_cutoff, 0.2f);
    EXPECT_TRUE(m.double_sided);
    EXPECT_EQ(m.emissive_factor, glm::vec3(1, 0.5f, 0));
    ASSERT_EQ(scene->primitives.size(), 1u);
    EXPECT_EQ(scene->primitives[0].material, 0);
    expect_vec3(scene->primitives[0].positions[2], {0, 1, 0});
}
