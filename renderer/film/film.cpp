// renderer/film/film.cpp — pixel accumulation and channel resolve.
#include "renderer/film/film.h"

#include <algorithm>
#include <cmath>

namespace md3r {

Film::Film(int width, int height)
    : w_(std::max(width, 0)), h_(std::max(height, 0)), px_(static_cast<size_t>(w_) * h_) {}

void Film::add(int x, int y, const FilmSample& s, vec2 offset, float weight) {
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
    if (s.hit) {
        p.albedo += weight * s.albedo;
        p.normal += weight * s.normal;
        const float d2 = glm::dot(offset, offset);
        if (d2 < p.best_d2) {
            p.best_d2 = d2;
            p.depth = s.depth;
            for (int i = 0; i < 3; ++i) p.ids[i] = s.ids[i];
            p.motion = s.motion;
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
        img.channels[14].data[i] = p.motion.x;
        img.channels[15].data[i] = p.motion.y;
        img.channels[16].data[i] = -p.motion.x;  // linear motion across the frame: back = -forward
        img.channels[17].data[i] = -p.motion.y;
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

}  // namespace md3r
