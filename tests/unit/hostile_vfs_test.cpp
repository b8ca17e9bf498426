// tests/unit/hostile_vfs_test.cpp — hostile archives and virtual paths: zip entries named with "..",
// absolute paths and drive letters, NUL bytes and overlong names, relative symlinks out of a folder.
// Covered elsewhere (not repeated): VfsPk3.EntryNamesThatEscapeAreNeverReachable,
// VfsPk3.TraversalAndInvalidPathsAreRefusedWithClearErrors, VfsDir.SymlinkOutOfTheMountedFolderIsRefused,
// VfsDir.SymlinkSwappedToOutsideAfterMountIsRefusedAtRead, NormalizeVpath.* (vfs_path_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "loaders/vfs/vfs.h"
#include "tests/support/test_data.h"
#include "tests/support/zip_builder.h"

namespace {

using namespace md3r;
namespace fs = std::filesystem;

std::string text_of(const Vfs& vfs, std::string_view p) {
    auto r = vfs.read_text(p);
    return r.ok() ? *r : "ERROR: " + r.error().str();
}

TEST(HostileVfs, ZipEntriesWithDotDotAndAbsoluteNamesStayInsideTheArchive) {
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(test::make_zip({{"../../etc/evil.cfg", "dotdot"},
                                                      {"models/../../evil2.cfg", "inner dotdot"},
                                                      {"/etc/passwd", "archive passwd"},
                                                      {"C:/windows/evil.cfg", "drive"},
                                                      {"safe.cfg", "safe"}}),
                                     "hostile.pk3")
                    .ok());
    // Only the entries whose names normalise are indexed; the leading '/' is dropped like the engine.
    EXPECT_EQ(vfs.list("", ".cfg"), std::vector<std::string>{"safe.cfg"});
    EXPECT_EQ(text_of(vfs, "etc/passwd"), "archive passwd");
    EXPECT_EQ(text_of(vfs, "/etc/passwd"), "archive passwd");
    EXPECT_FALSE(vfs.exists("etc/evil.cfg"));
    EXPECT_FALSE(vfs.exists("evil2.cfg"));
    EXPECT_FALSE(vfs.exists("windows/evil.cfg"));
    auto up = vfs.read("../../etc/evil.cfg");
    ASSERT_FALSE(up.ok());
    EXPECT_EQ(up.error().str(), "../../etc/evil.cfg: '..' components are not allowed");
    auto drive = vfs.read("C:/windows/evil.cfg");
    ASSERT_FALSE(drive.ok());
    EXPECT_EQ(drive.error().str(), "C:/windows/evil.cfg: absolute path with a drive letter is not allowed");
}

TEST(HostileVfs, NulByteInAVirtualPathIsRefusedWithTheByteEscaped) {
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(test::make_zip({{"skin.tga", "x"}}), "n.pk3").ok());
    auto r = vfs.read(std::string("skin.tga\0.jpg", 13));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "skin.tga\\x00.jpg: path contains a NUL byte");
    EXPECT_FALSE(vfs.exists(std::string("skin.tga\0", 9)));
    EXPECT_FALSE(vfs.resolve_image(std::string("skin\0.tga", 9)).has_value());
}

TEST(HostileVfs, OverlongVirtualPathIsRefusedAndOverlongEntryNamesAreNotIndexed) {
    VfsLimits lim;
    lim.max_path_length = 64;
    Vfs vfs(lim);
    const std::string longname = std::string(65, 'a') + ".txt";
    ASSERT_TRUE(vfs.mount_pk3_memory(test::make_zip({{longname, "long"}, {"ok.txt", "ok"}}), "l.pk3").ok());
    EXPECT_EQ(vfs.list("", ".txt"), std::vector<std::string>{"ok.txt"});
    auto r = vfs.read(longname);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "path is 69 characters long, more than the 64-character limit") << r.error().str();
}

TEST(HostileVfs, RelativeSymlinkClimbingOutOfTheFolderIsRefused) {
    fs::path root = test::scratch_dir("hostile_vfs_relsymlink");
    fs::create_directories(root / "outside");
    fs::create_directories(root / "mnt/models");
    std::ofstream(root / "outside/secret.txt") << "secret";
    fs::create_symlink("../../outside/secret.txt", root / "mnt/models/leak.txt");
    fs::create_directory_symlink("../..", root / "mnt/models/up");
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_dir(root / "mnt").ok());
    EXPECT_FALSE(vfs.exists("models/leak.txt"));
    EXPECT_FALSE(vfs.exists("models/up/outside/secret.txt"));
    auto r = vfs.read("models/leak.txt");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("outside the mounted folder"), std::string::npos) << r.error().str();
}

}  // namespace
