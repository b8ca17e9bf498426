// tests/bench/bench_bvh.cpp — BVH update benchmark through md3r::Accel: per-frame commit ms and
// incoherent-ray Mrays/s for Refit, Rebuild and K=3 motion blur on a deforming character.
//
// Usage: bench_bvh [--threads N (default 1; 0 = TBB default)] [--frames F (24)] [--size small|large|both]
// Prints a markdown table (the source of docs/decisions/bvh-update.md).
#include <tbb/global_control.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "renderer/accel/accel.h"
#include "tests/bench/bench_character.h"

using namespace md3r;

namespace {

constexpr double kFps = 24.0, kShutter = 1.0 / 48.0;

struct Mode {
    const char* name;
    BvhPolicy policy;
    int steps;
    int rebuild_every;
};

// Incoherent "bounce" rays: origin on a random triangle at a random shutter time (offset 1e-4
// along Ng), cosine-weighted direction about Ng. Generated from the mesh (not timed).
std::vector<Ray> bounce_rays(const TriangleMesh& m, size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    std::uniform_int_distribution<uint32_t> tri(0, m.num_triangles() - 1);
    const int segs = m.time_steps() - 1;
    std::vector<Ray> rays(n);
    for (Ray& r : rays) {
        const uint32_t t = tri(rng);
        r.time = segs > 0 ? u01(rng) : 0.5f;
        const float ft = r.time * segs;
        const int s0 = std::min(static_cast<int>(ft), std::max(segs - 1, 0));
        const float f = segs > 0 ? ft - s0 : 0.0f;
        vec3 p[3];
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = m.indices[3 * t + k];
            p[k] = segs > 0 ? glm::mix(m.position(s0, v), m.position(s0 + 1, v), f) : m.position(0, v);
        }
        float a = u01(rng), b = u01(rng);
        if (a + b > 1) { a = 1 - a; b = 1 - b; }
        const vec3 ng = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
        const vec3 tx = glm::normalize(std::abs(ng.x) > 0.5f ? glm::cross(ng, vec3(0, 1, 0)) : glm::cross(ng, vec3(1, 0, 0)));
        const vec3 ty = glm::cross(ng, tx);
        const float r1 = u01(rng), phi = 6.2831853f * u01(rng), sr = std::sqrt(r1);
        r.origin = (1 - a - b) * p[0] + a * p[1] + b * p[2] + 1e-4f * ng;
        r.dir = glm::normalize(sr * std::cos(phi) * tx + sr * std::sin(phi) * ty + std::sqrt(1 - r1) * ng);
    }
    return rays;
}

// Thread CPU seconds: the machine is shared, so wall time overstates work under load. With the
// default --threads 1, Embree's builder runs on the calling thread, so this also covers commits.
double cpu_seconds() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

struct Throughput { double mrays; double hit_fraction; };

Throughput trace(const Accel& accel, const std::vector<Ray>& rays) {
    double best = 1e30;
    size_t hits = 0;
    for (int rep = 0; rep < 3; ++rep) {  // best of 3
        hits = 0;
        const double t0 = cpu_seconds();
        for (const Ray& r : rays) {
            Hit h;
            hits += accel.intersect(r, h) ? 1 : 0;
        }
        best = std::min(best, cpu_seconds() - t0);
    }
    return {rays.size() / best * 1e-6, static_cast<double>(hits) / rays.size()};
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / v.size();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

void run(const char* label, const bench::Character& ch, int frames, size_t nrays) {
    const Mode modes[] = {
        {"refit (K=1)", BvhPolicy::Refit, 1, 0},
        {"refit, rebuild every 8 (K=1)", BvhPolicy::Refit, 1, 8},
        {"rebuild (K=1)", BvhPolicy::Rebuild, 1, 0},
        {"refit settings (K=3)", BvhPolicy::Refit, 3, 0},
        {"rebuild (K=3)", BvhPolicy::Rebuild, 3, 0},
    };
    const int measure[] = {6, 12, frames - 1};
    for (const Mode& mode : modes) {
        TriangleMesh m;
        ch.init_mesh(m, mode.steps);
        auto made = Accel::create(mode.policy);
        if (!made) { std::fprintf(stderr, "%s\n", made.error().str().c_str()); return; }
        std::unique_ptr<Accel> accel = std::move(made.value());
        accel->force_rebuild_every(mode.rebuild_every);
        accel->add_dynamic_mesh(m);
        std::vector<double> commit_ms, commit_cpu_ms;
        std::vector<Throughput> tp;
        int refits = 0;
        for (int f = 0; f < frames; ++f) {
            const double t = f / kFps;
            for (int k = 0; k < mode.steps; ++k)
                ch.pose(m, k, mode.steps == 1 ? t : t + kShutter * k / (mode.steps - 1));
            const double c0 = cpu_seconds();
            if (auto r = accel->commit_frame(); !r) { std::fprintf(stderr, "%s\n", r.error().str().c_str()); return; }
            const double c1 = cpu_seconds();
            if (f > 0) {
                commit_ms.push_back(accel->stats().last_commit_ms);
                commit_cpu_ms.push_back(1e3 * (c1 - c0));
            }
            refits += accel->stats().last_commit_refit ? 1 : 0;
            if (std::find(std::begin(measure), std::end(measure), f) != std::end(measure))
                tp.push_back(trace(*accel, bounce_rays(m, nrays, 1000u + f)));
        }
        std::printf("| %s | %s | %.3f | %.3f | %.3f | %d/%d |", label, mode.name, median(commit_cpu_ms),
                    mean(commit_cpu_ms), median(commit_ms), refits, frames);
        for (const Throughput& x : tp) std::printf(" %.2f (%.0f%%) |", x.mrays, 100 * x.hit_fraction);
        std::printf("\n");
        std::fflush(stdout);
    }
}

}  // namespace

int main(int argc, char** argv) {
    int threads = 1, frames = 24;
    std::string size = "both";
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--frames")) frames = std::max(14, std::atoi(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--size")) size = argv[i + 1];
    }
    std::unique_ptr<tbb::global_control> limit;
    if (threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);

    const bench::Character small(8, 15, 10, 1), large(8, 125, 100, 1);
    std::printf("threads=%d frames=%d (24 fps, 1/48 s shutter for K=3); commit ms = median of frames 1..%d;\n"
                "times are thread CPU time (commit wall time from AccelStats also shown);\n"
                "Mrays/s = 1-thread Accel::intersect incoherent bounce rays, best of 3, at frames 6, 12, %d (hit %%)\n\n",
                threads, frames, frames - 1, frames - 1);
    std::printf("| mesh | mode | commit CPU ms (median) | commit CPU ms (mean) | commit wall ms (median) | refit commits |"
                " Mrays/s f6 | Mrays/s f12 | Mrays/s f%d |\n", frames - 1);
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    if (size != "large") {
        const std::string l = std::to_string(small.triangle_count()) + " tris";
        run(l.c_str(), small, frames, 500000);
    }
    if (size != "small") {
        const std::string l = std::to_string(large.triangle_count()) + " tris";
        run(l.c_str(), large, frames, 200000);
    }
    return 0;
}
