// loaders/md3/normal_table.h — decoding of MD3's 16-bit lat/long normals through one 256x256 table.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "loaders/base/math.h"

namespace md3r {

enum class NormalDecode {
    Seed,     // the article: angles = byte * 2pi / 255 (default)
    Engine,   // ioq3: byte*4 into a 1024-entry sine table of period 1023 (not exactly unit length)
    Div256,   // byte * 2pi / 256 (assimp, Blender exporter)
};

std::optional<NormalDecode> parse_normal_decode(std::string_view name);  // "seed" | "engine" | "256"
std::string_view normal_decode_name(NormalDecode d);

// The table for one decoder, built once (thread-safe static) and shared. Seed and Div256 entries are
// unit length; Engine entries are stored exactly as ioq3 decodes them (|n| in ~[0.9975, 1.0012]) -
// read_md3 normalises them when it fills Md3Surface::normals.
// code = (lat << 8) | lng; x = cos(lat) sin(lng), y = sin(lat) sin(lng), z = cos(lng).
const vec3* normal_table(NormalDecode d);
inline vec3 decode_normal(uint16_t code, NormalDecode d) { return normal_table(d)[code]; }

}  // namespace md3r
