// clamdem calibrate end to end: the paper's tables (analysis only) and a
// runnable chain PB -> steepest -> BBD -> optimum -> verification on a small
// awk "model", with caching; plus the input template and JSON paths.
#include "dem/core/types.hpp"
#include "dem/io/json.hpp"
#include "dem/study/calibration.hpp"
#include "dem/study/input_template.hpp"

#include "study_test_util.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <tuple>
#include <vector>
#include <yaml-cpp/yaml.h>

using namespace dem::study;
using dem::study::test::slurp;
using dem::study::test::spit;
using dem::study::test::TempDir;

namespace {
// The report's number format (%.4g unless told).
std::string fmt4(double v, int sig = 4)
{
    char b[48];
    std::snprintf(b, sizeof b, "%.*g", sig, v);
    return b;
}
}  // namespace

TEST_CASE("Input template: values set at key paths, clear errors", "[study][calibrate]")
{
    const std::string base = "time: {step: 1e-7, end: 0.01}\n"
                             "bonds:\n  types:\n    - {pair: [shell, shell], normal_strength: 1, shear_strength: 2}\n"
                             "    - {pair: [shell, flesh], normal_strength: 3}\n"
                             "walls:\n  - {name: plate, velocity: [0, 0, 0]}\n";
    const std::string out = substitute_yaml(base, "drop.yaml",
                                            {{"bonds.types[pair=shell,flesh].normal_strength", 2.2e8},
                                             {"time.end", 0.02},
                                             {"walls.0.velocity.2", -5.05}});
    const YAML::Node n = YAML::Load(out);
    CHECK(n["bonds"]["types"][1]["normal_strength"].as<double>() == 2.2e8);
    CHECK(n["bonds"]["types"][0]["normal_strength"].as<double>() == 1);
    CHECK(n["time"]["end"].as<double>() == 0.02);
    CHECK(n["time"]["step"].as<double>() == 1e-7);
    CHECK(n["walls"][0]["velocity"][2].as<double>() == -5.05);
    CHECK_THROWS_WITH(substitute_yaml(base, "drop.yaml", {{"time.ned", 1}}),
                      Catch::Contains("drop.yaml: key 'time.ned': no key 'ned' at 'time', which holds: step, end"));
    CHECK_THROWS_WITH(substitute_yaml(base, "drop.yaml", {{"bonds.types[pair=flesh,flesh].normal_strength", 1}}),
                      Catch::Contains("pair = flesh,flesh") && Catch::Contains("found: shell,shell; shell,flesh"));
    CHECK_THROWS_AS(substitute_yaml(base, "drop.yaml", {{"bonds.types", 1}}), dem::InputError);

    const auto j = dem::io::parse_json(R"({"peak_force": {"measured": 4.5, "raw": [1, 2]}})", "s.json");
    CHECK(json_at_path(j, "peak_force.measured").as_double() == 4.5);
    CHECK(json_at_path(j, "peak_force.raw.1").as_int() == 2);
    CHECK_THROWS_WITH(json_at_path(j, "peak_force.filtered"),
                      Catch::Contains("no 'filtered' at 'peak_force' (it holds: measured, raw)"));
}

TEST_CASE("calibrate: the paper's tables, analysed and flagged", "[study][calibrate]")
{
    TempDir tmp("paper");
    for (const char* t : {"table4_plackett_burman.csv", "table5_steepest_ascent.csv", "table6_box_behnken_as_printed.csv"})
        spit(tmp / t, slurp(dem::study::test::reference(t)));
    const std::string factors =
        "factors:\n"
        "  - {name: X1, low: 1e11, high: 1e12}\n  - {name: X2, low: 1e15, high: 5e15, fixed: 3e15}\n"
        "  - {name: X3, low: 4e12, high: 4e13}\n  - {name: X4, low: 4e7, high: 4e8, fixed: 2.2e8}\n"
        "  - {name: X5, low: 1e11, high: 9e12, fixed: 4.55e12}\n  - {name: X6, low: 1e11, high: 9e12}\n"
        "  - {name: X7, low: 1e6, high: 9e7}\n  - {name: X8, low: 1e6, high: 9e7, fixed: 4.55e7}\n";
    const std::string head = "target: {value: 4.67, unit: N}\nresponse: {name: F_sim_N}\noutput: out\n" + factors;
    const std::string stages =
        "stages:\n"
        "  - {name: screening, type: pb, table: table4_plackett_burman.csv}\n"
        "  - {name: path, type: steepest, factors: [X7, X3, X1, X6], table: table5_steepest_ascent.csv, units: actual}\n"
        "  - name: surface\n    type: bbd\n    factors: [X1, X3, X6, X7]\n    box_from: path\n"
        "    table: table6_box_behnken_as_printed.csv\n";
    // As printed: the study stops with the design check's findings.
    spit(tmp / "printed.yaml", head + stages);
    std::ostringstream log;
    CHECK_THROWS_WITH(run_calibration(tmp / "printed.yaml", {}, log),
                      Catch::Contains("stage 'surface': the table is not a valid design") &&
                          Catch::Contains("runs 3 and 16 are all (0,-1,0,-1)") && Catch::Contains("corrections"));
    // The reports are still written, with the findings that stopped the study.
    const std::string stopped = slurp(tmp / "out/report.html");
    CHECK_THAT(stopped, Catch::Contains("<td class=\"fail\">duplicated run: runs 3 and 16 are all (0,-1,0,-1)") &&
                            Catch::Contains("<p class=\"fail\">The study stopped here: stage &#39;surface&#39;"));
    CHECK_THAT(slurp(tmp / "out/report.md"), Catch::Contains("The study stopped here"));
    // With the corrections.
    spit(tmp / "fixed.yaml", head + stages +
                                 "    corrections:\n      - {run: 16, coded: [0, -1, 0, 1]}\n      - {run: 19, coded: [0, 0, 0, 0]}\n"
                                 "  - {name: optimum, type: optimise, from: surface}\n");
    CHECK(run_calibration(tmp / "fixed.yaml", {}, log) == 0);
    const auto pb = dem::io::read_json(tmp / "out/screening/analysis.json");
    CHECK(pb.at("effects").at(0).at("factor").as_string() == "X7");
    CHECK(pb.at("effects").at(7).at("factor").as_string() == "X4");
    const auto path = dem::io::read_json(tmp / "out/path/analysis.json");
    CHECK(path.at("best_run").as_int() == 2);
    CHECK(path.at("best_actual").at("X1").as_double() == Approx(2.8e11));
    const auto bbd = dem::io::read_json(tmp / "out/surface/analysis.json");
    CHECK(bbd.at("design_check").size() == 0);
    const auto& c = bbd.at("coefficients");
    CHECK(c.at(3).at("term").as_string() == "X6");
    CHECK(c.at(3).at("coded").as_double() == Approx(0.31).margin(0.005));
    CHECK(c.at(9).at("term").as_string() == "X3X7");
    CHECK(c.at(9).at("coded").as_double() == Approx(0.17).margin(0.005));
    const auto opt = dem::io::read_json(tmp / "out/optimum/analysis.json");
    CHECK(opt.at("predicted").as_double() == Approx(4.67).margin(1e-3));
    for (const char* f : {"report.md", "screening/pareto.svg", "surface/contour_X1_X3.svg", "surface/residuals.svg",
                          "surface/predicted_vs_actual.svg", "surface/design.csv", "surface/anova.csv", "path/path.svg"})
        CHECK(std::filesystem::exists(tmp / "out" / f));
    const std::string md = slurp(tmp / "out/report.md");
    CHECK_THAT(md, Catch::Contains("run 16: (0,-1,0,-1) -> (0,-1,0,+1)"));

    // Study-file errors name the file, line and key.
    spit(tmp / "bad.yaml", head + "stages:\n  - {name: s, type: bbd, centre: 3}\n");
    CHECK_THROWS_WITH(run_calibration(tmp / "bad.yaml", {}, log),
                      Catch::Contains("bad.yaml:14: stages[0].centre: unknown key 'centre' for a bbd stage") &&
                          Catch::Contains("centre_points"));
    spit(tmp / "bad2.yaml", head + "stages:\n  - {name: s, type: bbd, factors: [X1, X9]}\n");
    CHECK_THROWS_WITH(run_calibration(tmp / "bad2.yaml", {}, log), Catch::Contains("unknown factor 'X9'"));
    // A fit of another column (response_column) has no target: no optimum from it, no path from its effects.
    spit(tmp / "bad_e.yaml", head + stages +
                                 "    allow_design_errors: true\n    response_column: relative_error_percent\n"
                                 "  - {name: optimum, type: optimise, from: surface}\n");
    CHECK_THROWS_WITH(run_calibration(tmp / "bad_e.yaml", {}, log),
                      Catch::Contains("bad_e.yaml:23: stages[3].from: stage 'surface' fits the column 'relative_error_percent', "
                                      "not the study's response 'F_sim_N'"));
    spit(tmp / "bad_e2.yaml", head + "stages:\n  - {name: screening, type: pb, table: table4_plackett_burman.csv, "
                                     "response_column: run}\n"
                                     "  - {name: path, type: steepest, from: screening, factors: [X7, X3]}\n");
    CHECK_THROWS_WITH(run_calibration(tmp / "bad_e2.yaml", {}, log), Catch::Contains("its effects point nowhere near the target"));
    spit(tmp / "bad3.yaml", head + "stages:\n  - {name: s, type: pb}\n");
    CHECK_THROWS_WITH(run_calibration(tmp / "bad3.yaml", {}, log), Catch::Contains("response.command is not set"));
}

TEST_CASE("calibrate: a runnable chain PB -> steepest -> BBD -> optimum -> verify, cached", "[study][calibrate]")
{
    TempDir tmp("chain");
    // The "model": F = 3 + 2a - 1.5a^2 + 0.5b + 0.3ab + 0.1c (+ a tiny wiggle), d inert.
    spit(tmp / "model.sh",
         "#!/bin/sh\n"
         "echo run >> ../../../count.txt\n"
         "awk '{gsub(\":\",\"\",$1); v[$1]=$2} END {a=v[\"a\"]; b=v[\"b\"]; c=v[\"c\"];"
         " f=3+2*a-1.5*a*a+0.5*b+0.3*a*b+0.1*c+0.002*sin(137*a+71*b+29*c);"
         " printf \"{\\\"peak_force\\\": {\\\"measured\\\": %.12g}}\\n\", f}' \"$1\" > summary.json\n");
    spit(tmp / "base.yaml", "model:\n  a: 0\n  b: 0\n  c: 0\n  d: 0\n");  // block style: one key a line for awk
    const std::string study =
        "target: {value: 4.0, uncertainty: 0.05}\n"
        "output: out\n"
        "factors:\n"
        "  - {name: A, key: model.a, low: 0, high: 0.4}\n"
        "  - {name: B, key: model.b, low: 0, high: 0.4}\n"
        "  - {name: C, key: model.c, low: 0, high: 1}\n"
        "  - {name: D, key: model.d, low: 0, high: 1}\n"
        "response:\n  name: F\n  base: base.yaml\n  command: [/bin/sh, model.sh, '{input}']\n"
        "  observable: peak_force.measured\n  parallel: 2\n"
        "stages:\n"
        "  - {name: screening, type: pb, runs: 12}\n"
        "  - {name: path, type: steepest, from: screening, factors: [A, B, C], steps: 6, step: 0.5, clamp: false}\n"
        "  - {name: surface, type: bbd, factors: [A, B, C], centre_points: 3, box_from: path}\n"
        "  - {name: optimum, type: optimise, from: surface}\n"
        "  - {name: check, type: verify, from: optimum}\n";
    spit(tmp / "study.yaml", study);
    // The model script is run from the run directory: give it an absolute path.
    std::string s = slurp(tmp / "study.yaml");
    s.replace(s.find("model.sh"), 8, (tmp / "model.sh").string());
    spit(tmp / "study.yaml", s);
    std::ostringstream log;
    REQUIRE(run_calibration(tmp / "study.yaml", {}, log) == 0);
    INFO(log.str());
    const auto pb = dem::io::read_json(tmp / "out/screening/analysis.json");
    CHECK(pb.at("effects").at(0).at("factor").as_string() == "A");
    CHECK(pb.at("effects").at(3).at("factor").as_string() == "D");
    const auto path = dem::io::read_json(tmp / "out/path/analysis.json");
    CHECK(path.at("ascent").as_bool());  // the screening mean is below 4.0
    const auto v = dem::io::read_json(tmp / "out/check/analysis.json");
    CHECK(v.at("relative_error").as_double() < 0.01);
    CHECK(v.at("inside_prediction_interval").as_bool());
    {
        // The HTML report's verification section: the simulated value, its error, inside the PI.
        const std::string html = slurp(tmp / "out/report.html");
        CHECK_THAT(html, Catch::Contains("<h2>Stage check (verification run)</h2>") &&
                             Catch::Contains("<td class=\"ok\">" + fmt4(v.at("simulated").as_double()) + "</td>") &&
                             Catch::Contains("<td>" + fmt4(100 * v.at("relative_error").as_double(), 3) + "</td>") &&
                             Catch::Contains("inside the PI</th>") && Catch::Contains("<img src=\"surface/contour_A_B.svg\""));
    }
    const std::string runs1 = slurp(tmp / "count.txt");
    // 11 + 7 + 13 unique BBD points (3 centre replicates run once) + 1, less points that coincide.
    const auto n1 = std::count(runs1.begin(), runs1.end(), '\n');
    CHECK(n1 >= 25);
    CHECK(n1 <= 32);
    // PB-12 on 4 factors repeats one point: it runs once.
    CHECK_THAT(log.str(), Catch::Contains("[screening] 11/11 done"));
    // A second call repeats nothing.
    std::ostringstream log2;
    REQUIRE(run_calibration(tmp / "study.yaml", {}, log2) == 0);
    const std::string runs2 = slurp(tmp / "count.txt");
    CHECK(std::count(runs2.begin(), runs2.end(), '\n') == n1);
    CHECK_THAT(log2.str(), Catch::Contains("(11 cached)"));
    // Static errors of the study are found before it writes anything: the
    // report of the finished study stays as it was.
    const std::string report = slurp(tmp / "out/report.md");
    std::string typo = s;
    typo.replace(typo.find("key: model.b"), 12, "key: model.bb");
    spit(tmp / "typo.yaml", typo);
    CHECK_THROWS_WITH(run_calibration(tmp / "typo.yaml", {}, log2),
                      Catch::Contains("typo.yaml:5: factors[1].key: ") && Catch::Contains("no key 'bb'"));
    std::string runs13 = s;
    runs13.replace(runs13.find("runs: 12"), 8, "runs: 13");
    spit(tmp / "runs13.yaml", runs13);
    CHECK_THROWS_WITH(run_calibration(tmp / "runs13.yaml", {}, log2),
                      Catch::Contains("runs13.yaml:15: stages[0].runs: Plackett-Burman: runs must be 12, 20 or 24, got 13"));
    CHECK(slurp(tmp / "out/report.md") == report);
    // A failing model is reported with its log, not turned into a missing value.
    spit(tmp / "model.sh", "#!/bin/sh\necho 'model exploded' >&2\nexit 4\n");
    spit(tmp / "study2.yaml", s.substr(0, s.find("stages:")) + "stages:\n  - {name: screening, type: factorial, factors: [A, B, D]}\n");
    CHECK_THROWS_WITH(run_calibration(tmp / "study2.yaml", {}, log2),
                      Catch::Contains("runs failed") && Catch::Contains("exit code 4") && Catch::Contains("model exploded"));
}

TEST_CASE("calibrate: report.html of the paper-tables study", "[study][calibrate][report]")
{
    namespace fs = std::filesystem;
    // The tutorial's study as it is, on its tables (tutorials/clamdem/calibration).
    TempDir tmp("report");
    const fs::path tut = fs::path(CLAMDEM_REFERENCE_DIR).parent_path();
    spit(tmp / "paper_tables.yaml", slurp(tut / "paper_tables.yaml"));
    for (const char* t : {"table4_plackett_burman.csv", "table5_steepest_ascent.csv", "table6_box_behnken_as_printed.csv"})
        spit(tmp / "tables" / t, slurp(tut / "tables" / t));
    std::ostringstream log;
    REQUIRE(run_calibration(tmp / "paper_tables.yaml", {}, log) == 0);
    const fs::path out = tmp / "results/paper_tables";
    REQUIRE(fs::exists(out / "report.html"));
    const std::string html = slurp(out / "report.html");
    INFO(log.str());

    // A section per stage.
    for (const char* h : {"<h1>Calibration report: Xu et al. 2025, Tables 4-6</h1>", "<h2>Factors</h2>",
                          "<h2>Stage screening (Plackett-Burman screening)</h2>",
                          "<h2>Stage path (path of steepest ascent/descent)</h2>",
                          "<h2>Stage surface_as_printed (Box-Behnken response surface)</h2>",
                          "<h2>Stage surface (Box-Behnken response surface)</h2>", "<h2>Stage optimum (optimiser)</h2>",
                          "<h2>Summary</h2>"})
        CHECK_THAT(html, Catch::Contains(h));

    // Screening: the paper's ranking, the effects table with the numbers of analysis.json.
    // The screening model as a whole is not significant (F(8, 3) = 5.64, p = 0.091 by an
    // independent recomputation), which the paper's "p < 0.01" for four factors hides.
    CHECK_THAT(html, Catch::Contains("<p>The main-effects model as a whole: F(8, 3) = 5.636, p = 0.0913 (not significant "
                                     "at 5 %). Ranking by |effect|: X7, X3, X1, X6, X8, X5, X2, X4.</p>"));
    const auto pb = dem::io::read_json(out / "screening/analysis.json");
    const auto& e0 = pb.at("effects").at(0);
    CHECK_THAT(html, Catch::Contains("<tr><td>1</td><td>X7</td><td>1e+06</td><td>9e+07</td><td>" +
                                     fmt4(e0.at("effect").as_double()) + "</td><td>" + fmt4(e0.at("coefficient").as_double())));
    char p7[32];  // X7 is the only effect with p < 0.05 (README): marked
    std::snprintf(p7, sizeof p7, "%.4f", e0.at("p").as_double());
    CHECK(e0.at("p").as_double() < 0.05);
    CHECK_THAT(html, Catch::Contains(std::string("<td class=\"ok\">") + p7 + "</td><td>" +
                                     fmt4(e0.at("contribution_percent").as_double(), 3) + "</td></tr>"));
    // The design table in coded and actual units.
    CHECK_THAT(html, Catch::Contains("<th>X1 coded</th>") && Catch::Contains("<th>X7 actual (Pa)</th>"));
    // p values against an exact rational least-squares recomputation (session
    // 21, Python fractions + mpmath t tails): all eight factors (3 error df),
    // and the four largest with the other columns pooled (7 df).
    const auto p_of = [](const dem::io::Json& a, const std::string& f) {
        for (const auto& e : a.at("effects").as_array())
            if (e.at("factor").as_string() == f) return e.at("p").as_double();
        return -1.0;
    };
    const auto pr = dem::io::read_json(out / "screening_reduced/analysis.json");
    CHECK(pb.at("df_error").as_double() == 3);
    CHECK(pr.at("df_error").as_double() == 7);
    for (const auto& [f, p8, p4] : std::vector<std::tuple<std::string, double, double>>{
             {"X1", 0.085325, 0.031914}, {"X3", 0.071750, 0.023487}, {"X6", 0.091907, 0.036308}, {"X7", 0.018388, 0.0016670}}) {
        INFO(f);
        CHECK(p_of(pb, f) == Approx(p8).epsilon(2e-5));
        CHECK(p_of(pr, f) == Approx(p4).epsilon(5e-5));
    }

    // Path: the best run marked; the path computed from the screening beside
    // the table, which does not follow it (Table 5 walks from all-low to
    // all-high; the steepest path descends from the centre).
    CHECK_THAT(html, Catch::Contains("<td class=\"ok\">2</td>") && Catch::Contains("Smallest error: run 2"));
    const std::string md = slurp(out / "report.md");
    CHECK_THAT(md, Catch::Contains("Path: steepest descent from (0, 0, 0, 0) in 5 steps of 0.4 coded units along the base "
                                   "factor X7, the others in proportion to their coefficients; per step: X7 -0.4, X3 -0.233393"));
    CHECK_THAT(md, Catch::Contains("| 5 | -1 | 1e+06 | -1 | 4e+12 | -1 | 1e+11 | -1 | 1e+11 |"));
    CHECK_THAT(md, Catch::Contains("The table's runs do not follow the computed path: run 6 lies 2 coded units from its "
                                   "nearest point."));
    CHECK_THAT(md, Catch::Contains("| 2 | -0.591 | 1.92e+07 | -0.5944 | 1.13e+13 | -0.6 | 2.8e+11 | -0.591 | 1.92e+12 | 4.7 | "
                                   "0.642 |"));  // e in %

    // Table 6 as printed: the design check's findings marked as failures.
    CHECK_THAT(html, Catch::Contains("<td class=\"fail\">duplicated run: runs 3 and 16 are all (0,-1,0,-1)") &&
                         Catch::Contains("(0,-1,0,+1)") && Catch::Contains("analysed anyway"));
    CHECK_THAT(html, Catch::Contains("<tr><td class=\"fail\">16</td><td>0</td><td>-1</td><td>0</td><td>-1</td>"));
    // The corrected table: the corrections, a clean check, the paper's coefficients.
    CHECK_THAT(html, Catch::Contains("<tr><td>16</td><td class=\"fail\">(0,-1,0,-1)</td><td class=\"ok\">(0,-1,0,+1)</td>"));
    CHECK_THAT(html, Catch::Contains("Design check: no problems found"));
    const auto bbd = dem::io::read_json(out / "surface/analysis.json");
    for (std::size_t t : {3u, 9u}) {
        const auto& c = bbd.at("coefficients").at(t);
        CHECK_THAT(html, Catch::Contains("<tr><td>" + c.at("term").as_string() + "</td><td>" + fmt4(c.at("coded").as_double()) +
                                         "</td>"));
    }
    CHECK(bbd.at("coefficients").at(3).at("coded").as_double() == Approx(0.31).margin(0.005));
    CHECK_THAT(html, Catch::Contains("<caption>ANOVA (partial sums of squares)</caption>") &&
                         Catch::Contains("<tr><td>Cor Total</td>") && Catch::Contains("<tr><td>Lack of Fit</td>"));
    CHECK_THAT(html, Catch::Contains("<tr><td>R²</td><td>" + fmt4(bbd.at("fit").at("r2").as_double()) + "</td></tr>"));
    CHECK_THAT(html, Catch::Contains("<td>Adequate precision</td>"));
    // The paper's printed intercept 3.37594 is the force model's intercept in
    // actual units (beside its coded coefficients), and its R^2 0.9600 and
    // adjusted R^2 0.9134 are those of the same design fitted to its E % column.
    CHECK(bbd.at("coefficients").at(0).at("actual").as_double() == Approx(3.37594).margin(5e-6));
    const auto e_fit = dem::io::read_json(out / "surface_E/analysis.json").at("fit");
    CHECK(e_fit.at("r2").as_double() == Approx(0.9600).margin(5e-5));
    CHECK(e_fit.at("adj_r2").as_double() == Approx(0.9134).margin(5e-5));
    CHECK(bbd.at("fit").at("r2").as_double() == Approx(0.9151).margin(5e-5));
    // The rest of the force model's statistics against the exact recomputation.
    CHECK(bbd.at("fit").at("pred_r2").as_double() == Approx(0.542657).epsilon(1e-5));
    CHECK(bbd.at("fit").at("press").as_double() == Approx(0.9442719).epsilon(1e-6));
    CHECK(bbd.at("fit").at("adeq_precision").as_double() == Approx(9.98932).epsilon(1e-5));
    const auto row = [&](const std::string& src) {
        for (const auto& r : bbd.at("anova").as_array())
            if (r.at("source").as_string() == src) return r;
        FAIL("no ANOVA row " << src);
        return bbd;
    };
    CHECK(row("Model").at("f").as_double() == Approx(9.23635).epsilon(1e-5));
    CHECK(row("Model").at("p").as_double() == Approx(2.2063e-4).epsilon(1e-4));
    CHECK(row("Lack of Fit").at("ss").as_double() == Approx(0.1566296).epsilon(1e-6));
    CHECK(row("Lack of Fit").at("df").as_double() == 10);
    CHECK(row("Lack of Fit").at("f").as_double() == Approx(1.67476).epsilon(1e-5));
    CHECK(row("Lack of Fit").at("p").as_double() == Approx(0.43110).epsilon(1e-4));
    CHECK(row("Pure Error").at("ss").as_double() == Approx(0.0187047).epsilon(1e-5));
    CHECK(row("Pure Error").at("df").as_double() == 2);
    // The optimum's canonical analysis: the corrected force surface has a
    // saddle inside the box (an independent recomputation gave coded (0.50,
    // 0.09, 0.46, 0.31), 4.789, eigenvalues -0.282, -0.159, -0.046, +0.028).
    const auto can = dem::io::read_json(out / "optimum/analysis.json").at("canonical");
    CHECK(can.at("nature").as_string() == "saddle point");
    CHECK(can.at("inside_box").as_bool());
    CHECK(can.at("stationary_response").as_double() == Approx(4.789).margin(5e-4));
    const double xs[] = {0.50, 0.09, 0.46, 0.31}, ev[] = {-0.282, -0.159, -0.046, 0.028};
    const char* fn[] = {"X1", "X3", "X6", "X7"};
    for (int k = 0; k < 4; ++k) {
        CHECK(can.at("stationary_coded").at(fn[k]).as_double() == Approx(xs[k]).margin(0.005));
        CHECK(can.at("eigenvalues").at(k).as_double() == Approx(ev[k]).margin(5e-4));
    }
    CHECK_THAT(html, Catch::Contains("The target is met on a whole 3-dimensional surface of settings"));
    // That stage's tables name its column and give no e (it has no target).
    const std::string e_csv = slurp(out / "surface_E/design.csv");
    CHECK_THAT(e_csv.substr(0, e_csv.find('\n')), Catch::EndsWith("X7_actual,relative_error_percent,predicted"));
    CHECK_THAT(html, Catch::Contains("<th>relative_error_percent</th><th>predicted</th></tr>"));

    // The plots the stages write, embedded by relative path, and present.
    for (const char* f : {"screening/pareto.svg", "path/path.svg", "surface/residuals.svg", "surface/predicted_vs_actual.svg",
                          "surface/contour_X1_X3.svg", "surface/contour_X6_X7.svg"}) {
        CHECK_THAT(html, Catch::Contains(std::string("<img src=\"") + f + "\""));
        CHECK(fs::exists(out / f));
    }

    // The optimum with its prediction interval.
    const auto opt = dem::io::read_json(out / "optimum/analysis.json");
    CHECK_THAT(html, Catch::Contains("<td class=\"ok\">" + fmt4(opt.at("predicted").as_double()) + "</td><td>" +
                                     fmt4(opt.at("pi95_low").as_double()) + "</td><td>" + fmt4(opt.at("pi95_high").as_double()) +
                                     "</td>"));
    CHECK_THAT(html, Catch::Contains("<tr><td>X7</td><td>" + fmt4(opt.at("coded").at("X7").as_double()) + "</td><td>" +
                                     fmt4(opt.at("actual").at("X7").as_double()) + "</td><td>Pa</td></tr>"));
    CHECK_THAT(log.str(), Catch::Contains("report.html"));
}

TEST_CASE("calibrate: a rebuilt model or program reruns the cached runs", "[study][calibrate][cache_key]")
{
    namespace fs = std::filesystem;
    TempDir tmp("rebuilt");
    // A clam-model folder, and a drop-like base that names it relative to the
    // run folder out/cache/<key>/ (as tutorials/clamdem/calibration/drop_base.yaml).
    spit(tmp / "mdl/model.yaml", "particles: particles.csv\n");
    spit(tmp / "mdl/particles.csv", "id,x\n1,0\n");
    spit(tmp / "base.yaml", "model: ../../../mdl\na: 0\nb: 0\n");
    spit(tmp / "model.sh", "#!/bin/sh\necho run >> " + (tmp / "count.txt").string() +
                               "\nawk '{gsub(\":\",\"\",$1); v[$1]=$2} END {printf \"{\\\"f\\\": %g}\\n\", 1+v[\"a\"]+2*v[\"b\"]+0.5*v[\"a\"]*v[\"b\"]}'"
                               " \"$1\" > summary.json\n");
    fs::permissions(tmp / "model.sh", fs::perms::owner_all);
    spit(tmp / "study.yaml", "target: {value: 2}\noutput: out\n"
                             "factors:\n  - {name: A, key: a, low: 0, high: 1}\n  - {name: B, key: b, low: 0, high: 1}\n"
                             "response: {name: F, base: base.yaml, command: [./model.sh, '{input}'], observable: f}\n"
                             "stages:\n  - {name: s, type: factorial}\n");
    auto runs = [&] {
        const std::string c = slurp(tmp / "count.txt");
        return std::count(c.begin(), c.end(), '\n');
    };
    std::ostringstream log;
    REQUIRE(run_calibration(tmp / "study.yaml", {0, true}, log) == 0);
    CHECK(runs() == 4);
    REQUIRE(run_calibration(tmp / "study.yaml", {0, true}, log) == 0);
    CHECK(runs() == 4);  // all cached
    spit(tmp / "mdl/particles.csv", "id,x\n1,1\n");  // the model rebuilt
    REQUIRE(run_calibration(tmp / "study.yaml", {0, true}, log) == 0);
    CHECK(runs() == 8);
    spit(tmp / "mdl/model.yaml", "particles: particles.csv # rebuilt\n");
    REQUIRE(run_calibration(tmp / "study.yaml", {0, true}, log) == 0);
    CHECK(runs() == 12);
    // The program rebuilt at the same path (its content is in every key).
    spit(tmp / "model.sh", slurp(tmp / "model.sh") + "# rebuilt\n");
    REQUIRE(run_calibration(tmp / "study.yaml", {0, true}, log) == 0);
    CHECK(runs() == 16);
    REQUIRE(run_calibration(tmp / "study.yaml", {0, true}, log) == 0);
    CHECK(runs() == 16);
    // A wrong observable stops the study after its first run (one at a
    // time here), which stays cached for the corrected study.
    spit(tmp / "model.sh", slurp(tmp / "model.sh") + "# rebuilt again\n");
    std::string wrong = slurp(tmp / "study.yaml");
    wrong.replace(wrong.find("observable: f"), 13, "observable: g");
    spit(tmp / "wrong.yaml", wrong);
    // It is the study file's mistake (an InputError, exit 3, at the line of
    // response.observable), not a failed run.
    CHECK_THROWS_WITH(run_calibration(tmp / "wrong.yaml", {1, true}, log),
                      Catch::Contains("wrong.yaml:") &&
                          Catch::Contains(": response.observable: 'g' is not in the runs' summary.json (stage '"));
    CHECK_THROWS_AS(run_calibration(tmp / "wrong.yaml", {1, true}, log), dem::InputError);  // the cached run
    CHECK(runs() == 17);
    REQUIRE(run_calibration(tmp / "study.yaml", {1, true}, log) == 0);
    CHECK(runs() == 20);
}

TEST_CASE("calibrate: stage mistakes are refused before any run, at their line", "[study][calibrate]")
{
    TempDir tmp("stage_checks");
    spit(tmp / "model.sh", "#!/bin/sh\necho run >> " + (tmp / "count.txt").string() +
                               "\necho '{\"peak_force\": {\"measured\": 4}}' > summary.json\n");
    spit(tmp / "base.yaml", "model:\n  a: 0\n  b: 0\n  c: 0\n");
    const std::string head =
        "target: {value: 4.0}\n"                                                              // 1
        "output: out\n"                                                                       // 2
        "factors:\n"                                                                          // 3
        "  - {name: A, key: model.a, low: 0, high: 0.4}\n"                                    // 4
        "  - {name: B, key: model.b, low: 0, high: 0.4}\n"                                    // 5
        "  - {name: C, key: model.c, low: 0, high: 1}\n"                                      // 6
        "response:\n  name: F\n  base: base.yaml\n  command: [/bin/sh, " + (tmp / "model.sh").string() +
        ", '{input}']\n  observable: peak_force.measured\n"                                   // 7-11
        "stages:\n"                                                                           // 12
        "  - {name: screening, type: pb, factors: [A, B]}\n";                                 // 13
    auto refused = [&](const std::string& stages) {
        spit(tmp / "study.yaml", head + stages);
        std::ostringstream log;
        std::string what = "(accepted)";
        try {
            run_calibration(tmp / "study.yaml", {}, log);
        } catch (const std::exception& e) {
            what = e.what();
        }
        CHECK(!std::filesystem::exists(tmp / "count.txt"));  // before any run
        return what;
    };
    // A factor named twice (it was analysed as two factors, one of them never set).
    CHECK_THAT(refused("  - {name: s2, type: pb, factors: [A, B, A]}\n"),
               Catch::Contains("study.yaml:14: stages[1].factors[2]: factor 'A' is listed twice in this stage"));
    // Saturated screening: no error degree of freedom left for the t tests
    // (found after all runs before).
    CHECK_THAT(refused("  - {name: s2, type: factorial, factors: [A, B, C], generators: [\"C=AB\"]}\n"),
               Catch::Contains("study.yaml:14: stages[1].factors: 3 factors in the 4 runs of this fractional factorial "
                               "leave no degree of freedom for the error of the main effects (at most 2 factors)"));
    // A Box-Behnken design needs 3 factors (found when the stage was reached).
    CHECK_THAT(refused("  - {name: rs, type: bbd, factors: [A, B]}\n"),
               Catch::Contains("study.yaml:14: stages[1].factors: ") && Catch::Contains("Box-Behnken"));
    // A path factor the screening did not estimate, named at its list item;
    // without a factors key the stage line is named.
    CHECK_THAT(refused("  - {name: path, type: steepest, from: screening, factors: [A, C]}\n"),
               Catch::Contains("study.yaml:14: stages[1].factors[1]: factor 'C' was not in stage 'screening'"));
    CHECK_THAT(refused("  - {name: path, type: steepest, from: screening}\n"),
               Catch::Contains("study.yaml:14: stages[1]: factor 'C' was not in stage 'screening' (give factors:"));
}

TEST_CASE("calibrate: tables in the wrong units, non-finite values and a wrong run count", "[study][calibrate]")
{
    TempDir tmp("table_checks");
    const std::string head = "target: {value: 4.0}\noutput: out\nfactors:\n"
                             "  - {name: A, low: 1e11, high: 1e12}\n"
                             "  - {name: B, low: 0.1, high: 0.5}\n"
                             "response: {name: F}\n"
                             "stages:\n";
    auto refused = [&](const std::string& table, const std::string& stage) {
        spit(tmp / "t.csv", table);
        spit(tmp / "study.yaml", head + stage);
        std::ostringstream log;
        try {
            run_calibration(tmp / "study.yaml", {}, log);
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    const std::string path_actual = "run,A,B,F\n1,3e11,0.2,4.5\n2,5e11,0.25,4.2\n3,7e11,0.3,3.9\n";
    // A path in actual units read as coded (the default): values of 1e11 coded.
    CHECK_THAT(refused(path_actual, "  - {name: path, type: steepest, table: t.csv}\n"),
               Catch::Contains("study.yaml:8: stages[0].table: ") && Catch::Contains("t.csv:2: column 'A': the coded value 3e+11 "
                               "is outside the accepted [-10, 10]; is the table in actual units? (units: actual)"));
    // Read as actual, it is accepted; the path's best point is run 3 (3.9).
    REQUIRE(refused(path_actual, "  - {name: path, type: steepest, table: t.csv, units: actual}\n") == "(accepted)");
    // Actual values far outside the box.
    CHECK_THAT(refused("A,B,F\n3e11,0.2,4.5\n5e13,0.25,4.2\n", "  - {name: path, type: steepest, table: t.csv, units: actual}\n"),
               Catch::Contains("t.csv:3: column 'A': the actual value 5e+13 is 109.9 in coded units of the box 1e+11 .. 1e+12"));
    // nan in a response or a factor column, named at its line.
    CHECK_THAT(refused("A,B,F\n0.5,0.2,4.5\n1,0.25,nan\n", "  - {name: path, type: steepest, table: t.csv}\n"),
               Catch::Contains("t.csv:3: column 'F': the response nan is not a finite number"));
    CHECK_THAT(refused("A,B,F\n# a comment line\n0.5,inf,4.5\n", "  - {name: path, type: steepest, table: t.csv}\n"),
               Catch::Contains("t.csv:3: column 'B': inf is not a finite number"));
    // A 12-run table given to a stage that says 20 runs.
    std::string pb = "A,B,F\n";
    for (int i = 0; i < 12; ++i) pb += std::string(i % 2 ? "1" : "-1") + "," + (i % 4 < 2 ? "1" : "-1") + "," + std::to_string(4 + 0.1 * i) + "\n";
    REQUIRE(refused(pb, "  - {name: s, type: pb, table: t.csv}\n") == "(accepted)");
    CHECK_THAT(refused(pb, "  - {name: s, type: pb, runs: 20, table: t.csv}\n"),
               Catch::Contains("study.yaml:8: stages[0].runs: the stage says 20 runs, the table t.csv has 12"));
}

TEST_CASE("calibrate: a response-surface box from a path is centred on the best path point", "[study][calibrate]")
{
    TempDir tmp("box_from");
    spit(tmp / "model.sh",
         "#!/bin/sh\n"
         "awk '{gsub(\":\",\"\",$1); v[$1]=$2} END {a=v[\"a\"]; b=v[\"b\"]; c=v[\"c\"];"
         " printf \"{\\\"peak_force\\\": {\\\"measured\\\": %.12g}}\\n\", 3+2*a-1.5*a*a+0.5*b+0.3*a*b+0.1*c+0.2*c*c}' \"$1\" > summary.json\n");
    spit(tmp / "base.yaml", "model:\n  a: 0\n  b: 0\n  c: 0\n");
    // A path stopped at A's upper bound (coded 1) from its second point on;
    // B and C go on. The best point (F nearest 4.0) is the second: its
    // neighbours lie 0.5 coded before it (A) and at the same A after it.
    spit(tmp / "path.csv", "A,B,C,F\n0.5,0.2,0.1,3.0\n1,0.4,0.2,3.98\n1,0.6,0.3,4.5\n1,0.8,0.4,5.0\n");
    spit(tmp / "study.yaml",
         "target: {value: 4.0}\noutput: out\nfactors:\n"
         "  - {name: A, key: model.a, low: 0, high: 0.4}\n"
         "  - {name: B, key: model.b, low: 0, high: 0.4}\n"
         "  - {name: C, key: model.c, low: 0, high: 1}\n"
         "response:\n  name: F\n  base: base.yaml\n  command: [/bin/sh, " + (tmp / "model.sh").string() +
             ", '{input}']\n  observable: peak_force.measured\n"
         "stages:\n"
         "  - {name: path, type: steepest, table: path.csv}\n"
         "  - {name: surface, type: bbd, box_from: path, allow_design_errors: true}\n");
    std::ostringstream log;
    REQUIRE(run_calibration(tmp / "study.yaml", {}, log) == 0);
    INFO(log.str());
    const auto f = dem::io::read_json(tmp / "out/surface/analysis.json").at("factors").as_array();
    REQUIRE(f.size() == 3);
    // A: best at coded 1 (actual 0.4), half-width 0.5 coded (0.1): 0.3 .. 0.5,
    // not the neighbours' 0.3 .. 0.4; B: coded 0.4 +- 0.2 (0.04): 0.24 .. 0.32;
    // C: coded 0.2 +- 0.1 (0.05): 0.55 .. 0.65 (actual 0.5 + 0.5 c).
    const double expect[3][2] = {{0.3, 0.5}, {0.24, 0.32}, {0.55, 0.65}};
    for (int k = 0; k < 3; ++k) {
        INFO(f[k].at("name").as_string());
        CHECK(f[k].at("low").as_double() == Approx(expect[k][0]).epsilon(1e-12));
        CHECK(f[k].at("high").as_double() == Approx(expect[k][1]).epsilon(1e-12));
    }
    CHECK_THAT(log.str(), Catch::Contains("A: the box centred on the best path point, 0.3 .. 0.5, reaches beyond the "
                                          "screening range 0 .. 0.4"));
}
