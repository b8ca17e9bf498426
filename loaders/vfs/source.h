// loaders/vfs/source.h — one mounted source (a folder or a .pk3) with its case-insensitive index.
//
// Private to loaders/vfs. Every source builds, at mount time, a map from the lowercased virtual
// path to the entry (name with stored case + a source-specific handle) and a map of the folders it
// contains, so lookups, listing and describe() never touch the disk or the archive directory again.
#pragma once

#include <cstdint>
#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "loaders/base/expected.h"
#include "loaders/vfs/vfs.h"
#include "loaders/vfs/vpath.h"

namespace md3r::vfs_detail {

struct Entry {
    std::string stored;   // normalised virtual path with the case as stored
    uint64_t index = 0;   // zip entry index (archives); unused for folders
};

class Source {
public:
    explicit Source(std::string name) : name_(std::move(name)) {}
    virtual ~Source() = default;
    Source(const Source&) = delete;
    Source& operator=(const Source&) = delete;

    const std::string& name() const { return name_; }
    const Entry* find(const std::string& key) const {
        auto it = files_.find(key);
        return it == files_.end() ? nullptr : &it->second;
    }
    const std::map<std::string, Entry>& files() const { return files_; }
    const std::map<std::string, std::string>& dirs() const { return dirs_; }
    // Names that exist but were refused at mount time (e.g. symlinks escaping the folder), with why.
    const std::map<std::string, std::string>& refused() const { return refused_; }

    virtual Expected<std::vector<std::byte>> read(const Entry& e, const VfsLimits& limits) const = 0;
    virtual std::string describe(const Entry& e) const = 0;

protected:
    // Adds a file (replacing an earlier same-key file) and every folder above it.
    void add_file(const std::string& stored, uint64_t index) {
        std::string key = lower(stored);
        files_[key] = Entry{stored, index};
        add_parents(stored);
    }
    void add_dir(const std::string& stored) {
        dirs_.emplace(lower(stored), stored);
        add_parents(stored);
    }
    void add_refused(const std::string& stored, std::string why) { refused_[lower(stored)] = std::move(why); }
    size_t entry_count() const { return files_.size() + dirs_.size() + refused_.size(); }

private:
    void add_parents(const std::string& stored) {
        for (size_t pos = stored.find('/'); pos != std::string::npos; pos = stored.find('/', pos + 1)) {
            std::string d = stored.substr(0, pos);
            dirs_.emplace(lower(d), d);
        }
    }
    std::string name_;
    std::map<std::string, Entry> files_;
    std::map<std::string, std::string> dirs_;
    std::map<std::string, std::string> refused_;
};

// Folder mount: indexes the tree (case-insensitively) now; never follows anything out of `dir`.
Expected<std::unique_ptr<Source>> open_dir_source(const std::filesystem::path& dir, const VfsLimits& limits);
// .pk3 mounts, read in place with libzip.
Expected<std::unique_ptr<Source>> open_zip_file_source(const std::filesystem::path& file, const VfsLimits& limits);
Expected<std::unique_ptr<Source>> open_zip_memory_source(std::vector<std::byte> data, std::string name,
                                                         const VfsLimits& limits);

}  // namespace md3r::vfs_detail
