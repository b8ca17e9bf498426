// renderer/film/film.cpp — pixel accumulation and channel resolve.
#include "renderer/film/film.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace md3r {

Film::Film(int width, int height, bool halves)
    : w_(std::max(width, 0)), h_(std::max(height, 0)), px_(static_cast<size_t>(w_) * h_),
      halves_(halves ? 2 * px_.size() : 0) {}

void Film::add(int x, int y, const FilmSample& s, vec2 offset, float weight, int sample_index) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    PixelAccum& p = px_[static_cast<size_t>(y) * w_ + x];
    ++p.samples;
    if (!(weight > 0.0f)) return;
    const vec3& L = s.radiance;  // finite: render_frame rejects (and counts) the rest
    p.weight += weight;
    if (s.catcher) {
        p.catcher_weight += weight;
        p.catcher_occ += weight * s.catcher_occluded;
        p.catcher_unocc += weight * s.catcher_unoccluded;
    } else {
        p.rgb += weight * L;
        p.alpha += weight * s.alpha;
    }
    if (!halves_.empty()) {
        HalfAccum& h = halves_[2 * (static_cast<size_t>(y) * w_ + x) + (sample_index & 1)];
        h.weight += weight;
        if (!s.catcher) h.rgb += weight * L;  // as the beauty: a catcher sample adds weight only
        if (s.hit) {
            h.albedo += weight * s.denoise_albedo;
            h.normal += weight * s.normal;
        }
    }
    if (s.hit) {
        p.albedo += weight * s.albedo;
        p.normal += weight * s.normal;
        const float d2 = glm::dot(offset, offset);
        if (d2 < p.best_d2) {
            p.best_d2 = d2;
            p.depth = s.depth;
            for (int i = 0; i < 3; ++i) p.ids[i] = s.ids[i];
            p.forward = s.forward;
            p.backward = s.backward;
        }
    }
}

FrameImage Film::resolve(bool with_spp) const {
    FrameImage img;
    img.width = w_;
    img.height = h_;
    const size_t n = static_cast<size_t>(w_) * h_;
    const char* names[] = {"R", "G", "B", "A", "albedo.R", "albedo.G", "albedo.B", "N.x", "N.y", "N.z",
                           "Z", "id.object", "id.part", "id.surface", "forward.u", "forward.v",
                           "backward.u", "backward.v"};
    for (int c = 0; c < 18; ++c) {
        OutputChannel ch;
        ch.name = names[c];
        ch.half = c < 10;
        ch.data.assign(n, 0.0f);
        img.channels.push_back(std::move(ch));
    }
    for (size_t i = 0; i < n; ++i) {
        const PixelAccum& p = px_[i];
        img.channels[10].data[i] = kBackgroundDepth;  // until a sample hits
        if (p.weight <= 0.0f) continue;
        const float inv = 1.0f / p.weight;
        float alpha = p.alpha * inv;
        if (p.catcher_weight > 0.0f) {
            // Shadow amount of the catcher: 1 - E_occluded / E_unoccluded (0 when unlit).
            const float shadow =
                p.catcher_unocc > 0.0f ? std::clamp(1.0f - p.catcher_occ / p.catcher_unocc, 0.0f, 1.0f) : 0.0f;
            alpha += shadow * p.catcher_weight * inv;
        }
        const vec3 rgb = p.rgb * inv;
        img.channels[0].data[i] = rgb.r;
        img.channels[1].data[i] = rgb.g;
        img.channels[2].data[i] = rgb.b;
        img.channels[3].data[i] = std::clamp(alpha, 0.0f, 1.0f);
        const vec3 alb = p.albedo * inv;
        img.channels[4].data[i] = alb.r;
        img.channels[5].data[i] = alb.g;
        img.channels[6].data[i] = alb.b;
        const float nl = glm::length(p.normal);
        const vec3 nn = nl > 0.0f ? p.normal / nl : vec3(0.0f);
        img.channels[7].data[i] = nn.x;
        img.channels[8].data[i] = nn.y;
        img.channels[9].data[i] = nn.z;
        if (p.best_d2 < 1e30f) img.channels[10].data[i] = p.depth;
        img.channels[11].data[i] = p.ids[0];
        img.channels[12].data[i] = p.ids[1];
        img.channels[13].data[i] = p.ids[2];
        img.channels[14].data[i] = p.forward.x;
        img.channels[15].data[i] = p.forward.y;
        img.channels[16].data[i] = p.backward.x;
        img.channels[17].data[i] = p.backward.y;
    }
    if (with_spp) {
        OutputChannel spp;
        spp.name = "spp";
        spp.data.resize(n);
        for (size_t i = 0; i < n; ++i) spp.data[i] = static_cast<float>(px_[i].samples);
        img.channels.push_back(std::move(spp));
    }
    return img;
}

void Film::append_half_channels(FrameImage& img) const {
    if (halves_.empty()) return;
    const size_t n = px_.size();
    const char* comp[3][3] = {{"R", "G", "B"}, {"albedo.R", "albedo.G", "albedo.B"}, {"N.x", "N.y", "N.z"}};
    for (int half = 0; half < 2; ++half)
        for (int kind = 0; kind < 3; ++kind)
            for (int c = 0; c < 3; ++c) {
                OutputChannel ch;
                ch.name = "half" + std::to_string(half) + "." + comp[kind][c];
                ch.half = kind != 0;  // colour in float: the variance estimate needs the precision
                ch.data.assign(n, 0.0f);
                for (size_t i = 0; i < n; ++i) {
                    const HalfAccum& h = halves_[2 * i + half];
                    if (!(h.weight > 0.0f)) continue;
                    const vec3& v = kind == 0 ? h.rgb : (kind == 1 ? h.albedo : h.normal);
                    ch.data[i] = v[c] / h.weight;
                }
                img.channels.push_back(std::move(ch));
            }
}

}  // namespace md3r
