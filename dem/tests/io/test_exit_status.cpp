// clamdem's exit status (dem/apps/clamdem/commands.hpp, ExitStatus): 0 done,
// 1 a run failed, 2 a bad command line, 3 bad input in a file.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

#ifdef CLAMDEM_EXE
namespace {
namespace fs = std::filesystem;

const fs::path& dir()
{
    static const fs::path d = [] {
        const fs::path p = fs::temp_directory_path() / "clamdem_test_exit_status";
        fs::remove_all(p);
        fs::create_directories(p);
        return p;
    }();
    return d;
}

// Runs clamdem with `args` (shell words) and returns its exit status; the
// output goes to dir()/log.txt.
int clamdem(const std::string& args)
{
    const std::string cmd = std::string("\"") + CLAMDEM_EXE + "\" " + args + " > \"" + (dir() / "log.txt").string() +
                            "\" 2>&1";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

std::string log()
{
    std::ifstream in(dir() / "log.txt");
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

const char* good_case = R"(materials:
  m: {density: 2600, shear_modulus: 1e8, poisson_ratio: 0.3}
interactions:
  - {pair: [m, m], restitution: 0.3, static_friction: 0.5, rolling_friction: 0}
particles:
  blocks:
    - {material: m, radius: 1e-3, spacing: 3e-3, origin: [0, 0, 0], counts: [1, 1, 1]}
time: {step: 1e-7, end: 1e-6}
threads: 1
)";
}  // namespace

TEST_CASE("clamdem exit status: 0 done, 1 a failed run, 2 a bad command line, 3 a bad input file", "[io][cli]")
{
    std::ofstream(dir() / "case.yaml") << good_case << "output: {directory: out}\n";
    CHECK(clamdem("--help") == 0);
    CHECK(clamdem("run \"" + (dir() / "case.yaml").string() + "\"") == 0);

    // 2: the command line.
    CHECK(clamdem("") == 2);
    CHECK(clamdem("nosuch") == 2);
    CHECK_THAT(log(), Catch::Contains("unknown command 'nosuch'"));
    CHECK(clamdem("run \"" + (dir() / "case.yaml").string() + "\" --frobnicate") == 2);
    CHECK_THAT(log(), Catch::Contains("unknown option '--frobnicate'"));
    CHECK(clamdem("calibrate study.yaml --parallel 0") == 2);
    CHECK_THAT(log(), Catch::Contains("--parallel needs a whole number in [1, 1024], got '0'") &&
                          Catch::Contains("see clamdem calibrate --help"));
    CHECK(clamdem("calibrate study.yaml --parallel") == 2);
    CHECK_THAT(log(), Catch::Contains("--parallel needs a value"));
    CHECK(clamdem("drop") == 2);
    CHECK_THAT(log(), Catch::Contains("give the drop YAML file"));
    CHECK(clamdem("bench --threads x") == 2);
    CHECK(clamdem("drop drop.yaml --orientation up") == 2);  // checked before the file is read
    CHECK_THAT(log(), Catch::Contains("--orientation: ") && Catch::Contains("'up'"));

    // 3: a file's content (or a missing file).
    CHECK(clamdem("run \"" + (dir() / "missing.yaml").string() + "\"") == 3);
    CHECK_THAT(log(), Catch::Contains("missing.yaml") && Catch::Contains("input error"));
    std::ofstream(dir() / "bad.yaml") << good_case << "colour: blue\n";
    CHECK(clamdem("run \"" + (dir() / "bad.yaml").string() + "\"") == 3);
    CHECK_THAT(log(), Catch::Contains("bad.yaml:10: colour: unknown key 'colour'"));
    std::ofstream(dir() / "big_step.yaml") << std::string(good_case).replace(std::string(good_case).find("1e-7"), 4, "1e-3");
    CHECK(clamdem("run \"" + (dir() / "big_step.yaml").string() + "\"") == 3);
    CHECK_THAT(log(), Catch::Contains("big_step.yaml:8: time.step") && Catch::Contains("exceeds the allowed"));
    CHECK(clamdem("bench --case a --threads 1 --steps 1 --dt 1e-5") == 3);  // the benchmark's step: an option
    CHECK_THAT(log(), Catch::Contains("--dt = 1e-05 s exceeds the allowed") && Catch::Contains("give a smaller --dt")
                          && !Catch::Contains("allow_unsafe"));
    std::ofstream(dir() / "batch.yaml") << "base: drop_qiuck.yaml\nheights: [0.95]\n";
    CHECK(clamdem("drop-batch \"" + (dir() / "batch.yaml").string() + "\"") == 3);
    CHECK_THAT(log(), Catch::Contains("batch.yaml:1: base: no such drop file: ") && Catch::Contains("drop_qiuck.yaml"));

    // 1: the run itself fails (its output folder cannot be made: a file is
    // in the way).
    std::ofstream(dir() / "in_the_way") << "a file\n";
    std::ofstream(dir() / "blocked.yaml") << good_case << "output: {directory: in_the_way/out}\n";
    CHECK(clamdem("run \"" + (dir() / "blocked.yaml").string() + "\"") == 1);
    CHECK_THAT(log(), Catch::Contains("clamdem: error: cannot create the output folder") &&
                          Catch::Contains("blocked.yaml: output.directory"));
    fs::remove_all(dir());
}
#endif
