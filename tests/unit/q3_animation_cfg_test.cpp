// Tests for loaders/q3/animation_cfg: the CG_ParseAnimationFile grammar, timing, skip rule,
// derived records, error lines, and the frame-range check.
#include <gtest/gtest.h>

#include <string>

#include "loaders/q3/animation_cfg.h"

using namespace md3r;

namespace {

// n records "first num loop fps" with first = 10*i, one record per line, CRLF line ends.
std::string records(int n, const char* eol = "\r\n", int fps = 20) {
    std::string s;
    for (int i = 0; i < n; ++i)
        s += std::to_string(10 * i) + "\t10\t" + std::to_string(i % 2 ? 10 : 0) + "\t" + std::to_string(fps) + eol;
    return s;
}

Expected<AnimationSet> parse(const std::string& text, Diagnostics& d, AnimationCfgOptions o = {}) {
    return parse_animation_cfg(text, "animation.cfg", d, o);
}

}  // namespace

TEST(AnimationNames, EnumOrderMatchesEngine) {
    EXPECT_EQ(static_cast<int>(AnimId::LEGS_TURN), 24);
    EXPECT_EQ(static_cast<int>(AnimId::TORSO_GETFLAG), 25);
    EXPECT_EQ(static_cast<int>(AnimId::TORSO_NEGATIVE), 30);
    EXPECT_EQ(static_cast<int>(AnimId::LEGS_BACKCR), 31);
    EXPECT_EQ(static_cast<int>(AnimId::FLAG_STAND2RUN), 35);
    EXPECT_EQ(kAnimCount, 36);
    EXPECT_EQ(anim_name(AnimId::LEGS_WALKCR), "LEGS_WALKCR");
    EXPECT_EQ(anim_name(AnimId::FLAG_RUN), "FLAG_RUN");
    for (int i = 0; i < kAnimCount; ++i) {
        auto id = anim_from_name(anim_name(static_cast<AnimId>(i)));
        ASSERT_TRUE(id);
        EXPECT_EQ(static_cast<int>(*id), i);
    }
}

TEST(AnimationNames, LookupIsCaseInsensitiveAndSuggestsClosest) {
    EXPECT_EQ(anim_from_name("legs_run"), AnimId::LEGS_RUN);
    EXPECT_EQ(anim_from_name("Torso_Stand2"), AnimId::TORSO_STAND2);
    EXPECT_FALSE(anim_from_name("LEGS_RUNN"));
    EXPECT_EQ(suggest_anim_name("LEGS_RUNN"), "LEGS_RUN");
    EXPECT_EQ(suggest_anim_name("torso_atack2"), "TORSO_ATTACK2");
    EXPECT_EQ(suggest_anim_name("LEGS_IDLCR"), "LEGS_IDLECR");
}

TEST(AnimationCfg, HeaderKeywordsAreCaseInsensitive) {
    Diagnostics d;
    auto r = parse("SEX f\r\nFootSteps BOOT\r\nheadOffset 1.5 0 -2\r\nFIXEDLEGS\r\nfixedTorso\r\n" + records(25), d);
    ASSERT_TRUE(r) << r.error().str();
    EXPECT_EQ(r->sex, Sex::Female);
    EXPECT_EQ(r->footsteps, "boot");
    EXPECT_FLOAT_EQ(r->head_offset.x, 1.5f);
    EXPECT_FLOAT_EQ(r->head_offset.z, -2.0f);
    EXPECT_TRUE(r->fixed_legs);
    EXPECT_TRUE(r->fixed_torso);
    EXPECT_EQ(d.warning_count(), 0u);
}

TEST(AnimationCfg, DefaultsWithoutHeaderAndSexLetters) {
    Diagnostics d;
    auto r = parse(records(25), d);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->sex, Sex::Male);
    EXPECT_EQ(r->footsteps, "normal");
    EXPECT_FALSE(r->fixed_legs);
    auto n = parse("sex neuter\n" + records(25), d);
    ASSERT_TRUE(n);
    EXPECT_EQ(n->sex, Sex::Neuter);
    auto m = parse("sex xyz\n" + records(25), d);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->sex, Sex::Male);
}

TEST(AnimationCfg, BadFootstepsWarnsAndKeepsNormal) {
    Diagnostics d;
    auto r = parse("footsteps squishy\n" + records(25), d);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->footsteps, "normal");
    EXPECT_TRUE(d.contains("Bad footsteps parm 'squishy'"));
}

TEST(AnimationCfg, CommentsQuotesTabsAndLineEndingsAreSeparators) {
    std::string text = "// header comment sex f\r\n/* block\r\n comment fixedlegs */ sex m\r\n";
    text += "\"0\" 10 0 20 // trailing comment 99 99\r\n";
    text += records(25).substr(records(1).size());  // records 1..24
    Diagnostics d;
    auto r = parse(text, d);
    ASSERT_TRUE(r) << r.error().str();
    EXPECT_EQ(r->sex, Sex::Male);
    EXPECT_FALSE(r->fixed_legs);
    EXPECT_EQ(r->records_read, 25);
    EXPECT_EQ(r->anims[1].first_frame, 10);
    // LF-only and CR-only separators parse identically.
    Diagnostics d2;
    auto lf = parse(records(25, "\n"), d2);
    auto cr = parse(records(25, "\r"), d2);
    ASSERT_TRUE(lf && cr);
    EXPECT_EQ(lf->anims[24].first_frame, cr->anims[24].first_frame);
    EXPECT_EQ(lf->anims[24].first_frame, 240 - 70);  // legs skip 130 - 60
}

TEST(AnimationCfg, NegativeFrameCountMeansReversed) {
    std::string text = "0 -7 0 15\n" + records(25).substr(records(1).size());
    Diagnostics d;
    auto r = parse(text, d);
    ASSERT_TRUE(r) << r.error().str();
    EXPECT_EQ(r->anims[0].num_frames, 7);
    EXPECT_TRUE(r->anims[0].reversed);
    EXPECT_FALSE(r->anims[1].reversed);
}

TEST(AnimationCfg, FpsZeroBecomesOneWithWarning) {
    std::string text = "0 10 0 0\n" + records(25).substr(records(1).size());
    Diagnostics d;
    auto r = parse(text, d);
    ASSERT_TRUE(r);
    EXPECT_FLOAT_EQ(r->anims[0].fps, 1.0f);
    EXPECT_EQ(r->anims[0].frame_lerp_ms, 1000);
    EXPECT_EQ(r->anims[0].initial_lerp_ms, 1000);
    EXPECT_TRUE(d.contains("fps 0"));
}

TEST(AnimationCfg, FrameLerpIsTruncatedToWholeMilliseconds) {
    Diagnostics d;
    auto r = parse(records(25, "\n", 15), d);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->anims[3].frame_lerp_ms, 66);  // 1000/15 = 66.67 -> 66
    EXPECT_DOUBLE_EQ(r->anims[3].frame_duration_ms, 66.0);
    AnimationCfgOptions exact;
    exact.truncate_ms = false;
    auto e = parse(records(25, "\n", 15), d, exact);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->anims[3].frame_lerp_ms, 66);
    EXPECT_NEAR(e->anims[3].frame_duration_ms, 1000.0 / 15.0, 1e-9);
    // A non-integer fps is read with atof.
    std::string text = "0 10 0 12.5\n" + records(25).substr(records(1).size());
    auto f = parse(text, d);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->anims[0].frame_lerp_ms, 80);
}

TEST(AnimationCfg, LegsSkipAppliesToRecords13To24Only) {
    // TORSO_GESTURE (6) first = 60 and LEGS_WALKCR (13) first = 130: skip = 70.
    std::string text;
    for (int i = 0; i < 31; ++i) text += std::to_string(10 * i) + " 5 0 20\n";
    Diagnostics d;
    auto r = parse(text, d);
    ASSERT_TRUE(r) << r.error().str();
    EXPECT_EQ(r->legs_skip, 70);
    EXPECT_EQ(r->anims[12].first_frame, 120);                                    // TORSO_STAND2 untouched
    EXPECT_EQ(r->anims[13].first_frame, 60);                                     // 130 - 70
    EXPECT_EQ(r->anims[24].first_frame, 170);                                    // 240 - 70
    EXPECT_EQ(r->anims[25].first_frame, 250);                                    // TA records untouched
    EXPECT_EQ(r->anims[0].first_frame, 0);
    EXPECT_EQ(r->records_read, 31);
    EXPECT_TRUE(d.contains("legs skip 70"));
}

TEST(AnimationCfg, NegativeFirstFrameAfterSkipIsError) {
    // Gesture at 200, LEGS_WALKCR at 130 -> skip -70; LEGS_WALK "10" becomes 80, fine; but make
    // LEGS_RUN's first 0 and a positive skip of 130 so it becomes -130.
    std::string text;
    for (int i = 0; i < 25; ++i) {
        int first = i == 6 ? 0 : i == 13 ? 130 : i == 15 ? 0 : 200;
        text += std::to_string(first) + " 5 0 20\n";
    }
    Diagnostics d;
    auto r = parse(text, d);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().str().find("animation.cfg:16:"), std::string::npos) << r.error().str();
    EXPECT_NE(r.error().str().find("LEGS_RUN"), std::string::npos);
}

TEST(AnimationCfg, TwentyFiveRecordsCopyTeamArenaRecordsFromGesture) {
    Diagnostics d;
    auto r = parse(records(25), d);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->records_read, 25);
    const Animation& g = (*r)[AnimId::TORSO_GESTURE];
    for (int i = 25; i <= 30; ++i) {
        const Animation& a = r->anims[static_cast<size_t>(i)];
        EXPECT_EQ(a.first_frame, g.first_frame);
        EXPECT_EQ(a.num_frames, g.num_frames);
        EXPECT_EQ(a.loop_frames, g.loop_frames);
        EXPECT_EQ(a.frame_lerp_ms, g.frame_lerp_ms);
        EXPECT_FALSE(a.reversed);
    }
    EXPECT_TRUE(d.contains("6 TA animations copied from TORSO_GESTURE"));

    Diagnostics d31;
    auto full = parse(records(31), d31);
    ASSERT_TRUE(full);
    EXPECT_EQ(full->records_read, 31);
    EXPECT_EQ((*full)[AnimId::TORSO_NEGATIVE].first_frame, 300);
    EXPECT_FALSE(d31.contains("copied"));
    // Tokens after the 31st record are ignored silently.
    auto extra = parse(records(31) + "1 2 3 4 5\n", d31);
    ASSERT_TRUE(extra);
}

TEST(AnimationCfg, FewerThan25RecordsIsErrorWithLine) {
    Diagnostics d;
    auto r = parse(records(24, "\n"), d);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("got 24 records"), std::string::npos) << r.error().str();
    EXPECT_NE(r.error().message.find("LEGS_TURN missing"), std::string::npos);
    EXPECT_EQ(r.error().where.line, 25);
}

TEST(AnimationCfg, RecordCutOffMidwayIsErrorWithLine) {
    Diagnostics d;
    auto r = parse(records(20, "\n") + "200 10", d);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("record 20"), std::string::npos) << r.error().str();
    EXPECT_NE(r.error().message.find("line 21"), std::string::npos);
    EXPECT_NE(r.error().message.find("loopFrames missing"), std::string::npos);
    EXPECT_EQ(r.error().where.line, 21);
    // A record cut in a TA record (25..30) is also fatal.
    auto ta = parse(records(26, "\n") + "7 8 9", d);
    ASSERT_FALSE(ta);
    EXPECT_NE(ta.error().message.find("TORSO_GUARDBASE"), std::string::npos);
}

TEST(AnimationCfg, FileOf19999BytesIsRejected) {
    std::string base = records(25, "\n");
    std::string ok = base + "//" + std::string(19998 - base.size() - 2, 'x');
    ASSERT_EQ(ok.size(), 19998u);
    Diagnostics d;
    EXPECT_TRUE(parse(ok, d));
    std::string big = ok + "x";
    auto r = parse(big, d);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("too long"), std::string::npos);
}

TEST(AnimationCfg, UnknownTokenWarnsAndIsSkippedAlone) {
    Diagnostics d;
    auto r = parse("bogus\n" + records(25), d);
    ASSERT_TRUE(r);
    EXPECT_TRUE(d.contains("unknown token 'bogus'"));
    EXPECT_FALSE(d.contains("misaligned"));
    EXPECT_EQ(d.items().front().where.line, 1);
}

TEST(AnimationCfg, UnknownTokenBeforeNumberHintsAtMisalignment) {
    // "bogus 12" on one line makes 12 the first record's first frame: the 101 number tokens no longer split
    // into 25 records of 4, so record 25 (TORSO_GETFLAG) is cut after one value.
    Diagnostics d;
    auto r = parse("bogus 12\n" + records(25), d);
    EXPECT_TRUE(d.contains("unknown token 'bogus'"));
    EXPECT_TRUE(d.contains("misaligned"));
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("TORSO_GETFLAG"), std::string::npos) << r.error().str();
    // A signed first record is an unknown keyword too.
    Diagnostics d2;
    auto s = parse("-5 10 0 20\n" + records(25), d2);
    EXPECT_TRUE(d2.contains("unknown token '-5'"));
}

TEST(AnimationCfg, OverlongTokenIsTruncatedTo1023Characters) {
    Diagnostics d;
    auto r = parse(std::string(2000, 'k') + "\n" + records(25), d);
    ASSERT_TRUE(r);
    EXPECT_TRUE(d.contains("truncated"));
    EXPECT_TRUE(d.contains("unknown token '" + std::string(1023, 'k') + "'"));
    EXPECT_FALSE(d.contains(std::string(1024, 'k')));
}

TEST(AnimationCfg, ZeroFramesAndBadLoopWarn) {
    std::string text = records(25, "\n");
    text.replace(0, text.find('\n'), "0 0 0 20");      // record 0: numFrames 0
    size_t l2 = text.find('\n') + 1;
    text.replace(l2, text.find('\n', l2) - l2, "10 5 9 20");  // record 1: loop 9 > num 5
    Diagnostics d;
    auto r = parse(text, d);
    ASSERT_TRUE(r);
    EXPECT_TRUE(d.contains("BOTH_DEATH1 has 0 frames"));
    EXPECT_TRUE(d.contains("BOTH_DEAD1: loopFrames 9"));
}

TEST(AnimationCfg, DerivedRecordsFollowTheEngine) {
    Diagnostics d;
    auto r = parse(records(25), d);
    ASSERT_TRUE(r);
    const auto& s = *r;
    EXPECT_EQ(s[AnimId::LEGS_BACKCR].first_frame, s[AnimId::LEGS_WALKCR].first_frame);
    EXPECT_EQ(s[AnimId::LEGS_BACKCR].num_frames, s[AnimId::LEGS_WALKCR].num_frames);
    EXPECT_TRUE(s[AnimId::LEGS_BACKCR].reversed);
    EXPECT_TRUE(s[AnimId::LEGS_BACKWALK].reversed);
    EXPECT_EQ(s[AnimId::LEGS_BACKWALK].first_frame, s[AnimId::LEGS_WALK].first_frame);
    EXPECT_EQ(s[AnimId::FLAG_RUN].num_frames, 16);
    EXPECT_EQ(s[AnimId::FLAG_RUN].frame_lerp_ms, 66);
    EXPECT_EQ(s[AnimId::FLAG_STAND].first_frame, 16);
    EXPECT_EQ(s[AnimId::FLAG_STAND].frame_lerp_ms, 50);
    EXPECT_TRUE(s[AnimId::FLAG_STAND2RUN].reversed);
    EXPECT_EQ(s[AnimId::FLAG_STAND2RUN].loop_frames, 1);
}

TEST(AnimationCfg, FrameRangeCheckNamesTheAnimationAndPart) {
    Diagnostics d;
    auto r = parse(records(25), d);  // skip = 130 - 60 = 70; LEGS_TURN: 240-70 .. +9 -> needs 179
    ASSERT_TRUE(r);
    FrameNeeds n = frame_needs(*r);
    EXPECT_EQ(n.lower, 179);
    EXPECT_EQ(n.lower_by, AnimId::LEGS_TURN);
    EXPECT_EQ(n.upper, 129);  // TORSO_STAND2: 120 + 10 - 1
    EXPECT_EQ(n.upper_by, AnimId::TORSO_STAND2);
    EXPECT_TRUE(check_frame_ranges(*r, 180, 130, "animation.cfg"));
    auto bad = check_frame_ranges(*r, 179, 130, "animation.cfg");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("anim LEGS_TURN needs frame 179, lower has 179"), std::string::npos)
        << bad.error().str();
    EXPECT_EQ(bad.error().where.line, 25);
    auto bad_up = check_frame_ranges(*r, 180, 100, "animation.cfg");
    ASSERT_FALSE(bad_up);
    EXPECT_NE(bad_up.error().message.find("anim TORSO_RAISE needs frame 109, upper has 100"), std::string::npos)
        << bad_up.error().str();
}
