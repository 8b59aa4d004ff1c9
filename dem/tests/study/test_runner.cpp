// The run executor: child processes, cache keys, failures with logs, resume.
#include "dem/study/hash.hpp"
#include "dem/study/runner.hpp"

#include "study_test_util.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <sstream>

using namespace dem::study;
using dem::study::test::slurp;
using dem::study::test::spit;
using dem::study::test::TempDir;

TEST_CASE("SHA-256 matches the FIPS 180-4 test vectors", "[study][runner]")
{
    CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    Sha256 h;  // incremental, across block boundaries
    const std::string a(1000, 'a');
    for (int i = 0; i < 1000; ++i) h.update(a);
    CHECK(h.hex() == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

namespace {
Job sh_job(const std::string& name, const std::string& script)
{
    Job j;
    j.name = name;
    j.input_text = script;
    j.input_file = "run.sh";
    j.command = {"/bin/sh", "{input}", "{dir}"};
    return j;
}
}  // namespace

TEST_CASE("Runner: results, failures with logs, cache keys", "[study][runner]")
{
    TempDir tmp("runner");
    const std::string count = (tmp / "count.txt").string();
    std::vector<Job> jobs;
    for (int i = 0; i < 3; ++i)
        jobs.push_back(sh_job("ok" + std::to_string(i), "echo ok" + std::to_string(i) + " >> " + count +
                                                            "\necho '{\"peak_force\": {\"measured\": " + std::to_string(i) +
                                                            ".5}}' > summary.json\n"));
    jobs.push_back(sh_job("exit3", "echo 'something went wrong' >&2\nexit 3\n"));
    jobs.push_back(sh_job("nosummary", "echo 'no summary here'\n"));
    jobs.push_back(sh_job("badjson", "echo '{\"a\": ' > summary.json\n"));
    jobs.push_back(sh_job("dir", "test \"$1\" = \"$(pwd)\" || exit 9\necho '{\"x\": 1}' > summary.json\n"));
    jobs.push_back(sh_job("ok1-again", jobs[1].input_text));  // same key as ok1: runs once

    std::ostringstream prog;
    RunnerOptions opt;
    opt.cache_dir = tmp / "cache";
    opt.parallel = 3;
    opt.progress = &prog;
    const auto res = run_jobs(jobs, opt);
    REQUIRE(res.size() == jobs.size());
    for (int i = 0; i < 3; ++i) {
        CHECK(res[i].status == RunStatus::ran);
        CHECK(res[i].summary.at("peak_force").at("measured").as_double() == Approx(i + 0.5));
        CHECK(std::filesystem::exists(res[i].dir / "done"));
        CHECK(res[i].dir == std::filesystem::absolute(opt.cache_dir) / res[i].key);
        CHECK(res[i].key.size() == 16);
    }
    CHECK(res[3].status == RunStatus::failed);
    CHECK(res[3].exit_code == 3);
    CHECK_THAT(res[3].error, Catch::Contains("exit code 3") && Catch::Contains("log.txt") &&
                                 Catch::Contains("something went wrong"));
    CHECK(!std::filesystem::exists(res[3].dir / "done"));
    CHECK(res[3].summary.is_null());
    CHECK_THAT(res[4].error, Catch::Contains("wrote no summary.json") && Catch::Contains("no summary here"));
    CHECK_THAT(res[5].error, Catch::Contains("not valid JSON"));
    CHECK(res[6].status == RunStatus::ran);
    CHECK(res[7].key == res[1].key);
    CHECK(res[7].name == "ok1-again");
    CHECK(res[7].summary.at("peak_force").at("measured").as_double() == Approx(1.5));
    CHECK(slurp(count).size() == 3 * 4);  // "okN\n" three times: the duplicate did not run again
    const std::string p = prog.str();
    CHECK_THAT(p, Catch::Contains("[runs] 0/7 done") && Catch::Contains("3 failed") && Catch::Contains("elapsed"));
    {   // Each line after a run has ended counts the runs going then: min(3, runs left).
        std::istringstream lines(p);
        int checked = 0;
        for (std::string l; std::getline(lines, l);) {
            int done = 0, total = 0, failed = 0, going = 0;
            if (std::sscanf(l.c_str(), "[runs] %d/%d done, %d failed, %d running", &done, &total, &failed, &going) != 4
                || done + failed == 0)
                continue;
            CHECK(going == std::min(3, total - done - failed));
            ++checked;
        }
        CHECK(checked >= 1);
    }
    CHECK_THAT(failure_report(res), Catch::Contains("3 of 8 runs failed") && Catch::Contains("run 'badjson' failed"));

    // Keys: the name does not matter, the input and the command do.
    Job a = jobs[0];
    a.name = "renamed";
    CHECK(job_key(a) == res[0].key);
    a.input_text += " ";
    CHECK(job_key(a) != res[0].key);
    a = jobs[0];
    a.command.push_back("x");
    CHECK(job_key(a) != res[0].key);
    a = jobs[0];
    a.salt = "v2";
    CHECK(job_key(a) != res[0].key);
}

TEST_CASE("Runner: an interrupted study resumes and repeats no finished run", "[study][runner]")
{
    TempDir tmp("resume");
    const std::string count = (tmp / "count.txt").string();
    const std::string gate = (tmp / "gate").string();
    std::vector<Job> jobs;
    for (int i = 0; i < 4; ++i)
        jobs.push_back(sh_job("r" + std::to_string(i), "echo r" + std::to_string(i) + " >> " + count + "\n" +
                                                           (i == 2 ? "test -f " + gate + " || exit 1\n" : "") +
                                                           "echo '{\"v\": " + std::to_string(10 * i) + "}' > summary.json\n"));
    RunnerOptions opt;
    opt.cache_dir = tmp / "cache";
    opt.parallel = 2;
    auto res = run_jobs(jobs, opt);
    CHECK(res[0].ok());
    CHECK(!res[2].ok());
    // A partial run of r3: its summary exists but the done stamp does not.
    std::filesystem::remove(res[3].dir / "done");
    spit(tmp / "gate", "");
    std::ostringstream prog;
    opt.progress = &prog;
    res = run_jobs(jobs, opt);
    for (int i = 0; i < 4; ++i) CHECK(res[i].ok());
    CHECK(res[0].status == RunStatus::cached);
    CHECK(res[1].status == RunStatus::cached);
    CHECK(res[2].status == RunStatus::ran);
    CHECK(res[3].status == RunStatus::ran);
    CHECK(res[2].summary.at("v").as_int() == 20);
    // r0..r3 once, then only r2 and r3 again.
    std::istringstream lines(slurp(count));
    std::vector<std::string> l;
    for (std::string s; std::getline(lines, s);) l.push_back(s);
    REQUIRE(l.size() == 6);
    CHECK(std::count(l.begin(), l.end(), "r0") == 1);
    CHECK(std::count(l.begin(), l.end(), "r2") == 2);
    CHECK(std::count(l.begin(), l.end(), "r3") == 2);
    CHECK_THAT(prog.str(), Catch::Contains("(2 cached)"));
    // A third call runs nothing.
    res = run_jobs(jobs, opt);
    for (const auto& r : res) CHECK(r.status == RunStatus::cached);
    const std::string after = slurp(count);
    CHECK(std::count(after.begin(), after.end(), '\n') == 6);
}

TEST_CASE("Runner: a summary that check refuses stops the batch, and the run stays cached", "[study][runner]")
{
    TempDir tmp("check");
    const std::string count = (tmp / "count.txt").string();
    std::vector<Job> jobs;
    for (int i = 0; i < 5; ++i)  // r1 writes "w", not the "v" that the check wants
        jobs.push_back(sh_job("r" + std::to_string(i), "echo r" + std::to_string(i) + " >> " + count + "\necho '{\"" +
                                                           (i == 1 ? "w" : "v") + "\": " + std::to_string(i) +
                                                           "}' > summary.json\n"));
    RunnerOptions opt;
    opt.cache_dir = tmp / "cache";
    opt.parallel = 1;
    const auto want_v = [](const dem::io::Json& s) {
        return s.contains("v") ? std::string() : std::string("no key v");
    };
    opt.check = want_v;
    std::ostringstream prog;
    opt.progress = &prog;
    auto res = run_jobs(jobs, opt);
    CHECK_THAT(prog.str(), Catch::Contains("[runs] 1/5 done, 1 failed, 0 running, 3 not started (a summary was refused)"));
    const std::string after = prog.str().substr(prog.str().find("no key v"));
    CHECK_THAT(after, Catch::Contains("3 not started") && !Catch::Contains(" left"));  // nothing more will run
    opt.progress = nullptr;
    CHECK(res[0].status == RunStatus::ran);
    CHECK(res[1].status == RunStatus::failed);
    CHECK_THAT(res[1].error, Catch::Contains("run 'r1' failed: no key v (the run itself succeeded"));
    for (int i = 2; i < 5; ++i) {
        CHECK(res[i].status == RunStatus::skipped);
        CHECK(!res[i].ok());
    }
    CHECK(slurp(count) == "r0\nr1\n");  // nothing started after the refused run
    CHECK_THAT(failure_report(res), Catch::StartsWith("1 of 5 runs failed (3 more not started after it):\nrun 'r1' failed"));
    // Without the check r1 is found in the cache, the others run.
    opt.check = nullptr;
    res = run_jobs(jobs, opt);
    CHECK(res[1].status == RunStatus::cached);
    for (int i = 2; i < 5; ++i) CHECK(res[i].status == RunStatus::ran);
    CHECK(slurp(count) == "r0\nr1\nr2\nr3\nr4\n");
    // With it, the cached r1 is refused as well; the other cached runs pass.
    opt.check = want_v;
    res = run_jobs(jobs, opt);
    CHECK(res[0].status == RunStatus::cached);
    CHECK(res[1].status == RunStatus::failed);
    CHECK_THAT(res[1].error, Catch::Contains("run 'r1' (cached, ") && Catch::Contains("no key v"));
    for (int i = 2; i < 5; ++i) CHECK(res[i].status == RunStatus::cached);
    CHECK(failure_report(res).rfind("1 of 5 runs failed:", 0) == 0);
    // A check that throws refuses with the exception's text.
    opt.check = [](const dem::io::Json& s) -> std::string {
        (void)s.at("v");  // throws on r1's summary
        return {};
    };
    res = run_jobs(jobs, opt);
    CHECK(res[0].ok());
    CHECK(res[1].status == RunStatus::failed);
    CHECK_THAT(res[1].error, Catch::Contains("the summary check failed: "));
}

TEST_CASE("Runner: after a refused summary the runs in flight finish, and no more start", "[study][runner]")
{
    TempDir tmp("check_parallel");
    const std::string gate = (tmp / "gate").string();
    std::vector<Job> jobs;
    // r0: refused at once (and opens the gate); r1: in flight beside it, ends
    // 0.3 s after the gate opens; r2, r3 and r3's twin (the same key): not started.
    jobs.push_back(sh_job("r0", "touch " + gate + "\necho '{\"w\": 0}' > summary.json\n"));
    jobs.push_back(sh_job("r1", "while [ ! -f " + gate + " ]; do sleep 0.05; done\nsleep 0.3\necho '{\"v\": 1}' > summary.json\n"));
    jobs.push_back(sh_job("r2", "echo '{\"v\": 2}' > summary.json\n"));
    jobs.push_back(sh_job("r3", "echo '{\"v\": 3}' > summary.json\n"));
    jobs.push_back(sh_job("r3-twin", jobs[3].input_text));
    RunnerOptions opt;
    opt.cache_dir = tmp / "cache";
    opt.parallel = 2;
    opt.check = [](const dem::io::Json& s) { return s.contains("v") ? std::string() : std::string("no key v"); };
    const auto res = run_jobs(jobs, opt);
    CHECK(res[0].status == RunStatus::failed);
    CHECK(res[1].status == RunStatus::ran);
    CHECK(res[1].summary.at("v").as_int() == 1);
    for (int i = 2; i < 5; ++i) CHECK(res[i].status == RunStatus::skipped);
    CHECK(res[4].name == "r3-twin");
    CHECK(!std::filesystem::exists(res[2].dir));  // never started
    CHECK_THAT(failure_report(res), Catch::StartsWith("1 of 5 runs failed (3 more not started after it):"));
}

TEST_CASE("Runner: N at a time, timeouts, missing programs, thread setting", "[study][runner]")
{
    TempDir tmp("parallel");
    // Each job waits until all three have started: passes only if they run concurrently.
    const std::string d = tmp.path().string();
    std::vector<Job> jobs;
    for (int i = 0; i < 3; ++i)
        jobs.push_back(sh_job("p" + std::to_string(i),
                              "touch " + d + "/started" + std::to_string(i) +
                                  "\nn=0\nwhile [ $n -lt 200 ]; do\n"
                                  "  [ -f " + d + "/started0 ] && [ -f " + d + "/started1 ] && [ -f " + d +
                                  "/started2 ] && break\n  sleep 0.05; n=$((n+1))\ndone\n"
                                  "[ $n -lt 200 ] || exit 5\n"
                                  "echo \"{\\\"omp\\\": \\\"$OMP_NUM_THREADS\\\"}\" > summary.json\n"));
    RunnerOptions opt;
    opt.cache_dir = tmp / "cache";
    opt.parallel = 3;
    opt.threads_per_job = 2;
    const auto res = run_jobs(jobs, opt);
    for (const auto& r : res) {
        CHECK(r.ok());
        if (r.ok()) CHECK(r.summary.at("omp").as_string() == "2");
    }

    Job slow = sh_job("slow", "sleep 5\necho '{}' > summary.json\n");
    Job missing;
    missing.name = "missing";
    missing.command = {"no-such-program-clamdem-test", "{input}"};
    opt.timeout_s = 0.3;
    const auto r2 = run_jobs({slow, missing}, opt);
    CHECK(!r2[0].ok());
    CHECK_THAT(r2[0].error, Catch::Contains("timeout"));
    CHECK(!r2[1].ok());
    CHECK(r2[1].exit_code == 127);
    CHECK_THAT(r2[1].error, Catch::Contains("cannot execute 'no-such-program-clamdem-test'"));

    Job bad = slow;
    bad.input_file = "a/b";
    CHECK_THROWS_AS(run_jobs({bad}, opt), std::invalid_argument);
    CHECK(expand_command({"x", "--out={dir}/o", "{input}"}, "/i.yaml", "/d") ==
          std::vector<std::string>{"x", "--out=/d/o", "/i.yaml"});
    CHECK(format_duration(0.5) == "0.5 s");  // a timeout below 1 s
    CHECK(format_duration(3.25) == "3.25 s");
    CHECK(format_duration(41) == "41 s");
    CHECK(format_duration(185) == "3 min 05 s");
}

TEST_CASE("Runner: cache keys see the content of depends files and of the program", "[study][runner][cache_key]")
{
    namespace fs = std::filesystem;
    TempDir tmp("key");
    // A depends file (e.g. the model's particles.csv): its content, not only its path, enters the key.
    spit(tmp / "particles.csv", "id,x\n1,0\n");
    Job j = sh_job("a", "echo '{}' > summary.json\n");
    const std::string k0 = job_key(j);
    j.depends = {tmp / "particles.csv"};
    const std::string k1 = job_key(j);
    CHECK(k1 != k0);
    spit(tmp / "particles.csv", "id,x\n1,1\n");  // same size, other content
    const std::string k2 = job_key(j);
    CHECK(k2 != k1);
    spit(tmp / "particles.csv", "id,x\n1,0\n");
    CHECK(job_key(j) == k1);
    j.depends = {tmp / "missing.csv"};
    CHECK_THROWS_WITH(job_key(j), Catch::Contains("missing.csv") && Catch::Contains("cannot be read"));

    // files_fingerprint: content and path.
    const std::string f1 = files_fingerprint({tmp / "particles.csv"});
    CHECK(f1.size() == 64);
    CHECK(files_fingerprint({tmp / "particles.csv"}) == f1);
    spit(tmp / "particles.csv", "id,x\n1,2\n");
    CHECK(files_fingerprint({tmp / "particles.csv"}) != f1);
    spit(tmp / "copy.csv", "id,x\n1,0\n");
    CHECK(files_fingerprint({tmp / "copy.csv"}) != f1);

    // A program "rebuilt" at the same path, in the build layout bin/ + lib/libclamdem.so:
    // the salt changes with the executable and with the library.
    spit(tmp / "build/bin/clamdem", "#!/bin/sh\necho v1\n");
    spit(tmp / "build/lib/libclamdem.so", "library v1");
    fs::permissions(tmp / "build/bin/clamdem", fs::perms::owner_all);
    const std::string exe = (tmp / "build/bin/clamdem").string();
    const auto libs = clamdem_libraries(exe);
    REQUIRE(libs.size() == 1);
    CHECK(libs[0] == fs::canonical(tmp / "build/lib/libclamdem.so"));
    const std::string s1 = program_fingerprint(exe);
    CHECK_THAT(s1, Catch::StartsWith("program " + exe + " "));
    CHECK(program_fingerprint(exe) == s1);  // memoised, and stable
    spit(tmp / "build/bin/clamdem", "#!/bin/sh\necho version 2\n");
    const std::string s2 = program_fingerprint(exe);
    CHECK(s2 != s1);
    spit(tmp / "build/lib/libclamdem.so", "library version 2");
    const std::string s3 = program_fingerprint(exe);
    CHECK(s3 != s2);
    // The salt of a job makes the key differ.
    j.depends.clear();
    j.salt = s1;
    const std::string ks1 = job_key(j);
    j.salt = s3;
    CHECK(job_key(j) != ks1);

    // A program on PATH is found there; a missing one is named.
    CHECK(resolve_program("sh").is_absolute());
    CHECK(resolve_program("sh").filename() == "sh");
    CHECK(resolve_program("no-such-program-clamdem-test").empty());
    CHECK_THAT(program_fingerprint("no-such-program-clamdem-test"), Catch::Contains("(not found)"));
    // This test program loads libclamdem (a shared library): it is found from /proc/self/maps.
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto mine = clamdem_libraries(self);
        REQUIRE(!mine.empty());
        CHECK_THAT(mine[0].filename().string(), Catch::StartsWith("libclamdem"));
    }
}
