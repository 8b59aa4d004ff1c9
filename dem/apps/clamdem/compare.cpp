// clamdem compare MODEL.yaml DATA.yaml: the model against measurements.
//
// Runs (or reuses from the cache) the comparison model at every measured
// condition (dem/include/dem/study/comparison.hpp), and writes a report of
// measured against predicted (dem/include/dem/study/compare.hpp).
//   --with-effect NAME=S   switch a physical effect on (repeatable); the report
//                          then shows the model as given and the model with
//                          the effects side by side (before / after)
//   --output DIR           default: compare (relative to the working directory)
//   --parallel N           child processes at a time (default: the model's run.parallel)
//   --quiet                no progress lines
// Writes into DIR: report.html, comparison.csv, comparison.json, parity_K.svg,
// residuals_<condition>_K.svg. Exit status 0 whether or not the model fits
// (the verdict is in the report and comparison.json), 3 for bad input.
#include "commands.hpp"
#include "mvm_report.hpp"

#include "dem/io/json.hpp"

#include <cstdlib>
#include <iostream>

namespace clamdem {

using namespace dem;
namespace fs = std::filesystem;

int cmd_compare(int argc, char** argv)
{
    const char* usage =
        "usage: clamdem compare MODEL.yaml DATA.yaml [--with-effect NAME=S]... [--output DIR] [--parallel N] [--quiet]\n"
        "  MODEL.yaml: a comparison model (format: clamfoam-comparison-model); DATA.yaml: measurements\n"
        "  (format: clamfoam-measurements). Effects: clamdem compare --list-effects.\n";
    std::vector<std::string> files;
    std::map<std::string, double> with;
    fs::path out = "compare";
    int parallel = 0;
    bool quiet = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::cout << usage;
            return 0;
        } else if (a == "--list-effects") {
            for (const auto& e : effects::registry())
                std::cout << e.name << " (" << effects::to_string(e.kind) << "; strength: " << e.strength_unit << ", [0, "
                          << e.max_strength << "]): " << e.description << "\n";
            return 0;
        } else if (a == "--with-effect") {
            add_effect_switch(with, option_value("compare", argc, argv, i));
        } else if (a == "--output") {
            out = option_value("compare", argc, argv, i);
        } else if (a == "--parallel") {
            parallel = positive_int_option("compare", "--parallel", option_value("compare", argc, argv, i));
        } else if (a == "--quiet") {
            quiet = true;
        } else if (!a.empty() && a[0] != '-') {
            files.push_back(a);
        } else {
            std::cerr << "clamdem compare: unexpected argument '" << a << "'\n" << usage;
            return 2;
        }
    }
    if (files.size() != 2) {
        std::cerr << usage;
        return 2;
    }
    const study::ComparisonModel model = load_model(files[0], parallel);
    const study::MeasurementSet data = study::read_measurements(files[1]);
    study::check_drop_observables(data);
    const auto conditions = study::conditions_of(data);
    std::vector<study::Variant> variants = {{"model", {}, {}, {}}};
    if (!with.empty()) {
        std::string label = "model +";
        for (const auto& [k, s] : with) label += " " + k + "=" + num(s);
        variants.push_back({label, with, {}, {}});
    }
    if (!quiet)
        std::cerr << "clamdem compare: " << data.records.size() << " records at " << conditions.size() << " conditions, "
                  << variants.size() << " model variant(s)\n";
    const auto pred = study::predict(model, conditions, variants, quiet ? nullptr : &std::cerr);
    std::vector<ModelColumn> cols;
    for (std::size_t v = 0; v < variants.size(); ++v)
        cols.push_back({variants[v].label, study::compare_stats(data, conditions, pred[v])});

    fs::create_directories(out);
    io::HtmlReport report("Model against measurement");
    report.paragraph("Model: " + fs::absolute(files[0]).string() + " (drop input " + model.drop_file.string() + ")");
    report.paragraph("Data: " + fs::absolute(files[1]).string() + (data.source.empty() ? "" : " (" + data.source + ")"));
    if (!data.chain.empty()) report.paragraph("Measurement chain as reported: " + data.chain);
    report.paragraph(std::string("Peak force compared as ") +
                     (model.ideal_gauge ? "the contact force itself (ideal gauge)" : "the reading of the model's gauge chain") +
                     ".");
    io::Json j = io::Json::object();
    j["model"] = fs::absolute(files[0]).string();
    j["data"] = fs::absolute(files[1]).string();
    const auto fails = write_comparison(out, data, conditions, cols, report, j);
    const auto& last = cols.back().stats;
    const std::string verdict = last.p < 0.01 ? "does not fit: the misfit exceeds the measurement scatter (lack-of-fit p = " +
                                                    num(last.p, 3) + ")"
                                              : "fits within the measurement scatter (lack-of-fit p = " + num(last.p, 3) + ")";
    j["verdict"] = verdict;
    io::write_json(out / "comparison.json", j);
    report.link("comparison.json", "comparison.json");
    report.write(out / "report.html");
    for (const auto& c : cols)
        std::cout << "clamdem compare: " << c.label << ": mean relative error " << num(100 * c.stats.mean_relative_error, 3)
                  << " %, chi2/dof " << num(c.stats.chi2_per_dof, 3) << ", lack-of-fit p " << num(c.stats.p, 3) << ", "
                  << c.stats.failing << " of " << c.stats.rows.size() << " records outside 2 sigma\n";
    std::cout << "clamdem compare: the " << cols.back().label << " " << verdict << "; report " << (out / "report.html").string()
              << "\n";
    return 0;
}

}  // namespace clamdem
