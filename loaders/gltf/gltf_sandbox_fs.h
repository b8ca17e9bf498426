// loaders/gltf/gltf_sandbox_fs.h — the file-system callbacks handed to tinygltf while loading.
//
// Second line of defence after gltf_prescan: tinygltf may only see regular files inside the scene
// folder (canonical path check at open time, so symlinks out are refused too), paths are never
// expanded (no ~ or $VAR), and the total bytes read across all external files is capped.
// Plain std signatures (they match tinygltf's FsCallbacks typedefs) so no tinygltf type leaks here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace md3r {

struct SandboxFs {
    std::filesystem::path folder;  // canonical scene folder
    uint64_t budget_bytes = 0;     // bytes still allowed to be read
    std::string refused_outside;   // first path refused for lying outside the folder
    std::string over_budget;       // first file refused for exceeding the size budget
};

// `user` is a SandboxFs*.
bool sandbox_file_exists(const std::string& abs_path, void* user);
std::string sandbox_expand_path(const std::string& path, void* user);
bool sandbox_read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user);
bool sandbox_write_whole_file(std::string* err, const std::string& path, const std::vector<unsigned char>& data,
                              void* user);

}  // namespace md3r
