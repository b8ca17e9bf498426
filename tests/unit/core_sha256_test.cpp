// tests/unit/core_sha256_test.cpp — SHA-256 against the FIPS 180-4 example vectors (and every
// padding length around the 55/56/64-byte block boundary).
#include <gtest/gtest.h>

#include <set>

#include "renderer/core/sha256.h"

using namespace md3r;

TEST(CoreSha256, FipsExampleVectors) {
    EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(CoreSha256, BlockBoundaryLengthsDifferAndAreStable) {
    std::set<std::string> seen;
    for (size_t n : {55u, 56u, 57u, 63u, 64u, 65u, 119u, 120u}) {
        const std::string h = sha256_hex(std::string(n, 'x'));
        EXPECT_EQ(h.size(), 64u);
        EXPECT_TRUE(seen.insert(h).second) << n;
        EXPECT_EQ(h, sha256_hex(std::string(n, 'x')));
    }
    // 64 x "a": one full block + a padding block (value from coreutils sha256sum).
    EXPECT_EQ(sha256_hex(std::string(64, 'a')), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}
