// loaders/md3/normal_table.cpp — the three 256x256 lat/long normal lookup tables (Seed, Engine, Div256).
//
// Each table is built once on first use (C++ function-local statics are thread-safe) and shared.
// Seed and Div256 are unit length by construction (up to float rounding). The Engine table emulates
// ioq3's decode exactly (byte*4 into a 1024-entry sine table of period 1023, cos = table[(i+256)&1023]),
// so its vectors are NOT exactly unit length (|n| in ~[0.9975, 1.0012]); they are stored as decoded
// and the MD3 reader normalises them when it fills Md3Surface::normals.
#include "loaders/md3/normal_table.h"

#include <cmath>
#include <vector>

namespace md3r {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

std::vector<vec3> build_polar(double divisor) {
    std::vector<vec3> t(65536);
    for (int lat = 0; lat < 256; ++lat) {
        const double a = lat * kTwoPi / divisor;
        for (int lng = 0; lng < 256; ++lng) {
            const double b = lng * kTwoPi / divisor;
            t[(lat << 8) | lng] = vec3(static_cast<float>(std::cos(a) * std::sin(b)),
                                       static_cast<float>(std::sin(a) * std::sin(b)),
                                       static_cast<float>(std::cos(b)));
        }
    }
    return t;
}

std::vector<vec3> build_engine() {
    // ioq3 tr_init.c: sinTable[i] = sin(DEG2RAD(i * 360 / (FUNCTABLE_SIZE - 1))), stored as float.
    float sin_table[1024];
    for (int i = 0; i < 1024; ++i)
        sin_table[i] = static_cast<float>(std::sin(i * kTwoPi / 1023.0));
    std::vector<vec3> t(65536);
    for (int lat = 0; lat < 256; ++lat) {
        const int la = lat * 4;
        for (int lng = 0; lng < 256; ++lng) {
            const int lo = lng * 4;
            t[(lat << 8) | lng] = vec3(sin_table[(la + 256) & 1023] * sin_table[lo],
                                       sin_table[la] * sin_table[lo],
                                       sin_table[(lo + 256) & 1023]);
        }
    }
    return t;
}

}  // namespace

const vec3* normal_table(NormalDecode d) {
    switch (d) {
        case NormalDecode::Engine: {
            static const std::vector<vec3> table = build_engine();
            return table.data();
        }
        case NormalDecode::Div256: {
            static const std::vector<vec3> table = build_polar(256.0);
            return table.data();
        }
        case NormalDecode::Seed:
        default: {
            static const std::vector<vec3> table = build_polar(255.0);
            return table.data();
        }
    }
}

std::optional<NormalDecode> parse_normal_decode(std::string_view name) {
    if (name == "seed") return NormalDecode::Seed;
    if (name == "engine") return NormalDecode::Engine;
    if (name == "256") return NormalDecode::Div256;
    return std::nullopt;
}

std::string_view normal_decode_name(NormalDecode d) {
    switch (d) {
        case NormalDecode::Engine: return "engine";
        case NormalDecode::Div256: return "256";
        case NormalDecode::Seed: break;
    }
    return "seed";
}

}  // namespace md3r
