// loaders/gltf/json_lite.h — a small, bounded JSON reader for the pre-load safety scan.
//
// tinygltf reads external files and image buffer views while it parses, so the few fields that
// decide what it may touch (buffer/image URIs, buffer view extents) are checked first, from the
// raw JSON, with this reader. It builds a DOM with a nesting limit and a value limit; it never
// throws and never recurses deeper than kMaxDepth. Not a general JSON library: numbers are doubles.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace md3r::json_lite {

struct Value {
    enum class Kind { Null, Bool, Number, String, Array, Object };
    Kind kind = Kind::Null;
    bool boolean = false;
    double number = 0.0;
    std::string string;
    std::vector<Value> array;
    std::map<std::string, Value, std::less<>> object;

    bool is_object() const { return kind == Kind::Object; }
    bool is_array() const { return kind == Kind::Array; }
    bool is_string() const { return kind == Kind::String; }
    bool is_number() const { return kind == Kind::Number; }
    // Member of an object, or nullptr (also when this is not an object).
    const Value* find(std::string_view key) const;
};

inline constexpr int kMaxDepth = 64;
// Values (scalars, strings, arrays, objects) in one document. A DOM costs about 100-200 bytes per
// value here and in tinygltf, so this, not the file size, bounds a glTF's parse memory: 60 MiB of
// "0," would otherwise take 5.8 GB. Real props hold a few thousand (geometry is in binary buffers).
inline constexpr size_t kMaxValues = 1'000'000;

struct ParseResult {
    bool ok = false;
    Value value;
    size_t error_offset = 0;  // byte offset of the failure
    std::string error;        // "expected ':'", "nesting deeper than 64", ...
};

ParseResult parse(std::string_view text);

}  // namespace md3r::json_lite
