// tests/render/render_test_scene.h — small synthetic scenes for the analytic render tests:
// mesh builders (icosphere, quads with K time steps), accel setup, and image statistics.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "renderer/accel/accel.h"
#include "renderer/integrator/render_frame.h"

namespace md3r::test {

// Icosphere of `radius` at `center`, `subdiv` subdivisions, outward CCW triangles, flat (no normals)
// unless smooth_normals.
inline TriangleMesh make_icosphere(const vec3& center, float radius, int subdiv, bool smooth_normals = false) {
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    std::vector<vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (auto& p : v) p = glm::normalize(p);
    std::vector<uint32_t> f = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6,
                               7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7,
                               9, 8, 1};
    for (int s = 0; s < subdiv; ++s) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
        auto midpoint = [&](uint32_t a, uint32_t b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back(glm::normalize(v[a] + v[b]));
            const uint32_t i = static_cast<uint32_t>(v.size() - 1);
            mid[key] = i;
            return i;
        };
        std::vector<uint32_t> nf;
        for (size_t i = 0; i < f.size(); i += 3) {
            const uint32_t a = f[i], b = f[i + 1], c = f[i + 2];
            const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            nf.insert(nf.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        f.swap(nf);
    }
    TriangleMesh m;
    m.allocate(static_cast<uint32_t>(v.size()), 1, smooth_normals);
    for (uint32_t i = 0; i < v.size(); ++i) {
        m.set_position(0, i, center + radius * v[i]);
        if (smooth_normals) m.normals[0][i] = v[i];
    }
    m.indices = f;
    return m;
}

// Rectangle corner + a*e1 + b*e2 (a, b in [0,1]); front face (CCW) normal = e1 x e2.
// uv: (0,0) at corner, (1,0) at corner+e1, (0,1) at corner+e2.
inline TriangleMesh make_quad(const vec3& corner, const vec3& e1, const vec3& e2) {
    TriangleMesh m;
    m.allocate(4, 1, false);
    m.set_position(0, 0, corner);
    m.set_position(0, 1, corner + e1);
    m.set_position(0, 2, corner + e1 + e2);
    m.set_position(0, 3, corner + e2);
    m.indices = {0, 1, 2, 0, 2, 3};
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    return m;
}

// A horizontal ground quad at height y, facing +Y, of half-size h around the origin.
inline TriangleMesh make_ground(float y, float h) {
    return make_quad(vec3(-h, y, h), vec3(2 * h, 0, 0), vec3(0, 0, -2 * h));
}

inline Material lambert(const vec3& albedo) {
    Material m;
    m.base_factor = albedo;
    m.specular = 0.0f;
    return m;
}

// Owns meshes + accel for a test scene.
struct TestScene {
    std::vector<std::unique_ptr<TriangleMesh>> meshes;
    std::unique_ptr<Accel> accel;
    RenderScene scene;

    TestScene() {
        auto a = Accel::create(BvhPolicy::Rebuild);
        EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().str());
        if (a.ok()) accel = std::move(a.value());
        scene.accel = accel.get();
    }
    // Adds the mesh with a new material; returns the mesh's material index.
    uint32_t add(TriangleMesh m, const Material& mat, bool dynamic = false) {
        m.material = static_cast<uint32_t>(scene.materials.size());
        m.visibility = mat.visibility();
        scene.materials.push_back(mat);
        meshes.push_back(std::make_unique<TriangleMesh>(std::move(m)));
        if (dynamic)
            accel->add_dynamic_mesh(*meshes.back());
        else
            accel->add_static_mesh(*meshes.back());
        return meshes.back()->material;
    }
    bool commit() {
        auto r = accel->commit_frame();
        EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().str());
        return r.ok();
    }
    FrameImage render(const RenderSettings& s) {
        auto r = render_frame(scene, s);
        EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().str());
        return r.ok() ? std::move(r.value()) : FrameImage{};
    }
};

inline void look(Camera& cam, const vec3& pos, const vec3& at, const vec3& up, float fov) {
    cam.poses = {CameraPose{pos, at, up, fov}};
}

inline RenderSettings box_settings(int w, int h, int spp) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.spp = spp;
    s.filter = FilterKind::Box;
    s.filter_radius = 0.5f;
    s.seed = 7;
    s.adaptive = false;  // every pixel gets spp samples: the tests' noise bounds assume it (adaptive_test.cpp turns it on)
    return s;
}

inline const std::vector<float>& channel(const FrameImage& img, const char* name) {
    static const std::vector<float> empty;
    const OutputChannel* c = img.find(name);
    EXPECT_NE(c, nullptr) << "missing channel " << name;
    return c ? c->data : empty;
}

struct Stats {
    double mean = 0.0, stderr_ = 0.0;
    int n = 0;
};

// Mean and standard error (of the mean) over pixels of a channel inside [x0,x1) x [y0,y1).
inline Stats region_stats(const FrameImage& img, const char* name, int x0, int y0, int x1, int y1) {
    const auto& d = channel(img, name);
    Stats s;
    double sum = 0.0, sum2 = 0.0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const double v = d[static_cast<size_t>(y) * img.width + x];
            sum += v;
            sum2 += v * v;
            ++s.n;
        }
    if (s.n == 0) return s;
    s.mean = sum / s.n;
    const double var = std::max(0.0, sum2 / s.n - s.mean * s.mean) * s.n / std::max(1, s.n - 1);
    s.stderr_ = std::sqrt(var / s.n);
    return s;
}

inline float pixel(const FrameImage& img, const char* name, int x, int y) {
    return channel(img, name)[static_cast<size_t>(y) * img.width + x];
}

}  // namespace md3r::test
