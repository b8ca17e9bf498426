// renderer/farm/slurm_script.cpp — sbatch script generation, submission and task-state parsing.
#include "renderer/farm/slurm_script.h"

#include <sys/wait.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "renderer/farm/frame_range.h"

namespace md3r {
namespace {

namespace fs = std::filesystem;

// Step of an arithmetic progression, 0 if the list is not one.
int arithmetic_step(const std::vector<int>& f) {
    if (f.size() < 2) return 1;
    const long step = static_cast<long>(f[1]) - f[0];
    for (size_t i = 2; i < f.size(); ++i)
        if (static_cast<long>(f[i]) - f[i - 1] != step) return 0;
    return static_cast<int>(step);
}

}  // namespace

std::string shell_quote(const std::string& s) {
    std::string o = "'";
    for (char c : s) {
        if (c == '\'') o += "'\\''";
        else o += c;
    }
    return o + "'";
}

int slurm_task_count(const SlurmJobSpec& spec) {
    const int c = spec.chunk < 1 ? 1 : spec.chunk;
    return static_cast<int>((spec.frames.size() + c - 1) / c);
}

std::vector<int> slurm_task_frames(const SlurmJobSpec& spec, int task) {
    const size_t c = spec.chunk < 1 ? 1 : spec.chunk;
    std::vector<int> out;
    for (size_t i = task * c; i < spec.frames.size() && i < (task + 1) * c; ++i) out.push_back(spec.frames[i]);
    return out;
}

Expected<std::string> make_sbatch_script(const SlurmJobSpec& s) {
    const SourceLoc loc{"submit slurm"};
    if (s.frames.empty()) return fail(loc, "no frames to submit");
    if (s.chunk < 1) return fail(loc, "--chunk must be >= 1");
    if (s.max_parallel < 0) return fail(loc, "--max-parallel must be >= 0");
    for (char c : s.job_name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
            return fail(loc, "job name '" + s.job_name + "' may only hold letters, digits, '_', '-', '.'");
    for (char c : s.partition)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ',' || c == '.'))
            return fail(loc, "bad partition name '" + s.partition + "'");
    const int tasks = slurm_task_count(s);
    const int step = arithmetic_step(s.frames);

    std::ostringstream o;
    o << "#!/bin/bash\n";
    o << "# md3render job array: " << s.frames.size() << " frames (" << format_frame_spec(s.frames) << "), " << s.chunk
      << " per task, " << tasks << " tasks.\n";
    o << "#SBATCH --job-name=" << s.job_name << "\n";
    o << "#SBATCH --array=0-" << (tasks - 1);
    if (s.max_parallel > 0) o << "%" << s.max_parallel;
    o << "\n";
    if (!s.partition.empty()) o << "#SBATCH --partition=" << s.partition << "\n";
    if (s.cpus_per_task > 0) o << "#SBATCH --cpus-per-task=" << s.cpus_per_task << "\n";
    o << "#SBATCH --output=" << (s.log_dir / (s.job_name + "_%A_%a.log")).string() << "\n";
    if (!s.workdir.empty()) o << "#SBATCH --chdir=" << s.workdir.string() << "\n";
    o << "#SBATCH --requeue\n";
    o << "#SBATCH --open-mode=append\n\n";
    o << "set -u\n";
    o << "EXE=" << shell_quote(s.executable.string()) << "\n";
    o << "SCENE=" << shell_quote(s.scene.string()) << "\n";
    o << "ID=${SLURM_ARRAY_TASK_ID:?not running as a Slurm array task}\n";
    if (step != 0) {
        // Arithmetic list: frames from the task id and the real last frame.
        o << "FIRST=" << s.frames.front() << " LAST=" << s.frames.back() << " STEP=" << step << " CHUNK=" << s.chunk << "\n";
        o << "START=$(( FIRST + ID * CHUNK * STEP ))\n";
        o << "END=$(( START + (CHUNK - 1) * STEP ))\n";
        o << "if (( END > LAST )); then END=$LAST; fi\n";
        o << "FRAMES=\"${START}-${END}x${STEP}\"\n";
    } else {
        o << "CHUNKS=(";
        for (int t = 0; t < tasks; ++t) o << (t ? " " : "") << shell_quote(format_frame_spec(slurm_task_frames(s, t)));
        o << ")\n";
        o << "FRAMES=${CHUNKS[$ID]}\n";
    }
    o << "echo \"md3render task $ID of job ${SLURM_ARRAY_JOB_ID:-?} on $(hostname -s): frames $FRAMES"
         " (restart ${SLURM_RESTART_COUNT:-0}, cpus ${SLURM_CPUS_PER_TASK:-all})\"\n";
    o << "\"$EXE\" render \"$SCENE\" --frames \"$FRAMES\" --skip-existing";
    for (const auto& a : s.extra_args) o << " " << shell_quote(a);
    o << "\n";
    o << "rc=$?\n";
    o << "echo \"md3render task $ID exit $rc\"\n";
    o << "# 75 = transient (EX_TEMPFAIL): requeued where slurm.conf has RequeueExit=75.\n";
    o << "exit $rc\n";
    return o.str();
}

std::string run_capture(const std::string& command, int* status) {
    std::string out;
    FILE* p = ::popen(command.c_str(), "r");
    if (!p) {
        if (status) *status = -1;
        return out;
    }
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int st = ::pclose(p);
    if (status) *status = (st != -1 && WIFEXITED(st)) ? WEXITSTATUS(st) : -1;
    return out;
}

Expected<std::string> submit_sbatch(const std::string& script_text, const fs::path& script_path) {
    const SourceLoc loc{script_path.string()};
    std::error_code ec;
    if (script_path.has_parent_path()) fs::create_directories(script_path.parent_path(), ec);
    if (ec) return fail(Error::os(loc, "cannot create directory " + script_path.parent_path().string(), ec.value()));
    {
        errno = 0;
        std::ofstream f(script_path, std::ios::binary | std::ios::trunc);
        f << script_text;
        f.flush();
        if (!f) return fail(Error::os(loc, "cannot write the sbatch script", errno ? errno : EIO));
    }
    int st = 0;
    std::string out = run_capture("sbatch --parsable " + shell_quote(script_path.string()) + " 2>&1", &st);
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r' || out.back() == ' ')) out.pop_back();
    if (st != 0) return fail(loc, "sbatch failed (status " + std::to_string(st) + "): " + out);
    // --parsable prints "jobid" or "jobid;cluster"; keep the id (last line, sbatch may warn first).
    const size_t nl = out.find_last_of('\n');
    std::string id = nl == std::string::npos ? out : out.substr(nl + 1);
    id = id.substr(0, id.find(';'));
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
        return fail(loc, "unexpected sbatch output: " + out);
    return id;
}

std::vector<SlurmTaskState> parse_scontrol_jobs(const std::string& text) {
    std::vector<SlurmTaskState> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.find("JobId=") == std::string::npos) continue;
        SlurmTaskState t;
        std::istringstream words(line);
        std::string w;
        while (words >> w) {
            const size_t eq = w.find('=');
            if (eq == std::string::npos) continue;
            const std::string k = w.substr(0, eq), v = w.substr(eq + 1);
            auto to_int = [](const std::string& s) {
                try {
                    return std::stoi(s);
                } catch (...) {
                    return 0;
                }
            };
            if (k == "JobId") t.job_id = v;
            else if (k == "ArrayTaskId") t.task = v.find_first_not_of("0123456789") == std::string::npos && !v.empty() ? to_int(v) : -1;
            else if (k == "JobState") t.state = v;
            else if (k == "Reason") t.reason = v;
            else if (k == "Restarts") t.restarts = to_int(v);
            else if (k == "ExitCode") {
                const size_t c = v.find(':');
                t.exit_code = to_int(v.substr(0, c));
                if (c != std::string::npos) t.exit_signal = to_int(v.substr(c + 1));
            }
        }
        out.push_back(t);
    }
    return out;
}

namespace {

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    return s;
}

// A Slurm query: stdout+stderr and status; "Invalid job id" (a finished job Slurm has purged) is not
// a failure; any other non-zero status is, with the tool's own words.
Expected<std::string> slurm_query(const std::string& tool, const std::string& command) {
    int st = 0;
    std::string out = run_capture(command + " 2>&1", &st);
    if (st == 0) return out;
    if (out.find("Invalid job id") != std::string::npos) return std::string();
    return fail(SourceLoc{tool}, "failed (status " + std::to_string(st) + "): " +
                                     (trimmed(out).empty() ? std::string("no output") : trimmed(out)));
}

}  // namespace

Expected<bool> slurm_job_active(const std::string& job_id) {
    MD3R_TRY(std::string out,
             slurm_query("squeue", "squeue -h -r -j " + shell_quote(job_id) + " -t PD,R,CG,CF,S -o %i"));
    // Each listed element is a line starting with the job id; anything else is a warning of squeue's.
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);)
        if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0]))) return true;
    return false;
}

Expected<std::vector<SlurmTaskState>> slurm_job_tasks(const std::string& job_id) {
    MD3R_TRY(std::string out, slurm_query("scontrol", "scontrol -o show job " + shell_quote(job_id)));
    return parse_scontrol_jobs(out);
}

int slurm_release_requeued(const std::string& job_id) {
    int n = 0;
    auto tasks = slurm_job_tasks(job_id);
    if (!tasks) return 0;
    for (const auto& t : *tasks)
        if (t.state == "PENDING" && t.restarts > 0 && t.reason == "BeginTime") {
            int st = 0;
            run_capture("scontrol update jobid=" + shell_quote(t.job_id) + " StartTime=now 2>&1", &st);
            if (st == 0) ++n;
        }
    return n;
}

}  // namespace md3r
