// Hidden-effect tests of the model-against-measurement loop (issue 7), with
// the project's own simulator: `clamdem synth` makes drop-test data from the
// elastic test clam (data/hidden_effects/) with exactly one effect switched
// on in the truth and not in the model; `clamdem compare` and
// `clamdem diagnose` must find it.
//
// Design: heights 0.95-1.35 m (5) x orientation flat/dorsal, 4 observables
// (gauge peak, impulse, contact duration, rebound height), 10 replicates with
// 1.5 % Gaussian noise, fixed seeds; height 1.15 m held out of the fit.
// Cases (each its own CTest entry, dem.hiddenEffects.*; they share one run
// cache, primed by the fixture, so only the truth and confirmation runs are
// new in each):
//   hidden measurement_chain, orientation_scatter, size_mass_scatter,
//   air_drag: the baseline misfit is flagged (p < 0.01), the hidden effect
//   ranks first with inclusion >= 0.8, every other candidate <= 0.2, its
//   strength is positive with an interval covering the truth, and with it
//   switched on the held-out error falls to the noise level (p >= 0.01);
//   null: no hidden effect, several seeds: nothing is claimed;
//   omission: the hidden effect (a slow gauge) is left out of the library:
//   "unexplained";
//   confounding: the model's own load cell has a calibratable natural
//   frequency, so a slower gauge in the truth is reported as confounded with
//   that parameter.
// These are hidden Catch2 cases ([.]); CTest runs them from dem/CMakeLists.txt.
#include "dem/effects/effect.hpp"
#include "dem/io/json.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

namespace fs = std::filesystem;
using dem::io::Json;

namespace {

const fs::path inputs = fs::path(CLAMDEM_TEST_DATA) / "hidden_effects";
const fs::path work = CLAMDEM_HIDDEN_DIR;

int sh(const std::string& cmd)
{
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

std::string exe() { return std::string("\"") + CLAMDEM_EXE + "\""; }

// The model, the drop input and the synthetic design, in the work folder.
void stage_inputs()
{
    fs::create_directories(work);
    for (const char* f : {"model.yaml", "synth.yaml", "drop_elastic.yaml", "clam_test.yaml", "model_gauge.yaml",
                          "synth_gauge.yaml", "drop_elastic_gauge.yaml"})
        fs::copy_file(inputs / f, work / f, fs::copy_options::overwrite_existing);
}

void require_ok(const std::string& cmd, const std::string& log)
{
    INFO(cmd << "\nlog: " << log);
    const int rc = sh("cd \"" + work.string() + "\" && " + cmd + " > \"" + log + "\" 2>&1");
    if (rc != 0) {
        std::ifstream in(work / log);
        std::string all((std::istreambuf_iterator<char>(in)), {});
        FAIL(cmd << " exited with " << rc << "\n" << all);
    }
}

Json synth_and_diagnose(const std::string& name, const std::string& synth_args, const std::string& diag_args,
                        const std::string& model = "model.yaml", const std::string& synth = "synth.yaml")
{
    require_ok(exe() + " synth " + synth + " " + synth_args + " --output data_" + name + " --quiet", "log.synth_" + name);
    require_ok(exe() + " diagnose " + model + " data_" + name + "/measurements.yaml --holdout height=1.15 " + diag_args +
                   " --output diagnose_" + name + " --quiet",
               "log.diagnose_" + name);
    return dem::io::read_json(work / ("diagnose_" + name) / "diagnosis.json");
}

const Json& candidate(const Json& d, const std::string& name)
{
    for (const auto& c : d.at("ranked").as_array())
        if (c.at("effect").as_string() == name) return c;
    FAIL("no candidate " << name);
    return d;
}

void check_found(const std::string& effect, double truth)
{
    const std::string name = "hidden_" + effect;
    const Json d = synth_and_diagnose(name, "--with-effect " + effect + "=" + std::to_string(truth), "");
    INFO("diagnosis: " << d.at("sentence").as_string());
    // 1. The baseline comparison flags the misfit.
    require_ok(exe() + " compare model.yaml data_" + name + "/measurements.yaml --output compare_" + name + " --quiet",
               "log.compare_" + name);
    const Json c = dem::io::read_json(work / ("compare_" + name) / "comparison.json");
    CHECK(c.at("models").at(0).at("lack_of_fit_p").as_double() < 0.01);
    CHECK(d.at("lack_of_fit_p_baseline").as_double() < 0.01);
    // 2. The hidden effect ranks first, inclusion >= 0.8; the others <= 0.2.
    const auto& ranked = d.at("ranked").as_array();
    REQUIRE(ranked.at(0).at("effect").as_string() == effect);
    CHECK(ranked.at(0).at("inclusion").as_double() >= 0.8);
    for (std::size_t i = 1; i < ranked.size(); ++i) {
        INFO("candidate " << ranked[i].at("effect").as_string());
        CHECK(ranked[i].at("inclusion").as_double() <= 0.2);
    }
    CHECK(d.at("verdict").as_string() == "explained");
    // 3. Right sign, and the (confirmed) interval covers the truth.
    REQUIRE(d.contains("confirmation"));
    const Json& s = d.at("confirmation").at("strength").at(effect);
    CHECK(s.at("value").as_double() > 0);
    CHECK(s.at("lo95").as_double() <= truth);
    CHECK(s.at("hi95").as_double() >= truth);
    // 4. Held-out error falls to the noise level.
    CHECK(d.at("held_out_after").at("p").as_double() >= 0.01);
    CHECK(d.at("held_out_after").at("rms_z").as_double() < d.at("held_out_before").at("rms_z").as_double());
    CHECK(d.at("fit_after").at("p").as_double() >= 0.01);
}

}  // namespace

TEST_CASE("hidden effects: fixture", "[.][hidden-effects]")
{
    stage_inputs();
    require_ok(exe() + " build clam_test.yaml", "log.build");
    // Prime the run cache: the baseline, sensitivities and every signature.
    require_ok(exe() + " synth synth.yaml --output data_null_1 --quiet", "log.synth_null_1");
    require_ok(exe() + " diagnose model.yaml data_null_1/measurements.yaml --holdout height=1.15 --no-confirm --output "
                       "diagnose_prime --quiet",
               "log.prime");
    CHECK(fs::exists(work / "diagnose_prime" / "diagnosis.json"));
}

TEST_CASE("hidden effects: measurement_chain", "[.][hidden-effects]") { check_found("measurement_chain", 0.03); }
TEST_CASE("hidden effects: orientation_scatter", "[.][hidden-effects]") { check_found("orientation_scatter", 6); }
TEST_CASE("hidden effects: size_mass_scatter", "[.][hidden-effects]") { check_found("size_mass_scatter", 0.07); }
TEST_CASE("hidden effects: air_drag", "[.][hidden-effects]")
{
    check_found("air_drag", 2.0);
    // Without --holdout every record is fitted, and the held-out errors are
    // null, not a chi2 of 0 (the confirmation runs too: explained).
    require_ok(exe() + " diagnose model.yaml data_hidden_air_drag/measurements.yaml --candidates air_drag"
                       " --output diagnose_all_fitted --quiet",
               "log.diagnose_all_fitted");
    const Json d = dem::io::read_json(work / "diagnose_all_fitted" / "diagnosis.json");
    CHECK(d.at("records_fit").as_double() == 40);  // 5 heights x 2 orientations x 4 observables
    CHECK(d.at("records_held_out").as_double() == 0);
    CHECK(d.at("verdict").as_string() == "explained");
    CHECK(d.at("held_out_before").is_null());
    CHECK(d.at("held_out_after").is_null());
    CHECK(d.at("fit_after").at("p").as_double() >= 0.01);
}

TEST_CASE("hidden effects: null", "[.][hidden-effects]")
{
    for (int seed : {1, 2, 3}) {
        const std::string name = "null_" + std::to_string(seed);
        const Json d = synth_and_diagnose(name, "--seed " + std::to_string(seed), "--no-confirm");
        INFO("seed " << seed << ": " << d.at("sentence").as_string());
        CHECK(d.at("verdict").as_string() != "explained");
        CHECK(d.at("verdict").as_string() != "confounded");
        CHECK(d.at("selected").as_array().empty());
    }
}

TEST_CASE("hidden effects: omission", "[.][hidden-effects]")
{
    // The truth has a slow gauge; the library has no measurement effect.
    const Json d = synth_and_diagnose("omission", "--with-effect measurement_chain=0.03", "--without measurement_chain");
    INFO(d.at("sentence").as_string());
    CHECK(d.at("lack_of_fit_p_recalibrated").as_double() < 0.01);
    CHECK(d.at("verdict").as_string() == "unexplained");
    CHECK(d.at("sentence").as_string().find("No candidate explains the residuals") != std::string::npos);
    // Options that leave no candidate to test are refused (exit 2), before
    // any run: "unexplained" would read as a finding.
    CHECK(sh("cd \"" + work.string() + "\" && " + exe() +
             " diagnose model.yaml data_omission/measurements.yaml --candidates air_drag --without air_drag"
             " --output diagnose_none > log.diagnose_none 2>&1") == 2);
    std::ifstream in(work / "log.diagnose_none");
    const std::string log((std::istreambuf_iterator<char>(in)), {});
    CHECK(log.find("no candidate effect is left to test") != std::string::npos);
    CHECK(!fs::exists(work / "diagnose_none" / "diagnosis.json"));
    // A --holdout condition the data lack, or a value they lack: exit 2,
    // naming what the data hold (it was "no record matches", exit 3).
    auto diag_log = [&](const std::string& args) {
        const int rc = sh("cd \"" + work.string() + "\" && " + exe() + " diagnose model.yaml data_omission/measurements.yaml " +
                          args + " --output diagnose_bad > log.diagnose_bad 2>&1");
        std::ifstream f(work / "log.diagnose_bad");
        return std::to_string(rc) + " " + std::string((std::istreambuf_iterator<char>(f)), {});
    };
    CHECK_THAT(diag_log("--holdout heigth=1.15"),
               Catch::StartsWith("2 ") && Catch::Contains("--holdout heigth=1.15: the data (data_omission/measurements.yaml) "
                                                          "have no condition 'heigth'; their conditions: height, orientation"));
    CHECK_THAT(diag_log("--holdout height=1.2"),
               Catch::StartsWith("2 ") && Catch::Contains("no record of the data (data_omission/measurements.yaml) has "
                                                          "height = 1.2; its values there: 0.95, 1.05, 1.15, 1.25, 1.35"));
    CHECK_THAT(diag_log("--holdout orientation=upside"),
               Catch::StartsWith("2 ") && Catch::Contains("its values there: dorsal, flat"));
    // A misspelt observable in the data is named at its line before any run
    // (it was found after all the simulations).
    {
        fs::create_directories(work / "data_badobs");
        for (const char* f : {"peak_force_measured.csv", "impulse.csv", "contact_duration.csv", "rebound_height.csv"})
            fs::copy_file(work / "data_omission" / f, work / "data_badobs" / f, fs::copy_options::overwrite_existing);
        std::ifstream f(work / "data_omission" / "measurements.yaml");
        std::string text((std::istreambuf_iterator<char>(f)), {});
        const std::string from = "observable: peak_force_measured";
        REQUIRE(text.find(from) != std::string::npos);
        text.replace(text.find(from), from.size(), "observable: peak_forse_measured");
        std::ofstream(work / "data_badobs" / "measurements.yaml") << text;
        for (const char* cmd : {"compare", "diagnose"}) {
            INFO(cmd);
            CHECK(sh("cd \"" + work.string() + "\" && " + exe() + " " + cmd +
                     " model.yaml data_badobs/measurements.yaml --output badobs > log.badobs 2>&1") == 3);
            std::ifstream lf(work / "log.badobs");
            const std::string blog((std::istreambuf_iterator<char>(lf)), {});
            CHECK(blog.find("data_badobs/measurements.yaml:9: tables[0].observable: 'peak_forse_measured' is not an "
                            "observable of the drop test") != std::string::npos);
        }
    }
    // A model with every effect already on leaves nothing to test either:
    // the model's fault (exit 3, its file named), not the options'.
    {
        std::ifstream f(work / "model.yaml");
        std::string text((std::istreambuf_iterator<char>(f)), {});
        text += "effects:\n";
        for (const auto& e : dem::effects::registry()) text += "  " + e.name + ": " + std::to_string(0.01 * e.max_strength) + "\n";
        std::ofstream(work / "model_all_on.yaml") << text;
    }
    CHECK(sh("cd \"" + work.string() + "\" && " + exe() +
             " diagnose model_all_on.yaml data_omission/measurements.yaml --output diagnose_all_on"
             " > log.diagnose_all_on 2>&1") == 3);
    std::ifstream aon(work / "log.diagnose_all_on");
    const std::string alog((std::istreambuf_iterator<char>(aon)), {});
    CHECK(alog.find("model_all_on.yaml: no candidate effect is left to test") != std::string::npos);
    CHECK(!fs::exists(work / "diagnose_all_on" / "diagnosis.json"));
    // synth checks its grid before any run: an orientation the drop test
    // does not know, a height given twice, an unknown observable.
    auto synth_refusal = [&](const std::string& from, const std::string& to) {
        std::ifstream f(work / "synth.yaml");
        std::string text((std::istreambuf_iterator<char>(f)), {});
        REQUIRE(text.find(from) != std::string::npos);
        text.replace(text.find(from), from.size(), to);
        std::ofstream(work / "synth_bad.yaml") << text;
        const int rc = sh("cd \"" + work.string() + "\" && " + exe() + " synth synth_bad.yaml --output data_bad > log.synth_bad 2>&1");
        std::ifstream log_in(work / "log.synth_bad");
        return std::to_string(rc) + " " + std::string((std::istreambuf_iterator<char>(log_in)), {});
    };
    CHECK_THAT(synth_refusal("[flat, dorsal]", "[flat, upside]"),
               Catch::StartsWith("3 ") && Catch::Contains("synth_bad.yaml:7: conditions.orientation[1]: orientation 'upside' is not accepted"));
    CHECK_THAT(synth_refusal("[0.95, 1.05,", "[0.95, 0.95,"),
               Catch::StartsWith("3 ") && Catch::Contains("synth_bad.yaml:6: conditions.height[1]: given twice in height"));
    CHECK_THAT(synth_refusal("rebound_height]", "rebound_hieght]"),
               Catch::StartsWith("3 ") && Catch::Contains("observables[3]: not an observable of the drop test; valid: peak_force_measured,"));
    CHECK(!fs::exists(work / "data_bad" / "measurements.yaml"));
    // A comparison model's misspelt parameter key is named at its line in
    // the model file, before any run.
    {
        std::ifstream f(work / "model.yaml");
        std::string text((std::istreambuf_iterator<char>(f)), {});
        const std::string from = "shell-shell.normal_stiffness";
        REQUIRE(text.find(from) != std::string::npos);
        text.replace(text.find(from), from.size(), "shell-shell.normal_stifness");
        std::ofstream(work / "model_bad.yaml") << text;
    }
    CHECK(sh("cd \"" + work.string() + "\" && " + exe() +
             " compare model_bad.yaml data_omission/measurements.yaml --output compare_bad > log.compare_bad 2>&1") == 3);
    std::ifstream cin(work / "log.compare_bad");
    const std::string clog((std::istreambuf_iterator<char>(cin)), {});
    CHECK(clog.find("model_bad.yaml:7: parameters[0].key: parameter 'shell_bond_stiffness' set to 4.55e+12") != std::string::npos);
    CHECK(clog.find("normal_stifness") != std::string::npos);
}

TEST_CASE("hidden effects: confounding", "[.][hidden-effects]")
{
    // The model reads the plate through a 6 kHz load cell whose natural
    // frequency is a calibratable parameter; the truth's cell is slower
    // (measurement_chain = 0.03 ms, 5.3 kHz): recalibrating the parameter
    // absorbs it, and the effect must be reported as confounded with it.
    const Json d = synth_and_diagnose("confounding", "--with-effect measurement_chain=0.03", "", "model_gauge.yaml",
                                      "synth_gauge.yaml");
    INFO(d.at("sentence").as_string());
    CHECK(d.at("lack_of_fit_p_baseline").as_double() < 0.01);
    CHECK(d.at("lack_of_fit_p_recalibrated").as_double() >= 0.01);
    CHECK(d.at("verdict").as_string() == "confounded");
    bool named = false;
    for (const auto& c : d.at("confounded").as_array())
        named = named || c.as_string() == "measurement_chain~gauge_natural_frequency";
    CHECK(named);
    CHECK(candidate(d, "measurement_chain").at("identifiability").as_double() < 0.3);
    CHECK(d.at("sentence").as_string().find("measurement_chain is confounded with parameter gauge_natural_frequency") !=
          std::string::npos);
}
