// Tests for loaders/q3/skin: the engine's CommaParse quirks, the line-by-line cross-check
// warnings, case-insensitive lookup, and the skin file candidate order.
#include <gtest/gtest.h>

#include <string>

#include "loaders/q3/skin.h"

using namespace md3r;

namespace {
Expected<Skin> parse(const std::string& text, Diagnostics& d) { return parse_skin(text, "upper_test.skin", d); }
}  // namespace

TEST(Skin, ParsesEntriesAndSkipsTagLines) {
    Diagnostics d;
    auto s = parse("u_torso,models/players/x/body.tga\r\nu_head,models/players/x/head.tga\r\n\r\ntag_head,\r\ntag_weapon", d);
    ASSERT_TRUE(s) << s.error().str();
    ASSERT_EQ(s->entries.size(), 2u);
    EXPECT_EQ(s->entries[0].surface, "u_torso");
    EXPECT_EQ(s->entries[0].shader, "models/players/x/body.tga");
    EXPECT_EQ(s->entries[0].line, 1);
    EXPECT_EQ(s->entries[1].line, 2);
    ASSERT_EQ(s->tags.size(), 2u);
    EXPECT_EQ(s->tags[0], "tag_head");
    EXPECT_EQ(s->tags[1], "tag_weapon");
    EXPECT_EQ(d.warning_count(), 0u);
}

TEST(Skin, EmptyValueSwallowsNextLinesTokenLikeBeret) {
    // beret/upper_cooldude.skin style: "u_vest," has no value.
    std::string text =
        "u_torso,models/players/beret/cooldude.tga\r\n"
        "u_vest,\r\n"
        "tag_head,\r\n"
        "tag_weapon,\r\n"
        "tag_torso";
    Diagnostics d;
    auto s = parse(text, d);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->entries.size(), 4u);
    EXPECT_EQ(s->entries[1].surface, "u_vest");
    EXPECT_EQ(s->entries[1].shader, "tag_head");  // swallowed: the surface becomes invisible
    // The comma left behind after "tag_head" starts a token of its own: junk entries.
    EXPECT_EQ(s->entries[2].surface, ",");
    EXPECT_EQ(s->entries[2].shader, "tag_weapon");
    EXPECT_EQ(s->entries[3].surface, ",");
    EXPECT_EQ(s->entries[3].shader, "tag_torso");
    EXPECT_TRUE(s->tags.empty());
    EXPECT_TRUE(d.contains("line 2: empty value swallows next token 'tag_head'"));
    EXPECT_TRUE(d.contains("line 3: junk entry ','"));
    EXPECT_TRUE(d.contains("line 4: junk entry ','"));
}

TEST(Skin, EmptyValueAtEndOfTextIsAnEmptyShader) {
    Diagnostics d;
    auto s = parse("u_torso,a.tga\nu_vest,", d);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->entries.size(), 2u);
    EXPECT_EQ(s->entries[1].shader, "");
    EXPECT_EQ(d.warning_count(), 0u);
}

TEST(Skin, TokenStartingAtACommaSwallowsIt) {
    Diagnostics d;
    auto s = parse("a,b.tga\n,x,y.tga\n", d);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->entries.size(), 2u);
    EXPECT_EQ(s->entries[1].surface, ",x");
    EXPECT_EQ(s->entries[1].shader, "y.tga");
    // A space before the comma: the comma is not skipped, so the value token is ",b.tga".
    Diagnostics d2;
    auto t = parse("a ,b.tga\n", d2);
    ASSERT_TRUE(t);
    ASSERT_EQ(t->entries.size(), 1u);
    EXPECT_EQ(t->entries[0].shader, ",b.tga");
    EXPECT_TRUE(d2.contains("engine reads 'a' -> ',b.tga', the line says 'b.tga'"));
    // A space after the comma is just whitespace.
    Diagnostics d3;
    auto u = parse("a, b.tga\n", d3);
    ASSERT_TRUE(u);
    EXPECT_EQ(u->entries[0].shader, "b.tga");
    EXPECT_EQ(d3.warning_count(), 0u);
}

TEST(Skin, TagTokenConsumesOnlyItselfSoAValueBecomesASurface) {
    Diagnostics d;
    auto s = parse("tag_head,foo\nu_x,bar.tga\n", d);
    ASSERT_TRUE(s);
    ASSERT_GE(s->entries.size(), 1u);
    EXPECT_EQ(s->entries[0].surface, "foo");
    EXPECT_EQ(s->entries[0].shader, "u_x");
    EXPECT_TRUE(d.contains("tag_ token with a value after its comma"));
}

TEST(Skin, TagSubstringTestIsCaseSensitiveAndAnywhere) {
    Diagnostics d;
    auto s = parse("my_tag_x\nTAG_HEAD,bar.tga\n", d);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->entries.size(), 1u);
    EXPECT_EQ(s->entries[0].surface, "tag_head");  // uppercase is not a tag; the name is lowercased
    EXPECT_EQ(s->entries[0].shader, "bar.tga");
    ASSERT_EQ(s->tags.size(), 1u);
    EXPECT_EQ(s->tags[0], "my_tag_x");
}

TEST(Skin, FindIsCaseInsensitiveAndFirstMatchWins) {
    Diagnostics d;
    auto s = parse("U_Torso,First.tga\nu_torso,second.tga\n", d);
    ASSERT_TRUE(s);
    const SkinEntry* e = s->find("U_TORSO");
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->shader, "First.tga");  // shader names keep their case
    EXPECT_EQ(s->find("u_legs"), nullptr);
}

TEST(Skin, CommentsAndQuotedTokens) {
    Diagnostics d;
    auto s = parse("// header\n/* block,\n comment */\"u a\",\"x y.tga\"\nu_b,b.tga // trailing\n", d);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->entries.size(), 2u);
    EXPECT_EQ(s->entries[0].surface, "u a");
    EXPECT_EQ(s->entries[0].shader, "x y.tga");
    EXPECT_EQ(s->entries[1].shader, "b.tga");
}

TEST(Skin, NoEntriesIsAnError) {
    Diagnostics d;
    EXPECT_FALSE(parse("", d));
    EXPECT_FALSE(parse("tag_head,\r\ntag_weapon,\r\n", d));
    auto r = parse("// only a comment\n", d);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("no surface entries"), std::string::npos);
}

TEST(Skin, MoreThan256EntriesWarnsAndKeepsTheFirst256) {
    std::string text;
    for (int i = 0; i < 300; ++i) {
        text += 's';
        text += std::to_string(i);
        text += ",x.tga\n";
    }
    Diagnostics d;
    auto s = parse(text, d);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->entries.size(), 256u);
    EXPECT_EQ(s->entries.back().surface, "s255");
    EXPECT_TRUE(d.contains("300 entries"));
}

TEST(Skin, CheckAgainstModelSurfacesReportsBothDirections) {
    Diagnostics d;
    auto s = parse("u_torso,a.tga\nu_extra,b.tga\n", d);
    ASSERT_TRUE(s);
    check_skin_surfaces(*s, {"u_torso", "u_arm"}, d);
    EXPECT_EQ(d.warning_count(), 1u);
    EXPECT_TRUE(d.contains("surface u_arm has no skin entry (engine draws default grey)"));
    EXPECT_TRUE(d.contains("skin surface 'u_extra' is not in the model"));
}

TEST(SkinCandidates, NonTeamOrderForDefaultAndNamedSkins) {
    std::vector<std::string> want = {
        "models/players/sergei/lower_default_default.skin",
        "models/players/sergei/lower_default.skin",
        "models/players/characters/sergei/lower_default_default.skin",
        "models/players/characters/sergei/lower_default.skin",
    };
    EXPECT_EQ(skin_candidates("sergei", "lower", "default", "default"), want);
    std::vector<std::string> named = {
        "models/players/sergei/upper_red_default.skin",
        "models/players/sergei/upper_red.skin",
        "models/players/characters/sergei/upper_red_default.skin",
        "models/players/characters/sergei/upper_red.skin",
    };
    EXPECT_EQ(skin_candidates("sergei", "upper", "red", "default"), named);
}

TEST(SkinCandidates, TeamOrderForRedAndBlue) {
    std::vector<std::string> red = {
        "models/players/major/lower_default_red.skin",
        "models/players/major/lower_red.skin",
        "models/players/characters/major/lower_default_red.skin",
        "models/players/characters/major/lower_red.skin",
    };
    EXPECT_EQ(skin_candidates("major", "lower", "default", "red"), red);
    auto blue = skin_candidates("major", "upper", "sly", "blue");
    ASSERT_EQ(blue.size(), 4u);
    EXPECT_EQ(blue[0], "models/players/major/upper_sly_blue.skin");
    EXPECT_EQ(blue[1], "models/players/major/upper_blue.skin");
}

TEST(SkinCandidates, HeadSkinsTrySubFolderFirstThenHeadsFolder) {
    std::vector<std::string> ffa = {
        "models/players/angelyss/rai/head_default.skin",
        "models/players/angelyss/head_rai.skin",
        "models/players/heads/angelyss/rai/head_default.skin",
        "models/players/heads/angelyss/head_rai.skin",
    };
    EXPECT_EQ(skin_candidates("angelyss", "head", "rai", "default"), ffa);
    std::vector<std::string> red = {
        "models/players/angelyss/rai/head_red.skin",
        "models/players/angelyss/head_red.skin",
        "models/players/heads/angelyss/rai/head_red.skin",
        "models/players/heads/angelyss/head_red.skin",
    };
    EXPECT_EQ(skin_candidates("angelyss", "head", "rai", "red"), red);
    // "*name" heads live only in models/players/heads/.
    std::vector<std::string> star = {
        "models/players/heads/xian/default/head_default.skin",
        "models/players/heads/xian/head_default.skin",
    };
    EXPECT_EQ(skin_candidates("*xian", "head", "default", "default"), star);
}

TEST(SkinCandidates, TeamNameFolderIsTriedBeforeThePlainPatterns) {
    auto c = skin_candidates("james", "lower", "lily", "red", "stroggs/");
    ASSERT_EQ(c.size(), 8u);
    EXPECT_EQ(c[0], "models/players/james/stroggs/lower_lily_red.skin");
    EXPECT_EQ(c[1], "models/players/james/stroggs/lower_red.skin");
    EXPECT_EQ(c[2], "models/players/james/lower_lily_red.skin");
    EXPECT_EQ(c[3], "models/players/james/lower_red.skin");
    EXPECT_EQ(c[4], "models/players/characters/james/stroggs/lower_lily_red.skin");
}
