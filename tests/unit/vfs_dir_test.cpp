// Tests for folder mounts and mount_base: case-insensitive loose lookups, priority of loose files
// over paks and of later paks over earlier ones, symlinks that leave the folder, unreadable names.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "loaders/vfs/vfs.h"
#include "tests/support/test_data.h"
#include "tests/support/zip_builder.h"

using namespace md3r;
namespace fs = std::filesystem;

namespace {

void put(const fs::path& p, const std::string& s) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << s;
}

std::string read_or_error(const Vfs& vfs, std::string_view p) {
    auto r = vfs.read_text(p);
    return r.ok() ? *r : "ERROR: " + r.error().str();
}

}  // namespace

TEST(VfsDir, LooseLookupIsCaseInsensitiveAndReportsRealPath) {
    fs::path d = md3r::test::scratch_dir("vfs_dir_case");
    put(d / "Models/Players/Arachna/TorsoBlue.tga", "tex");
    put(d / "scripts/a.shader", "sh");
    Vfs vfs;
    auto m = vfs.mount_dir(d);
    ASSERT_TRUE(m.ok()) << m.error().str();
    EXPECT_EQ(read_or_error(vfs, "models/players/arachna/torsoblue.tga"), "tex");
    EXPECT_EQ(read_or_error(vfs, "\\MODELS\\players\\ARACHNA\\torsoblue.TGA"), "tex");
    EXPECT_EQ(vfs.resolve_image("models/players/arachna/torsoblue").value_or("-"),
              "Models/Players/Arachna/TorsoBlue.tga");
    EXPECT_EQ(vfs.describe("models/players/arachna/torsoblue.tga"),
              (fs::canonical(d) / "Models/Players/Arachna/TorsoBlue.tga").string());
    EXPECT_EQ(vfs.list("SCRIPTS", ".shader"), std::vector<std::string>{"scripts/a.shader"});
    EXPECT_EQ(vfs.list_dirs("models/players"), std::vector<std::string>{"Models/Players/Arachna"});
}

TEST(VfsDir, MountingMissingFolderOrFileFails) {
    Vfs vfs;
    auto a = vfs.mount_dir("/nonexistent/md3r/folder");
    ASSERT_FALSE(a.ok());
    EXPECT_EQ(a.error().where.file, "/nonexistent/md3r/folder");
    EXPECT_FALSE(vfs.mount_pk3("/nonexistent/md3r/x.pk3").ok());
    EXPECT_FALSE(vfs.mount_base("/nonexistent/md3r/base").ok());
    EXPECT_EQ(vfs.mount_count(), 0u);
}

TEST(VfsDir, AbsoluteUnixPathIsLookedUpInsideTheMountNotOnTheHost) {
    fs::path d = md3r::test::scratch_dir("vfs_dir_abs");
    put(d / "x.txt", "x");
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_dir(d).ok());
    auto r = vfs.read("/etc/passwd");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("/etc/passwd: file not found"), std::string::npos) << r.error().str();
    EXPECT_EQ(read_or_error(vfs, "/x.txt"), "x");
    EXPECT_FALSE(vfs.read("../" + d.filename().string() + "/x.txt").ok());
}

TEST(VfsDir, SymlinkOutOfTheMountedFolderIsRefused) {
    fs::path root = md3r::test::scratch_dir("vfs_dir_symlink");
    put(root / "outside/secret.txt", "secret");
    put(root / "mnt/inside.txt", "inside");
    fs::create_symlink(root / "outside/secret.txt", root / "mnt/leak.txt");
    fs::create_directory_symlink(root / "outside", root / "mnt/leakdir");
    fs::create_symlink(root / "mnt/inside.txt", root / "mnt/alias.txt");  // stays inside: allowed
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_dir(root / "mnt").ok());
    EXPECT_FALSE(vfs.exists("leak.txt"));
    auto r = vfs.read("leak.txt");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("outside the mounted folder"), std::string::npos) << r.error().str();
    EXPECT_FALSE(vfs.exists("leakdir/secret.txt"));
    EXPECT_EQ(read_or_error(vfs, "alias.txt"), "inside");
}

TEST(VfsDir, SymlinkSwappedToOutsideAfterMountIsRefusedAtRead) {
    fs::path root = md3r::test::scratch_dir("vfs_dir_swap");
    put(root / "outside/secret.txt", "secret");
    put(root / "mnt/real.txt", "real");
    fs::create_symlink(root / "mnt/real.txt", root / "mnt/link.txt");
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_dir(root / "mnt").ok());
    ASSERT_EQ(read_or_error(vfs, "link.txt"), "real");
    fs::remove(root / "mnt/link.txt");
    fs::create_symlink(root / "outside/secret.txt", root / "mnt/link.txt");
    auto r = vfs.read("link.txt");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("outside the mounted folder"), std::string::npos) << r.error().str();
}

TEST(VfsDir, LooseFileAboveSizeLimitIsRefused) {
    fs::path d = md3r::test::scratch_dir("vfs_dir_limit");
    put(d / "big.bin", std::string(2000, 'b'));
    VfsLimits lim;
    lim.max_entry_bytes = 1999;
    Vfs vfs(lim);
    ASSERT_TRUE(vfs.mount_dir(d).ok());
    auto r = vfs.read("big.bin");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("2000 bytes exceeds the 1999-byte limit"), std::string::npos) << r.error().str();
}

TEST(VfsDir, FolderWithTooManyEntriesIsRefused) {
    fs::path d = md3r::test::scratch_dir("vfs_dir_cap");
    for (char c = 'a'; c < 'a' + 12; ++c) put(d / std::string(1, c), "");
    VfsLimits lim;
    lim.max_mount_entries = 10;
    Vfs vfs(lim);
    auto r = vfs.mount_dir(d);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("more than 10 entries"), std::string::npos) << r.error().str();
    EXPECT_EQ(vfs.mount_count(), 0u);
    lim.max_mount_entries = 12;
    EXPECT_TRUE(Vfs(lim).mount_dir(d).ok());
}

TEST(VfsDir, MountBaseOrdersPaksByNameAndPutsLooseFilesOnTop) {
    fs::path d = md3r::test::scratch_dir("vfs_dir_base");
    // Engine order compares names with letters folded to upper case: "pak0" < "PAK1" < "pak_z"
    // ('_' sorts after 'Z'), so pak_z wins over PAK1, which wins over pak0.
    md3r::test::write_file(d / "pak0.pk3", md3r::test::make_zip({{"common.txt", "pak0"}, {"only0.txt", "0"},
                                                                 {"both.txt", "pak0"}, {"three.txt", "pak0"}}));
    md3r::test::write_file(d / "PAK1.pk3", md3r::test::make_zip({{"Common.txt", "PAK1"}, {"Both.TXT", "PAK1"}}));
    md3r::test::write_file(d / "pak_z.pk3", md3r::test::make_zip({{"three.txt", "pak_z"}}));
    put(d / "both.txt", "loose");
    put(d / "notapak.zip", "ignored");
    Vfs vfs;
    auto m = vfs.mount_base(d);
    ASSERT_TRUE(m.ok()) << m.error().str();
    EXPECT_EQ(vfs.mount_count(), 4u);  // three paks + the folder
    EXPECT_EQ(read_or_error(vfs, "common.txt"), "PAK1");
    EXPECT_EQ(vfs.describe("COMMON.TXT"), "PAK1.pk3:Common.txt");
    EXPECT_EQ(read_or_error(vfs, "three.txt"), "pak_z");
    EXPECT_EQ(read_or_error(vfs, "only0.txt"), "0");
    EXPECT_EQ(read_or_error(vfs, "both.txt"), "loose");
    EXPECT_EQ(vfs.describe("both.txt"), (fs::canonical(d) / "both.txt").string());
    EXPECT_EQ(vfs.list("", ".txt"), (std::vector<std::string>{"both.txt", "Common.txt", "only0.txt", "three.txt"}));
}

TEST(VfsDir, MountBaseWithABrokenPakMountsNothing) {
    fs::path d = md3r::test::scratch_dir("vfs_dir_badbase");
    md3r::test::write_file(d / "pak0.pk3", md3r::test::make_zip({{"a.txt", "a"}}));
    put(d / "pak1.pk3", "this is not a zip file at all");
    Vfs vfs;
    auto m = vfs.mount_base(d);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.error().where.file, (d / "pak1.pk3").string());
    EXPECT_EQ(vfs.mount_count(), 0u);
    EXPECT_FALSE(vfs.exists("a.txt"));
}

TEST(VfsDir, Pk3FileMountReadsInPlace) {
    fs::path d = md3r::test::scratch_dir("vfs_dir_pk3file");
    md3r::test::write_file(d / "x.pk3", md3r::test::make_zip({{"models/a.md3", "IDP3"}}));
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3(d / "x.pk3").ok());
    EXPECT_EQ(read_or_error(vfs, "Models/A.md3"), "IDP3");
    EXPECT_EQ(vfs.describe("models/a.md3"), "x.pk3:models/a.md3");
}
