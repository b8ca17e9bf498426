// renderer/texture/texture.cpp — MIP pyramid construction (exact area averaging of straight RGBA,
// each channel on its own, any size), wrap-addressed bilinear lookups, trilinear LOD selection,
// alpha masks.
#include "renderer/texture/texture.h"

#include <algorithm>
#include <cmath>

namespace md3r {
namespace {

// Exact area-average downsample of one axis: n source texels -> m destination texels (m <= n).
// Destination texel i covers source interval [i*n/m, (i+1)*n/m); each source texel is weighted by
// its overlap. `stride` and `count` describe the other axis so one routine serves both passes.
void resample_axis(const std::vector<float>& src, std::vector<float>& dst, int n, int m, int other,
                   bool along_x) {
    // along_x: src is other rows of n texels, dst is other rows of m texels.
    // !along_x: src is n rows of other texels, dst is m rows of other texels.
    dst.assign(static_cast<size_t>(m) * other * 4, 0.0f);
    const double scale = static_cast<double>(n) / m;
    for (int i = 0; i < m; ++i) {
        const double lo = i * scale, hi = (i + 1) * scale;
        const int j0 = static_cast<int>(std::floor(lo));
        const int j1 = std::min(n - 1, static_cast<int>(std::ceil(hi)) - 1);
        for (int j = j0; j <= j1; ++j) {
            const double wgt = (std::min<double>(hi, j + 1) - std::max<double>(lo, j)) / scale;
            if (wgt <= 0.0) continue;
            const float w = static_cast<float>(wgt);
            for (int k = 0; k < other; ++k) {
                const size_t s = along_x ? (static_cast<size_t>(k) * n + j) : (static_cast<size_t>(j) * other + k);
                const size_t d = along_x ? (static_cast<size_t>(k) * m + i) : (static_cast<size_t>(i) * other + k);
                for (int c = 0; c < 4; ++c) dst[4 * d + c] += w * src[4 * s + c];
            }
        }
    }
}

inline int wrap_index(int i, int n) {
    int r = i % n;
    return r < 0 ? r + n : r;
}

inline float wrap01(float v) {
    if (!std::isfinite(v)) return 0.0f;
    float f = v - std::floor(v);
    return f >= 1.0f ? 0.0f : f;
}

}  // namespace

std::shared_ptr<const Texture> Texture::create(const ImageRGBA& image) {
    if (image.empty() ||
        image.pixels.size() < 4 * static_cast<size_t>(image.width) * static_cast<size_t>(image.height))
        return constant(vec4(0.5f, 0.5f, 0.5f, 1.0f));  // unusable image: neutral grey, opaque
    auto tex = std::shared_ptr<Texture>(new Texture());
    Level l0;
    l0.w = image.width;
    l0.h = image.height;
    l0.rgba.resize(image.pixels.size());
    for (size_t i = 0; i < l0.rgba.size(); i += 4) {
        float a = image.pixels[i + 3];
        a = std::isfinite(a) ? std::clamp(a, 0.0f, 1.0f) : 1.0f;
        if (a < 1.0f) tex->has_alpha_ = true;
        for (int c = 0; c < 3; ++c) {
            const float v = image.pixels[i + c];
            l0.rgba[i + c] = std::isfinite(v) ? std::max(v, 0.0f) : 0.0f;  // straight: alpha never touches colour
        }
        l0.rgba[i + 3] = a;
    }
    tex->levels_.push_back(std::move(l0));
    std::vector<float> tmp;
    while (tex->levels_.back().w > 1 || tex->levels_.back().h > 1) {
        const Level& prev = tex->levels_.back();
        Level next;
        next.w = std::max(1, prev.w / 2);
        next.h = std::max(1, prev.h / 2);
        resample_axis(prev.rgba, tmp, prev.w, next.w, prev.h, true);
        resample_axis(tmp, next.rgba, prev.h, next.h, next.w, false);
        tex->levels_.push_back(std::move(next));
    }
    return tex;
}

std::shared_ptr<const Texture> Texture::constant(const vec4& rgba) {
    auto tex = std::shared_ptr<Texture>(new Texture());
    Level l;
    l.w = l.h = 1;
    const float a = std::isfinite(rgba.a) ? std::clamp(rgba.a, 0.0f, 1.0f) : 1.0f;
    l.rgba = {rgba.r, rgba.g, rgba.b, a};
    tex->has_alpha_ = a < 1.0f;
    tex->levels_.push_back(std::move(l));
    return tex;
}

vec4 Texture::bilinear(const Level& l, vec2 st) const {
    const float u = wrap01(st.x) * static_cast<float>(l.w) - 0.5f;
    const float v = wrap01(st.y) * static_cast<float>(l.h) - 0.5f;
    const float fu = std::floor(u), fv = std::floor(v);
    const float ax = u - fu, ay = v - fv;
    const int x0 = wrap_index(static_cast<int>(fu), l.w), x1 = wrap_index(static_cast<int>(fu) + 1, l.w);
    const int y0 = wrap_index(static_cast<int>(fv), l.h), y1 = wrap_index(static_cast<int>(fv) + 1, l.h);
    auto texel = [&](int x, int y) {
        const float* p = l.rgba.data() + 4 * (static_cast<size_t>(y) * l.w + x);
        return vec4(p[0], p[1], p[2], p[3]);
    };
    const vec4 top = texel(x0, y0) * (1.0f - ax) + texel(x1, y0) * ax;
    const vec4 bot = texel(x0, y1) * (1.0f - ax) + texel(x1, y1) * ax;
    return top * (1.0f - ay) + bot * ay;
}

float Texture::lod(vec2 dst_dx, vec2 dst_dy) const {
    const vec2 size(static_cast<float>(levels_[0].w), static_cast<float>(levels_[0].h));
    const float len = std::max(glm::length(dst_dx * size), glm::length(dst_dy * size));
    if (!std::isfinite(len)) return static_cast<float>(levels_.size() - 1);
    if (len <= 1.0f) return 0.0f;
    return std::log2(len);
}

vec4 Texture::sample_lod(vec2 st, float lod) const {
    const int top = static_cast<int>(levels_.size()) - 1;
    if (!(lod > 0.0f)) return bilinear(levels_[0], st);  // also catches NaN
    if (lod >= static_cast<float>(top)) return bilinear(levels_[top], st);
    const int l0 = static_cast<int>(std::floor(lod));
    const float f = lod - static_cast<float>(l0);
    const vec4 a = bilinear(levels_[l0], st);
    if (f <= 0.0f) return a;
    const vec4 b = bilinear(levels_[l0 + 1], st);
    return a * (1.0f - f) + b * f;
}

vec4 Texture::sample(vec2 st, vec2 dst_dx, vec2 dst_dy) const { return sample_lod(st, lod(dst_dx, dst_dy)); }

int Texture::width() const { return levels_[0].w; }
int Texture::height() const { return levels_[0].h; }
int Texture::levels() const { return static_cast<int>(levels_.size()); }
bool Texture::has_alpha() const { return has_alpha_; }
int Texture::level_width(int level) const { return levels_[std::clamp(level, 0, levels() - 1)].w; }
int Texture::level_height(int level) const { return levels_[std::clamp(level, 0, levels() - 1)].h; }

vec3 Texture::average() const {
    const Level& l = levels_[0];
    double sum[3] = {0, 0, 0};
    for (size_t i = 0; i < l.rgba.size(); i += 4)
        for (int c = 0; c < 3; ++c) sum[c] += l.rgba[i + c];
    const double n = std::max<double>(1.0, static_cast<double>(l.rgba.size() / 4));
    return vec3(static_cast<float>(sum[0] / n), static_cast<float>(sum[1] / n), static_cast<float>(sum[2] / n));
}

AlphaMask make_alpha_mask(const ImageRGBA& image, AlphaMask::Func func) {
    AlphaMask m;
    m.func = func;
    if (image.empty() ||
        image.pixels.size() < 4 * static_cast<size_t>(image.width) * static_cast<size_t>(image.height))
        return m;
    m.width = image.width;
    m.height = image.height;
    m.alpha.resize(static_cast<size_t>(image.width) * image.height);
    for (size_t i = 0; i < m.alpha.size(); ++i) {
        float a = image.pixels[4 * i + 3];
        a = std::isfinite(a) ? std::clamp(a, 0.0f, 1.0f) : 1.0f;
        m.alpha[i] = static_cast<uint8_t>(std::lround(a * 255.0f));
    }
    return m;
}

}  // namespace md3r
