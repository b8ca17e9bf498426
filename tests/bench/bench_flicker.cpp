// tests/bench/bench_flicker.cpp — frame-to-frame flicker on the static ground of a MOVING shot
// (issue 16's turntable target; docs/denoiser.md "Flicker on a turntable"), from two renders of the
// same sequence with different seeds, no reference needed.
//
// For frame f and its ground pixel x, the difference to the next frame where the same surface
// point is seen, D_f(x) = I_f+1(x + forward(x)) - I_f(x) (bilinear in frame f+1; forward.u/v in
// pixels, +v up), holds the real change of the image (the orbit, the light on the ground) and the
// temporal noise. The real change is the same in both seeds' sequences, so D_A - D_B is noise
// alone, and flicker = RMS(D_A - D_B) / sqrt(2) is what one sequence's frame-to-frame differences
// carry beyond the real change. The motion and the pixel masks come from sequence A, so both
// sequences are measured on the same pixels. A pixel counts when it and its 3x3 in frame f, and the
// four bilinear taps in frame f+1, all show the same static surface (the ground or a prop; not a
// character, not the sky): the ground away from silhouettes, the horizon and disocclusions.
//   bench_flicker A.####.exr B.####.exr FIRST LAST [--prefix noisy.]   (patterns: #### or %04d)
// --prefix: the colour channels read (default "": R,G,B; "noisy." the raw beauty of a --denoise frame).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "renderer/farm/frame_pattern.h"
#include "renderer/output/exr_writer.h"

using namespace md3r;

namespace {

FrameImage load(const std::string& pattern, int frame) {
    auto path = expand_frame_pattern(pattern, frame);
    if (!path || !pattern_has_frame(pattern)) {
        std::fprintf(stderr, "bench_flicker: '%s' is not a frame pattern (#### or %%04d)\n", pattern.c_str());
        std::exit(2);
    }
    auto img = read_exr(*path);
    if (!img) {
        std::fprintf(stderr, "%s\n", img.error().str().c_str());
        std::exit(2);
    }
    return std::move(*img);
}

const std::vector<float>& channel(const FrameImage& img, const std::string& name) {
    const OutputChannel* c = img.find(name);
    if (!c || c->data.size() != static_cast<size_t>(img.width) * img.height) {
        std::fprintf(stderr, "bench_flicker: %s channel '%s'\n", c ? "wrong size of" : "missing", name.c_str());
        std::exit(2);
    }
    return c->data;
}

// The ground or a prop (stored id.object 1001, 2001, ...; docs/aovs.md): not a character (1..1000)
// and not the background (0).
bool static_surface(float id) { return id > 1000.5f; }

struct Tally {
    double flicker = 0.0, noise = 0.0;
    size_t n = 0;
};

// Per pixel of frame a: in the shadows, its colour's luminance below 3/4 of the median over the
// static surface's pixels (the character's shadow on the ground).
std::vector<bool> shadowed(const FrameImage& a, const std::string& prefix, const std::vector<float>& id) {
    const std::vector<float>&r = channel(a, prefix + "R"), &g = channel(a, prefix + "G"), &b = channel(a, prefix + "B");
    std::vector<float> lum(r.size()), ground;
    for (size_t i = 0; i < r.size(); ++i) {
        lum[i] = 0.2126f * r[i] + 0.7152f * g[i] + 0.0722f * b[i];
        if (static_surface(id[i])) ground.push_back(lum[i]);
    }
    std::vector<bool> out(r.size(), false);
    if (ground.empty()) return out;
    std::nth_element(ground.begin(), ground.begin() + ground.size() / 2, ground.end());
    const float limit = 0.75f * ground[ground.size() / 2];
    for (size_t i = 0; i < r.size(); ++i) out[i] = lum[i] < limit;
    return out;
}

// Adds frame pair (f, f + 1) of both sequences: a and b frame f, a1 and b1 frame f + 1.
void add_pair(const FrameImage& a, const FrameImage& a1, const FrameImage& b, const FrameImage& b1,
              const std::string& prefix, Tally (&t)[2]) {
    const int w = a.width, h = a.height;
    for (const FrameImage* f : {&a1, &b, &b1})
        if (f->width != w || f->height != h) {
            std::fprintf(stderr, "bench_flicker: frames of different sizes (%dx%d and %dx%d)\n", w, h, f->width, f->height);
            std::exit(2);
        }
    const std::vector<float>& id = channel(a, "id.object");
    const std::vector<float>& id1 = channel(a1, "id.object");
    const std::vector<float>& fu = channel(a, "forward.u");
    const std::vector<float>& fv = channel(a, "forward.v");
    const char* rgb[3] = {"R", "G", "B"};
    const std::vector<float>*pa[3], *pa1[3], *pb[3], *pb1[3];  // per channel: frame f and f + 1 of A and B
    for (int c = 0; c < 3; ++c) {
        const std::string name = prefix + rgb[c];
        pa[c] = &channel(a, name), pa1[c] = &channel(a1, name), pb[c] = &channel(b, name), pb1[c] = &channel(b1, name);
    }
    const std::vector<bool> shadow = shadowed(a, prefix, id);
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            const size_t i = static_cast<size_t>(y) * w + x;
            if (!static_surface(id[i])) continue;
            bool same = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) same = same && id[i + dy * w + dx] == id[i];
            const float qx = x + fu[i], qy = y - fv[i];
            const int x0 = static_cast<int>(std::floor(qx)), y0 = static_cast<int>(std::floor(qy));
            if (!same || x0 < 0 || y0 < 0 || x0 + 1 >= w || y0 + 1 >= h) continue;
            const size_t j = static_cast<size_t>(y0) * w + x0;
            if (id1[j] != id[i] || id1[j + 1] != id[i] || id1[j + w] != id[i] || id1[j + w + 1] != id[i]) continue;
            const float tx = qx - x0, ty = qy - y0;
            Tally& tt = t[shadow[i] ? 1 : 0];
            auto at = [&](const std::vector<float>& v) {  // bilinear at (qx, qy)
                const float top = v[j] + tx * (v[j + 1] - v[j]);
                const float bottom = v[j + w] + tx * (v[j + w + 1] - v[j + w]);
                return top + ty * (bottom - top);
            };
            for (int c = 0; c < 3; ++c) {
                const double now_a = (*pa[c])[i], now_b = (*pb[c])[i];
                const double da = at(*pa1[c]) - now_a, db = at(*pb1[c]) - now_b;
                tt.flicker += (da - db) * (da - db);
                tt.noise += (now_a - now_b) * (now_a - now_b);
            }
            ++tt.n;
        }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 5) {
        std::fprintf(stderr, "usage: bench_flicker A.####.exr B.####.exr FIRST LAST [--prefix noisy.]\n");
        return 2;
    }
    const std::string pa = argv[1], pb = argv[2];
    const int first = std::atoi(argv[3]), last = std::atoi(argv[4]);
    std::string prefix;
    for (int k = 5; k + 1 < argc; ++k)
        if (std::string(argv[k]) == "--prefix") prefix = argv[k + 1];
    if (!(last > first)) {
        std::fprintf(stderr, "bench_flicker: need at least two frames\n");
        return 2;
    }
    Tally t[2];  // lit, in the shadows
    FrameImage a = load(pa, first), b = load(pb, first);
    for (int f = first; f < last; ++f) {
        FrameImage a1 = load(pa, f + 1), b1 = load(pb, f + 1);
        add_pair(a, a1, b, b1, prefix, t);
        a = std::move(a1);
        b = std::move(b1);
    }
    const Tally all{t[0].flicker + t[1].flicker, t[0].noise + t[1].noise, t[0].n + t[1].n};
    auto rms = [](double sum, size_t n) { return n ? std::sqrt(sum / (2.0 * 3.0 * static_cast<double>(n))) : 0.0; };
    std::printf("frames %d-%d, %zu pixel pairs of static ground: flicker %.6f, per-frame noise %.6f (channels '%sR/G/B'); "
                "lit %zu: flicker %.6f; in the shadows %zu: flicker %.6f\n",
                first, last, all.n, rms(all.flicker, all.n), rms(all.noise, all.n), prefix.c_str(), t[0].n,
                rms(t[0].flicker, t[0].n), t[1].n, rms(t[1].flicker, t[1].n));
    return all.n ? 0 : 1;
}
