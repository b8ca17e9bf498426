// loaders/scene/toml_access.cpp — typed, located reads of toml++ nodes with gathered errors.
#include "loaders/scene/toml_access.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "loaders/scene/scene_parser.h"
#include "loaders/scene/suggest.h"

namespace md3r::scene_detail {

void ParseCtx::error(SourceLoc where, std::string msg) {
    if (errors.size() >= kMaxErrors) {
        ++dropped;
        return;
    }
    errors.emplace_back(std::move(where), std::move(msg));
}

SourceLoc ParseCtx::loc(const toml::source_region& src) const {
    if (src.path && *src.path != file) return SourceLoc{*src.path};  // a --set value
    if (src.begin.line == 0) return SourceLoc{file};
    return SourceLoc::at_line(file, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column));
}

bool Range::contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_incl ? v < lo : v <= lo) return false;
    if (hi_incl ? v > hi : v >= hi) return false;
    return true;
}

std::string format_number(double v) {
    char buf[64];
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15)
        std::snprintf(buf, sizeof buf, "%.0f", v);
    else
        std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string Range::violation(double v) const {
    if (!std::isfinite(v)) return "a finite number";
    if (lo_incl ? v < lo : v <= lo) return std::string(lo_incl ? ">= " : "> ") + format_number(lo);
    return std::string(hi_incl ? "<= " : "< ") + format_number(hi);
}

std::string type_phrase(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::table: return "a table";
        case toml::node_type::array: return "an array";
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a floating-point number";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::date: return "a date";
        case toml::node_type::time: return "a time";
        case toml::node_type::date_time: return "a date-time";
        default: return "nothing";
    }
}

static void type_error(const toml::node& n, const std::string& what, const char* expected, ParseCtx& ctx) {
    ctx.error(ctx.loc(n), what + ": expected " + expected + ", got " + type_phrase(n));
}

std::optional<int64_t> node_int(const toml::node& n, const std::string& what, Range r, ParseCtx& ctx) {
    const auto* v = n.as_integer();
    if (!v) {
        type_error(n, what, "an integer", ctx);
        return std::nullopt;
    }
    const int64_t x = v->get();
    if (!r.contains(static_cast<double>(x))) {
        ctx.error(ctx.loc(n), what + " must be " + r.violation(static_cast<double>(x)) + " (got " + std::to_string(x) + ")");
        return std::nullopt;
    }
    return x;
}

std::optional<double> node_number(const toml::node& n, const std::string& what, Range r, ParseCtx& ctx) {
    double x = 0.0;
    if (const auto* i = n.as_integer()) {
        x = static_cast<double>(i->get());
    } else if (const auto* f = n.as_floating_point()) {
        x = f->get();
    } else {
        type_error(n, what, "a number", ctx);
        return std::nullopt;
    }
    if (!r.contains(x)) {
        ctx.error(ctx.loc(n), what + " must be " + r.violation(x) + " (got " + format_number(x) + ")");
        return std::nullopt;
    }
    return x;
}

std::optional<bool> node_bool(const toml::node& n, const std::string& what, ParseCtx& ctx) {
    if (const auto* b = n.as_boolean()) return b->get();
    type_error(n, what, "a boolean (true or false)", ctx);
    return std::nullopt;
}

std::optional<std::string> node_string(const toml::node& n, const std::string& what, ParseCtx& ctx) {
    if (const auto* s = n.as_string()) return s->get();
    type_error(n, what, "a string", ctx);
    return std::nullopt;
}

std::optional<vec3> node_vec3(const toml::node& n, const std::string& what, Range r, ParseCtx& ctx) {
    const auto* a = n.as_array();
    if (!a) {
        type_error(n, what, "an array of 3 numbers [x, y, z]", ctx);
        return std::nullopt;
    }
    if (a->size() != 3) {
        ctx.error(ctx.loc(n), what + ": expected 3 numbers [x, y, z], got " + std::to_string(a->size()) +
                                  (a->size() == 1 ? " element" : " elements"));
        return std::nullopt;
    }
    vec3 out{0.0f};
    bool ok = true;
    for (size_t i = 0; i < 3; ++i) {
        auto c = node_number((*a)[i], what + "[" + std::to_string(i) + "]", r, ctx);
        if (c) out[static_cast<int>(i)] = static_cast<float>(*c);
        else ok = false;
    }
    if (!ok) return std::nullopt;
    return out;
}

std::optional<std::vector<std::pair<std::string, SourceLoc>>> node_string_list(const toml::node& n,
                                                                               const std::string& what,
                                                                               ParseCtx& ctx) {
    std::vector<std::pair<std::string, SourceLoc>> out;
    if (const auto* s = n.as_string()) {
        out.emplace_back(s->get(), ctx.loc(n));
        return out;
    }
    const auto* a = n.as_array();
    if (!a) {
        type_error(n, what, "a string or an array of strings", ctx);
        return std::nullopt;
    }
    bool ok = true;
    for (size_t i = 0; i < a->size(); ++i) {
        auto s = node_string((*a)[i], what + "[" + std::to_string(i) + "]", ctx);
        if (s) out.emplace_back(*s, ctx.loc((*a)[i]));
        else ok = false;
    }
    if (!ok) return std::nullopt;
    return out;
}

TableReader::TableReader(const toml::table& t, std::string path, std::string display, ParseCtx& ctx)
    : t_(t), path_(std::move(path)), display_(std::move(display)), ctx_(ctx) {}

std::string TableReader::full(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

SourceLoc TableReader::loc() const { return ctx_.loc(t_); }

SourceLoc TableReader::key_loc(std::string_view key) const {
    auto it = t_.find(key);
    if (it == t_.end()) return loc();
    return ctx_.loc(it->first.source());
}

const toml::node* TableReader::take(std::string_view key) {
    const toml::node* n = t_.get(key);
    if (n) used_.insert(std::string(key));
    return n;
}

bool TableReader::get_int(std::string_view key, int& out, Range r) {
    const toml::node* n = take(key);
    if (!n) return false;
    // Keep any user range inside int.
    r.lo = std::max(r.lo, static_cast<double>(std::numeric_limits<int>::min()));
    r.hi = std::min(r.hi, static_cast<double>(std::numeric_limits<int>::max()));
    auto v = node_int(*n, full(key), r, ctx_);
    if (v) out = static_cast<int>(*v);
    return v.has_value();
}

bool TableReader::get_u64(std::string_view key, uint64_t& out) {
    const toml::node* n = take(key);
    if (!n) return false;
    auto v = node_int(*n, full(key), at_least(0), ctx_);
    if (v) out = static_cast<uint64_t>(*v);
    return v.has_value();
}

bool TableReader::get_double(std::string_view key, double& out, Range r) {
    const toml::node* n = take(key);
    if (!n) return false;
    auto v = node_number(*n, full(key), r, ctx_);
    if (v) out = *v;
    return v.has_value();
}

bool TableReader::get_float(std::string_view key, float& out, Range r) {
    r.lo = std::max(r.lo, -1e30);
    r.hi = std::min(r.hi, 1e30);
    double d = 0.0;
    if (!get_double(key, d, r)) return false;
    out = static_cast<float>(d);
    return true;
}

bool TableReader::get_bool(std::string_view key, bool& out) {
    const toml::node* n = take(key);
    if (!n) return false;
    auto v = node_bool(*n, full(key), ctx_);
    if (v) out = *v;
    return v.has_value();
}

bool TableReader::get_string(std::string_view key, std::string& out) {
    const toml::node* n = take(key);
    if (!n) return false;
    auto v = node_string(*n, full(key), ctx_);
    if (v) out = *v;
    return v.has_value();
}

bool TableReader::get_vec3(std::string_view key, vec3& out, Range r) {
    const toml::node* n = take(key);
    if (!n) return false;
    r.lo = std::max(r.lo, -1e30);
    r.hi = std::min(r.hi, 1e30);
    auto v = node_vec3(*n, full(key), r, ctx_);
    if (v) out = *v;
    return v.has_value();
}

bool TableReader::enum_lookup(std::string_view key, const std::vector<std::string_view>& names, size_t& index) {
    const toml::node* n = take(key);
    if (!n) return false;
    auto s = node_string(*n, full(key), ctx_);
    if (!s) return false;
    for (size_t i = 0; i < names.size(); ++i) {
        if (names[i] == *s) {
            index = i;
            return true;
        }
    }
    std::string list;
    for (size_t i = 0; i < names.size(); ++i) list += (i ? ", " : "") + std::string(names[i]);
    ctx_.error(ctx_.loc(*n), "unknown " + std::string(key) + " '" + *s + "' (expected " + list + ")");
    return false;
}

bool TableReader::require(std::string_view key) {
    if (has(key)) return true;
    ctx_.error(loc(), display_ + " is missing required key '" + std::string(key) + "'");
    return false;
}

void TableReader::mark_known_used() {
    const std::vector<std::string> known = spec_children(path_);
    for (auto&& [k, v] : t_)
        for (const auto& c : known)
            if (c == k.str()) used_.insert(c);
}

void TableReader::finish(std::string_view unused_why) {
    const std::vector<std::string> known = spec_children(path_);
    for (auto&& [k, v] : t_) {
        const std::string name(k.str());
        if (used_.count(name)) continue;
        const SourceLoc where = ctx_.loc(k.source());
        bool is_known = false;
        for (const auto& c : known) is_known = is_known || c == name;
        if (is_known) {
            ctx_.error(where, "key '" + name + "' in " + display_ + " is not used " +
                                  (unused_why.empty() ? std::string("here") : std::string(unused_why)));
            continue;
        }
        std::string msg = !path_.empty()                  ? "unknown key '" + name + "' in " + display_
                          : v.is_table() || v.is_array() ? "unknown section '" + name + "'"
                                                         : "unknown key '" + name + "' at the top level";
        std::string owner;  // a top-level key that belongs in a section: "spp" -> render.spp
        if (path_.empty())
            for (const auto& spec : scene_key_specs())
                if (owner.empty() && spec.key.size() > name.size() &&
                    spec.key.compare(spec.key.size() - name.size() - 1, std::string::npos, "." + name) == 0)
                    owner = spec.key;
        if (!owner.empty()) {
            msg += " (did you mean '" + name + "' in [" + owner.substr(0, owner.size() - name.size() - 1) + "]?)";
        } else if (auto s = closest_name(name, known)) {
            msg += " (did you mean '" + *s + "'?)";
        } else {
            std::string list;
            for (size_t i = 0; i < known.size(); ++i) list += (i ? ", " : "") + known[i];
            msg += (path_.empty() ? " (sections: " : " (valid keys: ") + list + ")";
        }
        ctx_.error(where, msg);
    }
}

}  // namespace md3r::scene_detail
