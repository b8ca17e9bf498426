// loaders/gltf/json_lite.cpp — recursive-descent JSON parser with a depth limit (see json_lite.h).
#include "loaders/gltf/json_lite.h"

#include <cstdlib>

namespace md3r::json_lite {

const Value* Value::find(std::string_view key) const {
    if (kind != Kind::Object) return nullptr;
    auto it = object.find(key);
    return it == object.end() ? nullptr : &it->second;
}

namespace {

class Parser {
public:
    explicit Parser(std::string_view t) : t_(t) {}

    ParseResult run() {
        ParseResult r;
        skip_ws();
        if (!value(r.value, 0)) return fail_result();
        skip_ws();
        if (p_ != t_.size()) { set_error("trailing characters after the JSON value"); return fail_result(); }
        r.ok = true;
        return r;
    }

private:
    std::string_view t_;
    size_t p_ = 0;
    size_t values_ = 0;
    std::string err_;
    size_t err_at_ = 0;

    ParseResult fail_result() {
        ParseResult r;
        r.error = err_;
        r.error_offset = err_at_;
        return r;
    }
    bool set_error(std::string msg) {
        if (err_.empty()) { err_ = std::move(msg); err_at_ = p_; }
        return false;
    }
    void skip_ws() {
        while (p_ < t_.size() && (t_[p_] == ' ' || t_[p_] == '\t' || t_[p_] == '\n' || t_[p_] == '\r')) ++p_;
    }
    bool literal(std::string_view word) {
        if (t_.substr(p_, word.size()) != word) return set_error("invalid literal");
        p_ += word.size();
        return true;
    }

    bool value(Value& v, int depth) {
        if (depth > kMaxDepth) return set_error("nesting deeper than " + std::to_string(kMaxDepth));
        if (++values_ > kMaxValues) return set_error("more than " + std::to_string(kMaxValues) + " values");
        if (p_ >= t_.size()) return set_error("unexpected end of JSON");
        char c = t_[p_];
        switch (c) {
            case '{': return object(v, depth);
            case '[': return array(v, depth);
            case '"': v.kind = Value::Kind::String; return string(v.string);
            case 't': v.kind = Value::Kind::Bool; v.boolean = true; return literal("true");
            case 'f': v.kind = Value::Kind::Bool; v.boolean = false; return literal("false");
            case 'n': v.kind = Value::Kind::Null; return literal("null");
            default: return number(v);
        }
    }

    bool object(Value& v, int depth) {
        v.kind = Value::Kind::Object;
        ++p_;  // '{'
        skip_ws();
        if (p_ < t_.size() && t_[p_] == '}') { ++p_; return true; }
        for (;;) {
            skip_ws();
            if (p_ >= t_.size() || t_[p_] != '"') return set_error("expected a string key");
            std::string key;
            if (!string(key)) return false;
            skip_ws();
            if (p_ >= t_.size() || t_[p_] != ':') return set_error("expected ':'");
            ++p_;
            skip_ws();
            Value member;
            if (!value(member, depth + 1)) return false;
            v.object.insert_or_assign(std::move(key), std::move(member));
            skip_ws();
            if (p_ < t_.size() && t_[p_] == ',') { ++p_; continue; }
            if (p_ < t_.size() && t_[p_] == '}') { ++p_; return true; }
            return set_error("expected ',' or '}'");
        }
    }

    bool array(Value& v, int depth) {
        v.kind = Value::Kind::Array;
        ++p_;  // '['
        skip_ws();
        if (p_ < t_.size() && t_[p_] == ']') { ++p_; return true; }
        for (;;) {
            skip_ws();
            Value element;
            if (!value(element, depth + 1)) return false;
            v.array.push_back(std::move(element));
            skip_ws();
            if (p_ < t_.size() && t_[p_] == ',') { ++p_; continue; }
            if (p_ < t_.size() && t_[p_] == ']') { ++p_; return true; }
            return set_error("expected ',' or ']'");
        }
    }

    static int hex(char c) {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    }
    bool hex4(unsigned& out) {
        if (p_ + 4 > t_.size()) return set_error("truncated \\u escape");
        out = 0;
        for (int i = 0; i < 4; ++i) {
            int h = hex(t_[p_ + i]);
            if (h < 0) return set_error("invalid \\u escape");
            out = out * 16 + unsigned(h);
        }
        p_ += 4;
        return true;
    }
    static void put_utf8(std::string& s, unsigned cp) {
        if (cp < 0x80) {
            s += char(cp);
        } else if (cp < 0x800) {
            s += char(0xC0 | (cp >> 6));
            s += char(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            s += char(0xE0 | (cp >> 12));
            s += char(0x80 | ((cp >> 6) & 0x3F));
            s += char(0x80 | (cp & 0x3F));
        } else {
            s += char(0xF0 | (cp >> 18));
            s += char(0x80 | ((cp >> 12) & 0x3F));
            s += char(0x80 | ((cp >> 6) & 0x3F));
            s += char(0x80 | (cp & 0x3F));
        }
    }

    bool string(std::string& out) {
        ++p_;  // opening quote
        for (;;) {
            if (p_ >= t_.size()) return set_error("unterminated string");
            char c = t_[p_++];
            if (c == '"') return true;
            if (static_cast<unsigned char>(c) < 0x20) return set_error("control character in string");
            if (c != '\\') { out += c; continue; }
            if (p_ >= t_.size()) return set_error("unterminated string");
            char e = t_[p_++];
            switch (e) {
                case '"': out += '"'; break;
                case '\\': out += '\\'; break;
                case '/': out += '/'; break;
                case 'b': out += '\b'; break;
                case 'f': out += '\f'; break;
                case 'n': out += '\n'; break;
                case 'r': out += '\r'; break;
                case 't': out += '\t'; break;
                case 'u': {
                    unsigned cp = 0;
                    if (!hex4(cp)) return false;
                    if (cp >= 0xD800 && cp < 0xDC00 && t_.substr(p_, 2) == "\\u") {
                        p_ += 2;
                        unsigned lo = 0;
                        if (!hex4(lo)) return false;
                        if (lo >= 0xDC00 && lo < 0xE000) cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                    }
                    put_utf8(out, cp);
                    break;
                }
                default: return set_error("invalid escape in string");
            }
        }
    }

    bool number(Value& v) {
        size_t start = p_;
        if (p_ < t_.size() && t_[p_] == '-') ++p_;
        bool digits = false;
        while (p_ < t_.size() && ((t_[p_] >= '0' && t_[p_] <= '9') || t_[p_] == '.' || t_[p_] == 'e' ||
                                  t_[p_] == 'E' || t_[p_] == '+' || t_[p_] == '-')) {
            if (t_[p_] >= '0' && t_[p_] <= '9') digits = true;
            ++p_;
        }
        if (!digits) { p_ = start; return set_error("unexpected character"); }
        std::string tok(t_.substr(start, p_ - start));
        char* end = nullptr;
        v.kind = Value::Kind::Number;
        v.number = std::strtod(tok.c_str(), &end);
        if (end != tok.c_str() + tok.size()) { p_ = start; return set_error("malformed number"); }
        return true;
    }
};

}  // namespace

ParseResult parse(std::string_view text) { return Parser(text).run(); }

}  // namespace md3r::json_lite
