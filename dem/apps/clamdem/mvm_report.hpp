#pragma once
// Shared by clamdem compare, diagnose and synth (model against measurement):
// command-line effect switches, the clamdem executable that runs the drops,
// and the comparison tables, plots and report sections.
#include "dem/io/html_report.hpp"
#include "dem/study/compare.hpp"
#include "dem/study/comparison.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace clamdem {

/// Parses a --with-effect value NAME=STRENGTH (an effect of the registry,
/// strength in its range) into `with`; UsageError (exit 2) on a bad value
/// or an effect given twice.
void add_effect_switch(std::map<std::string, double>& with, const std::string& arg);

/// Reads the comparison model and sets its executable (this clamdem) and the
/// cache salt (this clamdem's build, so a rebuilt binary reruns).
dem::study::ComparisonModel load_model(const std::filesystem::path& file, int parallel_override);

/// One model's comparison against the data.
struct ModelColumn {
    std::string label;
    dem::study::CompareStats stats;
};

/// comparison.csv (one row per record and model), comparison.json, parity.svg
/// (all models side by side in one file each: parity_<k>.svg) and
/// residuals_<condition>.svg; adds the sections to the report. Returns the
/// "where it fails" lines of the last model.
std::vector<std::string> write_comparison(const std::filesystem::path& dir, const dem::study::MeasurementSet& set,
                                          const std::vector<dem::study::Condition>& conditions,
                                          const std::vector<ModelColumn>& models, dem::io::HtmlReport& report,
                                          dem::io::Json& json);

/// "12.3 %" style numbers.
std::string num(double v, int digits = 4);

}  // namespace clamdem
