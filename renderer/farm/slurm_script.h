// renderer/farm/slurm_script.h — a Slurm job array for a frame list: the sbatch script text,
// submission (`sbatch --parsable`) and reading back per-task state (`scontrol -o show job`,
// `squeue`), which works without Slurm accounting (sacct needs slurmdbd).
//
// The array is 0-based, one task per chunk of `chunk` frames: task ids never depend on frame numbers,
// so shots starting at 1001 or negative frames need no MaxArraySize change. An arithmetic frame list
// (A..B by S) is computed from SLURM_ARRAY_TASK_ID with the real last frame (SLURM_ARRAY_TASK_MAX is
// the highest task id, not the range end); any other list is baked into the script as a table.
// Each task runs `md3render render SCENE --frames CHUNK --skip-existing ...`, so a requeued task
// only redoes missing frames. The script exits with md3render's status: 75 (transient) is requeued
// by clusters configured with RequeueExit=75; `#SBATCH --requeue` lets `scontrol requeue` (and
// node failures) rerun a task.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "loaders/base/expected.h"

namespace md3r {

struct SlurmJobSpec {
    std::filesystem::path scene;        // absolute
    std::vector<int> frames;            // sorted, unique, non-empty
    int chunk = 1;                      // frames per array task
    std::string partition;              // "" = the cluster default
    int max_parallel = 0;               // the array's %N throttle; 0 = none
    int cpus_per_task = 0;              // 0 = not requested
    std::string job_name = "md3render";
    std::filesystem::path executable;   // md3render (absolute)
    std::filesystem::path log_dir;      // per-task logs <log_dir>/<job_name>_%A_%a.log (absolute)
    std::filesystem::path workdir;      // --chdir (absolute)
    std::vector<std::string> extra_args;  // appended to `md3render render`
};

// The frames of array task `task` (0-based), as the script computes them.
std::vector<int> slurm_task_frames(const SlurmJobSpec& spec, int task);
int slurm_task_count(const SlurmJobSpec& spec);

Expected<std::string> make_sbatch_script(const SlurmJobSpec& spec);

// POSIX-shell single quoting.
std::string shell_quote(const std::string& s);

// Runs a command through /bin/sh, capturing stdout; *status = exit status (or -1).
std::string run_capture(const std::string& command, int* status);

// Writes the script to script_path and runs `sbatch --parsable script_path`; returns the job id.
Expected<std::string> submit_sbatch(const std::string& script_text, const std::filesystem::path& script_path);

struct SlurmTaskState {
    int task = -1;            // ArrayTaskId (-1: not an array element)
    std::string job_id;       // JobId of the element
    std::string state;        // COMPLETED, FAILED, PENDING, RUNNING, CANCELLED, ...
    std::string reason;
    int exit_code = 0;        // ExitCode=N:S -> N
    int exit_signal = 0;      //              -> S
    int restarts = 0;
};

// Parses `scontrol -o show job <id>` output (one line per element, key=value fields).
std::vector<SlurmTaskState> parse_scontrol_jobs(const std::string& text);

// True while squeue still lists an unfinished element (PD,R,CG,CF,S) of job_id; false once Slurm no
// longer knows the job ("Invalid job id"). An error (with squeue's own message) when squeue fails
// otherwise: controller unreachable, command missing.
Expected<bool> slurm_job_active(const std::string& job_id);
// The elements of job_id from `scontrol -o show job` (empty once Slurm forgot the job); an error when
// scontrol fails otherwise.
Expected<std::vector<SlurmTaskState>> slurm_job_tasks(const std::string& job_id);

// Requeued tasks are held about 2 minutes (EligibleTime = now + 121 s); this lifts the hold of
// pending elements with Restarts > 0 (`scontrol update jobid=... StartTime=now`). Returns how many.
int slurm_release_requeued(const std::string& job_id);

}  // namespace md3r
