// tests/unit/output_atomic_test.cpp — write_file_atomic failure semantics, modes, stale temp cleanup,
// and final paths that are symbolic links (replaced, never written through).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <stdexcept>

#include "renderer/output/atomic_file.h"
#include "tests/support/test_data.h"

namespace md3r {
namespace {

namespace fs = std::filesystem;

Expected<void> write_text(const fs::path& p, const std::string& s) {
    std::ofstream f(p, std::ios::binary);
    f << s;
    if (!f) return fail(SourceLoc{p.string()}, "write failed");
    return {};
}

size_t count_entries(const fs::path& dir) {
    size_t n = 0;
    for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it) ++n;
    return n;
}

TEST(OutputAtomic, WritesThroughTempAndCreatesParents) {
    const auto dir = test::scratch_dir("output_atomic_ok");
    const fs::path final_path = dir / "a" / "b" / "out.txt";
    fs::path seen_tmp;
    auto r = write_file_atomic(final_path, [&](const fs::path& tmp) {
        seen_tmp = tmp;
        EXPECT_EQ(tmp.parent_path(), final_path.parent_path());
        EXPECT_TRUE(is_temp_name_for(tmp.filename().string(), "out.txt")) << tmp;
        EXPECT_FALSE(fs::exists(final_path));
        return write_text(tmp, "hello");
    });
    ASSERT_TRUE(r.ok()) << r.error().str();
    EXPECT_EQ(test::read_text(final_path), "hello");
    EXPECT_FALSE(fs::exists(seen_tmp));
    EXPECT_EQ(count_entries(final_path.parent_path()), 1u);
    EXPECT_EQ(seen_tmp.filename().string().rfind(".out.txt.tmp." + std::to_string(::getpid()) + ".", 0), 0u);
}

TEST(OutputAtomic, UncreatableFolderNamesTheOsReason) {
    const auto dir = test::scratch_dir("output_atomic_notdir");
    std::ofstream(dir / "file") << "a file where a folder should be";
    auto r = write_file_atomic(dir / "file" / "sub" / "out.exr", [&](const fs::path& tmp) { return write_text(tmp, "x"); });
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("cannot create directory " + (dir / "file" / "sub").string() + ": Not a directory"),
              std::string::npos)
        << r.error().str();
    EXPECT_EQ(r.error().kind, ErrorKind::System);
    EXPECT_EQ(r.error().sys_errno, ENOTDIR);
}

TEST(OutputAtomic, FailingWriterLeavesNoFinalAndNoTempFile) {
    const auto dir = test::scratch_dir("output_atomic_fail");
    auto r = write_file_atomic(dir / "out.exr", [&](const fs::path& tmp) -> Expected<void> {
        (void)write_text(tmp, "partial");
        return fail(SourceLoc{"w"}, "disk on fire");
    });
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("disk on fire"), std::string::npos);
    EXPECT_EQ(count_entries(dir), 0u);
}

TEST(OutputAtomic, ThrowingWriterIsAnErrorAndCleansUp) {
    const auto dir = test::scratch_dir("output_atomic_throw");
    auto r = write_file_atomic(dir / "out.png", [&](const fs::path& tmp) -> Expected<void> {
        (void)write_text(tmp, "partial");
        throw std::runtime_error("boom");
    });
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("boom"), std::string::npos);
    EXPECT_EQ(count_entries(dir), 0u);
}

TEST(OutputAtomic, ExistingFinalFileIsUntouchedWhenRewriteFails) {
    const auto dir = test::scratch_dir("output_atomic_keep");
    const fs::path p = dir / "frame.exr";
    ASSERT_TRUE(write_file_atomic(p, [&](const fs::path& t) { return write_text(t, "version 1"); }).ok());
    auto r = write_file_atomic(p, [&](const fs::path& t) -> Expected<void> {
        (void)write_text(t, "version 2, half written");
        return fail(SourceLoc{"w"}, "failed");
    });
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(test::read_text(p), "version 1");
    EXPECT_EQ(count_entries(dir), 1u);
    ASSERT_TRUE(write_file_atomic(p, [&](const fs::path& t) { return write_text(t, "version 3"); }).ok());
    EXPECT_EQ(test::read_text(p), "version 3");
}

TEST(OutputAtomic, WriterThatProducesNothingIsAnError) {
    const auto dir = test::scratch_dir("output_atomic_nothing");
    auto r = write_file_atomic(dir / "x.bin", [&](const fs::path& t) -> Expected<void> {
        fs::remove(t);
        return {};
    });
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(fs::exists(dir / "x.bin"));
}

TEST(OutputAtomic, FinalModeFollowsUmask) {
    const auto dir = test::scratch_dir("output_atomic_mode");
    const mode_t old = ::umask(027);
    auto r = write_file_atomic(dir / "m.txt", [&](const fs::path& t) -> Expected<void> {
        ::chmod(t.c_str(), 0600);  // a library that creates files privately
        return write_text(t, "x");
    });
    ::umask(old);
    ASSERT_TRUE(r.ok());
    struct stat st {};
    ASSERT_EQ(::stat((dir / "m.txt").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(OutputAtomic, CleansOnlyStaleTempFilesOfMatchingNames) {
    const auto dir = test::scratch_dir("output_atomic_clean");
    auto touch = [&](const std::string& n) { std::ofstream(dir / n) << "x"; };
    touch(".frame_0001.exr.tmp.999999999.abcd1234");             // dead pid, matches: removed
    touch(".frame_0002.exr.tmp.999999998.zzzz0000");             // dead pid, matches: removed
    touch(".frame_0003.exr.tmp." + std::to_string(::getpid()) + ".abcd1234");  // live (us): kept
    touch(".preview.png.tmp.999999999.abcd1234");                // other name: kept by the glob
    touch(".frame_0004.exr.tmp.notapid.abcd1234");               // not our pattern: kept
    touch("frame_0001.exr");                                      // a real output: kept
    touch(".hidden");
    EXPECT_EQ(clean_stale_temp_files(dir, "frame_*.exr"), 2u);
    EXPECT_TRUE(fs::exists(dir / ("frame_0001.exr")));
    EXPECT_TRUE(fs::exists(dir / (".frame_0003.exr.tmp." + std::to_string(::getpid()) + ".abcd1234")));
    EXPECT_TRUE(fs::exists(dir / ".preview.png.tmp.999999999.abcd1234"));
    EXPECT_EQ(count_entries(dir), 5u);
    EXPECT_EQ(clean_stale_temp_files(dir, "*"), 1u);  // now the preview temp goes too
    EXPECT_EQ(clean_stale_temp_files(dir / "missing"), 0u);
}

// A hostile (or stale) symlink at the output name must not redirect the write: rename(2) replaces the
// link itself, so the file it pointed at keeps its bytes and the output is a regular file.
TEST(OutputAtomic, SymlinkAtTheFinalPathIsReplacedNotWrittenThrough) {
    const auto dir = test::scratch_dir("output_atomic_symlink");
    fs::create_directories(dir / "outside");
    fs::create_directories(dir / "renders");
    const fs::path victim = dir / "outside" / "victim.txt";
    ASSERT_TRUE(write_text(victim, "precious").ok());
    const fs::path final_path = dir / "renders" / "frame_0001.exr";
    fs::create_symlink(victim, final_path);
    ASSERT_TRUE(fs::is_symlink(fs::symlink_status(final_path)));

    auto r = write_file_atomic(final_path, [](const fs::path& tmp) { return write_text(tmp, "rendered"); });
    ASSERT_TRUE(r.ok()) << r.error().str();
    EXPECT_EQ(test::read_text(victim), "precious");
    EXPECT_FALSE(fs::is_symlink(fs::symlink_status(final_path)));
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(final_path)));
    EXPECT_EQ(test::read_text(final_path), "rendered");
}

TEST(OutputAtomic, FailedWriteLeavesASymlinkAtTheFinalPathAndItsTargetAlone) {
    const auto dir = test::scratch_dir("output_atomic_symlink_fail");
    const fs::path victim = dir / "victim.txt";
    ASSERT_TRUE(write_text(victim, "precious").ok());
    const fs::path final_path = dir / "out" / "f.exr";
    fs::create_directories(final_path.parent_path());
    fs::create_symlink(victim, final_path);
    auto r = write_file_atomic(final_path, [](const fs::path& tmp) -> Expected<void> {
        (void)write_text(tmp, "partial");
        return fail(SourceLoc{tmp.string()}, "encoder failed");
    });
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(test::read_text(victim), "precious");
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(final_path)));
    EXPECT_EQ(count_entries(final_path.parent_path()), 1u);  // temp file removed
}

}  // namespace
}  // namespace md3r
