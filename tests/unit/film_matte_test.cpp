// tests/unit/film_matte_test.cpp — Cryptomatte's ranking filter on hand-made samples: coverage is
// weight / total weight, ranks sorted by coverage (ties by id bits), top `levels` kept, odd level
// counts pad the last quad with zeros, ids past the per-pixel capacity are dropped.
#include <gtest/gtest.h>

#include "renderer/film/matte_film.h"

using namespace md3r;

namespace {
float at(const FrameImage& img, const std::string& name, int i = 0) {
    const OutputChannel* c = img.find(name);
    EXPECT_NE(c, nullptr) << name;
    return c ? c->data[i] : -1.0f;
}
void add_sample(PixelMattes& m, float object, float material, float asset, float w, bool hit = true) {
    const float ids[3] = {object, material, asset};
    m.add(ids, hit, w);
}
const std::array<std::string, 3> kLayers{"CryptoObject", "CryptoMaterial", "CryptoAsset"};
}  // namespace

TEST(FilmMatte, CoverageIsWeightOverTotalSortedDescending) {
    PixelMattes m;
    add_sample(m, 1.0f, 5.0f, 7.0f, 0.5f);
    add_sample(m, 2.0f, 5.0f, 7.0f, 1.0f);
    add_sample(m, 1.0f, 6.0f, 7.0f, 0.25f);
    add_sample(m, 0.0f, 0.0f, 0.0f, 0.25f, false);  // background: only the total
    add_sample(m, 3.0f, 6.0f, 7.0f, 0.0f);           // zero weight: nothing
    MatteFilm film(1, 1, 6);
    film.store(0, 0, m);
    FrameImage img;
    film.append_channels(img, kLayers);
    ASSERT_EQ(img.channels.size(), 3u * 3u * 4u);
    EXPECT_FALSE(img.channels[0].half);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject00.R"), 2.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject00.G"), 0.5f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject00.B"), 1.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject00.A"), 0.375f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject01.R"), 0.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject01.G"), 0.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoMaterial00.R"), 5.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoMaterial00.G"), 0.75f);
    EXPECT_FLOAT_EQ(at(img, "CryptoMaterial00.B"), 6.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoMaterial00.A"), 0.125f);
    EXPECT_FLOAT_EQ(at(img, "CryptoAsset00.R"), 7.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoAsset00.G"), 0.875f);  // = the pixel's alpha
}

TEST(FilmMatte, KeepsTheTopLevelsAndPadsAnOddLevelCount) {
    PixelMattes m;
    for (int i = 1; i <= 5; ++i) add_sample(m, static_cast<float>(i), 1.0f, 1.0f, static_cast<float>(i));
    MatteFilm film(2, 1, 3);  // 3 levels: quads 00 and 01, 01.B/A stay 0
    film.store(1, 0, m);
    FrameImage img;
    film.append_channels(img, kLayers);
    ASSERT_EQ(img.channels.size(), 3u * 2u * 4u);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject00.R", 1), 5.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject00.B", 1), 4.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject01.R", 1), 3.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject01.G", 1), 3.0f / 15.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject01.B", 1), 0.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject01.A", 1), 0.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject00.R", 0), 0.0f);  // pixel 0 never stored
}

TEST(FilmMatte, EqualCoverageRanksBySmallerIdBitsWhateverTheSampleOrder) {
    PixelMattes a, b;
    add_sample(a, 3.0f, 1.0f, 1.0f, 1.0f);
    add_sample(a, 2.0f, 1.0f, 1.0f, 1.0f);
    add_sample(b, 2.0f, 1.0f, 1.0f, 1.0f);
    add_sample(b, 3.0f, 1.0f, 1.0f, 1.0f);
    MatteFilm film(2, 1, 2);
    film.store(0, 0, a);
    film.store(1, 0, b);
    FrameImage img;
    film.append_channels(img, kLayers);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject00.R", 0), 2.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject00.R", 1), 2.0f);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject00.B", 0), 3.0f);
}

TEST(FilmMatte, IdsPastTheCapacityAreDroppedNotMerged) {
    PixelMattes m;
    for (int i = 0; i < kMatteCapacity + 8; ++i) add_sample(m, static_cast<float>(i + 1), 1.0f, 1.0f, 1.0f);
    EXPECT_EQ(m.size(0), kMatteCapacity);
    EXPECT_EQ(m.size(1), 1);
    EXPECT_FLOAT_EQ(m.total_weight(), static_cast<float>(kMatteCapacity + 8));
    MatteFilm film(1, 1, 2);
    film.store(0, 0, m);
    FrameImage img;
    film.append_channels(img, kLayers);
    EXPECT_FLOAT_EQ(at(img, "CryptoObject00.G"), 1.0f / (kMatteCapacity + 8));
    EXPECT_FLOAT_EQ(at(img, "CryptoMaterial00.G"), 1.0f);
}

TEST(FilmMatte, DisabledFilmAddsNoChannels) {
    MatteFilm film(4, 4, 0);
    EXPECT_FALSE(film.enabled());
    FrameImage img;
    film.append_channels(img, kLayers);
    EXPECT_TRUE(img.channels.empty());
}
