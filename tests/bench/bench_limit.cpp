// tests/bench/bench_limit.cpp — bench-limit's bare-Embree side (docs/performance.md, "The benchmark
// suite"): replays a ray recording of md3render (MD3R_RECORD_RAYS=FILE, renderer/accel/ray_recorder.h)
// on an Embree scene built from the recorded triangles with the accel's layout and build settings
// (dynamic and small static meshes in the top scene, larger static ones in a HIGH scene instanced
// with identity, as renderer/accel/embree_accel.h lays them out), on one
// thread, and prints Mrays/s for rtcIntersect1/rtcOccluded1, the 4/8/16-wide packets (rays grouped
// in recorded order, closest-hit and shadow rays in separate streams) and rtcIntersect1M/rtcOccluded1M
// streams (incoherent), with the fraction of the recorded results each reproduces.
//   bench_limit RECORDING [--frame N (0 = the first commit)] [--reps R (5)] [--cull]
// --cull adds a back-face culling filter on the recorded one-sided meshes (md3render's filter also
// tests alpha and "no shadow"; bare Embree, the default, has no filter at all).
#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <limits>
#include <string>
#include <vector>

#include "renderer/accel/embree_accel.h"
#include "renderer/accel/ray_recorder.h"

using md3r::RecordedRay;
using Clock = std::chrono::steady_clock;

namespace {

struct Mesh {
    uint32_t dynamic, steps, verts, tris, flags;
    std::vector<std::vector<float>> pos;  // padded by one float
    std::vector<uint32_t> idx;
};

struct Recording {
    bool refit = false;
    std::vector<Mesh> meshes;
    std::vector<RecordedRay> rays;
};

bool load(const char* path, int frame, Recording& out) {
    std::FILE* f = std::fopen(path, "rb");
    if (!f) { std::perror(path); return false; }
    int geoms = -1;
    bool have_accel = false;
    uint32_t accel0 = 0;
    char tag[4];
    uint32_t accel;
    uint64_t bytes;
    std::vector<char> buf;
    while (std::fread(tag, 1, 4, f) == 4 && std::fread(&accel, 4, 1, f) == 1 && std::fread(&bytes, 8, 1, f) == 1) {
        buf.resize(bytes);
        if (bytes && std::fread(buf.data(), 1, bytes, f) != bytes) break;
        if (!have_accel) { accel0 = accel; have_accel = true; }
        if (accel != accel0) continue;
        if (!std::memcmp(tag, "GEOM", 4)) {
            if (++geoms > frame) break;
            if (geoms < frame) continue;
            const uint32_t* p = reinterpret_cast<const uint32_t*>(buf.data());
            out.refit = p[0] != 0;
            const uint32_t n = p[1];
            p += 2;
            for (uint32_t i = 0; i < n; ++i) {
                Mesh m{p[0], p[1], p[2], p[3], p[4], {}, {}};
                p += 5;
                for (uint32_t k = 0; k < m.steps; ++k) {
                    std::vector<float> v(3 * size_t(m.verts) + 1, 0.0f);
                    std::memcpy(v.data(), p, 12 * size_t(m.verts));
                    p += 3 * size_t(m.verts);
                    m.pos.push_back(std::move(v));
                }
                m.idx.assign(p, p + 3 * size_t(m.tris));
                p += 3 * size_t(m.tris);
                out.meshes.push_back(std::move(m));
            }
        } else if (!std::memcmp(tag, "RAYS", 4) && geoms == frame) {
            const auto* r = reinterpret_cast<const RecordedRay*>(buf.data());
            out.rays.insert(out.rays.end(), r, r + bytes / sizeof(RecordedRay));
        }
    }
    std::fclose(f);
    if (geoms < frame) { std::fprintf(stderr, "%s: no commit %d in the recording\n", path, frame); return false; }
    return true;
}

// Back-face culling of one-sided meshes (the geometric normal (p1-p0)x(p2-p0) is the front side;
// Embree's Ng has that direction, so a ray with dot(dir, Ng) > 0 meets the back).
void cull_filter(const RTCFilterFunctionNArguments* a) {
    for (unsigned i = 0; i < a->N; ++i) {
        if (a->valid[i] != -1) continue;
        const float dx = RTCRayN_dir_x(a->ray, a->N, i), dy = RTCRayN_dir_y(a->ray, a->N, i), dz = RTCRayN_dir_z(a->ray, a->N, i);
        const float d = dx * RTCHitN_Ng_x(a->hit, a->N, i) + dy * RTCHitN_Ng_y(a->hit, a->N, i) + dz * RTCHitN_Ng_z(a->hit, a->N, i);
        if (d > 0.0f) a->valid[i] = 0;
    }
}

struct Scene {
    RTCDevice dev = nullptr;
    RTCScene top = nullptr, stat = nullptr;
    std::vector<RTCGeometry> geoms;
    ~Scene() {
        for (RTCGeometry g : geoms) rtcReleaseGeometry(g);
        if (top) rtcReleaseScene(top);
        if (stat) rtcReleaseScene(stat);
        if (dev) rtcReleaseDevice(dev);
    }
};

void build(Recording& rec, bool cull, Scene& s) {
    s.dev = rtcNewDevice("threads=1");
    s.top = rtcNewScene(s.dev);
    rtcSetSceneFlags(s.top, rec.refit ? RTC_SCENE_FLAG_DYNAMIC : RTC_SCENE_FLAG_NONE);
    rtcSetSceneBuildQuality(s.top, rec.refit ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_MEDIUM);
    for (Mesh& m : rec.meshes) {
        RTCGeometry g = rtcNewGeometry(s.dev, RTC_GEOMETRY_TYPE_TRIANGLE);
        if (m.steps > 1) rtcSetGeometryTimeStepCount(g, m.steps);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.idx.data(), 0, 12, m.tris);
        for (uint32_t k = 0; k < m.steps; ++k)
            rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, k, RTC_FORMAT_FLOAT3, m.pos[k].data(), 0, 12, m.verts);
        if (cull && (m.flags & md3r::kRecOneSided)) {
            rtcSetGeometryIntersectFilterFunction(g, &cull_filter);
            rtcSetGeometryOccludedFilterFunction(g, &cull_filter);
        }
        if (m.dynamic) {
            rtcSetGeometryBuildQuality(g, rec.refit && m.steps == 1 ? RTC_BUILD_QUALITY_REFIT : RTC_BUILD_QUALITY_MEDIUM);
            rtcCommitGeometry(g);
            rtcAttachGeometry(s.top, g);
        } else if (m.tris <= md3r::EmbreeAccel::kInlineStaticMaxTriangles) {  // as the accel: small static meshes inline
            rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_HIGH);
            rtcCommitGeometry(g);
            rtcAttachGeometry(s.top, g);
        } else {
            if (!s.stat) {
                s.stat = rtcNewScene(s.dev);
                rtcSetSceneBuildQuality(s.stat, RTC_BUILD_QUALITY_HIGH);
            }
            rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_HIGH);
            rtcCommitGeometry(g);
            rtcAttachGeometry(s.stat, g);
        }
        s.geoms.push_back(g);
    }
    if (s.stat) {
        rtcCommitScene(s.stat);
        RTCGeometry inst = rtcNewGeometry(s.dev, RTC_GEOMETRY_TYPE_INSTANCE);
        rtcSetGeometryInstancedScene(inst, s.stat);
        const float identity[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
        rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity);
        rtcCommitGeometry(inst);
        rtcAttachGeometry(s.top, inst);
        s.geoms.push_back(inst);
    }
    rtcCommitScene(s.top);
}

void to_rtc(const RecordedRay& r, RTCRay& o) {
    o.org_x = r.org[0]; o.org_y = r.org[1]; o.org_z = r.org[2];
    o.dir_x = r.dir[0]; o.dir_y = r.dir[1]; o.dir_z = r.dir[2];
    o.tnear = r.tnear; o.tfar = r.tfar; o.time = r.time;
    o.mask = ~0u; o.id = 0; o.flags = 0;
}

// One result per ray of a stream: 1 = hit / blocked.
using Results = std::vector<uint8_t>;

void trace1(RTCScene sc, const std::vector<RecordedRay>& rays, bool shadow, Results& res) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t i = 0; i < rays.size(); ++i) {
        if (shadow) {
            RTCRay r;
            to_rtc(rays[i], r);
            rtcOccluded1(sc, &ctx, &r);
            res[i] = r.tfar == -std::numeric_limits<float>::infinity();
        } else {
            RTCRayHit rh;
            to_rtc(rays[i], rh.ray);
            rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(sc, &ctx, &rh);
            res[i] = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
    }
}

// Lane-wise packet fill, shared by the 4/8/16 widths (the SOA layouts only differ in N).
template <int N, class RayHitN, class RayN>
void traceN(RTCScene sc, const std::vector<RecordedRay>& rays, bool shadow, Results& res) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    alignas(64) RayHitN rh;
    alignas(64) int valid[N];
    for (size_t base = 0; base < rays.size(); base += N) {
        RayN& r = rh.ray;
        for (int l = 0; l < N; ++l) {
            const size_t i = base + l;
            valid[l] = i < rays.size() ? -1 : 0;
            const RecordedRay& q = rays[i < rays.size() ? i : base];
            r.org_x[l] = q.org[0]; r.org_y[l] = q.org[1]; r.org_z[l] = q.org[2];
            r.dir_x[l] = q.dir[0]; r.dir_y[l] = q.dir[1]; r.dir_z[l] = q.dir[2];
            r.tnear[l] = q.tnear; r.tfar[l] = q.tfar; r.time[l] = q.time;
            r.mask[l] = ~0u; r.id[l] = 0; r.flags[l] = 0;
            rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
        }
        if (shadow) {
            if constexpr (N == 4) rtcOccluded4(valid, sc, &ctx, &r);
            else if constexpr (N == 8) rtcOccluded8(valid, sc, &ctx, &r);
            else rtcOccluded16(valid, sc, &ctx, &r);
        } else {
            if constexpr (N == 4) rtcIntersect4(valid, sc, &ctx, &rh);
            else if constexpr (N == 8) rtcIntersect8(valid, sc, &ctx, &rh);
            else rtcIntersect16(valid, sc, &ctx, &rh);
        }
        for (int l = 0; l < N && base + l < rays.size(); ++l)
            res[base + l] = shadow ? r.tfar[l] == -std::numeric_limits<float>::infinity() : rh.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
    }
}

// Stream API (rtcIntersect1M / rtcOccluded1M) in chunks of M rays, flagged coherent or not.
template <bool Coherent>
void trace1M(RTCScene sc, const std::vector<RecordedRay>& rays, bool shadow, Results& res) {
    constexpr size_t M = 256;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = Coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    std::vector<RTCRayHit> rh(M);
    for (size_t base = 0; base < rays.size(); base += M) {
        const size_t n = std::min(M, rays.size() - base);
        for (size_t l = 0; l < n; ++l) {
            to_rtc(rays[base + l], rh[l].ray);
            rh[l].hit.geomID = rh[l].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        }
        if (shadow) rtcOccluded1M(sc, &ctx, &rh[0].ray, static_cast<unsigned>(n), sizeof(RTCRayHit));
        else rtcIntersect1M(sc, &ctx, rh.data(), static_cast<unsigned>(n), sizeof(RTCRayHit));
        for (size_t l = 0; l < n; ++l)
            res[base + l] = shadow ? rh[l].ray.tfar == -std::numeric_limits<float>::infinity() : rh[l].hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
}

using TraceFn = void (*)(RTCScene, const std::vector<RecordedRay>&, bool, Results&);

}  // namespace

// The recorded rays the replay answers differently, by the mesh the replay hits (its nearest hit):
// md3render's visibility filter passes through alpha-tested texels, which the replay (no textures)
// cannot, so those differences should all sit on alpha-tested meshes.
void report_differences(const Scene& s, const Recording& rec, const std::vector<RecordedRay>& prim, const Results& rp,
                        const std::vector<RecordedRay>& shadow, const Results& rs) {
    // The top scene's geometry ids in attach order: dynamic and small static meshes, then the instance.
    std::vector<int> mesh_of_geom;
    for (size_t m = 0; m < rec.meshes.size(); ++m)
        if (rec.meshes[m].dynamic || rec.meshes[m].tris <= md3r::EmbreeAccel::kInlineStaticMaxTriangles)
            mesh_of_geom.push_back(static_cast<int>(m));
    std::map<int, std::pair<size_t, size_t>> by_mesh;  // mesh (-1: instanced static) -> closest-hit, shadow
    auto nearest_mesh = [&](const RecordedRay& r) {
        RTCRayHit rh{};
        to_rtc(r, rh.ray);
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        RTCIntersectContext c;
        rtcInitIntersectContext(&c);
        rtcIntersect1(s.top, &c, &rh);
        return rh.hit.geomID < mesh_of_geom.size() ? mesh_of_geom[rh.hit.geomID] : -1;
    };
    for (size_t i = 0; i < prim.size(); ++i)
        if (rp[i] != (prim[i].kind == md3r::kRecIntersectHit)) ++by_mesh[nearest_mesh(prim[i])].first;
    for (size_t i = 0; i < shadow.size(); ++i)
        if (rs[i] != (shadow[i].kind == md3r::kRecOccludedBlocked)) ++by_mesh[nearest_mesh(shadow[i])].second;
    for (const auto& [m, n] : by_mesh) {
        std::string mesh = "an instanced static mesh";
        if (m >= 0) {
            mesh = "mesh " + std::to_string(m);
            if (rec.meshes[static_cast<size_t>(m)].flags & md3r::kRecAlphaTested) mesh += " (alpha-tested)";
        }
        std::printf("differs from the recording: %zu closest-hit, %zu shadow rays on %s\n", n.first, n.second, mesh.c_str());
    }
}

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_limit RECORDING [--frame N] [--reps R] [--cull]\n");
        return 2;
    }
    int frame = 0, reps = 5;
    bool cull = false;
    for (int i = 2; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--frame") && i + 1 < argc) frame = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--cull")) cull = true;
    }
    Recording rec;
    if (!load(argv[1], frame, rec)) return 1;
    std::vector<RecordedRay> prim, shadow;  // closest-hit and shadow streams, recorded order
    for (const RecordedRay& r : rec.rays) (r.kind >= md3r::kRecOccludedClear ? shadow : prim).push_back(r);
    uint64_t tris = 0;
    for (const Mesh& m : rec.meshes) tris += m.tris;
    Scene s;
    build(rec, cull, s);
    std::printf("recording %s, commit %d: %zu meshes, %llu triangles, %s; %zu rays (%zu closest-hit, %zu shadow), %s, 1 thread, %d reps (median)\n",
                argv[1], frame, rec.meshes.size(), static_cast<unsigned long long>(tris), rec.refit ? "refit settings" : "rebuild settings",
                rec.rays.size(), prim.size(), shadow.size(), cull ? "back-face culling filter" : "no filter", reps);
    struct Variant { const char* name; TraceFn fn; };
    const Variant variants[] = {
        {"rtcIntersect1 / rtcOccluded1", &trace1},
        {"rtcIntersect4 / rtcOccluded4", &traceN<4, RTCRayHit4, RTCRay4>},
        {"rtcIntersect8 / rtcOccluded8", &traceN<8, RTCRayHit8, RTCRay8>},
        {"rtcIntersect16 / rtcOccluded16", &traceN<16, RTCRayHit16, RTCRay16>},
        // (The COHERENT stream flag is left out: on these rays Embree 3.13.5's rtcOccluded1M did not
        // finish within ten minutes.)
        {"rtcIntersect1M / rtcOccluded1M", &trace1M<false>},
    };
    std::printf("| variant | Mrays/s | closest-hit Mrays/s | shadow Mrays/s | results as recorded |\n|---|---:|---:|---:|---:|\n");
    Results rp(prim.size()), rs(shadow.size()), first_rp, first_rs;
    for (const Variant& v : variants) {
        std::vector<double> tp, ts;
        for (int k = 0; k < reps; ++k) {
            auto t0 = Clock::now();
            v.fn(s.top, prim, false, rp);
            auto t1 = Clock::now();
            v.fn(s.top, shadow, true, rs);
            auto t2 = Clock::now();
            tp.push_back(std::chrono::duration<double>(t1 - t0).count());
            ts.push_back(std::chrono::duration<double>(t2 - t1).count());
        }
        std::vector<double> tt(reps);
        for (int k = 0; k < reps; ++k) tt[k] = tp[k] + ts[k];
        auto median = [](std::vector<double> x) { std::sort(x.begin(), x.end()); return x[x.size() / 2]; };
        size_t same = 0;
        for (size_t i = 0; i < prim.size(); ++i) same += rp[i] == (prim[i].kind == md3r::kRecIntersectHit);
        for (size_t i = 0; i < shadow.size(); ++i) same += rs[i] == (shadow[i].kind == md3r::kRecOccludedBlocked);
        std::printf("| %s | %.2f | %.2f | %.2f | %.4f |\n", v.name, rec.rays.size() / median(tt) * 1e-6, prim.size() / median(tp) * 1e-6,
                    shadow.size() / median(ts) * 1e-6, rec.rays.empty() ? 1.0 : double(same) / rec.rays.size());
        std::fflush(stdout);
        if (&v == &variants[0]) {
            first_rp = rp;
            first_rs = rs;
        }
    }
    report_differences(s, rec, prim, first_rp, shadow, first_rs);
    return 0;
}
