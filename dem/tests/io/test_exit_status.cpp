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
    CHECK(clamdem("compare m.yaml d.yaml --with-effect air_drag=1 --with-effect air_drag=2") == 2);
    CHECK_THAT(log(), Catch::Contains("--with-effect 'air_drag=2': the effect air_drag is already switched on (strength 1)"));
    CHECK(clamdem("compare m.yaml d.yaml --with-effect air_dreg=1") == 2);
    CHECK_THAT(log(), Catch::Contains("unknown effect 'air_dreg'; the effects are: "));
    CHECK(clamdem("synth s.yaml --with-effect measurement_chain=500") == 2);
    CHECK_THAT(log(), Catch::Contains("--with-effect: strength 500 of effect measurement_chain"));
    CHECK(clamdem("diagnose m.yaml d.yaml --bootstrap 0") == 2);
    CHECK_THAT(log(), Catch::Contains("--bootstrap needs a whole number in [20, 100000], got '0'"));
    CHECK(clamdem("diagnose m.yaml d.yaml --candidates air_dreg") == 2);
    CHECK_THAT(log(), Catch::Contains("--candidates: unknown effect 'air_dreg'"));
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

    // A clam surface from an STL, checked before any building: a cube of
    // side 50 in millimetres read as metres, and one with a face missing.
    auto cube_stl = [](const fs::path& file, double side, int faces) {
        std::ofstream o(file);
        o << "solid cube\n";
        // Each face: a corner, two edges (outward normal = e1 x e2).
        const double f[6][9] = {{0, 0, 0, 0, 1, 0, 1, 0, 0}, {0, 0, 1, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 1, 0, 0, 0, 0, 1},
                                {0, 1, 0, 0, 0, 1, 1, 0, 0}, {0, 0, 0, 0, 0, 1, 0, 1, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}};
        for (int k = 0; k < faces; ++k) {
            const double* c = f[k];
            auto v = [&](double a, double b) {
                o << "vertex " << side * (c[0] + a * c[3] + b * c[6]) << ' ' << side * (c[1] + a * c[4] + b * c[7]) << ' '
                  << side * (c[2] + a * c[5] + b * c[8]) << "\n";
            };
            o << "facet normal 0 0 0\nouter loop\n";
            v(0, 0), v(1, 0), v(1, 1);
            o << "endloop\nendfacet\nfacet normal 0 0 0\nouter loop\n";
            v(0, 0), v(1, 1), v(0, 1);
            o << "endloop\nendfacet\n";
        }
        o << "endsolid cube\n";
    };
    cube_stl(dir() / "mm.stl", 50, 6);
    std::ofstream(dir() / "clam_mm.yaml") << "name: c\ngeometry:\n  type: stl\n  outer_stl: mm.stl\n";
    CHECK(clamdem("build \"" + (dir() / "clam_mm.yaml").string() + "\"") == 3);
    CHECK_THAT(log(), Catch::Contains("clam_mm.yaml:4: geometry.outer_stl: ") && Catch::Contains("mm.stl is 50 m across with scale 1")
                          && Catch::Contains("accepted 0.001 to 1 m") && Catch::Contains("needs scale: 1e-3"));
    cube_stl(dir() / "open.stl", 0.05, 5);
    std::ofstream(dir() / "clam_open.yaml") << "name: c\ngeometry:\n  type: stl\n  outer_stl: open.stl\n";
    CHECK(clamdem("build \"" + (dir() / "clam_open.yaml").string() + "\"") == 3);
    CHECK_THAT(log(), Catch::Contains("clam_open.yaml:4: geometry.outer_stl: ") && Catch::Contains("open.stl: the surface is not closed"));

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
