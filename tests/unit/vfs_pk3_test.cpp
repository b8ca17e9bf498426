// Tests for in-memory .pk3 mounts: lookup rules, priority, extension fallback, listing,
// describe(), zip-bomb limits and damaged archives.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "loaders/vfs/vfs.h"
#include "tests/support/zip_builder.h"

using namespace md3r;
using md3r::test::make_zip;

namespace {

std::string text(const std::vector<std::byte>& b) { return std::string(reinterpret_cast<const char*>(b.data()), b.size()); }

std::string read_or_error(const Vfs& vfs, std::string_view p) {
    auto r = vfs.read_text(p);
    return r.ok() ? *r : "ERROR: " + r.error().str();
}

// Deterministic, incompressible-ish bytes.
std::string noise(size_t n, uint32_t seed = 1) {
    std::string s(n, '\0');
    for (char& c : s) {
        seed = seed * 1664525u + 1013904223u;
        c = static_cast<char>(seed >> 24);
    }
    return s;
}

// Overwrites the 32-bit little-endian field at `off` of every header with signature `sig`.
int patch_headers(std::vector<std::byte>& z, uint32_t sig, size_t off, uint32_t value) {
    int n = 0;
    for (size_t i = 0; i + off + 4 <= z.size(); ++i) {
        uint32_t s;
        std::memcpy(&s, z.data() + i, 4);
        if (s != sig) continue;
        std::memcpy(z.data() + i + off, &value, 4);
        ++n;
    }
    return n;
}
constexpr uint32_t kLocal = 0x04034b50, kCentral = 0x02014b50;
void patch_uncompressed_size(std::vector<std::byte>& z, uint32_t v) {
    ASSERT_EQ(patch_headers(z, kLocal, 22, v), 1);
    ASSERT_EQ(patch_headers(z, kCentral, 24, v), 1);
}

}  // namespace

TEST(VfsPk3, MountsInMemoryArchiveAndReadsEntries) {
    Vfs vfs;
    auto m = vfs.mount_pk3_memory(make_zip({{"models/players/x/lower.md3", "LOWER"}, {"readme.txt", "hi"}}), "a.pk3");
    ASSERT_TRUE(m.ok()) << m.error().str();
    EXPECT_EQ(vfs.mount_count(), 1u);
    EXPECT_EQ(read_or_error(vfs, "models/players/x/lower.md3"), "LOWER");
    EXPECT_EQ(read_or_error(vfs, "readme.txt"), "hi");
    EXPECT_TRUE(vfs.exists("readme.txt"));
    EXPECT_FALSE(vfs.exists("models/players/x"));  // a folder is not a file
    auto missing = vfs.read("nope.txt");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().where.file, "nope.txt");
    EXPECT_NE(missing.error().message.find("not found"), std::string::npos);
}

TEST(VfsPk3, StoredAndDeflatedEntriesReadIdentically) {
    const std::string big = noise(70000) + std::string(70000, 'z');
    for (bool compress : {false, true}) {
        Vfs vfs;
        ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"b.bin", big}}, compress), "b.pk3").ok());
        EXPECT_EQ(read_or_error(vfs, "b.bin"), big) << "compress=" << compress;
    }
}

TEST(VfsPk3, LookupIgnoresCaseAndBackslashesAndLeadingSlash) {
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"Models/Players/Arachna/TorsoBlue.tga", "T"}}), "a.pk3").ok());
    for (const char* p : {"models/players/arachna/torsoblue.tga", "MODELS\\PLAYERS\\ARACHNA\\TORSOBLUE.TGA",
                          "/models/players/arachna/TorsoBlue.tga", "\\Models/players\\arachna/torsoBLUE.tga"}) {
        EXPECT_EQ(read_or_error(vfs, p), "T") << p;
    }
    EXPECT_EQ(vfs.describe("models/players/arachna/torsoblue.tga"), "a.pk3:Models/Players/Arachna/TorsoBlue.tga");
    EXPECT_EQ(vfs.describe("missing.tga"), "");
}

TEST(VfsPk3, LaterMountWinsAndEarlierFilesStayVisible) {
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"a.txt", "one"}, {"only1.txt", "1"}}), "pak1.pk3").ok());
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"A.TXT", "two"}, {"only2.txt", "2"}}), "pak2.pk3").ok());
    EXPECT_EQ(read_or_error(vfs, "a.txt"), "two");
    EXPECT_EQ(vfs.describe("a.txt"), "pak2.pk3:A.TXT");
    EXPECT_EQ(read_or_error(vfs, "only1.txt"), "1");
    EXPECT_EQ(read_or_error(vfs, "only2.txt"), "2");
}

TEST(VfsPk3, ImageFallbackTriesGivenNameThenTgaJpgJpegPng) {
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"t/a.png", ""}, {"t/a.JPEG", ""}, {"t/a.jpg", ""}, {"t/b.png", ""},
                                               {"t/b.jpeg", ""}, {"t/c.png", ""}, {"t/d.tga", ""}, {"t/d.jpg", ""},
                                               {"t/e", ""}, {"t.dir/f.tga", ""}}),
                                     "t.pk3")
                    .ok());
    EXPECT_EQ(vfs.resolve_image("t/a.tga").value_or("-"), "t/a.jpg");    // tga missing -> jpg before jpeg/png
    EXPECT_EQ(vfs.resolve_image("t/b.tga").value_or("-"), "t/b.jpeg");   // jpeg before png
    EXPECT_EQ(vfs.resolve_image("t/c.tga").value_or("-"), "t/c.png");
    EXPECT_EQ(vfs.resolve_image("t/d.jpg").value_or("-"), "t/d.jpg");    // the name as given comes first
    EXPECT_EQ(vfs.resolve_image("t/d.png").value_or("-"), "t/d.tga");    // then tga
    EXPECT_EQ(vfs.resolve_image("T/A.PNG").value_or("-"), "t/a.png");    // stored case returned
    EXPECT_EQ(vfs.resolve_image("t/a").value_or("-"), "t/a.jpg");        // no extension: stem + ext
    EXPECT_EQ(vfs.resolve_image("t/e").value_or("-"), "t/e");            // extensionless file itself
    EXPECT_EQ(vfs.resolve_image("t.dir/f").value_or("-"), "t.dir/f.tga"); // a dot in a folder is no extension
    EXPECT_FALSE(vfs.resolve_image("t/zzz.tga").has_value());
    EXPECT_FALSE(vfs.resolve_image("../t/a.tga").has_value());
}

TEST(VfsPk3, ImageFallbackPrefersEarlierExtensionOverHigherPriorityMount) {
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"s/k.tga", ""}}), "low.pk3").ok());
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"s/k.jpg", ""}}), "high.pk3").ok());
    // The engine tries each candidate name across all mounts before the next candidate.
    EXPECT_EQ(vfs.resolve_image("s/k.tga").value_or("-"), "s/k.tga");
    EXPECT_EQ(vfs.resolve_image("s/k.png").value_or("-"), "s/k.tga");
}

TEST(VfsPk3, ListsFilesByExtensionAcrossMountsDeduplicated) {
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"scripts/b.shader", ""}, {"scripts/A.shader", ""},
                                               {"scripts/sub/deep.shader", ""}, {"scripts/notes.txt", ""}}),
                                     "p1.pk3")
                    .ok());
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"Scripts/a.SHADER", ""}, {"scripts/c.shader", ""}}), "p2.pk3").ok());
    std::vector<std::string> expect{"Scripts/a.SHADER", "scripts/b.shader", "scripts/c.shader"};
    EXPECT_EQ(vfs.list("scripts", ".shader"), expect);
    EXPECT_EQ(vfs.list("SCRIPTS/", ".Shader"), expect);
    EXPECT_EQ(vfs.list("scripts", ".txt"), std::vector<std::string>{"scripts/notes.txt"});
    EXPECT_EQ(vfs.list("scripts", "").size(), 4u);
    EXPECT_TRUE(vfs.list("nothing", ".shader").empty());
    EXPECT_TRUE(vfs.list("../scripts", ".shader").empty());
}

TEST(VfsPk3, ListsSubfoldersIncludingExplicitFolderEntries) {
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"models/players/sarge/lower.md3", ""},
                                               {"models/players/Grunt/head/x.skin", ""},
                                               {"models/players/empty/", ""},
                                               {"models/players/file.txt", ""}}),
                                     "p1.pk3")
                    .ok());
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"models/players/SARGE/upper.md3", ""}}), "p2.pk3").ok());
    std::vector<std::string> expect{"models/players/empty", "models/players/Grunt", "models/players/SARGE"};
    EXPECT_EQ(vfs.list_dirs("models/players"), expect);
    EXPECT_EQ(vfs.list_dirs(""), std::vector<std::string>{"models"});
    EXPECT_EQ(vfs.list_dirs("models/players/grunt"), std::vector<std::string>{"models/players/Grunt/head"});
}

TEST(VfsPk3, EntryNamesThatEscapeAreNeverReachable) {
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"../evil.txt", "x"}, {"C:/evil.txt", "x"}, {"ok.txt", "ok"}}), "e.pk3")
                    .ok());
    EXPECT_FALSE(vfs.exists("evil.txt"));
    EXPECT_EQ(vfs.list("", ".txt"), std::vector<std::string>{"ok.txt"});
}

TEST(VfsPk3, TraversalAndInvalidPathsAreRefusedWithClearErrors) {
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"etc/passwd", "virtual"}, {"b", "b"}}), "p.pk3").ok());
    // Leading slash dropped: the archive's own etc/passwd, never the host's.
    EXPECT_EQ(read_or_error(vfs, "/etc/passwd"), "virtual");
    auto dotdot = vfs.read("a/../../b");
    ASSERT_FALSE(dotdot.ok());
    EXPECT_EQ(dotdot.error().str(), "a/../../b: '..' components are not allowed");
    EXPECT_FALSE(vfs.read("../b").ok());
    EXPECT_FALSE(vfs.exists("../b"));
    auto drive = vfs.read("C:/b");
    ASSERT_FALSE(drive.ok());
    EXPECT_EQ(drive.error().str(), "C:/b: absolute path with a drive letter is not allowed");
    EXPECT_FALSE(vfs.read(std::string("b\0", 2)).ok());
    EXPECT_FALSE(vfs.read(std::string(300, 'b')).ok());
}

TEST(VfsPk3, EntryAboveSizeLimitIsRefusedAndAtLimitIsRead) {
    VfsLimits lim;
    lim.max_entry_bytes = 1000;
    Vfs vfs(lim);
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"models/x.md3", noise(1001)}, {"y.bin", noise(1000)}}), "evil.pk3").ok());
    auto r = vfs.read("models/X.md3");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "evil.pk3: entry 'models/x.md3': 1001 bytes exceeds the 1000-byte limit");
    auto ok = vfs.read("y.bin");
    ASSERT_TRUE(ok.ok()) << ok.error().str();
    EXPECT_EQ(ok->size(), 1000u);
}

TEST(VfsPk3, HugeDeclaredSizeIsRefusedBeforeAllocating) {
    auto z = make_zip({{"models/x.md3", noise(1000)}}, false);
    patch_uncompressed_size(z, 0xF0000000u);
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(std::move(z), "evil.pk3").ok());
    EXPECT_TRUE(vfs.exists("models/x.md3"));
    auto r = vfs.read("models/x.md3");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "evil.pk3: entry 'models/x.md3': 4026531840 bytes exceeds the 268435456-byte limit");
}

TEST(VfsPk3, StreamedZipBombOf300MegabytesIsRefusedBySize) {
    auto z = md3r::test::make_zip_of_zeros("models/x.md3", 300ull << 20);
    ASSERT_LT(z.size(), 2u << 20);  // it really is a bomb: tiny archive, huge entry
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(std::move(z), "evil.pk3").ok());
    auto r = vfs.read("models/x.md3");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "evil.pk3: entry 'models/x.md3': 314572800 bytes exceeds the 268435456-byte limit");
}

TEST(VfsPk3, HighCompressionRatioIsRefused) {
    VfsLimits lim;
    lim.max_compression_ratio = 100;
    Vfs vfs(lim);
    ASSERT_TRUE(vfs.mount_pk3_memory(make_zip({{"zeros.bin", std::string(1 << 20, '\0')}, {"n.bin", noise(5000)}}),
                                     "bomb.pk3")
                    .ok());
    auto r = vfs.read("zeros.bin");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("bomb.pk3: entry 'zeros.bin': compression ratio"), std::string::npos)
        << r.error().str();
    EXPECT_NE(r.error().str().find("exceeds the 100:1 limit"), std::string::npos) << r.error().str();
    EXPECT_TRUE(vfs.read("n.bin").ok());  // ordinary entries of the same archive still read
    // With the default limit (1000:1) the 1 MiB of zeros deflates at about 1030:1 and is refused too;
    // at a looser limit it reads back exactly.
    VfsLimits loose;
    loose.max_compression_ratio = 5000;
    Vfs vfs2(loose);
    ASSERT_TRUE(vfs2.mount_pk3_memory(make_zip({{"zeros.bin", std::string(1 << 20, '\0')}}), "ok.pk3").ok());
    auto z = vfs2.read("zeros.bin");
    ASSERT_TRUE(z.ok()) << z.error().str();
    EXPECT_EQ(text(*z), std::string(1 << 20, '\0'));
}

TEST(VfsPk3, DeclaredSizeLargerThanDataIsAnError) {
    auto z = make_zip({{"a.bin", noise(1000)}}, true);
    patch_uncompressed_size(z, 2000);
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(std::move(z), "short.pk3").ok());
    auto r = vfs.read("a.bin");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().where.file, "short.pk3");
    EXPECT_NE(r.error().message.find("entry 'a.bin'"), std::string::npos) << r.error().str();
}

TEST(VfsPk3, DeclaredSizeSmallerThanDataIsAnError) {
    auto z = make_zip({{"a.bin", noise(1000)}}, true);
    patch_uncompressed_size(z, 500);
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(std::move(z), "long.pk3").ok());
    auto r = vfs.read("a.bin");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().where.file, "long.pk3");
}

TEST(VfsPk3, CorruptedDataGivesErrorNotGarbage) {
    auto z = make_zip({{"a.bin", noise(4000)}}, false);
    // Flip bytes in the middle of the stored data: the CRC check must catch it.
    z[30 + 5 + 2000] ^= std::byte{0xff};
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(std::move(z), "crc.pk3").ok());
    auto r = vfs.read("a.bin");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().where.file, "crc.pk3");
}

TEST(VfsPk3, GarbageAndTruncatedArchivesAreRefusedAtMount) {
    auto good = make_zip({{"a.txt", noise(3000)}, {"b.txt", "b"}});
    std::vector<std::vector<std::byte>> bad;
    bad.emplace_back();                                                   // empty
    {
        std::string n = noise(5000);
        bad.emplace_back(reinterpret_cast<const std::byte*>(n.data()), reinterpret_cast<const std::byte*>(n.data()) + n.size());
    }
    bad.emplace_back(good.begin(), good.begin() + static_cast<long>(good.size() / 2));  // central directory gone
    bad.emplace_back(good.begin(), good.end() - 10);                                      // end record cut
    for (size_t i = 0; i < bad.size(); ++i) {
        Vfs vfs;
        auto m = vfs.mount_pk3_memory(bad[i], "bad.pk3");
        ASSERT_FALSE(m.ok()) << "case " << i;
        EXPECT_EQ(m.error().where.file, "bad.pk3");
        EXPECT_EQ(vfs.mount_count(), 0u);
    }
}

TEST(VfsPk3, EveryTruncationOfAnArchiveIsHandled) {
    auto good = make_zip({{"a.txt", noise(300)}, {"dir/b.txt", "bee"}});
    for (size_t len = 0; len < good.size(); ++len) {
        Vfs vfs;
        std::vector<std::byte> cut(good.begin(), good.begin() + static_cast<long>(len));
        if (!vfs.mount_pk3_memory(std::move(cut), "cut.pk3").ok()) continue;
        // If libzip accepted the prefix, reads must still either succeed exactly or fail cleanly.
        auto r = vfs.read("dir/b.txt");
        if (r.ok()) {
            EXPECT_EQ(text(*r), "bee");
        }
    }
}

TEST(VfsPk3, RandomlyCorruptedArchivesNeverCrashAndReadsMatchOrFail) {
    const std::string a = noise(2000, 7), b = std::string(3000, 'q');
    const auto good = make_zip({{"a.bin", a}, {"dir/b.txt", b}, {"dir/", ""}});
    uint32_t seed = 12345;
    auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
    int mounted = 0;
    for (int iter = 0; iter < 600; ++iter) {
        auto z = good;
        int flips = 1 + static_cast<int>(next() % 4);
        for (int k = 0; k < flips; ++k) z[next() % z.size()] = static_cast<std::byte>(next() >> 24);
        Vfs vfs;
        if (!vfs.mount_pk3_memory(std::move(z), "fuzz.pk3").ok()) continue;
        ++mounted;
        for (const auto& name : vfs.list("", "")) (void)vfs.read(name);
        for (const auto& name : vfs.list("dir", "")) (void)vfs.read(name);
        // A successful read of an intact name returns exactly the original bytes (CRC-checked).
        if (auto r = vfs.read("dir/b.txt"); r.ok()) {
            EXPECT_EQ(text(*r), b);
        }
        if (auto r = vfs.read("a.bin"); r.ok()) {
            EXPECT_EQ(text(*r), a);
        }
    }
    EXPECT_GT(mounted, 0);  // the mutations must not all be rejected at mount, or reads are untested
}
