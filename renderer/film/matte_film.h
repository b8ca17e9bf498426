// renderer/film/matte_film.h — Cryptomatte's ranking filter (docs/aovs.md, "Cryptomatte").
//
// PixelMattes gathers one pixel's camera samples, all in one go (each pixel is rendered by one tile
// task, its samples in order): per layer (object, material, asset) a fixed-capacity list of the
// distinct ids its samples hit with their summed filter weights, plus the pixel's total filter
// weight (background samples add only to the total, so a pixel's coverages sum to its alpha).
// MatteFilm keeps, per pixel and layer, the `levels` ids of largest coverage (= weight / total
// weight), sorted by coverage descending (ties: smaller id bits first, so the result is
// deterministic), and resolves them to the channels {layer}00.R/G/B/A, {layer}01..., float:
// R = id rank 2k, G = its coverage, B = id rank 2k+1, A = its coverage; 0 where a rank is empty.
//
// Memory: PixelMattes lives on the tile task's stack (3 x kMatteCapacity x 8 bytes); MatteFilm
// holds exactly the output, 3 x levels x 2 floats per pixel (144 bytes at the default 6 levels).
// An id past a pixel's kMatteCapacity distinct ids of a layer is dropped: its coverage is lost,
// never given to another id.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "renderer/core/frame_image.h"

namespace md3r {

inline constexpr int kCryptoLayers = 3;       // object, material, asset
inline constexpr int kMaxCryptoLevels = 16;   // ranks per layer the film can keep
inline constexpr int kMatteCapacity = 32;     // distinct ids per pixel and layer while accumulating

class PixelMattes {
public:
    struct Entry {
        float id;
        float weight;
    };
    // One camera sample: its filter weight and, when it hit a surface, the hit's id per layer.
    void add(const float* ids, bool hit, float weight);
    float total_weight() const { return total_; }
    int size(int layer) const { return count_[layer]; }
    const Entry& entry(int layer, int i) const { return entries_[layer][i]; }

    // Adaptive sampling renders a pixel in several passes; between them its accumulation is kept in
    // this compact form and restored exactly as it was (ids in the same order, the same sums).
    struct Saved {
        std::array<uint8_t, kCryptoLayers> count{};
        float total = 0.0f;
        std::vector<Entry> entries;  // layer 0's, then layer 1's, then layer 2's
    };
    Saved save() const;
    void restore(const Saved& saved);

private:
    // Only the first count_[l] entries of a layer are ever read: left uninitialised, so a pixel
    // without Cryptomatte costs nothing.
    std::array<std::array<Entry, kMatteCapacity>, kCryptoLayers> entries_;
    std::array<int, kCryptoLayers> count_{};
    float total_ = 0.0f;
};

class MatteFilm {
public:
    // levels = 0: disabled (no memory, no channels); else 1..kMaxCryptoLevels.
    MatteFilm(int width, int height, int levels);
    bool enabled() const { return levels_ > 0; }
    // Ranks and stores one pixel's mattes (x, y inside the film).
    void store(int x, int y, const PixelMattes& mattes);
    // Appends {layer}NN.R/G/B/A for the three layers named in `layers` (object, material, asset).
    void append_channels(FrameImage& image, const std::array<std::string, kCryptoLayers>& layers) const;

private:
    float* pixel_ranks(int x, int y, int layer) {
        return data_.data() + ((static_cast<size_t>(y) * w_ + x) * kCryptoLayers + layer) * 2 * levels_;
    }
    int w_, h_, levels_;
    std::vector<float> data_;  // per pixel, per layer: levels x (id, coverage)
};

}  // namespace md3r
