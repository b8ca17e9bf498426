// tests/unit/farm_slurm_test.cpp — sbatch script text and the frames each array task renders
// (the script is run by bash with SLURM_ARRAY_TASK_ID set and a stub md3render), scontrol parsing.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

#include "renderer/farm/frame_range.h"
#include "renderer/farm/slurm_script.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace md3r {
namespace {

namespace fs = std::filesystem;

SlurmJobSpec spec_for(const std::string& frames, int chunk, const fs::path& dir) {
    SlurmJobSpec s;
    s.scene = "/shots/a b/turntable.toml";
    s.frames = *parse_frame_spec(frames);
    s.chunk = chunk;
    s.executable = dir / "fake-md3render";
    s.log_dir = dir / "logs";
    s.workdir = dir;
    s.extra_args = {"--spp", "4", "--out", "out/it's.####.exr"};
    return s;
}

// Runs the generated script as array task `task`; the stub md3render prints its arguments.
std::string run_task(const SlurmJobSpec& s, int task, int* status) {
    const fs::path dir = s.workdir;
    {
        std::ofstream stub(s.executable);
        stub << "#!/bin/sh\nfor a in \"$@\"; do printf '[%s]' \"$a\"; done; echo\nexit ${FAKE_RC:-0}\n";
    }
    ::chmod(s.executable.c_str(), 0755);
    std::ofstream(dir / "job.sh") << *make_sbatch_script(s);
    auto r = test::run_command("cd " + shell_quote(dir.string()) + " && SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                               " bash job.sh");
    *status = r.status;
    return r.out;
}

TEST(FarmSlurm, ScriptHasTheArrayThrottleRequeueAndPerTaskLogs) {
    const fs::path dir = test::scratch_dir("farm_slurm_text");
    auto s = spec_for("1-240", 8, dir);
    s.partition = "render";
    s.max_parallel = 4;
    auto text = make_sbatch_script(s);
    ASSERT_TRUE(text.ok()) << text.error().str();
    EXPECT_EQ(slurm_task_count(s), 30);
    EXPECT_NE(text->find("#SBATCH --array=0-29%4\n"), std::string::npos) << *text;
    EXPECT_NE(text->find("#SBATCH --partition=render\n"), std::string::npos);
    EXPECT_NE(text->find("#SBATCH --requeue\n"), std::string::npos);
    EXPECT_NE(text->find("#SBATCH --output=" + (dir / "logs" / "md3render_%A_%a.log").string() + "\n"), std::string::npos);
    EXPECT_NE(text->find("--skip-existing"), std::string::npos);
    EXPECT_EQ(text->rfind("#!/bin/bash\n", 0), 0u);
    s.max_parallel = 0;
    s.partition.clear();
    EXPECT_NE(make_sbatch_script(s)->find("#SBATCH --array=0-29\n"), std::string::npos);
    EXPECT_EQ(make_sbatch_script(s)->find("--partition"), std::string::npos);
}

TEST(FarmSlurm, EachTaskRendersItsChunkUpToTheRealLastFrame) {
    const fs::path dir = test::scratch_dir("farm_slurm_chunks");
    // 1001-1010 by 8: the last task gets 1009-1010 (not 1009-1016), ids start at 0 for shots at 1001.
    auto s = spec_for("1001-1010", 8, dir);
    EXPECT_EQ(slurm_task_frames(s, 1), (std::vector<int>{1009, 1010}));
    int st = 0;
    std::string out = run_task(s, 0, &st);
    EXPECT_EQ(st, 0) << out;
    EXPECT_NE(out.find("[render][/shots/a b/turntable.toml][--frames][1001-1008x1][--skip-existing][--spp][4][--out][out/it's.####.exr]"),
              std::string::npos)
        << out;
    out = run_task(s, 1, &st);
    EXPECT_NE(out.find("[--frames][1009-1010x1]"), std::string::npos) << out;
    // Every task's --frames spec, parsed back, is exactly slurm_task_frames.
    auto stepped = spec_for("-7-20x3", 3, dir);
    for (int t = 0; t < slurm_task_count(stepped); ++t) {
        out = run_task(stepped, t, &st);
        const size_t a = out.find("[--frames][") + 11, b = out.find(']', a);
        auto parsed = parse_frame_spec(out.substr(a, b - a));
        ASSERT_TRUE(parsed.ok()) << out;
        EXPECT_EQ(*parsed, slurm_task_frames(stepped, t)) << "task " << t;
    }
}

TEST(FarmSlurm, IrregularFrameListsAreBakedIntoATable) {
    const fs::path dir = test::scratch_dir("farm_slurm_table");
    auto s = spec_for("1,2,5,9-11,40", 2, dir);
    ASSERT_EQ(slurm_task_count(s), 4);
    std::vector<int> all;
    for (int t = 0; t < 4; ++t) {
        int st = 0;
        const std::string out = run_task(s, t, &st);
        const size_t a = out.find("[--frames][") + 11, b = out.find(']', a);
        auto parsed = parse_frame_spec(out.substr(a, b - a));
        ASSERT_TRUE(parsed.ok()) << out;
        all.insert(all.end(), parsed->begin(), parsed->end());
    }
    EXPECT_EQ(all, s.frames);
}

TEST(FarmSlurm, ScriptExitsWithTheRenderersStatus) {
    const fs::path dir = test::scratch_dir("farm_slurm_rc");
    auto s = spec_for("1-4", 2, dir);
    int st = 0;
    setenv("FAKE_RC", "75", 1);
    const std::string out = run_task(s, 1, &st);
    unsetenv("FAKE_RC");
    EXPECT_EQ(st, 75) << out;
    EXPECT_NE(out.find("md3render task 1 exit 75"), std::string::npos) << out;
}

TEST(FarmSlurm, RejectsBadSpecs) {
    const fs::path dir = test::scratch_dir("farm_slurm_bad");
    auto s = spec_for("1-4", 0, dir);
    EXPECT_FALSE(make_sbatch_script(s).ok());
    s.chunk = 2;
    s.partition = "ci; rm -rf /";
    EXPECT_FALSE(make_sbatch_script(s).ok());
    s.partition.clear();
    s.frames.clear();
    EXPECT_FALSE(make_sbatch_script(s).ok());
}

TEST(FarmSlurm, ParsesScontrolOneLinePerTask) {
    const std::string text =
        "JobId=16 ArrayJobId=12 ArrayTaskId=3 JobName=md3render UserId=root(0) JobState=FAILED Reason=NonZeroExitCode "
        "Dependency=(null) Requeue=1 Restarts=0 BatchFlag=1 Reboot=0 ExitCode=3:0\n"
        "JobId=12 ArrayJobId=12 ArrayTaskId=0 JobName=md3render JobState=COMPLETED Reason=None Restarts=1 ExitCode=0:0\n"
        "JobId=17 ArrayJobId=12 ArrayTaskId=4 JobName=md3render JobState=PENDING Reason=BeginTime Restarts=1 ExitCode=0:9\n";
    auto t = parse_scontrol_jobs(text);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].task, 3);
    EXPECT_EQ(t[0].job_id, "16");
    EXPECT_EQ(t[0].state, "FAILED");
    EXPECT_EQ(t[0].exit_code, 3);
    EXPECT_EQ(t[1].restarts, 1);
    EXPECT_EQ(t[1].state, "COMPLETED");
    EXPECT_EQ(t[2].reason, "BeginTime");
    EXPECT_EQ(t[2].exit_signal, 9);
    EXPECT_TRUE(parse_scontrol_jobs("slurm_load_jobs error: Invalid job id specified\n").empty());
}

}  // namespace
}  // namespace md3r
