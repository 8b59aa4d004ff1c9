#include "dem/study/runner.hpp"

#include "dem/io/atomic_file.hpp"
#include "dem/io/errors.hpp"
#include "dem/study/hash.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace dem::study {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* to_string(RunStatus s)
{
    switch (s) {
    case RunStatus::ran: return "ran";
    case RunStatus::cached: return "cached";
    case RunStatus::failed: return "failed";
    case RunStatus::skipped: return "skipped";
    }
    return "?";
}

std::string format_duration(double s)
{
    if (!std::isfinite(s) || s < 0) return "?";
    char b[48];
    if (s < 10)
        std::snprintf(b, sizeof b, "%.3g s", s);  // a timeout of 0.5 s is not "0 s"
    else if (s < 60)
        std::snprintf(b, sizeof b, "%.0f s", s);
    else if (s < 3600)
        std::snprintf(b, sizeof b, "%d min %02d s", int(s / 60), int(std::fmod(s, 60)));
    else
        std::snprintf(b, sizeof b, "%d h %02d min", int(s / 3600), int(std::fmod(s, 3600) / 60));
    return b;
}

std::string job_key(const Job& job)
{
    Sha256 h;
    h.field("clamdem-study-job-v1");
    h.field(job.input_file);
    h.field(job.input_text);
    h.field(std::to_string(job.command.size()));
    for (const auto& t : job.command) h.field(t);
    for (const auto& d : job.depends) {
        std::ifstream in(d, std::ios::binary);
        if (!in) throw std::invalid_argument("job '" + job.name + "': dependency '" + d.string() + "' cannot be read");
        std::ostringstream s;
        s << in.rdbuf();
        h.field(d.string());
        h.field(s.str());
    }
    h.field(job.salt);
    return h.hex().substr(0, 16);
}

std::string files_fingerprint(const std::vector<fs::path>& files)
{
    Sha256 h;
    h.field("clamdem-files-v1");
    for (const auto& f : files) {
        std::ifstream in(f, std::ios::binary);
        if (!in) throw std::invalid_argument("fingerprint: '" + f.string() + "' cannot be read");
        h.field(f.string());
        std::string buf(1 << 16, '\0');
        std::uint64_t n = 0;
        Sha256 c;  // the content, streamed: executables are MBs
        while (in.read(&buf[0], static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
            c.update(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())));
            n += static_cast<std::uint64_t>(in.gcount());
        }
        h.field(std::to_string(n));
        h.field(c.hex());
    }
    return h.hex();
}

fs::path resolve_program(const std::string& program)
{
    if (program.empty()) return {};
    if (program.find('/') != std::string::npos) return fs::absolute(program);
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
    std::size_t a = 0;
    while (a <= dirs.size()) {
        std::size_t b = dirs.find(':', a);
        if (b == std::string::npos) b = dirs.size();
        const fs::path cand = fs::path(b > a ? dirs.substr(a, b - a) : ".") / program;
        std::error_code ec;
        if (fs::is_regular_file(cand, ec) && ::access(cand.c_str(), X_OK) == 0) return fs::absolute(cand);
        a = b + 1;
    }
    return {};
}

std::vector<fs::path> clamdem_libraries(const fs::path& exe)
{
    std::vector<fs::path> libs;
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && fs::equivalent(self, exe, ec) && !ec) {
        std::ifstream maps("/proc/self/maps");
        std::string line;
        while (std::getline(maps, line)) {
            const std::size_t p = line.find('/');
            if (p == std::string::npos) continue;
            std::string f = line.substr(p);
            // A library replaced on disk since it was loaded: hash the file there now.
            const std::string deleted = " (deleted)";
            if (f.size() > deleted.size() && f.compare(f.size() - deleted.size(), deleted.size(), deleted) == 0)
                f.resize(f.size() - deleted.size());
            if (fs::path(f).filename().string().rfind("libclamdem", 0) == 0) libs.push_back(f);
        }
    }
    const fs::path lib = exe.parent_path() / ".." / "lib";
    if (fs::is_directory(lib, ec))
        for (const auto& e : fs::directory_iterator(lib, ec)) {
            const std::string n = e.path().filename().string();
            if (n.rfind("libclamdem", 0) == 0 && n.find(".so") != std::string::npos && e.is_regular_file(ec)) libs.push_back(e.path());
        }
    for (auto& l : libs) l = fs::weakly_canonical(l, ec);
    std::sort(libs.begin(), libs.end());
    libs.erase(std::unique(libs.begin(), libs.end()), libs.end());
    libs.erase(std::remove_if(libs.begin(), libs.end(), [](const fs::path& l) {
                   std::error_code e;
                   return !fs::is_regular_file(l, e);
               }),
               libs.end());
    return libs;
}

std::string program_fingerprint(const std::string& program)
{
    const fs::path exe = resolve_program(program);
    std::error_code ec;
    if (exe.empty() || !fs::is_regular_file(exe, ec)) return "program " + program + " (not found)";
    std::vector<fs::path> files{exe};
    for (const auto& l : clamdem_libraries(exe)) files.push_back(l);
    // Memoised by what would change on a rebuild, so that a study hashes its
    // executable once and not once per job.
    std::string memo_key;
    for (const auto& f : files) {
        const auto t = fs::last_write_time(f, ec).time_since_epoch().count();
        memo_key += f.string() + '\n' + std::to_string(fs::file_size(f, ec)) + '\n' + std::to_string(t) + '\n';
    }
    static std::mutex m;
    static std::map<std::string, std::string> memo;
    std::lock_guard<std::mutex> lock(m);
    auto it = memo.find(memo_key);
    if (it == memo.end()) it = memo.emplace(memo_key, files_fingerprint(files)).first;
    return "program " + exe.string() + " " + it->second;
}

std::vector<std::string> expand_command(const std::vector<std::string>& command, const fs::path& input,
                                        const fs::path& dir)
{
    std::vector<std::string> out;
    for (std::string t : command) {
        for (const auto& [tok, val] : {std::pair<std::string, std::string>{"{input}", input.string()},
                                       std::pair<std::string, std::string>{"{dir}", dir.string()}}) {
            for (std::size_t p = t.find(tok); p != std::string::npos; p = t.find(tok, p + val.size()))
                t.replace(p, tok.size(), val);
        }
        out.push_back(std::move(t));
    }
    return out;
}

namespace {

std::string log_tail(const fs::path& log, int lines)
{
    std::ifstream in(log, std::ios::binary);
    if (!in) return "    (no log)\n";
    std::deque<std::string> q;
    std::string l;
    while (std::getline(in, l)) {
        q.push_back(l);
        if (static_cast<int>(q.size()) > lines) q.pop_front();
    }
    if (q.empty()) return "    (log is empty)\n";
    std::string o;
    for (const auto& s : q) o += "    | " + s + "\n";
    return o;
}

bool read_summary(const fs::path& p, io::Json& out, std::string& why)
{
    if (!fs::exists(p)) {
        why = "it wrote no " + p.filename().string();
        return false;
    }
    try {
        out = io::read_json(p);
        return true;
    } catch (const std::exception& e) {
        why = std::string("its summary is not valid JSON: ") + e.what();
        return false;
    }
}

std::string now_iso()
{
    const std::time_t t = std::time(nullptr);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return b;
}

struct Running {
    std::size_t slot;  // index into unique keys
    pid_t pid;
    Clock::time_point start;
    bool killed = false;
};

}  // namespace

std::vector<RunResult> run_jobs(const std::vector<Job>& jobs, const RunnerOptions& opt)
{
    if (opt.cache_dir.empty()) throw std::invalid_argument("runner: cache_dir is not set");
    if (opt.parallel < 1) throw std::invalid_argument("runner: parallel must be >= 1");
    for (const Job& j : jobs) {
        if (j.command.empty()) throw std::invalid_argument("job '" + j.name + "': empty command");
        if (j.input_file.empty() || j.input_file.find('/') != std::string::npos || j.input_file == "." ||
            j.input_file == ".." || j.input_file == "log.txt" || j.input_file == "summary.json" ||
            j.input_file == "done" || j.input_file == "job.json")
            throw std::invalid_argument("job '" + j.name + "': input_file '" + j.input_file +
                                        "' must be a plain file name other than log.txt, summary.json, done, job.json");
    }
    const fs::path cache = fs::absolute(opt.cache_dir);
    fs::create_directories(cache);

    std::vector<RunResult> results(jobs.size());
    // Unique keys: the first job with a key runs, the others share its result.
    std::map<std::string, std::size_t> first_of;
    std::vector<std::size_t> unique;  // job indices that own a key
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        results[i].name = jobs[i].name;
        results[i].key = job_key(jobs[i]);
        results[i].dir = cache / results[i].key;
        if (first_of.emplace(results[i].key, i).second) unique.push_back(i);
    }

    const auto t0 = Clock::now();
    std::size_t n_done = 0, n_cached = 0, n_failed = 0, n_ran = 0;
    double ran_wall = 0;
    const std::size_t total = unique.size();
    std::vector<std::size_t> pending;
    bool refused = false;  // check refused a summary: no run starts after it
    // The check's answer; a check that throws refuses with the exception's text.
    const auto refusal = [&opt](const io::Json& summary) -> std::string {
        if (!opt.check) return {};
        try {
            return opt.check(summary);
        } catch (const std::exception& e) {
            return std::string("the summary check failed: ") + e.what();
        }
    };
    for (std::size_t i : unique) {
        RunResult& r = results[i];
        const fs::path done = r.dir / "done";
        if (fs::exists(done)) {
            std::string why;
            if (read_summary(r.dir / "summary.json", r.summary, why)) {
                const std::string no = refusal(r.summary);
                if (!no.empty()) {
                    r.status = RunStatus::failed;
                    r.summary = io::Json();
                    r.error = "run '" + r.name + "' (cached, " + (r.dir / "summary.json").string() + "): " + no + "\n";
                    ++n_failed;
                    if (opt.progress) *opt.progress << r.error << std::flush;
                    refused = true;
                    continue;
                }
                r.status = RunStatus::cached;
                try {
                    r.wall_s = io::read_json(done).at("wall_s").as_double();
                } catch (const std::exception&) {
                    r.wall_s = 0;
                }
                ++n_done;
                ++n_cached;
                continue;
            }
        }
        pending.push_back(i);
    }

    std::vector<Running> running;
    const auto progress = [&](std::size_t n_running) {
        if (!opt.progress) return;
        const double el = std::chrono::duration<double>(Clock::now() - t0).count();
        // After a refusal only the runs in flight are left; the others will not start.
        const std::size_t left = !refused ? total - n_done - n_failed : n_running;
        std::ostringstream s;
        s << "[" << opt.label << "] " << n_done << "/" << total << " done";
        if (n_cached) s << " (" << n_cached << " cached)";
        s << ", " << n_failed << " failed, " << n_running << " running";
        if (refused) s << ", " << total - n_done - n_failed - n_running << " not started (a summary was refused)";
        s << ", " << format_duration(el) << " elapsed";
        if (left > 0 && n_ran > 0) {
            const double mean = ran_wall / std::max<std::size_t>(1, n_ran);
            s << ", ~" << format_duration(mean * left / std::min<std::size_t>(opt.parallel, left)) << " left";
        }
        *opt.progress << s.str() << std::endl;
    };
    if (opt.progress && total > 0) progress(0);

    // Build the child's environment once.
    std::vector<std::string> env_store;
    for (char** e = environ; e && *e; ++e)
        if (opt.threads_per_job <= 0 || std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0) env_store.emplace_back(*e);
    if (opt.threads_per_job > 0) env_store.push_back("OMP_NUM_THREADS=" + std::to_string(opt.threads_per_job));
    std::vector<char*> envp;
    for (auto& s : env_store) envp.push_back(s.data());
    envp.push_back(nullptr);

    const auto fail = [&](RunResult& r, const std::string& why) {
        const fs::path log = r.dir / "log.txt";
        r.status = RunStatus::failed;
        r.summary = io::Json();
        r.error = "run '" + r.name + "' failed: " + why + "\n  log: " + log.string() + "\n" +
                  log_tail(log, opt.log_tail_lines);
        ++n_failed;
        if (opt.progress) *opt.progress << r.error << std::flush;
    };

    std::size_t next = 0;
    bool finished = false;  // a run ended since the last progress line
    while ((!refused && next < pending.size()) || !running.empty()) {
        while (!refused && next < pending.size() && static_cast<int>(running.size()) < opt.parallel) {
            const std::size_t i = pending[next++];
            RunResult& r = results[i];
            const Job& job = jobs[i];
            std::error_code ec;
            fs::remove_all(r.dir, ec);  // a partial earlier run
            fs::create_directories(r.dir);
            const fs::path input = r.dir / job.input_file;
            const auto argv_s = expand_command(job.command, input, r.dir);
            io::Json meta = io::Json::object();
            meta["name"] = job.name;
            meta["key"] = r.key;
            io::Json a = io::Json::array();
            for (const auto& t : argv_s) a.push_back(t);
            meta["argv"] = a;
            meta["started"] = now_iso();
            io::write_file_atomic(input, job.input_text);
            io::write_json(r.dir / "job.json", meta);
            std::vector<char*> argv;
            std::vector<std::string> argv_copy = argv_s;
            for (auto& s : argv_copy) argv.push_back(s.data());
            argv.push_back(nullptr);
            const std::string dir_s = r.dir.string(), log_s = (r.dir / "log.txt").string();
            const pid_t pid = ::fork();
            if (pid < 0) {
                fail(r, std::string("fork failed: ") + std::strerror(errno));
                continue;
            }
            if (pid == 0) {
                // Child: only async-signal-safe calls until exec.
                const int fd = ::open(log_s.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
                if (fd < 0) ::_exit(126);
                ::dup2(fd, 1);
                ::dup2(fd, 2);
                if (fd > 2) ::close(fd);
                const int nul = ::open("/dev/null", O_RDONLY);
                if (nul >= 0) {
                    ::dup2(nul, 0);
                    if (nul > 2) ::close(nul);
                }
                if (::chdir(dir_s.c_str()) != 0) ::_exit(126);
                ::execvpe(argv[0], argv.data(), envp.data());
                const char* m1 = "clamdem runner: cannot execute '";
                const char* m3 = "': ";
                const char* m4 = std::strerror(errno);
                (void)!::write(2, m1, std::strlen(m1));
                (void)!::write(2, argv[0], std::strlen(argv[0]));
                (void)!::write(2, m3, std::strlen(m3));
                (void)!::write(2, m4, std::strlen(m4));
                (void)!::write(2, "\n", 1);
                ::_exit(127);
            }
            running.push_back({i, pid, Clock::now()});
        }
        // A line after runs have finished, once their successors have
        // started (the running count is then the steady one, not the gap
        // between); runs that finish in one poll share the line.
        if (finished) {
            progress(running.size());
            finished = false;
        }
        // Poll the running children.
        bool any = false;
        for (std::size_t k = 0; k < running.size();) {
            Running& ru = running[k];
            int st = 0;
            const pid_t w = ::waitpid(ru.pid, &st, WNOHANG);
            const double wall = std::chrono::duration<double>(Clock::now() - ru.start).count();
            if (w == 0) {
                if (opt.timeout_s > 0 && wall > opt.timeout_s && !ru.killed) {
                    ::kill(ru.pid, SIGKILL);
                    ru.killed = true;
                }
                ++k;
                continue;
            }
            any = true;
            RunResult& r = results[ru.slot];
            r.wall_s = wall;
            if (w < 0) {
                fail(r, std::string("waitpid failed: ") + std::strerror(errno));
            } else if (ru.killed) {
                r.exit_code = 128 + SIGKILL;
                fail(r, "killed after the timeout of " + format_duration(opt.timeout_s));
            } else if (WIFSIGNALED(st)) {
                r.exit_code = 128 + WTERMSIG(st);
                fail(r, std::string("killed by signal ") + std::to_string(WTERMSIG(st)) + " (" +
                            strsignal(WTERMSIG(st)) + ")");
            } else {
                r.exit_code = WEXITSTATUS(st);
                std::string why;
                if (r.exit_code != 0) {
                    fail(r, "exit code " + std::to_string(r.exit_code) +
                                (r.exit_code == 127 ? " (command not found?)" : ""));
                } else if (!read_summary(r.dir / "summary.json", r.summary, why)) {
                    fail(r, "exit code 0 but " + why);
                } else {
                    io::Json stamp = io::Json::object();
                    stamp["wall_s"] = wall;
                    stamp["finished"] = now_iso();
                    io::write_json(r.dir / "done", stamp);
                    ran_wall += wall;
                    ++n_ran;
                    const std::string no = refusal(r.summary);
                    if (no.empty()) {
                        r.status = RunStatus::ran;
                        ++n_done;
                    } else {
                        fail(r, no + " (the run itself succeeded and stays cached)");
                        refused = true;
                    }
                }
            }
            running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
            finished = true;
        }
        if (!any && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (finished) progress(0);
    // After a refused summary, the runs that did not start.
    for (; next < pending.size(); ++next) {
        RunResult& r = results[pending[next]];
        r.status = RunStatus::skipped;
        r.error = "run '" + r.name + "' not started: the runner stopped at a refused summary\n";
    }
    // Jobs sharing a key take the owner's result under their own name.
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        const std::size_t o = first_of.at(results[i].key);
        if (o == i) continue;
        const std::string name = results[i].name;
        results[i] = results[o];
        results[i].name = name;
    }
    return results;
}

std::string failure_report(const std::vector<RunResult>& results)
{
    std::string o;
    std::size_t n = 0, skipped = 0;
    for (const auto& r : results)
        if (r.status == RunStatus::skipped) {
            ++skipped;
        } else if (!r.ok()) {
            ++n;
            o += r.error;
        }
    if (n + skipped == 0) return {};
    return std::to_string(n) + " of " + std::to_string(results.size()) + " runs failed" +
           (skipped ? " (" + std::to_string(skipped) + " more not started after it)" : "") + ":\n" + o;
}

}  // namespace dem::study
