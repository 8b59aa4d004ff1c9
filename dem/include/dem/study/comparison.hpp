#pragma once
/// \file comparison.hpp
/// The model side of model-against-measurement (`clamdem compare`,
/// `clamdem diagnose`, `clamdem synth`): a comparison model file, the
/// conditions of a measurement set, and the forward runs that predict every
/// observable at every condition for a set of variants (effects switched on,
/// parameters moved), as cached child processes (runner.hpp).
///
/// Comparison model file (YAML; paths relative to it; SI):
///   format: clamfoam-comparison-model  [req]
///   drop: PATH                [req] base drop input (keys: apps/clamdem/drop.cpp);
///                             its model, physics, chain and times are used as given
///   gauge: model | ideal      model: peak_force_measured goes through the drop
///                             input's measurement chain; ideal: the gauge reports
///                             the contact force itself (default model)
///   specimens: 1              simulated specimens per condition (seeds 1..n, for
///                             orientation: random); observables are their mean
///   effects: {NAME: s}        physical effects switched on (dem/effects/effect.hpp)
///   parameters:               the model's own calibratable parameters, for
///     - name: NAME            recalibration in diagnose
///       key: PATH | [PATH..]  dotted drop-input path(s) set to the value, e.g.
///                             physics.bonds.shell-shell.normal_stiffness; a
///                             `measurement.` path sets the gauge chain (applied
///                             to stored force histories: no new runs)
///       value: V              the model's value (SI)
///       step: 0.05            relative step of the sensitivity runs, (0, 1]
///   run: {parallel: 2, threads_per_job: 1, timeout: 0, cache: cache}
///
/// Conditions. A measurement's conditions set drop-input keys: `height` (m)
/// and `seed` (numbers) and `orientation` (text). Any other condition is an
/// InputError naming it and the supported ones.
///
/// Observables of one simulated specimen (names as in measurement files):
///   peak_force_measured  N, the peak of the gauge readings (gauge above,
///                        plus measurement effects), on the stored force history
///   peak_force_raw       N, the peak plate contact force
///   impulse              N s;  contact_duration  s;  rebound_height  m
///   restitution          -, e_eff;  broken_shell_bonds  count
///   fracture_rate        -, the fraction of specimens that fractured
/// A condition's value is the mean over its specimens (specimens x the
/// populations of the specimen effects switched on).

#include "dem/effects/effect.hpp"
#include "dem/experiments/measurement_chain.hpp"
#include "dem/study/measurements.hpp"
#include "dem/study/runner.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace dem::study {

struct ModelParameter {
    std::string name;
    std::vector<std::string> keys;
    double value = 0;
    double step = 0.05;
    std::vector<std::string> key_where;  ///< "file:line: path" of each key, for messages
};

struct ComparisonModel {
    std::filesystem::path file, drop_file, model_dir;
    YAML::Node drop;                   ///< base drop input, model path made absolute
    std::string physics_yaml;          ///< the clam model's physics
    experiments::MeasurementChain chain;
    bool ideal_gauge = false;
    int specimens = 1;
    std::map<std::string, double> effects;
    std::vector<ModelParameter> parameters;
    RunnerOptions run;
    std::filesystem::path exe = "clamdem";  ///< the clamdem that runs the drops (set by the caller)
    std::string salt;                       ///< added to every run's cache key (e.g. the exe's hash)
};

ComparisonModel read_comparison_model(const std::filesystem::path& file);
/// The model's drop input with every parameter set to its value (its keys,
/// dotted paths, created where missing): for checking the keys and values.
YAML::Node drop_with_parameters(const ComparisonModel& m);

/// The names of the observables a drop run predicts.
const std::vector<std::string>& drop_observables();

/// InputError at the first record whose observable is not a drop-test
/// observable (the line of its `observable:` key, the valid names): found
/// before any run.
void check_drop_observables(const MeasurementSet& data);

struct Condition {
    std::map<std::string, double> values;
    std::map<std::string, std::string> labels;
    std::string text() const;   ///< "height=1.3 orientation=flat"
    bool operator==(const Condition& o) const { return values == o.values && labels == o.labels; }
};

/// The distinct conditions of a measurement set, in order of first appearance.
std::vector<Condition> conditions_of(const MeasurementSet& set);
/// Index of a record's condition in `conditions`.
std::size_t condition_index(const std::vector<Condition>& conditions, const Measurement& m);

/// A model variant: effects switched on (added to the model's own), the
/// parameters' relative factors (value x factor; empty: all 1) and the
/// conditions it is simulated at (at[c]; empty: all; the others are left
/// without observables).
struct Variant {
    std::string label;
    std::map<std::string, double> effects;
    std::vector<double> factors;
    std::vector<bool> at;
};

using Observables = std::map<std::string, double>;

/// Predictions [variant][condition]. All runs of all variants go to one
/// run_jobs call (parallel, cached); a failed run throws std::runtime_error
/// with the failure report. `progress` gets the runner's progress lines.
std::vector<std::vector<Observables>> predict(const ComparisonModel& model, const std::vector<Condition>& conditions,
                                              const std::vector<Variant>& variants, std::ostream* progress);

/// Observables of one finished drop run (its summary.json and force.csv), as
/// the gauge `chain` (or an ideal gauge) reports it. A chain sample rate <= 0
/// samples every point of the stored history.
Observables observe_run(const std::filesystem::path& run_dir, const io::Json& summary,
                        const experiments::MeasurementChain& chain, bool ideal_gauge);

}  // namespace dem::study
