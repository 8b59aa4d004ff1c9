#pragma once
/// \file runner.hpp
/// Runs a batch of independent jobs (simulations) as child processes, N at a
/// time, with a content-addressed cache, so an interrupted study resumes and
/// repeats no finished run.
///
/// A Job is an input text (the fully resolved input, e.g. YAML) written to
/// `<run dir>/<input_file>`, plus a command (argv). In the command, the token
/// `{input}` is replaced by the absolute path of that file and `{dir}` by the
/// absolute run directory (also inside longer tokens: `--output={dir}/out`).
/// The program is found on PATH when it has no '/'. The child runs with its
/// working directory set to the run directory, stdout and stderr both going
/// to `<run dir>/log.txt`, and must write `<run dir>/summary.json`.
///
/// Cache layout, `<cache>/<key>/` with key = the first 16 hex digits of
///   SHA-256( input_file, input_text, every command token (unreplaced),
///            every `depends` file's path and content, `salt` )
/// (each field length-prefixed). The job name is not part of the key, so
/// renaming a run does not rerun it; jobs of one batch with the same key run
/// once and share the result (replicated points of a deterministic model).
///
/// What the key does not see by itself: the command tokens are text, so a
/// program rebuilt at the same path (or a model rebuilt in the same folder)
/// would return the old cached runs. Callers therefore
///   - list the model's files (model.yaml, particles.csv) in `depends`, which
///     are read per job (they are small);
///   - put program_fingerprint(argv[0]) in `salt`: the content hash of the
///     executable and of the libclamdem shared library it loads, computed
///     once per process and file version (a few MB, not once per job).
/// `clamdem drop-batch` and `clamdem calibrate` do both, so a rebuilt clamdem,
/// libclamdem or model reruns the runs it affects.
///   job.json      name, key, resolved argv, written before the start
///   <input_file>  the input text
///   log.txt       stdout + stderr of the child
///   summary.json  written by the child
///   done          written atomically after a successful exit with a
///                 parsable summary.json: {"wall_s": ..., "finished": ...}
/// A directory without `done` is a partial run: it is wiped and run again.
///
/// A run fails when it cannot start, exits non-zero, is killed (signal or
/// timeout), or leaves summary.json missing or unparsable. A failure is
/// reported at once on the progress stream with its log path and the last
/// lines of the log, and it is a `failed` RunResult with that message —
/// never a silently missing value.
///
/// RunnerOptions::check reads each summary as it comes (a cached one too):
/// a run whose summary it refuses is `failed` with its reason (and stays in
/// the cache, since the run itself succeeded), and no further run starts (the
/// runs in flight finish; the others are `skipped`). A study that reads the
/// summaries wrongly (an observable that is not there) stops after its first
/// run rather than after a stage of them.
///
/// Progress (a line when runs have finished, on `progress` if set):
///   `[runs] 7/20 done (3 cached), 1 failed, 2 running, 41 s elapsed, ~1 min 10 s left`
/// The remaining time is the mean wall time of the runs finished in this
/// session times the runs left, divided by the parallel slots.

#include "dem/io/json.hpp"

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace dem::study {

/// One run: input text + command. See the file comment for the tokens.
struct Job {
    std::string name;                              ///< for messages and tables
    std::string input_text;                        ///< written verbatim to input_file
    std::string input_file = "input.yaml";         ///< a plain file name (no '/')
    std::vector<std::string> command;              ///< argv; argv[0] is the program
    std::vector<std::filesystem::path> depends;    ///< files whose content enters the key
    std::string salt;                              ///< anything else that should change the key
};

enum class RunStatus {
    ran,     ///< ran in this call and succeeded
    cached,  ///< a finished run was found in the cache
    failed,  ///< see RunResult::error
    skipped, ///< not started: the runner stopped at a run that check refused
};

const char* to_string(RunStatus s);

struct RunResult {
    std::string name;
    RunStatus status = RunStatus::failed;
    std::string key;                ///< cache key (16 hex digits)
    std::filesystem::path dir;      ///< the run directory
    io::Json summary;               ///< parsed summary.json; null if failed
    double wall_s = 0;              ///< wall time of the run (from `done` if cached)
    int exit_code = -1;             ///< exit status; 128+signal if killed; -1 if not run here
    std::string error;              ///< failure reason + log path + log tail; empty if ok
    bool ok() const { return status == RunStatus::ran || status == RunStatus::cached; }
};

struct RunnerOptions {
    std::filesystem::path cache_dir;    ///< required; created if missing
    int parallel = 1;                   ///< processes at a time (>= 1)
    int threads_per_job = 0;            ///< > 0: sets OMP_NUM_THREADS in each child
    double timeout_s = 0;               ///< > 0: a run longer than this is killed and failed
    int log_tail_lines = 12;            ///< log lines quoted in a failure report
    std::ostream* progress = nullptr;   ///< progress and failure lines; nullptr: silent
    std::string label = "runs";         ///< prefix of the progress lines
    /// Unset: no check. Else called on each run's summary.json; a non-empty
    /// answer is the reason the run fails, and the runner starts no more runs.
    std::function<std::string(const io::Json& summary)> check;
};

/// The cache key of a job (16 hex digits); see the file comment.
std::string job_key(const Job& job);

/// SHA-256 (64 hex digits) of the files' paths and contents, in the order
/// given. Throws std::invalid_argument naming a file that cannot be read.
std::string files_fingerprint(const std::vector<std::filesystem::path>& files);

/// The file a command's argv[0] runs: itself if it has a '/', else the first
/// executable match on PATH; empty if none is found.
std::filesystem::path resolve_program(const std::string& program);

/// The libclamdem shared libraries `exe` loads: the ones mapped into this
/// process (/proc/self/maps) when `exe` is this process's executable, plus
/// any `libclamdem*.so*` in `<exe dir>/../lib` (the build and install
/// layout). Canonical paths, sorted, without duplicates; empty for a static
/// build or a program that is not clamdem.
std::vector<std::filesystem::path> clamdem_libraries(const std::filesystem::path& exe);

/// A salt for Job::salt that changes when the program argv[0] or the
/// libclamdem it loads is rebuilt: "program <path> <hash>", with the hash
/// from files_fingerprint({exe} + clamdem_libraries(exe)). Memoised per
/// process by path, size and modification time, so a study hashes its
/// executable once. A program that is not found gives "program <name>
/// (not found)" (the run itself then fails with a clear message).
std::string program_fingerprint(const std::string& program);

/// Runs the jobs (cached ones are not rerun) and returns one result per job,
/// in the order given. Throws std::invalid_argument for a malformed job (empty
/// command, input_file with '/') or options; run failures are results.
std::vector<RunResult> run_jobs(const std::vector<Job>& jobs, const RunnerOptions& options);

/// A message listing every failed result (name, reason, log), or empty.
std::string failure_report(const std::vector<RunResult>& results);

/// Replaces `{input}` and `{dir}` in every token.
std::vector<std::string> expand_command(const std::vector<std::string>& command, const std::filesystem::path& input,
                                        const std::filesystem::path& dir);

/// Formats seconds as `41 s`, `3 min 05 s` or `2 h 04 min`.
std::string format_duration(double seconds);

}  // namespace dem::study
