// tests/unit/cli_report_test.cpp — `md3render report` and its model (renderer/farm/batch_report.h) on the
// sidecars of a small real batch rendered by the md3render binary: frames 1-4 of tests/farm/tiny.toml
// with frame 3 made to fail (a folder sits where its EXR goes), so the batch stops there and frame 4
// is never written. Checks the counts, the failed frame's recorded error, the medians against the
// sidecars' own numbers, the page's content and its validity (tests/report/html_check.py).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "renderer/farm/batch_report.h"
#include "renderer/farm/report_html.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;
namespace fs = std::filesystem;

namespace {
std::string exe() { return MD3R_EXE; }
std::string tiny() { return std::string(MD3R_SOURCE_DIR) + "/tests/farm/tiny.toml"; }
std::string checker() { return std::string(MD3R_SOURCE_DIR) + "/tests/report/html_check.py"; }

// Renders frames 1-4 into dir with frame 3 failing; returns the batch's exit status.
int render_partial_batch(const fs::path& dir, std::string* log) {
    fs::create_directories(dir / "t.0003.exr");  // rename over a folder fails: frame 3 FAILED
    auto r = test::run_command(exe() + " render " + tiny() + " --res 16x12 --spp 1 --frames 1-4 --out " +
                               test::shell_quote(dir / "t.####.exr"));
    if (log) *log = r.out + r.err;
    return r.status;
}

double sidecar_number(const fs::path& p, const std::string& key) {
    std::smatch m;
    const std::string j = test::read_text(p);
    if (!std::regex_search(j, m, std::regex("\"" + key + "\": ([-0-9.e]+)"))) return -1.0;
    return std::stod(m[1]);
}

size_t count_of(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}
}  // namespace

TEST(CliReport, SidecarParserReadsEscapesAndRefusesNesting) {
    auto f = parse_sidecar(R"({"frame": 3, "error": "a \"b\"\n\u00e9", "adaptive": false, "x": null})");
    ASSERT_TRUE(f) << f.error().str();
    EXPECT_EQ(f->at("frame"), "3");
    EXPECT_EQ(f->at("error"), "a \"b\"\n\xc3\xa9");
    EXPECT_EQ(f->at("adaptive"), "false");
    EXPECT_FALSE(parse_sidecar(R"({"a": {"b": 1}})"));
    EXPECT_FALSE(parse_sidecar(R"({"a": 1)"));
    EXPECT_FALSE(parse_sidecar("[1]"));
}

TEST(CliReport, Base64AndHtmlEscape) {
    const std::string in = "foobar";
    const auto* d = reinterpret_cast<const unsigned char*>(in.data());
    EXPECT_EQ(base64(d, 6), "Zm9vYmFy");
    EXPECT_EQ(base64(d, 2), "Zm8=");
    EXPECT_EQ(base64(d, 1), "Zg==");
    EXPECT_EQ(html_escape("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
}

TEST(CliReport, LowerMedianIsARealValue) {
    EXPECT_EQ(lower_median({5.0, 1.0, 3.0}).first, 3.0);
    EXPECT_EQ(lower_median({5.0, 1.0, 3.0}).second, 2u);
    EXPECT_EQ(lower_median({4.0, 2.0}).first, 2.0);
    EXPECT_EQ(lower_median({4.0, 2.0}).second, 1u);
    EXPECT_EQ(lower_median({7.0}).first, 7.0);
}

TEST(CliReport, ModelOfAPartialBatchFromRealSidecars) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_report_model");
    std::string log;
    ASSERT_EQ(render_partial_batch(dir, &log), 1) << log;
    ASSERT_TRUE(fs::exists(dir / "t.0003.exr.json")) << log;
    ASSERT_FALSE(fs::exists(dir / "t.0004.exr.json")) << log;

    auto r = load_batch_report(dir / "t.####.exr");
    ASSERT_TRUE(r) << r.error().str();
    EXPECT_EQ(r->requested, 4);  // from the sidecars' recorded "frames": frame 4 left no file
    EXPECT_EQ(r->rendered, 2);
    EXPECT_EQ(r->failed, 1);
    EXPECT_EQ(r->missing, 1);
    ASSERT_EQ(r->frames.size(), 4u);
    EXPECT_EQ(r->frames[2].frame, 3);
    EXPECT_EQ(r->frames[2].status, ReportFrame::Status::Failed);
    EXPECT_EQ(r->frames[3].status, ReportFrame::Status::Missing);
    // The failed frame's error is what the batch printed for it.
    ASSERT_FALSE(r->frames[2].error.empty());
    EXPECT_NE(log.find("frame 3 FAILED: " + r->frames[2].error), std::string::npos) << log << "\n" << r->frames[2].error;
    EXPECT_EQ(r->frames[2].exit, 1);

    // Medians and slowest frame against the sidecars' own numbers (two frames: the lower one).
    const double s1 = sidecar_number(dir / "t.0001.exr.json", "seconds");
    const double s2 = sidecar_number(dir / "t.0002.exr.json", "seconds");
    ASSERT_GT(s1, 0.0);
    ASSERT_GT(s2, 0.0);
    EXPECT_DOUBLE_EQ(r->seconds.median, std::min(s1, s2));
    EXPECT_EQ(r->seconds.median_frame, s1 <= s2 ? 1 : 2);
    ASSERT_FALSE(r->seconds.top.empty());
    EXPECT_EQ(r->seconds.top[0].first, s1 > s2 ? 1 : 2);
    EXPECT_EQ(r->seconds.count, 2);
    EXPECT_DOUBLE_EQ(r->spp.median, 1.0);  // not adaptive: every pixel got its one sample
    EXPECT_GT(r->peak_rss_mb.median, 1.0);
    EXPECT_NEAR(r->frame_seconds, s1 + s2 + sidecar_number(dir / "t.0003.exr.json", "seconds"), 1e-3);
    EXPECT_GT(r->cpu_seconds, 0.0);

    // The job as the sidecars record it.
    EXPECT_EQ(r->job.width, 16);
    EXPECT_EQ(r->job.height, 12);
    EXPECT_EQ(r->job.spp, 1);
    EXPECT_EQ(r->job.max_depth, 2);
    EXPECT_EQ(r->job.frames_spec, "1-4");
    ASSERT_TRUE(r->job.adaptive.has_value());
    EXPECT_TRUE(*r->job.adaptive);  // the default (docs/scene-format.md)
    EXPECT_GE(r->job.time_samples, 1);
    EXPECT_EQ(r->job.version, "0.1.0");
    EXPECT_NE(r->job.command.find("render"), std::string::npos) << r->job.command;
    EXPECT_NE(r->job.command.find("--frames 1-4"), std::string::npos) << r->job.command;
    EXPECT_EQ(fs::path(r->job.scene).filename(), "tiny.toml");
    EXPECT_EQ(r->job.hosts.size(), 1u);
    EXPECT_FALSE(r->job.first_date.empty());

    // The same batch through its folder.
    auto by_folder = load_batch_report(dir);
    ASSERT_TRUE(by_folder) << by_folder.error().str();
    EXPECT_EQ(by_folder->requested, 4);
    EXPECT_EQ(by_folder->failed, 1);
    // --frames widens what was requested: 5-6 were never rendered.
    auto wider = load_batch_report(dir / "t.####.exr", std::vector<int>{1, 2, 3, 4, 5, 6});
    ASSERT_TRUE(wider);
    EXPECT_EQ(wider->missing, 3);
}

TEST(CliReport, EtaOfTheMissingFramesFollowsTheBatchsPace) {
    // Two parallel tasks: frames 1 and 2 (10 s each) end at 12:00:10, frame 3 (10 s) at 12:00:20,
    // frame 4 has failed and 5-10 are missing: 3 frames in 20 s of wall clock, so 6 more take 40 s.
    EXPECT_EQ(parse_utc_date("1970-01-01T00:01:40Z"), 100);
    EXPECT_FALSE(parse_utc_date("2026-12-18 12:00:00").has_value());
    EXPECT_FALSE(parse_utc_date("2026-13-18T12:00:00Z").has_value());
    BatchReport r;
    auto frame = [&](int n, ReportFrame::Status st, const std::string& date) {
        ReportFrame f;
        f.frame = n;
        f.status = st;
        f.has_stats = !date.empty();
        f.seconds = 10.0;
        f.date = date;
        r.frames.push_back(f);
    };
    frame(1, ReportFrame::Status::Rendered, "2026-12-18T12:00:10Z");
    frame(2, ReportFrame::Status::Rendered, "2026-12-18T12:00:10Z");
    frame(3, ReportFrame::Status::Rendered, "2026-12-18T12:00:20Z");
    frame(4, ReportFrame::Status::Failed, "2026-12-18T12:00:15Z");
    for (int n = 5; n <= 10; ++n) frame(n, ReportFrame::Status::Missing, "");
    summarise_report(r);
    ASSERT_TRUE(r.eta_seconds.has_value());
    EXPECT_DOUBLE_EQ(*r.eta_seconds, 6 * 20.0 / 3);
    EXPECT_EQ(r.eta_date, "2026-12-18T12:01:00Z");
    // Nothing missing: no ETA; nothing dated: no ETA.
    for (auto& f : r.frames)
        if (f.status == ReportFrame::Status::Missing) f.status = ReportFrame::Status::Failed;
    summarise_report(r);
    EXPECT_FALSE(r.eta_seconds.has_value());
    BatchReport undated;
    undated.frames = {ReportFrame{}};
    summarise_report(undated);
    EXPECT_FALSE(undated.eta_seconds.has_value());
}

TEST(CliReport, PageOfAPartialBatchIsValidAndShowsEveryFrame) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_report_page");
    ASSERT_EQ(render_partial_batch(dir, nullptr), 1);
    // The batch wrote its own report at the end, failed frame included.
    const std::string automatic = test::read_text(dir / "report.html");
    EXPECT_NE(automatic.find("<td id=\"requested\">4</td>"), std::string::npos);
    EXPECT_NE(automatic.find("<li id=\"failure-3\">"), std::string::npos);
    EXPECT_NE(automatic.find("<td id=\"eta\">"), std::string::npos);  // frame 4 is missing
    EXPECT_NE(automatic.find("<td id=\"skipped\">0</td>"), std::string::npos);  // the run knows it skipped none
    const fs::path page = dir / "page.html";
    auto r = test::run_command(exe() + " report " + test::shell_quote(dir / "t.####.exr") + " --out " + test::shell_quote(page));
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("4 frames requested, 2 rendered, 1 failed, 1 missing"), std::string::npos) << r.out;
    const std::string html = test::read_text(page);
    EXPECT_NE(html.find("<td id=\"requested\">4</td>"), std::string::npos);
    EXPECT_NE(html.find("<td id=\"rendered\">2</td>"), std::string::npos);
    EXPECT_NE(html.find("<td id=\"failed\"><span class=\"bad\">1</span></td>"), std::string::npos);
    EXPECT_NE(html.find("<td id=\"missing\">1</td>"), std::string::npos);
    EXPECT_NE(html.find("<td id=\"skipped\">not recorded"), std::string::npos);  // sidecars cannot tell
    EXPECT_NE(html.find("<li id=\"failure-3\">frame 3 (exit 1)"), std::string::npos);
    EXPECT_NE(html.find("<td id=\"resolution\">16×12</td>"), std::string::npos);
    EXPECT_EQ(count_of(html, "src=\"data:image/png;base64,"), 2u);  // frames 1 and 2 have previews
    EXPECT_NE(html.find("<a href=\"t.0001.png\">"), std::string::npos);
    EXPECT_NE(html.find("id=\"frame-3\""), std::string::npos);
    EXPECT_NE(html.find("<figure class=\"frame failed\" id=\"frame-3\">"), std::string::npos);
    EXPECT_NE(html.find("<figure class=\"frame missing\" id=\"frame-4\">"), std::string::npos);
    EXPECT_NE(html.find("t.0004.exr"), std::string::npos);
    for (const char* id : {"plot-seconds", "plot-mrays", "plot-memory", "plot-spp"})
        EXPECT_NE(html.find(std::string("<svg id=\"") + id + "\""), std::string::npos) << id;
    EXPECT_EQ(html.find("<script"), std::string::npos);

    auto valid = test::run_command("python3 " + test::shell_quote(checker()) + " " + test::shell_quote(page));
    EXPECT_EQ(valid.status, 0) << valid.err << valid.out;
    // The checker can fail: the same page with one figure left open is rejected.
    std::string broken = html;
    broken.erase(broken.find("</figure>"), 9);
    const fs::path bad = dir / "broken.html";
    { std::ofstream(bad) << broken; }
    auto invalid = test::run_command("python3 " + test::shell_quote(checker()) + " " + test::shell_quote(bad));
    EXPECT_EQ(invalid.status, 1) << invalid.err << invalid.out;
}

TEST(CliReport, PageOfASingleStill) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_report_still");
    auto render = test::run_command("cd " + test::shell_quote(dir) + " && " + exe() + " render " + tiny() +
                                    " --frames 7 --res 16x12 --spp 1 --no-report --out still.exr");
    ASSERT_EQ(render.status, 0) << render.err << render.out;
    EXPECT_FALSE(fs::exists(dir / "report.html"));  // --no-report
    auto r = load_batch_report(dir / "still.exr");
    ASSERT_TRUE(r) << r.error().str();
    EXPECT_EQ(r->requested, 1);
    EXPECT_EQ(r->rendered, 1);
    EXPECT_EQ(r->failed, 0);
    ASSERT_EQ(r->frames.size(), 1u);
    EXPECT_EQ(r->frames[0].frame, 7);  // the still's frame number comes from its sidecar
    EXPECT_TRUE(r->frames[0].preview_exists);
    const fs::path page = dir / "sub" / "still.html";
    auto rep = test::run_command(exe() + " report " + test::shell_quote(dir / "still.exr") + " --out " + test::shell_quote(page));
    ASSERT_EQ(rep.status, 0) << rep.err;
    const std::string html = test::read_text(page);
    EXPECT_NE(html.find("<a href=\"../still.png\">"), std::string::npos);  // relative to the page's folder
    EXPECT_EQ(count_of(html, "src=\"data:image/png;base64,"), 1u);
    EXPECT_EQ(html.find("id=\"failures\""), std::string::npos);
    auto valid = test::run_command("python3 " + test::shell_quote(checker()) + " " + test::shell_quote(page));
    EXPECT_EQ(valid.status, 0) << valid.err << valid.out;
}

TEST(CliReport, NothingToReportIsAUsageError) {
    auto dir = test::scratch_dir("cli_report_empty");
    auto r = test::run_command(exe() + " report " + test::shell_quote(dir / "t.####.exr") + " --out " +
                               test::shell_quote(dir / "r.html"));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("no frames"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "r.html"));
}
