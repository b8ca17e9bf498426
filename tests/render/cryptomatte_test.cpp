// tests/render/cryptomatte_test.cpp — Cryptomatte from a real render: per pixel the coverages of a
// layer sum to the pixel's alpha and are sorted; per object the summed coverage over the image is
// its coverage from the id AOV (alpha summed over the pixels of its id) within the edge noise; two objects
// sharing a material name share one material id; mattes are deterministic and off by default.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "renderer/core/cryptomatte.h"
#include "renderer/light/environment.h"
#include "renderer/light/sun.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {

namespace {

struct MatteScene {
    TestScene ts;
    float ground = crypto_id("ground"), left = crypto_id("left"), right = crypto_id("right");
    float shiny = crypto_id("shiny"), matte = crypto_id("matte");

    MatteScene() {
        uint32_t next_object = 0;
        auto named = [&](TriangleMesh m, float object, float material, float asset) {
            m.object_id = next_object++;  // the id AOV's object index, in the order added
            m.crypto[0] = object;
            m.crypto[1] = material;
            m.crypto[2] = asset;
            return m;
        };
        ts.add(named(make_ground(0.0f, 20.0f), ground, matte, crypto_id("ground")), lambert(vec3(0.5f)));
        Material glossy;
        glossy.base_factor = vec3(0.7f, 0.3f, 0.2f);
        glossy.roughness = 0.3f;
        const float spheres = crypto_id("spheres");
        ts.add(named(make_icosphere(vec3(-1.1f, 1, 0), 1.0f, 2, true), left, shiny, spheres), glossy, true);
        ts.add(named(make_icosphere(vec3(1.1f, 1, 0), 1.0f, 2, true), right, shiny, spheres), glossy, true);
        EXPECT_TRUE(ts.commit());
        ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(0.3f, 0.4f, 0.6f)));
        ts.scene.lights.push_back(std::make_shared<SunLight>(vec3(1, 2, 1), 0.53f, vec3(3.0f)));
        look(ts.scene.camera, vec3(0, 1.6f, 6), vec3(0, 0.9f, 0), vec3(0, 1, 0), 40.0f);
    }
    RenderSettings settings() const {
        RenderSettings s;
        s.width = 64;
        s.height = 40;
        s.spp = 16;
        s.seed = 5;
        s.max_depth = 2;
        s.cryptomatte_levels = 6;
        return s;
    }
};

const char* kRank[6][2] = {{"00.R", "00.G"}, {"00.B", "00.A"}, {"01.R", "01.G"},
                           {"01.B", "01.A"}, {"02.R", "02.G"}, {"02.B", "02.A"}};

// Per-id summed coverage over the image of one layer, decoded by the spec.
std::map<float, double> coverage_by_id(const FrameImage& img, const std::string& layer) {
    std::map<float, double> out;
    for (int r = 0; r < 6; ++r) {
        const auto& ids = channel(img, (layer + kRank[r][0]).c_str());
        const auto& cov = channel(img, (layer + kRank[r][1]).c_str());
        for (size_t i = 0; i < ids.size(); ++i)
            if (cov[i] > 0.0f) out[ids[i]] += cov[i];
    }
    return out;
}

}  // namespace

TEST(Cryptomatte, ChannelsAreFloatQuadsPerLayer) {
    MatteScene m;
    const FrameImage img = m.ts.render(m.settings());
    for (const char* layer : {"CryptoObject", "CryptoMaterial", "CryptoAsset"})
        for (const char* q : {"00", "01", "02"})
            for (const char* c : {".R", ".G", ".B", ".A"}) {
                const OutputChannel* ch = img.find(std::string(layer) + q + c);
                ASSERT_NE(ch, nullptr) << layer << q << c;
                EXPECT_FALSE(ch->half);
            }
    EXPECT_EQ(img.find("CryptoObject03.R"), nullptr);
}

TEST(Cryptomatte, CoveragesOfEveryPixelSumToAlphaAndAreRanked) {
    MatteScene m;
    const FrameImage img = m.ts.render(m.settings());
    const auto& alpha = channel(img, "A");
    int partial = 0;
    for (const std::string layer : {"CryptoObject", "CryptoMaterial", "CryptoAsset"})
        for (size_t i = 0; i < alpha.size(); ++i) {
            double sum = 0.0;
            float prev = 2.0f;
            for (int r = 0; r < 6; ++r) {
                const float id = channel(img, (layer + kRank[r][0]).c_str())[i];
                const float cov = channel(img, (layer + kRank[r][1]).c_str())[i];
                ASSERT_TRUE(std::isfinite(id) && std::isfinite(cov));
                EXPECT_GE(cov, 0.0f);
                EXPECT_LE(cov, prev) << layer << " pixel " << i << " rank " << r;
                EXPECT_EQ(cov == 0.0f, id == 0.0f) << layer << " pixel " << i << " rank " << r;
                prev = cov;
                sum += cov;
            }
            EXPECT_NEAR(sum, alpha[i], 1e-5) << layer << " pixel " << i;
            partial += sum > 0.01 && sum < 0.99;
        }
    EXPECT_GT(partial, 10) << "the horizon and the sky silhouettes give anti-aliased coverage";
}

TEST(Cryptomatte, ObjectCoverageMatchesTheIdAov) {
    MatteScene m;
    const FrameImage img = m.ts.render(m.settings());
    const auto cov = coverage_by_id(img, "CryptoObject");
    // id.object is the object id + 1 of the pixel's hit sample nearest its centre (background
    // samples never win, so a silhouette pixel takes the object's id whatever its coverage): the
    // object's coverage from the id AOV is the alpha summed over the pixels of its id.
    std::map<float, double> count;
    const float ids[3] = {m.ground, m.left, m.right};
    const auto& id_object = channel(img, "id.object");
    const auto& alpha = channel(img, "A");
    for (size_t i = 0; i < id_object.size(); ++i)
        if (id_object[i] > 0.0f) count[ids[static_cast<int>(id_object[i]) - 1]] += alpha[i];
    ASSERT_EQ(cov.size(), 3u);
    for (float id : ids) {
        ASSERT_GT(count[id], 100.0);
        // Edge pixels differ (a filtered fraction against one sample), on average by nothing.
        std::printf("object %s: Cryptomatte coverage %.2f, id AOV x alpha %.2f pixels\n", crypto_id_hex(id).c_str(),
                    cov.at(id), count[id]);
        EXPECT_NEAR(cov.at(id), count[id], 0.015 * count[id]) << crypto_id_hex(id);
    }
    // The two spheres share the material "shiny" and the asset "spheres".
    const auto mat = coverage_by_id(img, "CryptoMaterial");
    EXPECT_NEAR(mat.at(m.shiny), cov.at(m.left) + cov.at(m.right), 1e-2);
    EXPECT_NEAR(mat.at(m.matte), cov.at(m.ground), 1e-2);
    EXPECT_NEAR(coverage_by_id(img, "CryptoAsset").at(crypto_id("spheres")), mat.at(m.shiny), 1e-2);
}

TEST(Cryptomatte, DeterministicForAnyThreadCountAndOffByDefault) {
    MatteScene m;
    RenderSettings s = m.settings();
    s.threads = 1;
    const FrameImage a = m.ts.render(s);
    s.threads = 2;
    s.tile_size = 7;
    const FrameImage b = m.ts.render(s);
    for (const auto& c : a.channels) {
        if (c.name.rfind("Crypto", 0) == 0) {
            EXPECT_EQ(c.data, channel(b, c.name.c_str())) << c.name;
        }
    }
    s.cryptomatte_levels = 0;
    for (const auto& c : m.ts.render(s).channels) EXPECT_NE(c.name.rfind("Crypto", 0), 0u) << c.name;
    EXPECT_EQ(RenderSettings{}.cryptomatte_levels, 0);
}

// Adaptive sampling renders a pixel in passes and keeps its mattes in between (PixelMattes::Saved):
// with a threshold no pixel meets, every pixel gets all its samples over four passes, and every
// channel, the mattes included, is bit for bit that of one uniform pass.
TEST(Cryptomatte, MattesKeptExactlyAcrossAdaptivePasses) {
    MatteScene m;
    RenderSettings s = m.settings();
    s.spp = 32;
    s.min_spp = 4;  // passes [0,4) [4,8) [8,16) [16,32)
    s.adaptive = true;
    s.noise_threshold = 0.0f;
    auto passes = m.ts.render(s);
    s.adaptive = false;
    auto uniform = m.ts.render(s);
    ASSERT_GT(uniform.channels.size(), 20u);
    for (const auto& ch : uniform.channels) {
        const OutputChannel* other = passes.find(ch.name);
        ASSERT_NE(other, nullptr) << ch.name;
        EXPECT_EQ(other->data, ch.data) << ch.name;
    }
    EXPECT_NE(passes.find("spp"), nullptr);
}

}  // namespace md3r::test
