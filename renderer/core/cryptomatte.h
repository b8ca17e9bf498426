// renderer/core/cryptomatte.h — Cryptomatte ids and metadata (Psyop's Cryptomatte specification 1.1):
// the MurmurHash3_x86_32 of a name (seed 0), its conversion to a float id that is never NaN, Inf or
// denormal (the exponent is clamped to [1, 254]), the 8-digit hex of that float's bits (manifest
// values), the 7-character metadata key of a layer, and the layer's header attributes
// (cryptomatte/<key>/name, hash, conversion, manifest) written into FrameImage::attributes.
//
// The channels themselves ({layer}00.R/G/B/A ...: id rank 0, coverage rank 0, id rank 1, coverage
// rank 1, ...) are made by the film (renderer/film/matte_film.h). docs/aovs.md, "Cryptomatte".
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <string_view>

#include "renderer/core/frame_image.h"

namespace md3r {

// MurmurHash3_x86_32 (Austin Appleby's 32-bit x86 variant) of `bytes` with `seed`.
uint32_t murmur3_32(std::string_view bytes, uint32_t seed = 0);

// The spec's uint32_to_float32 conversion: the hash's bits as a float with the exponent clamped
// to [1, 254] (no zero/denormal, no Inf/NaN exponent).
float crypto_hash_to_float(uint32_t hash);
// The id of a name: crypto_hash_to_float(murmur3_32(name, 0)).
float crypto_id(std::string_view name);
// Lower-case 8-digit hex of a float's bits (the manifest's value for an id).
std::string crypto_id_hex(float id);
// The metadata key of a layer: the first 7 hex digits of murmur3_32(layer name).
std::string crypto_layer_key(std::string_view layer);

// {"name":"hex",...} with the names in byte order, JSON-escaped.
std::string crypto_manifest_json(const std::set<std::string>& names);

// Adds cryptomatte/<key>/{name,hash,conversion,manifest} of `layer` to image.attributes.
void add_cryptomatte_metadata(FrameImage& image, const std::string& layer, const std::set<std::string>& names);

}  // namespace md3r
