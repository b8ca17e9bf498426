// Keeps docs/scene-format.md and the parser's key list (scene_key_specs) in step: every key the
// parser accepts is documented with the same default, and every documented key is accepted.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "loaders/scene/scene_parser.h"

using namespace md3r;

namespace {

struct DocRow {
    std::string type, default_value;
};

// Rows "| `render.spp` | int | 64 | meaning |" of the document.
std::map<std::string, DocRow> doc_rows() {
    std::ifstream f(std::string(MD3R_SOURCE_DIR) + "/docs/scene-format.md");
    EXPECT_TRUE(f.good()) << "docs/scene-format.md missing";
    std::map<std::string, DocRow> rows;
    const std::regex row(R"(^\| `([a-z0-9_.]+)` \| ([^|]*) \| ([^|]*) \|)");
    std::string line;
    while (std::getline(f, line)) {
        std::smatch m;
        if (!std::regex_search(line, m, row)) continue;
        EXPECT_EQ(rows.count(m[1]), 0u) << "documented twice: " << m[1];
        rows[m[1]] = {m[2], m[3]};
    }
    return rows;
}

}  // namespace

TEST(SceneDocs, EveryAcceptedKeyIsDocumentedWithItsDefault) {
    const auto rows = doc_rows();
    ASSERT_FALSE(rows.empty());
    for (const auto& spec : scene_key_specs()) {
        auto it = rows.find(spec.key);
        if (it == rows.end()) {
            ADD_FAILURE() << "`" << spec.key << "` is accepted by the parser but not documented in docs/scene-format.md";
            continue;
        }
        EXPECT_EQ(it->second.default_value, spec.default_value) << "default of " << spec.key;
        EXPECT_EQ(it->second.type, spec.type) << "type of " << spec.key;
    }
}

TEST(SceneDocs, EveryDocumentedKeyIsAcceptedByTheParser) {
    std::set<std::string> accepted;
    for (const auto& spec : scene_key_specs()) accepted.insert(spec.key);
    for (const auto& [key, row] : doc_rows())
        EXPECT_TRUE(accepted.count(key)) << "`" << key << "` is documented but the parser does not accept it";
}

// Each listed key is really read by the parser where the document puts it: written with a
// wrong-typed value it gives a type/range error (or none for booleans), never "unknown key" or
// "not used". (Light keys depend on the light type and are covered by scene_valid_test.)
TEST(SceneDocs, EveryListedKeyIsReadInItsSection) {
    const std::set<std::string> arrays = {"character", "light", "prop", "material", "camera.key", "character.track"};
    for (const auto& spec : scene_key_specs()) {
        const std::string section = spec.key.substr(0, spec.key.rfind('.'));
        const std::string leaf = spec.key.substr(spec.key.rfind('.') + 1);
        if (section == "light") continue;
        std::string text;
        if (section == "character.track") text += "[[character]]\n";
        text += arrays.count(section) ? "[[" + section + "]]\n" : "[" + section + "]\n";
        text += leaf + " = true\n";
        std::vector<Error> all;
        (void)parse_scene(text, "k.toml", "/x", &all);
        for (const auto& e : all) {
            EXPECT_EQ(e.message.find("unknown key '" + leaf + "'"), std::string::npos) << spec.key << ": " << e.str();
            EXPECT_EQ(e.message.find("key '" + leaf + "' in"), std::string::npos) << spec.key << ": " << e.str();
        }
    }
}
