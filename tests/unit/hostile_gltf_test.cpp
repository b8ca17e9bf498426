// tests/unit/hostile_gltf_test.cpp — hostile glTF JSON: nesting deeper than the JSON reader's depth
// limit is refused with a located error instead of recursing without bound. Buffer/image URIs with
// "..", absolute paths and symlinks are pinned by GltfImport.RefusesBufferUriThatEscapesTheSceneFolder,
// GltfImport.RefusesAbsoluteEncodedDotDotAndSymlinkedUris and GltfImport.RefusesImageUriThatEscapesTheSceneFolder.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "loaders/gltf/gltf_reader.h"
#include "tests/support/test_data.h"

namespace {

using namespace md3r;

TEST(HostileGltf, JsonNestedDeeperThan64LevelsIsRefused) {
    auto dir = test::scratch_dir("hostile_gltf_deep");
    std::string json = "{\"asset\":{\"version\":\"2.0\"},\"extras\":";
    for (int i = 0; i < 100000; ++i) json += "[";
    std::ofstream(dir / "deep.gltf") << json;
    Diagnostics d;
    auto r = read_gltf(dir / "deep.gltf", {}, d);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("nesting deeper than 64"), std::string::npos) << r.error().str();
    EXPECT_EQ(r.error().where.file.find("deep.gltf") == std::string::npos, false) << r.error().str();
}

}  // namespace
