// loaders/gltf/gltf_prescan.cpp — URI and bufferView checks on the raw JSON (see gltf_prescan.h).
#include "loaders/gltf/gltf_prescan.h"

#include <cmath>
#include <system_error>
#include <vector>

#include "loaders/gltf/json_lite.h"

namespace md3r {

namespace fs = std::filesystem;

std::string percent_decode(std::string_view uri) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    std::string out;
    out.reserve(uri.size());
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size()) {
            int hi = hex(uri[i + 1]), lo = hex(uri[i + 2]);
            if (hi >= 0 && lo >= 0) {
                out += char(hi * 16 + lo);
                i += 2;
                continue;
            }
        }
        out += uri[i];
    }
    return out;
}

bool path_inside_folder(const fs::path& p, const fs::path& folder) {
    std::error_code ec;
    fs::path canon_folder = fs::weakly_canonical(folder, ec);
    if (ec) return false;
    fs::path canon = fs::weakly_canonical(p.is_absolute() ? p : fs::absolute(p, ec), ec);
    if (ec) return false;
    fs::path rel = canon.lexically_relative(canon_folder);
    if (rel.empty()) return false;
    auto first = rel.begin();
    return first != rel.end() && *first != "..";
}

static bool has_dotdot_component(std::string_view s) {
    size_t start = 0;
    while (start <= s.size()) {
        size_t end = s.find_first_of("/\\", start);
        if (end == std::string_view::npos) end = s.size();
        if (s.substr(start, end - start) == "..") return true;
        start = end + 1;
    }
    return false;
}

std::string check_gltf_uri(const std::string& uri, const fs::path& folder, const std::string& kind) {
    if (uri.rfind("data:", 0) == 0) return {};
    const std::string refused = kind + " uri '" + uri + "' escapes the scene folder";
    const std::string decoded = percent_decode(uri);
    for (const std::string* s : {&uri, &decoded}) {
        if (s->empty()) continue;
        if ((*s)[0] == '/' || (*s)[0] == '\\') return refused;  // absolute
        size_t colon = s->find(':');
        size_t slash = s->find_first_of("/\\");
        if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
            return refused;  // "C:\..", "file:///..", "http://.."
        if (has_dotdot_component(*s)) return refused;
    }
    if (!path_inside_folder(folder / fs::path(decoded), folder)) return refused;
    return {};
}

namespace {

// A non-negative integral JSON number that fits a double exactly.
bool as_index(const json_lite::Value* v, uint64_t& out) {
    if (!v || !v->is_number()) return false;
    double d = v->number;
    if (!std::isfinite(d) || d < 0 || d > 9007199254740992.0 || std::floor(d) != d) return false;
    out = uint64_t(d);
    return true;
}

const std::vector<json_lite::Value>* array_member(const json_lite::Value& root, std::string_view key) {
    const json_lite::Value* v = root.find(key);
    return v && v->is_array() ? &v->array : nullptr;
}

}  // namespace

Expected<void> prescan_gltf_json(std::string_view json, int64_t json_offset, const fs::path& folder,
                                 const std::string& label) {
    const SourceLoc loc{label};
    json_lite::ParseResult parsed = json_lite::parse(json);
    if (!parsed.ok)
        return fail(SourceLoc::at_offset(label, json_offset + int64_t(parsed.error_offset)),
                    "invalid JSON: " + parsed.error);
    const json_lite::Value& root = parsed.value;
    if (!root.is_object()) return fail(loc, "the glTF JSON is not an object");

    std::vector<uint64_t> buffer_lengths;
    if (const auto* buffers = array_member(root, "buffers")) {
        for (size_t i = 0; i < buffers->size(); ++i) {
            const json_lite::Value& b = (*buffers)[i];
            uint64_t len = 0;
            if (!b.is_object() || !as_index(b.find("byteLength"), len))
                return fail(loc, "buffer " + std::to_string(i) + " has no valid byteLength");
            buffer_lengths.push_back(len);
            const json_lite::Value* uri = b.find("uri");
            if (uri && uri->is_string()) {
                std::string why = check_gltf_uri(uri->string, folder, "buffer");
                if (!why.empty()) return fail(loc, why);
            }
        }
    }
    if (const auto* images = array_member(root, "images")) {
        for (const json_lite::Value& im : *images) {
            const json_lite::Value* uri = im.find("uri");
            if (uri && uri->is_string()) {
                std::string why = check_gltf_uri(uri->string, folder, "image");
                if (!why.empty()) return fail(loc, why);
            }
        }
    }
    if (const auto* views = array_member(root, "bufferViews")) {
        for (size_t i = 0; i < views->size(); ++i) {
            const json_lite::Value& v = (*views)[i];
            const std::string name = "bufferView " + std::to_string(i);
            uint64_t buffer = 0, offset = 0, length = 0;
            if (!v.is_object() || !as_index(v.find("buffer"), buffer) || buffer >= buffer_lengths.size())
                return fail(loc, name + " refers to no valid buffer");
            if (v.find("byteOffset") && !as_index(v.find("byteOffset"), offset))
                return fail(loc, name + " has an invalid byteOffset");
            if (!as_index(v.find("byteLength"), length) || length == 0)
                return fail(loc, name + " has an invalid byteLength");
            if (offset > buffer_lengths[buffer] || length > buffer_lengths[buffer] - offset)
                return fail(loc, name + " (bytes " + std::to_string(offset) + ".." + std::to_string(offset + length) +
                                     ") exceeds buffer " + std::to_string(buffer) + " (" +
                                     std::to_string(buffer_lengths[buffer]) + " bytes)");
        }
    }
    return {};
}

}  // namespace md3r
