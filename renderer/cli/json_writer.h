// renderer/cli/json_writer.h — a minimal streaming JSON writer for machine-readable CLI output.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace md3r::cli {

class JsonWriter {
public:
    JsonWriter& begin_object();
    JsonWriter& end_object();
    JsonWriter& begin_array();
    JsonWriter& end_array();
    JsonWriter& key(std::string_view k);
    JsonWriter& value(std::string_view s);
    JsonWriter& value(const char* s) { return value(std::string_view(s)); }
    JsonWriter& value(double d);
    JsonWriter& value(long long i);
    JsonWriter& value(int i) { return value(static_cast<long long>(i)); }
    JsonWriter& value(size_t i) { return value(static_cast<long long>(i)); }
    JsonWriter& value(bool b);
    template <class T>
    JsonWriter& field(std::string_view k, const T& v) { key(k); return value(v); }
    const std::string& str() const { return out_; }
    static std::string escape(std::string_view s);

private:
    void comma();
    std::string out_;
    std::vector<bool> first_;  // per open container: next element is the first
    bool after_key_ = false;
};

}  // namespace md3r::cli
