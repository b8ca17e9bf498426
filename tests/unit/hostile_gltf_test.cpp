// tests/unit/hostile_gltf_test.cpp — hostile glTF JSON: nesting deeper than the JSON reader's depth
// limit is refused with a located error instead of recursing without bound. Buffer/image URIs with
// "..", absolute paths and symlinks are pinned by GltfImport.RefusesBufferUriThatEscapesTheSceneFolder,
// GltfImport.RefusesAbsoluteEncodedDotDotAndSymlinkedUris and GltfImport.RefusesImageUriThatEscapesTheSceneFolder.
#include <gtest/gtest.h>


#include <cstdio>
#include <fstream>
#include <string>

#include "loaders/gltf/gltf_reader.h"
#include "loaders/gltf/json_lite.h"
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

TEST(HostileGltf, JsonOfMoreThanAMillionValuesIsRefusedBeforeEitherDomIsBuilt) {
    // 60 MiB of "0," took 5.8 GB of parse memory before the bound (about 190 bytes a value over
    // the two DOMs). The document below is small, the count is what matters: the root object,
    // "asset", its object, "version" (a key, not a value), "2.0", "extras" and its array = 4
    // values, then n zeros.
    auto dir = test::scratch_dir("hostile_gltf_values");
    auto doc = [](size_t zeros) {
        std::string json = "{\"asset\":{\"version\":\"2.0\"},\"extras\":[";
        json.reserve(json.size() + 2 * zeros + 2);
        for (size_t i = 0; i < zeros; ++i) json += i ? ",0" : "0";
        return json + "]}";
    };
    constexpr size_t kOther = 4;
    std::ofstream(dir / "many.gltf") << doc(json_lite::kMaxValues - kOther + 1);
    std::ofstream(dir / "at_limit.gltf") << doc(json_lite::kMaxValues - kOther);
    Diagnostics d;
    auto over = read_gltf(dir / "many.gltf", {}, d);
    ASSERT_FALSE(over.ok());
    EXPECT_NE(over.error().str().find("invalid JSON: more than 1000000 values"), std::string::npos)
        << over.error().str();
    EXPECT_EQ(over.error().str().rfind("many.gltf: offset 0x", 0), 0u) << over.error().str();
    auto at = read_gltf(dir / "at_limit.gltf", {}, d);
    EXPECT_TRUE(at.ok()) << at.error().str();
}

TEST(HostileGltf, ImagesSharingOneBufferViewAreHeldToTheImageByteLimit) {
    // Each image naming a buffer view gets its own copy of the view: before the limit, a 1.4 MB
    // file of 400 images of one 1 MB view held 830 MB. Here: a 4104-byte view (a PNG signature and
    // zeros) and a limit of 10000 bytes, so two images fit and the third is refused.
    auto dir = test::scratch_dir("hostile_gltf_images");
    std::string bin = "\x89PNG\r\n\x1a\n";
    bin.resize(4104, '\0');
    std::ofstream(dir / "view.bin", std::ios::binary) << bin;
    auto doc = [](int images) {
        std::string json = R"({"asset":{"version":"2.0"},"buffers":[{"uri":"view.bin","byteLength":4104}],)"
                           R"("bufferViews":[{"buffer":0,"byteLength":4104}],"images":[)";
        for (int i = 0; i < images; ++i) json += std::string(i ? "," : "") + R"({"bufferView":0,"mimeType":"image/png"})";
        return json + "]}";
    };
    std::ofstream(dir / "two.gltf") << doc(2);
    std::ofstream(dir / "many.gltf") << doc(400);
    GltfLimits limits;
    limits.max_image_bytes = 10000;
    Diagnostics d;
    auto two = read_gltf(dir / "two.gltf", limits, d);
    ASSERT_TRUE(two.ok()) << two.error().str();
    ASSERT_EQ(two->images.size(), 2u);
    EXPECT_EQ(two->images[1].encoded.size(), 4104u);
    EXPECT_EQ(two->images[1].mime_type, "image/png");
    auto many = read_gltf(dir / "many.gltf", limits, d);
    ASSERT_FALSE(many.ok());
    EXPECT_EQ(many.error().str(),
              "many.gltf: image 2 (4104 bytes) takes the file's images past the limit of 10000 bytes (1792 left)");
}

// The process's peak RSS in MB (VmHWM), and a reset of it to the current RSS (Linux clear_refs 5).
double peak_rss_mb() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
    return -1.0;
}
bool reset_peak_rss() {
    std::ofstream out("/proc/self/clear_refs");
    out << "5";
    out.flush();
    return out.good();
}

TEST(HostileGltf, ImagesAreNotAllHeldTwiceWhileTheFileIsConverted) {
    // Four external 16 MiB images (kept encoded). tinygltf holds them all (64 MiB) when conversion
    // starts; copying each into the scene and releasing it at once keeps the peak near 64 + 16 MiB,
    // where copying them all first reached 128 MiB (the peak is reset before the read).
    auto dir = test::scratch_dir("hostile_gltf_image_peak");
    constexpr size_t kImage = 16u << 20;
    std::string json = R"({"asset":{"version":"2.0"},"images":[)";
    for (int i = 0; i < 4; ++i) {
        std::string name = "i";  // appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "i" + s
        name += std::to_string(i);
        name += ".png";
        {
            std::string png = "\x89PNG\r\n\x1a\n";
            png.resize(kImage, char(i + 1));
            std::ofstream(dir / name, std::ios::binary) << png;
        }
        json += i ? "," : "";
        json += R"({"uri":")";
        json += name;
        json += R"("})";
    }
    std::ofstream(dir / "four.gltf") << json + "]}";
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer keeps freed blocks in quarantine: peak RSS is not the reader's own peak";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    GTEST_SKIP() << "AddressSanitizer keeps freed blocks in quarantine: peak RSS is not the reader's own peak";
#endif
#endif
    if (!reset_peak_rss() || peak_rss_mb() < 0) GTEST_SKIP() << "no /proc/self/clear_refs or VmHWM here";
    const double before_mb = peak_rss_mb();
    Diagnostics d;
    auto g = read_gltf(dir / "four.gltf", GltfLimits{}, d);
    ASSERT_TRUE(g.ok()) << g.error().str();
    ASSERT_EQ(g->images.size(), 4u);
    for (const auto& im : g->images) EXPECT_EQ(im.encoded.size(), kImage);
    const double grew_mb = peak_rss_mb() - before_mb;
    EXPECT_LT(grew_mb, 96.0) << "peak grew by " << grew_mb << " MB for 64 MiB of images";
    EXPECT_GT(grew_mb, 60.0) << "the images themselves take 64 MiB; the measurement is broken";
    std::printf("peak RSS grew by %.1f MB reading 64 MiB of images\n", grew_mb);
}

}  // namespace
