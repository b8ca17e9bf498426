// renderer/film/matte_film.cpp — per-pixel id lists, ranking, and the Cryptomatte channels.
#include "renderer/film/matte_film.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace md3r {

namespace {

uint32_t bits_of(float f) {
    uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}

// Coverage descending; equal coverage: smaller id bits first.
bool ranks_before(const PixelMattes::Entry& a, const PixelMattes::Entry& b) {
    if (a.weight != b.weight) return a.weight > b.weight;
    return bits_of(a.id) < bits_of(b.id);
}

}  // namespace

void PixelMattes::add(const float* ids, bool hit, float weight) {
    if (!(weight > 0.0f)) return;
    total_ += weight;
    if (!hit) return;
    for (int l = 0; l < kCryptoLayers; ++l) {
        auto& list = entries_[l];
        int i = 0;
        while (i < count_[l] && list[i].id != ids[l]) ++i;
        if (i == count_[l]) {
            if (i == kMatteCapacity) continue;  // full: this id's coverage is dropped
            list[i].id = ids[l];
            list[i].weight = 0.0f;
            ++count_[l];
        }
        list[i].weight += weight;
    }
}

PixelMattes::Saved PixelMattes::save() const {
    Saved out;
    out.total = total_;
    for (int l = 0; l < kCryptoLayers; ++l) {
        out.count[l] = static_cast<uint8_t>(count_[l]);
        out.entries.insert(out.entries.end(), entries_[l].begin(), entries_[l].begin() + count_[l]);
    }
    return out;
}

void PixelMattes::restore(const Saved& saved) {
    total_ = saved.total;
    size_t at = 0;
    for (int l = 0; l < kCryptoLayers; ++l) {
        count_[l] = saved.count[l];
        for (int i = 0; i < count_[l]; ++i) entries_[l][i] = saved.entries[at++];
    }
}

MatteFilm::MatteFilm(int width, int height, int levels)
    : w_(std::max(width, 0)), h_(std::max(height, 0)), levels_(std::clamp(levels, 0, kMaxCryptoLevels)) {
    if (levels_ > 0) data_.assign(static_cast<size_t>(w_) * h_ * kCryptoLayers * 2 * levels_, 0.0f);
}

void MatteFilm::store(int x, int y, const PixelMattes& m) {
    if (!enabled() || x < 0 || y < 0 || x >= w_ || y >= h_ || !(m.total_weight() > 0.0f)) return;
    const float inv = 1.0f / m.total_weight();
    for (int l = 0; l < kCryptoLayers; ++l) {
        std::array<PixelMattes::Entry, kMatteCapacity> sorted;
        const int n = m.size(l);
        for (int i = 0; i < n; ++i) sorted[i] = m.entry(l, i);
        std::sort(sorted.begin(), sorted.begin() + n, ranks_before);
        float* out = pixel_ranks(x, y, l);
        for (int r = 0; r < std::min(n, levels_); ++r) {
            out[2 * r] = sorted[r].id;
            out[2 * r + 1] = std::min(1.0f, sorted[r].weight * inv);
        }
    }
}

void MatteFilm::append_channels(FrameImage& image, const std::array<std::string, kCryptoLayers>& layers) const {
    if (!enabled()) return;
    const size_t npix = static_cast<size_t>(w_) * h_;
    const char* comps[4] = {"R", "G", "B", "A"};
    const int quads = (levels_ + 1) / 2;
    for (int l = 0; l < kCryptoLayers; ++l)
        for (int q = 0; q < quads; ++q)
            for (int c = 0; c < 4; ++c) {
                const int rank = 2 * q + c / 2;  // R, G: rank 2q; B, A: rank 2q + 1
                char suffix[16];
                std::snprintf(suffix, sizeof suffix, "%02d.%s", q, comps[c]);
                OutputChannel ch;
                ch.name = layers[l] + suffix;
                ch.half = false;
                ch.data.assign(npix, 0.0f);
                if (rank < levels_)
                    for (size_t i = 0; i < npix; ++i)
                        ch.data[i] = data_[(i * kCryptoLayers + l) * 2 * levels_ + 2 * rank + (c % 2)];
                image.channels.push_back(std::move(ch));
            }
}

}  // namespace md3r
