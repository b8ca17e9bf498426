// tests/unit/cli_cryptomatte_test.cpp — `md3render render` with render.cryptomatte on the duel
// scene (two characters with weapons, a glTF prop, the ground): the EXR header carries the spec's
// cryptomatte/<key>/{name,hash,conversion,manifest} attributes (read with OpenEXR directly), each
// manifest is a JSON object of name → 8-digit hex, and every id found in the channels is listed in
// its layer's manifest.
#include <gtest/gtest.h>

#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cctype>
#include <map>
#include <optional>
#include <set>

#include "renderer/core/cryptomatte.h"
#include "renderer/output/exr_writer.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {

std::string exe() { return MD3R_EXE; }
std::string scenes() { return std::string(MD3R_SOURCE_DIR) + "/scenes/"; }

// A strict parser of a flat JSON object of strings ({"a":"b", ...}); nullopt on any syntax error.
class FlatJson {
public:
    explicit FlatJson(const std::string& s) : s_(s) {}
    std::optional<std::map<std::string, std::string>> parse() {
        std::map<std::string, std::string> out;
        if (!eat('{')) return std::nullopt;
        if (eat('}')) return end() ? std::optional(out) : std::nullopt;
        do {
            auto k = str();
            if (!k || !eat(':')) return std::nullopt;
            auto v = str();
            if (!v || out.count(*k)) return std::nullopt;
            out[*k] = *v;
        } while (eat(','));
        if (!eat('}') || !end()) return std::nullopt;
        return out;
    }

private:
    void ws() { while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_; }
    bool eat(char c) {
        ws();
        if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
        return false;
    }
    bool end() { ws(); return i_ == s_.size(); }
    std::optional<std::string> str() {
        if (!eat('"')) return std::nullopt;
        std::string out;
        while (i_ < s_.size() && s_[i_] != '"') {
            char c = s_[i_++];
            if (static_cast<unsigned char>(c) < 0x20) return std::nullopt;
            if (c == '\\') {
                if (i_ >= s_.size()) return std::nullopt;
                const char e = s_[i_++];
                const std::string simple = "\"\\/bfnrt", value = "\"\\/\b\f\n\r\t";
                if (auto p = simple.find(e); p != std::string::npos) c = value[p];
                else if (e == 'u' && i_ + 4 <= s_.size()) { c = static_cast<char>(std::stoi(s_.substr(i_, 4), nullptr, 16)); i_ += 4; }
                else return std::nullopt;
            }
            out += c;
        }
        if (i_ >= s_.size()) return std::nullopt;
        ++i_;
        return out;
    }
    const std::string& s_;
    size_t i_ = 0;
};

std::map<std::string, std::string> string_attributes(const std::filesystem::path& p) {
    std::map<std::string, std::string> out;
    Imf::InputFile in(p.c_str());
    for (auto it = in.header().begin(); it != in.header().end(); ++it)
        if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) out[it.name()] = s->value();
    return out;
}

}  // namespace

TEST(CliCryptomatte, DuelFrameHasSpecMetadataAndEveryIdIsInTheManifest) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_cryptomatte");
    std::filesystem::create_directories(dir / "props");
    std::filesystem::copy_file(scenes() + "duel.toml", dir / "duel.toml");
    auto p = test::run_command(exe() + " make-prop crate " + (dir / "props" / "crate.glb").string());
    ASSERT_EQ(p.status, 0) << p.err;
    auto r = test::run_command(exe() + " render " + (dir / "duel.toml").string() +
                               " --frames 12 --res 96x54 --spp 4 --no-preview --set render.max_depth=1"
                               " --set render.cryptomatte=true --out " + (dir / "d.####.exr").string());
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    const auto file = dir / "d.0012.exr";
    const auto attrs = string_attributes(file);
    auto img = read_exr(file);
    ASSERT_TRUE(img.ok()) << img.error().str();

    const std::map<std::string, std::set<std::string>> expected_names = {
        {"CryptoObject", {"sergei", "major", "ground", "crate"}},
        {"CryptoAsset", {"models/players/sergei", "models/players/major", "models/weapons2/bfg", "ground", "crate.glb"}},
        {"CryptoMaterial", {"ground"}}};
    for (const auto& [layer, must_have] : expected_names) {
        const std::string prefix = "cryptomatte/" + crypto_layer_key(layer) + "/";
        ASSERT_EQ(attrs.count(prefix + "name"), 1u) << prefix;
        EXPECT_EQ(attrs.at(prefix + "name"), layer);
        EXPECT_EQ(attrs.at(prefix + "hash"), "MurmurHash3_32");
        EXPECT_EQ(attrs.at(prefix + "conversion"), "uint32_to_float32");
        auto manifest = FlatJson(attrs.at(prefix + "manifest")).parse();
        ASSERT_TRUE(manifest) << "not a JSON object of strings: " << attrs.at(prefix + "manifest");
        std::set<std::string> hexes;
        for (const auto& [name, hex] : *manifest) {
            EXPECT_EQ(hex, crypto_id_hex(crypto_id(name))) << name;
            EXPECT_EQ(name.find('\\'), std::string::npos) << "backslashes are written as '/': " << name;
            hexes.insert(hex);
        }
        for (const auto& name : must_have) EXPECT_EQ(manifest->count(name), 1u) << layer << ": " << name;
        // Every id with coverage in the image is a manifest entry.
        int found = 0;
        for (const char* q : {"00", "01", "02"})
            for (const auto& [id_c, cov_c] : {std::pair{".R", ".G"}, std::pair{".B", ".A"}}) {
                const OutputChannel* ids = img->find(layer + q + id_c);
                const OutputChannel* cov = img->find(layer + q + cov_c);
                ASSERT_TRUE(ids && cov) << layer << q;
                EXPECT_FALSE(ids->half);
                for (size_t i = 0; i < ids->data.size(); ++i) {
                    if (!(cov->data[i] > 0.0f)) continue;
                    ++found;
                    EXPECT_EQ(hexes.count(crypto_id_hex(ids->data[i])), 1u) << layer << " id " << crypto_id_hex(ids->data[i]);
                }
            }
        EXPECT_GT(found, 96 * 54 / 4) << layer;
    }
}

TEST(CliCryptomatte, OffByDefault) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_cryptomatte_off");
    auto r = test::run_command(exe() + " render " + scenes() + "turntable.toml --frames 1 --res 24x16 --spp 1 --no-preview"
                               " --set render.max_depth=1 --out " + (dir / "t.####.exr").string());
    ASSERT_EQ(r.status, 0) << r.err;
    auto img = read_exr(dir / "t.0001.exr");
    ASSERT_TRUE(img.ok());
    for (const auto& c : img->channels) EXPECT_NE(c.name.rfind("Crypto", 0), 0u) << c.name;
    for (const auto& [name, value] : img->attributes) EXPECT_NE(name.rfind("cryptomatte/", 0), 0u) << name;
}
