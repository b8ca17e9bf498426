// loaders/gltf/gltf_sandbox_fs.cpp — folder-confined, size-capped file access for tinygltf.
#include "loaders/gltf/gltf_sandbox_fs.h"

#include <fstream>
#include <system_error>

#include "loaders/gltf/gltf_prescan.h"

namespace md3r {

namespace fs = std::filesystem;

static bool allowed(const std::string& path, SandboxFs& box, bool record) {
    std::error_code ec;
    if (!path_inside_folder(fs::path(path), box.folder)) {
        if (record && box.refused_outside.empty()) box.refused_outside = "'" + path + "' is outside the scene folder";
        return false;
    }
    return fs::is_regular_file(fs::path(path), ec);
}

bool sandbox_file_exists(const std::string& abs_path, void* user) {
    // Silent: tinygltf also probes "./uri" (the working directory) when the scene-folder candidate is
    // missing; that probe must fail without turning a missing file into a security error.
    return allowed(abs_path, *static_cast<SandboxFs*>(user), false);
}

std::string sandbox_expand_path(const std::string& path, void*) { return path; }

bool sandbox_read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    SandboxFs& box = *static_cast<SandboxFs*>(user);
    if (!allowed(path, box, true)) {
        if (err) *err += "refused to open " + path;
        return false;
    }
    std::error_code ec;
    uint64_t size = fs::file_size(fs::path(path), ec);
    if (ec) {
        if (err) *err += "cannot stat " + path;
        return false;
    }
    if (size > box.budget_bytes) {
        if (box.over_budget.empty())
            box.over_budget = "'" + path + "' (" + std::to_string(size) + " bytes) exceeds the remaining size limit of " +
                          std::to_string(box.budget_bytes) + " bytes";
        if (err) *err += "size limit exceeded by " + path;
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (err) *err += "cannot open " + path;
        return false;
    }
    out->resize(size_t(size));
    in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size));
    if (uint64_t(in.gcount()) != size) {
        if (err) *err += "short read on " + path;
        out->clear();
        return false;
    }
    box.budget_bytes -= size;
    return true;
}

bool sandbox_write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is not allowed while loading";
    return false;
}

}  // namespace md3r
