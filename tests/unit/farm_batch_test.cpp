// tests/unit/farm_batch_test.cpp — the batch loop with a fake renderer: skip-existing, exit codes,
// progress lines, stats sidecars, cancel by flag and by a real SIGTERM, outputs written while the
// next frame renders.
#include <gtest/gtest.h>

#include <signal.h>

#include <cerrno>
#include <cstring>
#include <algorithm>
#include <chrono>
#include <fstream>
#include <future>
#include <thread>
#include <set>
#include <regex>
#include <sstream>

#include "renderer/farm/batch_runner.h"
#include "renderer/farm/frame_pattern.h"
#include "renderer/output/atomic_file.h"
#include "tests/support/test_data.h"

namespace md3r {
namespace {

namespace fs = std::filesystem;

Unexpected fail_frame(int f) { return fail(SourceLoc{}, "frame " + std::to_string(f) + " broke"); }

// What the fake renderer reports: 0.5 s, 16 spp, 2e6 rays.
FrameJobResult fake_stats() {
    FrameJobResult r;
    r.seconds = 0.5;
    r.spp = 16;
    r.rays = 2000000;
    return r;
}

struct Fixture {
    fs::path dir;
    std::ostringstream log, err;
    std::vector<int> rendered;
    BatchOptions opt;
    explicit Fixture(const std::string& name, std::vector<int> frames) : dir(test::scratch_dir(name)) {
        opt.frames = std::move(frames);
        opt.outputs_of = [d = dir](int f) { return std::vector<fs::path>{d / *expand_frame_pattern("f.####.exr", f)}; };
        opt.log = &log;
        opt.err = &err;
        opt.progress_lines = true;
        opt.progress_bar = false;
        opt.host = "testhost";
    }
    fs::path out(int f) const { return dir / *expand_frame_pattern("f.####.exr", f); }
    // Writes "frame N" atomically (also as a deferred write, FrameJobResult::write_outputs).
    Expected<void> write_now(int f) {
        return write_file_atomic(out(f), [f](const fs::path& tmp) -> Expected<void> {
            std::ofstream(tmp) << "frame " << f;
            return {};
        });
    }
    // A fake renderer that writes each frame at once, like the real one before deferred writes.
    FrameRenderFn writer() {
        return [this](int f, const std::atomic<bool>&) -> Expected<FrameJobResult> {
            rendered.push_back(f);
            if (auto w = write_now(f); !w) return w.error();
            return fake_stats();
        };
    }
    fs::path sidecar(int f) const { return fs::path(out(f)) += ".json"; }
};

FrameJobResult deferred(std::function<Expected<void>()> write) {
    FrameJobResult r = fake_stats();
    r.write_outputs = std::move(write);
    return r;
}

TEST(FarmBatch, RendersEveryFrameInOrderAndExitsZero) {
    Fixture fx("farm_batch_all", {3, 1, 2});
    BatchSummary sum;
    fx.opt.summary = &sum;
    EXPECT_EQ(run_batch(fx.opt, fx.writer()), 0);
    EXPECT_EQ(fx.rendered, (std::vector<int>{3, 1, 2}));
    for (int f : {1, 2, 3}) EXPECT_EQ(test::read_text(fx.out(f)), "frame " + std::to_string(f));
    EXPECT_EQ(sum.rendered, 3);
    const std::string log = fx.log.str();
    EXPECT_NE(log.find("frame 3 start (1/3)"), std::string::npos) << log;
    EXPECT_TRUE(std::regex_search(log, std::regex("frame 2 end [0-9.]+ s 4\\.00 Mrays/s \\(3/3\\): .*f\\.0002\\.exr")))
        << log;  // 2e6 rays / 0.5 s
    EXPECT_NE(log.find("Summary: 3 frames requested, 3 rendered, 0 skipped, 0 not written"), std::string::npos) << log;
}

TEST(FarmBatch, ProgressLinesAreMonotonicDeadlineAndTractorFormats) {
    Fixture fx("farm_batch_progress", {1, 2, 3, 4});
    ASSERT_EQ(run_batch(fx.opt, fx.writer()), 0);
    std::istringstream in(fx.log.str());
    std::string line;
    std::vector<int> deadline, tractor;
    std::smatch m;
    while (std::getline(in, line)) {
        if (std::regex_match(line, m, std::regex("Progress: (\\d+)%"))) deadline.push_back(std::stoi(m[1]));
        if (std::regex_match(line, m, std::regex("ALF_PROGRESS (\\d+)%"))) tractor.push_back(std::stoi(m[1]));
        EXPECT_EQ(line.find('\r'), std::string::npos) << "no bar when not a TTY";
    }
    EXPECT_EQ(deadline, (std::vector<int>{0, 25, 50, 75, 100}));
    EXPECT_EQ(tractor, deadline);
}

// A renderer reporting `steps` progress updates inside each frame, failing the frames in `failing`.
FrameRenderProgressFn stepping(Fixture& fx, int steps, std::set<int> failing = {}) {
    return [&fx, steps, failing](int f, const std::atomic<bool>& c, const FrameProgressFn& progress) -> Expected<FrameJobResult> {
        for (int i = 1; i <= steps; ++i) {
            progress(i, steps);
            if (failing.count(f) && 2 * i >= steps) return fail_frame(f);
        }
        return fx.writer()(f, c);
    };
}

std::vector<int> progress_values(const std::string& log) {
    std::istringstream in(log);
    std::vector<int> out;
    std::smatch m;
    for (std::string line; std::getline(in, line);)
        if (std::regex_match(line, m, std::regex("Progress: (\\d+)%"))) out.push_back(std::stoi(m[1]));
    return out;
}

TEST(FarmBatch, ProgressInsideAFrameCountsTowardsTheBatch) {
    Fixture fx("farm_batch_inframe", {1, 2});
    ASSERT_EQ(run_batch(fx.opt, stepping(fx, 4)), 0);
    EXPECT_EQ(progress_values(fx.log.str()), (std::vector<int>{0, 12, 25, 37, 50, 62, 75, 87, 100})) << fx.log.str();
}

TEST(FarmBatch, AfterAFailedFrameThePercentageIsWhatWasWritten) {
    Fixture fx("farm_batch_honest", {1, 2, 3});
    fx.opt.keep_going = true;
    EXPECT_EQ(run_batch(fx.opt, stepping(fx, 2, {2})), 1);
    const auto p = progress_values(fx.log.str());
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p.back(), 66) << fx.log.str();  // 2 of 3 frames written, never 100
    EXPECT_EQ(std::count(p.begin(), p.end(), 100), 0) << fx.log.str();
}

TEST(FarmBatch, TerminalBarShowsTheFrameInFlightAndEtas) {
    Fixture fx("farm_batch_bar", {1, 2});
    fx.opt.progress_lines = false;
    fx.opt.progress_bar = true;
    ASSERT_EQ(run_batch(fx.opt, stepping(fx, 4)), 0);
    const std::string log = fx.log.str();
    EXPECT_NE(log.find("| frame 1 "), std::string::npos) << log;
    EXPECT_NE(log.find("% ETA "), std::string::npos) << log;
    EXPECT_NE(log.find("| batch ETA "), std::string::npos) << log;
    EXPECT_EQ(log.find("Progress: "), std::string::npos) << log;
    EXPECT_EQ(format_eta(65.0), "1:05");
    EXPECT_EQ(format_eta(3723.0), "1:02:03");
    EXPECT_EQ(format_eta(-1.0), "-");
}

TEST(FarmBatch, SkipExistingRendersOnlyMissingFrames) {
    Fixture fx("farm_batch_skip", {1, 2, 3, 4});
    for (int f : {2, 4}) {  // complete frames: the output and its stats sidecar
        std::ofstream(fx.out(f)) << "old";
        std::ofstream(fs::path(fx.out(f)) += ".json") << "{}";
    }
    fx.opt.skip_existing = true;
    EXPECT_EQ(run_batch(fx.opt, fx.writer()), 0);
    EXPECT_EQ(fx.rendered, (std::vector<int>{1, 3}));
    EXPECT_EQ(test::read_text(fx.out(2)), "old");
    EXPECT_NE(fx.log.str().find("frame 4 skipped, exists (4/4)"), std::string::npos) << fx.log.str();
    // Without the flag every frame is rendered again.
    Fixture again("farm_batch_noskip", {1, 2});
    std::ofstream(again.out(1)) << "old";
    EXPECT_EQ(run_batch(again.opt, again.writer()), 0);
    EXPECT_EQ(again.rendered, (std::vector<int>{1, 2}));
}

TEST(FarmBatch, RenderErrorExitsOneAndStopsUnlessKeepGoing) {
    Fixture fx("farm_batch_err", {1, 2, 3});
    auto w = fx.writer();
    auto failing = [&](int f, const std::atomic<bool>& c) -> Expected<FrameJobResult> {
        if (f == 2) return fail(SourceLoc{"scene.toml"}, "character 'x' has no model");
        return w(f, c);
    };
    EXPECT_EQ(run_batch(fx.opt, failing), 1);
    EXPECT_EQ(fx.rendered, (std::vector<int>{1}));
    EXPECT_FALSE(fs::exists(fx.out(3)));
    EXPECT_NE(fx.err.str().find("frame 2 FAILED: scene.toml: character 'x' has no model"), std::string::npos) << fx.err.str();

    Fixture kg("farm_batch_keepgoing", {1, 2, 3});
    kg.opt.keep_going = true;
    auto w2 = kg.writer();
    BatchSummary sum;
    kg.opt.summary = &sum;
    EXPECT_EQ(run_batch(kg.opt, [&](int f, const std::atomic<bool>& c) -> Expected<FrameJobResult> {
                  if (f == 2) return fail(SourceLoc{}, "boom");
                  return w2(f, c);
              }),
              1);
    EXPECT_EQ(kg.rendered, (std::vector<int>{1, 3}));
    EXPECT_EQ(sum.failed, 1);
    EXPECT_EQ(sum.frames[1].state, FrameOutcome::State::Failed);
}

TEST(FarmBatch, TransientErrorsExit75AndHardErrorsWin) {
    EXPECT_TRUE(is_transient_error(transient_error(Error("license server busy"))));
    EXPECT_EQ(transient_error(transient_error(Error("x"))).message, "transient: x");
    EXPECT_TRUE(is_transient_error(Error::os(SourceLoc{"out/f.exr"}, "write", ENOSPC)));
    EXPECT_TRUE(is_transient_error(Error::os(SourceLoc{"out/f.exr"}, "write", EDQUOT)));
    // The kind decides, never the text: a message that merely mentions a transient errno is not one.
    EXPECT_FALSE(is_transient_error(Error("texture 'No space left on device.tga' not found")));
    EXPECT_FALSE(is_transient_error(Error("scene.toml:3:1: unknown key")));

    Fixture fx("farm_batch_transient", {1, 2});
    EXPECT_EQ(run_batch(fx.opt, [](int, const std::atomic<bool>&) -> Expected<FrameJobResult> {
                  return fail(Error::os(SourceLoc{"out/f.0001.exr"}, "write", ENOSPC));
              }),
              75);

    Fixture mix("farm_batch_mixed", {1, 2});
    mix.opt.keep_going = true;
    EXPECT_EQ(run_batch(mix.opt, [](int f, const std::atomic<bool>&) -> Expected<FrameJobResult> {
                  if (f == 1) return transient_error(Error("disk busy"));
                  return fail(SourceLoc{}, "bad shader");
              }),
              1);
}

TEST(FarmBatch, PermissionErrorsArePermanentExit1) {
    for (int err : {EACCES, EPERM, EROFS}) {
        const Error e = Error::os(SourceLoc{"out/f.0001.exr"}, "cannot create temporary file", err);
        EXPECT_FALSE(is_transient_error(e)) << std::strerror(err);
        EXPECT_EQ(e.kind, ErrorKind::System);
        EXPECT_EQ(e.sys_errno, err);
        Fixture fx("farm_batch_perm_" + std::to_string(err), {1, 2});
        EXPECT_EQ(run_batch(fx.opt, [&](int, const std::atomic<bool>&) -> Expected<FrameJobResult> { return fail(e); }), 1);
        EXPECT_NE(fx.err.str().find("frame 1 FAILED: out/f.0001.exr: cannot create temporary file: " + std::string(std::strerror(err))),
                  std::string::npos)
            << fx.err.str();
        EXPECT_EQ(fx.err.str().find("transient"), std::string::npos) << fx.err.str();
    }
}

TEST(FarmBatch, UncreatableOutputFolderFailsBeforeRendering) {
    Fixture fx("farm_batch_nodir", {1});
    std::ofstream(fx.dir / "blocker") << "a file where a folder should be";
    fx.opt.outputs_of = [d = fx.dir](int) { return std::vector<fs::path>{d / "blocker" / "sub" / "f.exr"}; };
    EXPECT_EQ(run_batch(fx.opt, fx.writer()), 1);  // ENOTDIR is not transient
    EXPECT_TRUE(fx.rendered.empty());
    EXPECT_NE(fx.err.str().find("cannot create output directory: Not a directory"), std::string::npos) << fx.err.str();
}

TEST(FarmBatch, WritesAJsonStatsSidecarPerFrame) {
    Fixture fx("farm_batch_sidecar", {7});
    ASSERT_EQ(run_batch(fx.opt, fx.writer()), 0);
    const fs::path side = fx.dir / "f.0007.exr.json";
    ASSERT_TRUE(fs::exists(side));
    const std::string j = test::read_text(side);
    EXPECT_NE(j.find("\"frame\": 7,"), std::string::npos) << j;
    EXPECT_NE(j.find("\"spp\": 16,"), std::string::npos) << j;
    EXPECT_NE(j.find("\"rays\": 2000000,"), std::string::npos) << j;
    EXPECT_NE(j.find("\"mrays_per_s\": 4.0,"), std::string::npos) << j;
    EXPECT_NE(j.find("\"host\": \"testhost\""), std::string::npos) << j;
    EXPECT_NE(j.find("\"exit\": 0\n}\n"), std::string::npos) << j;  // the last member
    std::smatch m;
    ASSERT_TRUE(std::regex_search(j, m, std::regex("\"peak_rss_mb\": ([0-9.]+)")));
    EXPECT_GT(std::stod(m[1]), 1.0);  // this test process holds more than 1 MiB
    EXPECT_NEAR(std::stod(m[1]), peak_rss_mb(), 64.0);

    Fixture off("farm_batch_nosidecar", {7});
    off.opt.stats_sidecar = false;
    ASSERT_EQ(run_batch(off.opt, off.writer()), 0);
    EXPECT_FALSE(fs::exists(off.dir / "f.0007.exr.json"));
}

TEST(FarmBatch, AFrameWhoseSidecarCannotBeWrittenFailsAndItsOutputIsRemoved) {
    // Frame 2's sidecar name is taken by a folder, so its rename fails (a permanent error, exit 1);
    // the frame must not be left looking complete (EXR without stats) for --resume to skip.
    Fixture fx("farm_batch_sidecar_fails", {1, 2, 3});
    fs::create_directories(fx.dir / "f.0002.exr.json" / "x");
    BatchSummary sum;
    fx.opt.summary = &sum;
    EXPECT_EQ(run_batch(fx.opt, fx.writer()), 1);
    EXPECT_TRUE(fs::exists(fx.out(1)));
    EXPECT_TRUE(fs::exists(fx.dir / "f.0001.exr.json"));
    EXPECT_FALSE(fs::exists(fx.out(2)));
    EXPECT_FALSE(fs::exists(fx.out(3)));  // the batch stops at the failed frame
    EXPECT_EQ(sum.rendered, 1);
    EXPECT_EQ(sum.failed, 1);
    const std::string e = fx.err.str();
    EXPECT_NE(e.find("frame 2 FAILED: " + (fx.dir / "f.0002.exr.json").string() + ": stats sidecar: cannot rename"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("(the frame's outputs were removed)"), std::string::npos) << e;
    for (const auto& ent : fs::directory_iterator(fx.dir))
        EXPECT_EQ(ent.path().filename().string().find(".tmp."), std::string::npos) << ent.path();
}

TEST(FarmBatch, ResumeRedoesAFrameWhoseSidecarIsMissing) {
    // A batch killed between a frame's EXR rename and its sidecar's (found by farm.soak): the frame
    // is not complete, so --resume renders it again instead of skipping it without stats.
    Fixture fx("farm_batch_resume_nosidecar", {1, 2});
    ASSERT_EQ(run_batch(fx.opt, fx.writer()), 0);
    fs::remove(fx.dir / "f.0002.exr.json");
    fx.rendered.clear();
    fx.opt.skip_existing = true;
    BatchSummary sum;
    fx.opt.summary = &sum;
    EXPECT_EQ(run_batch(fx.opt, fx.writer()), 0);
    EXPECT_EQ(fx.rendered, (std::vector<int>{2}));
    EXPECT_EQ(sum.skipped, 1);
    EXPECT_TRUE(fs::exists(fx.dir / "f.0002.exr.json"));
    // Without sidecars, the outputs alone decide.
    fs::remove(fx.dir / "f.0002.exr.json");
    fx.rendered.clear();
    fx.opt.stats_sidecar = false;
    EXPECT_EQ(run_batch(fx.opt, fx.writer()), 0);
    EXPECT_TRUE(fx.rendered.empty());
}

TEST(FarmBatch, CancelFlagStopsAfterTheFrameInFlight) {
    Fixture fx("farm_batch_cancel", {1, 2, 3});
    std::atomic<bool> cancel{false};
    fx.opt.cancel = &cancel;
    fx.opt.install_signal_handlers = false;
    auto w = fx.writer();
    EXPECT_EQ(run_batch(fx.opt, [&](int f, const std::atomic<bool>& c) -> Expected<FrameJobResult> {
                  EXPECT_EQ(&c, &cancel);
                  if (f == 2) cancel = true;  // e.g. a farm stop arriving mid-frame; this frame finishes
                  return w(f, c);
              }),
              130);
    EXPECT_EQ(fx.rendered, (std::vector<int>{1, 2}));
    EXPECT_TRUE(fs::exists(fx.out(2)));
    EXPECT_FALSE(fs::exists(fx.out(3)));
}

TEST(FarmBatch, SigtermSetsTheCancelFlagAndExits143) {
    Fixture fx("farm_batch_sigterm", {1, 2, 3});
    bool saw_cancel = false;
    EXPECT_EQ(run_batch(fx.opt, [&](int f, const std::atomic<bool>& c) -> Expected<FrameJobResult> {
                  if (f == 1) {
                      ::raise(SIGTERM);  // the handler only sets the flag
                      saw_cancel = c.load();
                      return fail(SourceLoc{}, "abandoned");  // the renderer gives up on the frame
                  }
                  ADD_FAILURE() << "frame " << f << " started after SIGTERM";
                  return FrameJobResult{};
              }),
              143);
    EXPECT_TRUE(saw_cancel);
    EXPECT_NE(fx.err.str().find("abandoned (stop requested)"), std::string::npos) << fx.err.str();
    EXPECT_NE(fx.log.str().find("stopped by SIGTERM"), std::string::npos) << fx.log.str();
    // The handlers are restored: SIG_DFL again.
    struct sigaction sa {};
    sigaction(SIGTERM, nullptr, &sa);
    EXPECT_EQ(sa.sa_handler, SIG_DFL);
}

TEST(FarmBatch, DeferredWritesRunWhileTheNextFrameRenders) {
    Fixture fx("farm_batch_overlap", {1, 2, 3});
    std::promise<void> frame2_started;
    std::shared_future<void> started = frame2_started.get_future().share();
    bool overlapped = false, sidecar_before_outputs = false;
    BatchSummary sum;
    fx.opt.summary = &sum;
    const int status = run_batch(fx.opt, [&](int f, const std::atomic<bool>&) -> Expected<FrameJobResult> {
        fx.rendered.push_back(f);
        if (f == 2) frame2_started.set_value();
        return deferred([&, f]() -> Expected<void> {
            // Frame 1's write finishes only once frame 2 renders: run inline, it would time out.
            if (f == 1) overlapped = started.wait_for(std::chrono::seconds(20)) == std::future_status::ready;
            sidecar_before_outputs = sidecar_before_outputs || fs::exists(fx.sidecar(f));
            return fx.write_now(f);
        });
    });
    EXPECT_EQ(status, 0);
    EXPECT_TRUE(overlapped);
    EXPECT_FALSE(sidecar_before_outputs);  // a frame's stats come after its outputs
    EXPECT_EQ(sum.rendered, 3);
    for (int f : {1, 2, 3}) {
        EXPECT_EQ(test::read_text(fx.out(f)), "frame " + std::to_string(f));
        EXPECT_TRUE(fs::exists(fx.sidecar(f)));
    }
    const std::string log = fx.log.str();
    EXPECT_LT(log.find("frame 2 start"), log.find("frame 1 end")) << log;
    EXPECT_LT(log.find("frame 1 end"), log.find("frame 3 start")) << log;  // at most one write in flight
}

TEST(FarmBatch, WaitingForTheLastWriteCountsInThatFramesSeconds) {
    Fixture fx("farm_batch_write_seconds", {4});
    ASSERT_EQ(run_batch(fx.opt, [&](int f, const std::atomic<bool>&) -> Expected<FrameJobResult> {
                  return deferred([&, f]() -> Expected<void> {
                      std::this_thread::sleep_for(std::chrono::milliseconds(300));
                      return fx.write_now(f);
                  });
              }),
              0);
    std::smatch m;
    const std::string j = test::read_text(fx.sidecar(4));
    ASSERT_TRUE(std::regex_search(j, m, std::regex("\"seconds\": ([0-9.]+)"))) << j;
    EXPECT_GE(std::stod(m[1]), 0.29) << j;
}

TEST(FarmBatch, AFailedDeferredWriteFailsItsFrameAndStopsTheBatch) {
    Fixture fx("farm_batch_write_fails", {1, 2, 3, 4});
    BatchSummary sum;
    fx.opt.summary = &sum;
    const int status = run_batch(fx.opt, [&](int f, const std::atomic<bool>&) -> Expected<FrameJobResult> {
        fx.rendered.push_back(f);
        return deferred([&, f]() -> Expected<void> {
            if (f == 2) return fail(SourceLoc{fx.out(2).string()}, "disk said no");
            return fx.write_now(f);
        });
    });
    EXPECT_EQ(status, 1);
    EXPECT_EQ(fx.rendered, (std::vector<int>{1, 2, 3}));  // frame 3 rendered while frame 2 was written
    EXPECT_TRUE(fs::exists(fx.out(1)));
    EXPECT_FALSE(fs::exists(fx.out(2)));
    EXPECT_FALSE(fs::exists(fx.out(3)));  // the batch stops at the failed frame
    EXPECT_EQ(sum.rendered, 1);
    EXPECT_EQ(sum.failed, 1);
    const std::string e = fx.err.str();
    EXPECT_NE(e.find("frame 2 FAILED: " + fx.out(2).string() + ": disk said no"), std::string::npos) << e;
    EXPECT_NE(e.find("frame 3 not written (an earlier frame failed)"), std::string::npos) << e;
    EXPECT_NE(test::read_text(fx.sidecar(2)).find("\"exit\": 1"), std::string::npos);
    EXPECT_FALSE(fs::exists(fx.sidecar(3)));
    EXPECT_NE(fx.log.str().find("1 rendered, 0 skipped, 3 not written"), std::string::npos) << fx.log.str();
}

TEST(FarmBatch, AStopFinishesTheWriteInFlight) {
    Fixture fx("farm_batch_write_cancel", {1, 2, 3});
    std::atomic<bool> cancel{false};
    fx.opt.cancel = &cancel;
    fx.opt.install_signal_handlers = false;
    BatchSummary sum;
    fx.opt.summary = &sum;
    const int status = run_batch(fx.opt, [&](int f, const std::atomic<bool>&) -> Expected<FrameJobResult> {
        fx.rendered.push_back(f);
        if (f == 2) {
            cancel = true;
            return fail(SourceLoc{}, "abandoned");  // frame 2 gives up; frame 1 is still being written
        }
        return deferred([&, f]() -> Expected<void> {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            return fx.write_now(f);
        });
    });
    EXPECT_EQ(status, 130);
    EXPECT_EQ(fx.rendered, (std::vector<int>{1, 2}));
    EXPECT_EQ(test::read_text(fx.out(1)), "frame 1");
    EXPECT_TRUE(fs::exists(fx.sidecar(1)));
    EXPECT_FALSE(fs::exists(fx.out(2)));
    EXPECT_EQ(sum.rendered, 1);
}

TEST(FarmBatch, AWriteThatFailsDuringAStopIsAFailureNotAnAbandonedFrame) {
    Fixture fx("farm_batch_write_fails_stopping", {1, 2});
    std::atomic<bool> cancel{false};
    fx.opt.cancel = &cancel;
    fx.opt.install_signal_handlers = false;
    const int status = run_batch(fx.opt, [&](int f, const std::atomic<bool>&) -> Expected<FrameJobResult> {
        if (f == 2) {
            cancel = true;
            return fail(SourceLoc{}, "abandoned");
        }
        return deferred([&]() -> Expected<void> { return fail(SourceLoc{fx.out(1).string()}, "disk said no"); });
    });
    EXPECT_EQ(status, 130);
    const std::string e = fx.err.str();
    EXPECT_NE(e.find("frame 1 FAILED: " + fx.out(1).string() + ": disk said no"), std::string::npos) << e;
    EXPECT_NE(e.find("frame 2 abandoned (stop requested)"), std::string::npos) << e;
    EXPECT_NE(test::read_text(fx.sidecar(1)).find("\"exit\": 1"), std::string::npos);
}

TEST(FarmBatch, RemovesStaleTempFilesOfDeadWritersAtStart) {
    Fixture fx("farm_batch_stale", {1});
    // pid 999999999 cannot be running (above pid_max).
    const fs::path stale = fx.dir / ".f.0001.exr.tmp.999999999.abcdefgh";
    std::ofstream(stale) << "half a frame";
    ASSERT_TRUE(is_temp_name_for(stale.filename().string(), "f.0001.exr"));
    ASSERT_EQ(run_batch(fx.opt, fx.writer()), 0);
    EXPECT_FALSE(fs::exists(stale));
}

}  // namespace
}  // namespace md3r
