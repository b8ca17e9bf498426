// tests/unit/cli_farm_status_test.cpp — `farm-status` with fake squeue/scontrol on PATH: a failing
// squeue (controller down, command missing) is reported with its own message and a non-zero exit,
// never "frames: N/N written" and 0; a job Slurm has forgotten is finished.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;
namespace fs = std::filesystem;

namespace {
std::string exe() { return MD3R_EXE; }
std::string tiny() { return std::string(MD3R_SOURCE_DIR) + "/tests/farm/tiny.toml"; }
std::string q(const fs::path& p) { return test::shell_quote(p); }

void fake_tool(const fs::path& bin, const std::string& name, const std::string& body) {
    fs::create_directories(bin);
    std::ofstream(bin / name) << "#!/bin/sh\n" << body << "\n";
    ::chmod((bin / name).c_str(), 0755);
}

// Two frames on disk, and `farm-status 41` over them with the fakes in bin/ first on PATH.
test::CommandResult status_with(const fs::path& dir, const std::string& extra = "") {
    std::ofstream(dir / "t.0001.exr") << "x";
    std::ofstream(dir / "t.0002.exr") << "x";
    return test::run_command("PATH=" + q(dir / "bin") + ":\"$PATH\" " + exe() + " farm-status 41 --scene " + tiny() +
                             " --frames 1-2 --out " + q(dir / "t.####.exr") + " --timeout 20 " + extra);
}
}  // namespace

TEST(CliFarmStatus, FailingSqueueIsReportedWithANonZeroExit) {
    auto dir = test::scratch_dir("cli_farm_status_down");
    fake_tool(dir / "bin", "squeue", "echo 'squeue: error: Unable to contact slurm controller (connect failure)' >&2; exit 1");
    fake_tool(dir / "bin", "scontrol", "echo 'should not be reached' ; exit 0");
    auto r = status_with(dir);
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("job 41: squeue: failed (status 1): squeue: error: Unable to contact slurm controller (connect failure)"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out.find("written"), std::string::npos) << r.out;
}

TEST(CliFarmStatus, FailingScontrolIsReportedToo) {
    auto dir = test::scratch_dir("cli_farm_status_scontrol");
    fake_tool(dir / "bin", "squeue", "exit 0");
    fake_tool(dir / "bin", "scontrol", "echo 'slurm_load_jobs error: Unable to contact slurm controller' >&2; exit 1");
    auto r = status_with(dir);
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("scontrol: failed (status 1): slurm_load_jobs error: Unable to contact slurm controller"), std::string::npos)
        << r.err;
}

TEST(CliFarmStatus, MissingSqueueIsAnErrorNotAFinishedJob) {
    auto dir = test::scratch_dir("cli_farm_status_nosqueue");
    fake_tool(dir / "bin", "squeue", "echo 'squeue: command not found' >&2; exit 127");
    auto r = status_with(dir);
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("squeue: failed (status 127)"), std::string::npos) << r.err;
}

TEST(CliFarmStatus, AJobSlurmForgotIsFinishedAndFramesAreChecked) {
    auto dir = test::scratch_dir("cli_farm_status_purged");
    fake_tool(dir / "bin", "squeue", "echo 'slurm_load_jobs error: Invalid job id specified' >&2; exit 1");
    fake_tool(dir / "bin", "scontrol", "echo 'slurm_load_jobs error: Invalid job id specified' >&2; exit 1");
    auto r = status_with(dir);
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("frames: 2/2 written"), std::string::npos) << r.out;
}

TEST(CliFarmStatus, HealthySlurmReportsTasksAndFrames) {
    auto dir = test::scratch_dir("cli_farm_status_ok");
    fake_tool(dir / "bin", "squeue", "exit 0");
    fake_tool(dir / "bin", "scontrol",
              "echo 'JobId=42 ArrayJobId=41 ArrayTaskId=0 JobState=COMPLETED Reason=None Restarts=0 ExitCode=0:0'");
    auto r = status_with(dir);
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("task 0 (job 42): COMPLETED exit 0:0 restarts 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("frames: 2/2 written"), std::string::npos) << r.out;
}
