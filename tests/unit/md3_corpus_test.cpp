// Real-data tests: every player MD3 in the installed pak2-players.pk3 and pak2-players-mature.pk3
// (read directly with libzip; the VFS module is developed separately) loads without error, has the
// counts of docs/md3-format.md §corpus, and triggers exactly the documented normal fix-ups (§quirks).
#include <gtest/gtest.h>
#include <zip.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "loaders/md3/md3_reader.h"
#include "loaders/md3/tag_lerp.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {

struct Loaded {
    Md3Model model;
    Diagnostics diag;
};

// All models/players/**.md3 of the two player paks, path -> bytes (mature pak read last).
const std::map<std::string, std::vector<std::byte>>& player_md3_files() {
    static const std::map<std::string, std::vector<std::byte>> files = [] {
        std::map<std::string, std::vector<std::byte>> out;
        for (const char* pak : {"pak2-players.pk3", "pak2-players-mature.pk3"}) {
            const std::string path = (test::baseoa_path() / pak).string();
            int err = 0;
            zip_t* z = zip_open(path.c_str(), ZIP_RDONLY, &err);
            if (!z) continue;
            const zip_int64_t n = zip_get_num_entries(z, 0);
            for (zip_int64_t i = 0; i < n; ++i) {
                const char* name = zip_get_name(z, static_cast<zip_uint64_t>(i), 0);
                if (!name) continue;
                const std::string s = name;
                if (s.rfind("models/players/", 0) != 0 || s.size() < 4 || s.substr(s.size() - 4) != ".md3") continue;
                zip_stat_t st;
                if (zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE)) continue;
                std::vector<std::byte> bytes(st.size);
                zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
                if (!f) continue;
                const zip_int64_t got = zip_fread(f, bytes.data(), st.size);
                zip_fclose(f);
                if (got == static_cast<zip_int64_t>(st.size)) out[s] = std::move(bytes);
            }
            zip_close(z);
        }
        return out;
    }();
    return files;
}

const std::map<std::string, Loaded>& loaded_models() {
    static const std::map<std::string, Loaded> all = [] {
        std::map<std::string, Loaded> out;
        for (const auto& [path, bytes] : player_md3_files()) {
            Loaded l;
            auto r = read_md3(bytes, path, Md3Options{}, l.diag);
            if (r.ok()) l.model = std::move(r).value();
            else l.model.file_name = "ERROR: " + r.error().str();
            out.emplace(path, std::move(l));
        }
        return out;
    }();
    return all;
}

const Loaded& get(const std::string& character, const std::string& part) {
    static const Loaded empty;
    const auto& all = loaded_models();
    auto it = all.find("models/players/" + character + "/" + part + ".md3");
    return it == all.end() ? empty : it->second;
}

struct Counts {
    int frames, surfaces, verts, tris;
};

}  // namespace

TEST(Md3Corpus, EveryPlayerMd3LoadsWithoutError) {
    MD3R_REQUIRE_BASEOA();
    ASSERT_EQ(player_md3_files().size(), 82u);  // 17 characters, LOD0 + LOD files
    for (const auto& [path, l] : loaded_models()) {
        EXPECT_EQ(l.model.file_name, path) << l.model.file_name;
        EXPECT_GE(l.model.num_frames, 1) << path;
    }
}

TEST(Md3Corpus, Lod0CountsMatchTheFormatNotes) {
    MD3R_REQUIRE_BASEOA();
    // docs/md3-format.md §corpus: frames / surfaces / verts / tris of lower, upper, head.
    const std::map<std::string, std::array<Counts, 3>> table = {
        {"angelyss", {{{287, 4, 1904, 2566}, {278, 0, 0, 0}, {1, 3, 382, 518}}}},
        {"arachna", {{{263, 1, 876, 1326}, {171, 4, 1168, 1694}, {1, 3, 314, 486}}}},
        {"assassin", {{{190, 1, 332, 502}, {190, 1, 642, 918}, {190, 1, 230, 410}}}},
        {"ayumi", {{{301, 4, 774, 944}, {168, 1, 569, 798}, {1, 3, 366, 582}}}},
        {"beret", {{{172, 2, 635, 758}, {172, 2, 559, 730}, {240, 2, 221, 308}}}},
        {"gargoyle", {{{215, 1, 589, 926}, {180, 3, 1060, 1538}, {1, 1, 411, 660}}}},
        {"kyonshi", {{{210, 3, 390, 532}, {182, 3, 785, 1118}, {1, 4, 602, 880}}}},
        {"liz", {{{200, 1, 467, 698}, {200, 1, 529, 768}, {200, 1, 246, 424}}}},
        {"major", {{{213, 1, 370, 398}, {174, 1, 466, 540}, {1, 1, 139, 190}}}},
        {"merman", {{{194, 2, 279, 462}, {194, 3, 924, 1234}, {194, 2, 249, 372}}}},
        {"penguin", {{{200, 1, 377, 554}, {200, 1, 432, 652}, {200, 1, 294, 558}}}},
        {"sergei", {{{218, 1, 533, 794}, {218, 1, 954, 1220}, {218, 2, 590, 538}}}},
        {"skelebot", {{{175, 1, 644, 804}, {175, 2, 1213, 1118}, {1, 1, 283, 300}}}},
        {"smarine", {{{205, 1, 551, 684}, {205, 1, 985, 1211}, {205, 1, 580, 658}}}},
        {"sorceress", {{{325, 1, 363, 598}, {182, 2, 850, 1126}, {182, 1, 350, 550}}}},
        {"tony", {{{261, 2, 250, 386}, {191, 2, 362, 506}, {1, 1, 217, 298}}}},
    };
    const char* parts[3] = {"lower", "upper", "head"};
    for (const auto& [ch, counts] : table)
        for (int p = 0; p < 3; ++p) {
            SCOPED_TRACE(ch + "/" + parts[p]);
            const Md3Model& m = get(ch, parts[p]).model;
            int verts = 0, tris = 0;
            for (const auto& s : m.surfaces) {
                verts += s.num_verts;
                tris += static_cast<int>(s.triangles.size());
            }
            EXPECT_EQ(m.num_frames, counts[static_cast<size_t>(p)].frames);
            EXPECT_EQ(static_cast<int>(m.surfaces.size()), counts[static_cast<size_t>(p)].surfaces);
            EXPECT_EQ(verts, counts[static_cast<size_t>(p)].verts);
            EXPECT_EQ(tris, counts[static_cast<size_t>(p)].tris);
        }
}

TEST(Md3Corpus, TonyHasZeroVertexSurfacesAndAngelyssUpperHasNone) {
    MD3R_REQUIRE_BASEOA();
    const Md3Surface* belt = get("tony", "lower").model.find_surface("l_belt");
    const Md3Surface* vest = get("tony", "upper").model.find_surface("u_vest");
    ASSERT_NE(belt, nullptr);
    ASSERT_NE(vest, nullptr);
    EXPECT_EQ(belt->num_verts, 0);
    EXPECT_TRUE(vest->triangles.empty());
    EXPECT_EQ(vest->shaders.size(), 1u);
    const Md3Model& au = get("angelyss", "upper").model;
    EXPECT_TRUE(au.surfaces.empty());
    EXPECT_TRUE(au.has_tag("tag_head"));
    EXPECT_TRUE(au.has_tag("tag_weapon"));
}

TEST(Md3Corpus, RotatedNormalFixFiresOnAssassinBeretSkelebotOnly) {
    MD3R_REQUIRE_BASEOA();
    for (const char* ch : {"assassin", "beret", "skelebot"})
        for (const char* part : {"lower", "upper", "head"}) {
            const Loaded& l = get(ch, part);
            ASSERT_FALSE(l.model.surfaces.empty()) << ch << "/" << part;
            for (const auto& s : l.model.surfaces) {
                EXPECT_EQ(s.normal_report.rotation_deg, 90) << ch << "/" << part << " " << s.name;
                EXPECT_LT(s.normal_report.fit_error_deg[1], s.normal_report.fit_error_deg[0] - 30.0f);
            }
            EXPECT_TRUE(l.diag.contains("normals rotated 90 deg about Z - corrected"));
        }
    for (const char* ch : {"sergei", "liz"})
        for (const char* part : {"lower", "upper", "head"}) {
            const Loaded& l = get(ch, part);
            for (const auto& s : l.model.surfaces) {
                EXPECT_EQ(s.normal_report.rotation_deg, 0) << ch << "/" << part << " " << s.name;
                EXPECT_FALSE(s.normal_report.recomputed) << ch << "/" << part << " " << s.name;
            }
            EXPECT_FALSE(l.diag.contains("normals rotated")) << ch << "/" << part;
        }
}

TEST(Md3Corpus, AngelyssHeadClothesAndHairAreRotatedInEveryLod) {
    MD3R_REQUIRE_BASEOA();
    for (const char* part : {"head", "head_1", "head_2"}) {
        const Md3Model& m = get("angelyss", part).model;
        for (const auto& s : m.surfaces) {
            const bool expect = s.name == "h_clothes" || s.name == "h_hair";
            EXPECT_EQ(s.normal_report.rotation_deg, expect ? 90 : 0) << part << " " << s.name;
        }
    }
}

TEST(Md3Corpus, SorceressRingsNormalsAreRecomputedAndNothingElseIs) {
    MD3R_REQUIRE_BASEOA();
    std::set<std::string> recomputed;
    for (const auto& [path, l] : loaded_models())
        for (const auto& s : l.model.surfaces)
            if (s.normal_report.recomputed) recomputed.insert(path + ":" + s.name);
    EXPECT_EQ(recomputed, (std::set<std::string>{"models/players/sorceress/upper.md3:u_rings"}));
}

TEST(Md3Corpus, MinusZExporterCodesMatchDocumentedCounts) {
    MD3R_REQUIRE_BASEOA();
    const std::map<std::string, int> expected = {
        {"smarine/lower", 1729}, {"skelebot/upper", 1504}, {"smarine/upper", 192}, {"sergei/lower", 99}, {"skelebot/lower", 9}};
    std::map<std::string, int> found;
    for (const auto& [path, l] : loaded_models()) {
        int n = 0;
        for (const auto& s : l.model.surfaces) n += s.normal_report.minus_z_fixed;
        if (n == 0) continue;
        std::string key = path.substr(std::string("models/players/").size());
        found[key.substr(0, key.size() - 4)] = n;
    }
    EXPECT_EQ(found, expected);
}

TEST(Md3Corpus, ScaledTagsAreReportedAndNormalisedAtEvaluation) {
    MD3R_REQUIRE_BASEOA();
    int files = 0;
    for (const auto& [path, l] : loaded_models()) files += l.diag.contains("axis scaled");
    EXPECT_EQ(files, 36);  // docs/md3-format.md §quirk.scaled-tags: 36 player files
    const Md3Model& m = get("sergei", "upper").model;
    const Md3Tag* a = m.find_tag(10, "tag_weapon");
    const Md3Tag* b = m.find_tag(11, "tag_weapon");
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    EXPECT_NEAR(glm::length(a->axis[0]), 30.19f, 0.05f);
    const Orientation o = normalized_tag_lerp(*a, *b, 0.5f);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(glm::length(o.axis[i]), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::cross(o.axis[0], o.axis[1]), o.axis[2]), 1.0f, 1e-4f);
}
