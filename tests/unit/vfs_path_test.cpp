// Tests for normalize_vpath: separators, leading slashes, "." segments, and every refusal.
#include <gtest/gtest.h>

#include <string>

#include "loaders/vfs/vfs.h"

using namespace md3r;

TEST(NormalizeVpath, ConvertsBackslashesAndDropsLeadingSlashAndDotSegments) {
    auto a = normalize_vpath("\\models\\players\\sarge\\lower.md3");
    ASSERT_TRUE(a.ok()) << a.error().str();
    EXPECT_EQ(*a, "models/players/sarge/lower.md3");
    auto b = normalize_vpath("/./models//players/./Sarge/");
    ASSERT_TRUE(b.ok()) << b.error().str();
    EXPECT_EQ(*b, "models/players/Sarge");  // case is kept; lookups fold it
}

TEST(NormalizeVpath, RefusesParentComponentsAnywhere) {
    for (const char* p : {"../x", "a/../../b", "a\\..\\b", "a/..", ".."}) {
        auto r = normalize_vpath(p);
        ASSERT_FALSE(r.ok()) << p;
        EXPECT_NE(r.error().str().find("'..'"), std::string::npos) << r.error().str();
        EXPECT_EQ(r.error().where.file, p);  // the message names the path the user gave
    }
    // A name that merely contains dots is fine.
    EXPECT_TRUE(normalize_vpath("a/..b/c..").ok());
}

TEST(NormalizeVpath, RefusesDriveLettersButDropsLeadingSlashOfUnixAbsolutePaths) {
    for (const char* p : {"C:/x", "c:\\windows\\x", "/C:/x", "z:"}) {
        auto r = normalize_vpath(p);
        ASSERT_FALSE(r.ok()) << p;
        EXPECT_NE(r.error().message.find("drive letter"), std::string::npos) << r.error().str();
    }
    auto r = normalize_vpath("/etc/passwd");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(*r, "etc/passwd");  // a virtual path inside the mounts, never the host file
}

TEST(NormalizeVpath, RefusesNulBytesAndShowsThemEscaped) {
    std::string p("models/x.md3\0.tga", 17);
    auto r = normalize_vpath(p);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "models/x.md3\\x00.tga: path contains a NUL byte");
}

TEST(NormalizeVpath, RefusesOverlongNamesAtTheConfiguredLimit) {
    VfsLimits lim;
    lim.max_path_length = 20;
    EXPECT_TRUE(normalize_vpath(std::string(20, 'a'), lim).ok());
    auto r = normalize_vpath(std::string(21, 'a'), lim);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("21 characters"), std::string::npos) << r.error().str();
    EXPECT_FALSE(normalize_vpath(std::string(100000, 'a')).ok());  // default limit 255
}

TEST(NormalizeVpath, RefusesEmptyPaths) {
    for (const char* p : {"", "/", "\\\\", "./."}) EXPECT_FALSE(normalize_vpath(p).ok()) << p;
}
