// tests/unit/cli_outputs_test.cpp — every command creates the output folders it needs, I/O errors
// name the OS reason, and unwritable output folders fail before rendering with the permanent exit 1
// (issue 12: a fresh clone, the README's commands, and the errors a user meets).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;
namespace fs = std::filesystem;

namespace {
std::string exe() { return MD3R_EXE; }
std::string tiny() { return std::string(MD3R_SOURCE_DIR) + "/tests/farm/tiny.toml"; }
std::string q(const fs::path& p) { return test::shell_quote(p); }
bool have(const std::string& tool) { return test::run_command("command -v " + tool + " >/dev/null 2>&1").status == 0; }
}  // namespace

TEST(CliOutputs, MakePropCreatesTheFolderAsInTheReadme) {
    auto dir = test::scratch_dir("cli_prop_dir");
    const fs::path out = dir / "scenes" / "props" / "crate.glb";
    auto r = test::run_command(exe() + " make-prop crate " + q(out));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_GT(fs::file_size(out), 1000u);
    for (const auto& e : fs::directory_iterator(out.parent_path()))  // no temp file left behind
        EXPECT_EQ(e.path().filename(), "crate.glb");
}

TEST(CliOutputs, MakePropErrorNamesTheOsReason) {
    auto dir = test::scratch_dir("cli_prop_notdir");
    std::ofstream(dir / "props") << "a file where a folder should be";
    auto r = test::run_command(exe() + " make-prop crate " + q(dir / "props" / "crate.glb"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cannot create directory " + (dir / "props").string() + ": Not a directory"), std::string::npos) << r.err;
}

TEST(CliOutputs, RenderPreviewExportAndContactSheetCreateTheirFolders) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_out_dirs");
    auto r = test::run_command(exe() + " render " + tiny() + " --frames 1-2 --res 8x6 --spp 1 --out " + q(dir / "r" / "deep" / "t.####.exr"));
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_TRUE(fs::exists(dir / "r" / "deep" / "t.0002.exr"));
    EXPECT_TRUE(fs::exists(dir / "r" / "deep" / "t.0002.png"));
    auto c = test::run_command(exe() + " contact-sheet " + q(dir / "r" / "deep" / "t.####.exr") + " --out " + q(dir / "c" / "sheet.png"));
    EXPECT_EQ(c.status, 0) << c.err;
    EXPECT_TRUE(fs::exists(dir / "c" / "sheet.png"));
    auto p = test::run_command(exe() + " preview sergei --res 8x6 --spp 1 --out " + q(dir / "p" / "s.exr"));
    EXPECT_EQ(p.status, 0) << p.err;
    EXPECT_TRUE(fs::exists(dir / "p" / "s.exr"));
    EXPECT_TRUE(fs::exists(dir / "p" / "s.png"));
    auto e = test::run_command(exe() + " export sergei --out " + q(dir / "e" / "s.glb"));
    EXPECT_EQ(e.status, 0) << e.err;
    EXPECT_TRUE(fs::exists(dir / "e" / "s.glb"));
}

// A read-only output folder (a read-only tmpfs in a private mount namespace, so nothing leaks):
// checked before the first frame renders, "Read-only file system", exit 1 (not the transient 75).
TEST(CliOutputs, ReadOnlyOutputFolderFailsBeforeRenderingWithExit1) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_out_rofs");
    fs::create_directories(dir / "ro");
    const std::string mount = "mount -t tmpfs -o ro,size=64k tmpfs " + q(dir / "ro");
    // As root a private mount namespace; as a user an unprivileged user + mount namespace.
    const std::string ns = ::geteuid() == 0 ? "unshare -m" : "unshare -rm";
    if (!have("unshare") || test::run_command(ns + " sh -c " + q(mount)).status != 0)
        GTEST_SKIP() << "cannot mount a read-only tmpfs here (" << ns << " + mount -t tmpfs -o ro failed)";
    auto r = test::run_command(ns + " sh -c \"" + mount + " && exec " + exe() + " render " + tiny() +
                               " --frames 1 --res 8x6 --spp 1 --out " + q(dir / "ro" / "t.####.exr") + "\"");
    EXPECT_EQ(r.status, 1) << r.err << r.out;
    EXPECT_NE(r.err.find((dir / "ro").string() + ": output directory is not writable: Read-only file system"), std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("transient"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("frame 1 start"), std::string::npos) << r.out;
}

// --resume of a finished shot on a read-only mount has nothing to write: exit 0, every frame skipped.
TEST(CliOutputs, ResumeOfAFinishedShotOnAReadOnlyMountExits0) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_out_ro_resume");
    const std::string render = exe() + " render " + tiny() + " --frames 1-2 --res 8x6 --spp 1 --out " + q(dir / "done" / "t.####.exr");
    ASSERT_EQ(test::run_command(render).status, 0);
    const std::string ro = "mount --bind " + q(dir / "done") + " " + q(dir / "done") + " && mount -o remount,bind,ro " + q(dir / "done");
    const std::string ns = ::geteuid() == 0 ? "unshare -m" : "unshare -rm";
    if (!have("unshare") || test::run_command(ns + " sh -c \"" + ro + "\"").status != 0)
        GTEST_SKIP() << "cannot make a read-only bind mount here (" << ns << " + mount -o remount,bind,ro failed)";
    auto r = test::run_command(ns + " sh -c \"" + ro + " && exec " + render + " --resume\"");
    EXPECT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("2 frames requested, 0 rendered, 2 skipped"), std::string::npos) << r.out;
    // Without --resume the same folder is refused before anything renders.
    auto again = test::run_command(ns + " sh -c \"" + ro + " && exec " + render + "\"");
    EXPECT_EQ(again.status, 1) << again.err;
    EXPECT_NE(again.err.find("Read-only file system"), std::string::npos) << again.err;
}

// A folder the user may not write (0555; as root the render runs as "nobody", since root ignores
// modes): "Permission denied", exit 1, nothing rendered.
TEST(CliOutputs, PermissionDeniedIsPermanentExit1) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_out_eacces");
    fs::create_directories(dir / "locked");
    fs::permissions(dir / "locked", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                        fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    std::string as_user;
    if (::geteuid() == 0) {
        if (!have("setpriv")) GTEST_SKIP() << "running as root without setpriv: cannot drop to a user that modes apply to";
        as_user = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
        if (test::run_command(as_user + "test -x " + q(exe()) + " -a -r " + q(tiny())).status != 0)
            GTEST_SKIP() << "user 65534 cannot read " << exe() << " or the scene";
    }
    auto r = test::run_command(as_user + exe() + " render " + tiny() + " --frames 1 --res 8x6 --spp 1 --out " +
                               q(dir / "locked" / "sub" / "t.####.exr"));
    EXPECT_EQ(r.status, 1) << r.err << r.out;
    EXPECT_NE(r.err.find("Permission denied"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("transient"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("frame 1 start"), std::string::npos) << r.out;
}
