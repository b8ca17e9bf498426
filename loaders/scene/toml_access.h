// loaders/scene/toml_access.h — internal: typed, located, error-gathering access to toml++ nodes.
//
// ParseCtx collects every error of a parse. TableReader reads one TOML table: each typed getter
// marks its key used and reports type/range/enum errors; finish() reports unknown keys (not in
// scene_key_specs(), with a suggestion) and known keys the parser did not use in this context.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "loaders/base/error.h"
#include "loaders/base/math.h"

namespace md3r::scene_detail {

inline constexpr size_t kMaxErrors = 200;
// Most tables one array may hold ([[character]], [[light]], [[prop]], [[material]], [[camera.key]],
// [[character.track]]): more is an error, so a hostile file cannot make the parser quadratic or huge.
inline constexpr size_t kMaxArrayTables = 4096;

struct ParseCtx {
    std::string file;
    std::filesystem::path scene_dir;  // absolute
    std::vector<Error> errors;
    size_t dropped = 0;

    void error(SourceLoc where, std::string msg);
    // Nodes parsed from the file get file:line:col; nodes from a --set value get that label only.
    SourceLoc loc(const toml::source_region& src) const;
    SourceLoc loc(const toml::node& n) const { return loc(n.source()); }
};

// An allowed numeric interval (bounds may be open or infinite).
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_incl = true;
    bool hi_incl = true;
    bool contains(double v) const;
    // The bound `v` breaks: ">= 1", "> 0", "<= 8" (v outside the range).
    std::string violation(double v) const;
};
inline Range at_least(double v) { return {v, std::numeric_limits<double>::infinity(), true, true}; }
inline Range above(double v) { return {v, std::numeric_limits<double>::infinity(), false, true}; }
inline Range between(double a, double b) { return {a, b, true, true}; }
inline Range any_number() { return {}; }

std::string type_phrase(const toml::node& n);  // "a string", "an integer", ...
std::string format_number(double v);

// Node-level conversions (report into ctx, `what` is the dotted key used in messages).
std::optional<int64_t> node_int(const toml::node& n, const std::string& what, Range r, ParseCtx& ctx);
std::optional<double> node_number(const toml::node& n, const std::string& what, Range r, ParseCtx& ctx);
std::optional<bool> node_bool(const toml::node& n, const std::string& what, ParseCtx& ctx);
std::optional<std::string> node_string(const toml::node& n, const std::string& what, ParseCtx& ctx);
std::optional<vec3> node_vec3(const toml::node& n, const std::string& what, Range r, ParseCtx& ctx);
// A string or an array of strings.
std::optional<std::vector<std::pair<std::string, SourceLoc>>> node_string_list(const toml::node& n,
                                                                               const std::string& what,
                                                                               ParseCtx& ctx);

class TableReader {
public:
    // path: dotted spec path of this table ("render", "character.track"); display: "[render]".
    TableReader(const toml::table& t, std::string path, std::string display, ParseCtx& ctx);

    const toml::table& table() const { return t_; }
    ParseCtx& ctx() { return ctx_; }
    const std::string& display() const { return display_; }
    std::string full(std::string_view key) const;  // "render.spp"
    SourceLoc loc() const;
    SourceLoc key_loc(std::string_view key) const;
    bool has(std::string_view key) const { return t_.contains(key); }
    const toml::node* take(std::string_view key);  // marks used
    void mark_used(std::string_view key) { used_.insert(std::string(key)); }
    // Marks every present key that scene_key_specs() knows (unknown ones are still reported).
    void mark_known_used();

    bool get_int(std::string_view key, int& out, Range r);
    bool get_u64(std::string_view key, uint64_t& out);
    bool get_float(std::string_view key, float& out, Range r);
    bool get_double(std::string_view key, double& out, Range r);
    bool get_bool(std::string_view key, bool& out);
    bool get_string(std::string_view key, std::string& out);
    bool get_vec3(std::string_view key, vec3& out, Range r = any_number());
    template <class E>
    bool get_enum(std::string_view key, E& out, std::initializer_list<std::pair<std::string_view, E>> options);
    // Error "<display> is missing required key 'x'" when absent; returns presence.
    bool require(std::string_view key);

    // Reports keys never taken: unknown (with suggestion) or known-but-unused (`why` explains).
    void finish(std::string_view unused_why = {});

private:
    bool enum_lookup(std::string_view key, const std::vector<std::string_view>& names, size_t& index);

    const toml::table& t_;
    std::string path_;
    std::string display_;
    ParseCtx& ctx_;
    std::set<std::string> used_;
};

template <class E>
bool TableReader::get_enum(std::string_view key, E& out,
                           std::initializer_list<std::pair<std::string_view, E>> options) {
    std::vector<std::string_view> names;
    for (const auto& o : options) names.push_back(o.first);
    size_t idx = 0;
    if (!enum_lookup(key, names, idx)) return false;
    out = (options.begin() + idx)->second;
    return true;
}

// Immediate children of a spec path ("render" -> resolution, spp, ...; "" -> section names).
std::vector<std::string> spec_children(std::string_view path);

}  // namespace md3r::scene_detail
