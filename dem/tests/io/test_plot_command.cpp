// clamdem plot: an SVG plot of columns of a CSV or OpenFOAM .dat table.
#include "dem/io/svg_plot.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

#ifdef CLAMDEM_EXE
namespace {
namespace fs = std::filesystem;

int plot(const fs::path& dir, const std::string& args)
{
    const std::string cmd = std::string("cd \"") + dir.string() + "\" && \"" + CLAMDEM_EXE + "\" plot " + args +
                            " > log.txt 2>&1";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

std::string slurp(const fs::path& p)
{
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::size_t count(const std::string& s, const std::string& what)
{
    std::size_t n = 0;
    for (auto k = s.find(what); k != std::string::npos; k = s.find(what, k + 1)) ++n;
    return n;
}
}  // namespace

TEST_CASE("clamdem plot: columns of an OpenFOAM .dat table and of a CSV file, as SVG", "[io][cli][plot]")
{
    const fs::path dir = fs::temp_directory_path() / "clamdem_test_plot";
    fs::remove_all(dir);
    fs::create_directories(dir);
    // An OpenFOAM postProcessing file: comments, the last one names the columns.
    std::ofstream(dir / "loads.dat") << "# Fluid load [N]\n# Time\tFx\tFy\tFz\n"
                                        "0.001\t3\t4\t0\n0.002\t0\t0\t-2\n0.003\tnan\t1\t1\n";
    REQUIRE(plot(dir, "loads.dat --x Time --xscale 1e3 --y '|Fx,Fy,Fz|' --label '|F|' --y Fz --hline 4=limit") == 0);
    const std::string svg = slurp(dir / "loads.svg");  // default name: the table's, .svg
    CHECK(count(svg, "class=\"series\"") == 2);
    CHECK(count(svg, "class=\"refline\"") == 1);
    CHECK(count(svg, "class=\"legend-entry\"") == 3);
    CHECK_THAT(svg, Catch::Contains(">|F|<") && Catch::Contains(">Fz<") && Catch::Contains(">limit<"));
    // The same figure built here: |F| = 5, 2, nan (a gap) at t = 1, 2, 3 ms.
    dem::plot::Figure f;
    f.title = "loads.dat";
    f.x_axis.label = "Time";
    dem::plot::Series a, b;
    a.label = "|F|";
    a.x = b.x = {1, 2, 3};
    a.y = {5, 2, std::nan("")};
    b.label = "Fz";
    b.y = {0, -2, 1};
    f.series = {a, b};
    f.ref_lines.push_back(dem::plot::RefLine::horizontal(4, "limit"));
    CHECK(svg == dem::plot::render_svg(f));
    CHECK_THAT(slurp(dir / "log.txt"), Catch::Contains("; 1 point nan (gaps)"));

    // A CSV table, markers, an explicit output name.
    std::ofstream(dir / "sweep.csv") << "P_MPa,peak_F_N\n5,1.5\n10,3.1\n20,6.4\n";
    REQUIRE(plot(dir, "sweep.csv --x P_MPa --y peak_F_N --markers --output peak.svg") == 0);
    CHECK(count(slurp(dir / "peak.svg"), "class=\"marker\"") == 3);

    // Two tables laid over each other, a log x axis: each --y from each
    // table, the legend naming the table; the figure as built here.
    std::ofstream(dir / "sweep2.csv") << "P_MPa,peak_F_N\n5,1.2\n30,9.0\n";
    REQUIRE(plot(dir, "sweep.csv sweep2.csv --x P_MPa --y peak_F_N --label F --log-x --output both.svg") == 0);
    {
        dem::plot::Figure g;
        g.title = "sweep.csv, sweep2.csv";
        g.x_axis.label = "P_MPa";
        g.x_axis.log = true;
        g.y_axis.label = "F";
        dem::plot::Series p1, p2;
        p1.label = "F (sweep.csv)";
        p1.x = {5, 10, 20};
        p1.y = {1.5, 3.1, 6.4};
        p2.label = "F (sweep2.csv)";
        p2.x = {5, 30};
        p2.y = {1.2, 9.0};
        g.series = {p1, p2};
        CHECK(slurp(dir / "both.svg") == dem::plot::render_svg(g));
    }
    CHECK_THAT(slurp(dir / "log.txt"), Catch::Contains("both.svg (2 series from 2 tables, 5 rows)"));
    // A log axis leaves a point <= 0 out (a gap), and says so; a reference
    // line there is refused, naming the tables.
    std::ofstream(dir / "zero.csv") << "P_MPa,peak_F_N\n0,1\n2,0\n4,2\n";
    REQUIRE(plot(dir, "sweep.csv zero.csv --x P_MPa --y peak_F_N --log-x --log-y --output z.svg") == 0);
    CHECK_THAT(slurp(dir / "log.txt"), Catch::Contains("2 points <= 0 left out of the log axis"));
    CHECK(count(slurp(dir / "z.svg"), "class=\"series\"") == 2);
    CHECK(plot(dir, "sweep.csv zero.csv --x P_MPa --y peak_F_N --log-y --hline 0 --output z.svg") == 3);
    CHECK_THAT(slurp(dir / "log.txt"), Catch::Contains("sweep.csv, zero.csv: "));

    // Errors: the file and line, or the valid columns (exit 3); a bad command line (exit 2).
    CHECK(plot(dir, "loads.dat --x Time --y Fw") == 3);
    CHECK_THAT(slurp(dir / "log.txt"), Catch::Contains("loads.dat: no column 'Fw'; columns: Time, Fx, Fy, Fz"));
    std::ofstream(dir / "torn.dat") << "# t a\n1 2\n3\n";
    CHECK(plot(dir, "torn.dat --x t --y a") == 3);
    CHECK_THAT(slurp(dir / "log.txt"), Catch::Contains("torn.dat:3: 1 values, but the header names 2 columns"));
    std::ofstream(dir / "text.csv") << "t,a\n1,x\n";
    CHECK(plot(dir, "text.csv --x t --y a") == 3);
    CHECK_THAT(slurp(dir / "log.txt"), Catch::Contains("text.csv:2: column 'a': 'x' is not a number"));
    CHECK(plot(dir, "loads.dat --x Time") == 2);
    CHECK(plot(dir, "loads.dat --label L --y Fx --x Time") == 2);
    CHECK(plot(dir, "loads.dat --x Time --y Fx --xscale abc") == 2);
    fs::remove_all(dir);
}
#endif
