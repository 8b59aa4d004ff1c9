#pragma once
/// \file calibration.hpp
/// `clamdem calibrate study.yaml`: the calibration chain (screening, path of
/// steepest ascent/descent, response surface, optimum, verification) as
/// stages of a study file. See dem/README.md, section "Studies", for the file
/// format, and tutorials/clamdem/calibration for an example.
///
/// Study file (keys; [req] = required; units SI):
///   name: text
///   output: DIR                     # default <study stem>_results, next to the file
///   target: {value [req], uncertainty: 0, unit: N}
///   factors [req]: [{name [req], low [req], high [req], key: PATH | keys: [PATH..],
///                    fixed: VALUE (used when a stage does not vary it; default the centre),
///                    coding: linear|log, unit: TEXT}]
///   response:                       # how one run is made (runnable stages)
///     name: F                       # also the default response column of tables
///     unit: N
///     base: drop.yaml               # template input; factor values set at their keys
///     set: {PATH: VALUE}            # fixed values for every run
///     input_file: input.yaml
///     command: [clamdem, drop, "{input}", --output, "{dir}"]
///     observable: peak_force.measured   # JSON path in the run's summary.json
///     parallel: 1, threads_per_job: 0, timeout: 0 (s), cache: cache (under output)
///     depends: [FILE..]             # relative to the study file: files the runs read
///                                   # (a script, a table), whose content enters the cache key
///   stages [req]: [{name [req], type [req]: pb|factorial|steepest|bbd|ccd|optimise|verify, ...}]
///     pb:        factors: [..] (default all), runs: 12|20|24
///     factorial: factors, generators: ["D=ABC", ..] (none: full)
///     steepest:  from: STAGE (pb/factorial), factors, steps: 5, step: 1 (coded, base factor),
///                direction: auto|ascent|descent, clamp: true (the path stops at the
///                screening box's bounds, factor by factor; false lets it leave the box)
///     bbd:       factors, centre_points: 3, box: {NAME: [low, high]} | box_from: STAGE (steepest)
///     ccd:       as bbd, plus alpha: face_centred|rotatable
///     optimise:  from: STAGE (bbd/ccd)
///     verify:    from: STAGE (optimise)
///   A design stage with `table: FILE.csv` only analyses the table: columns
///   named after the factors (values in `units: coded|actual`, default coded),
///   a `run` column (optional) and the response column (`response_column`,
///   default response.name). `corrections: [{run: N, coded: [..]}]` replaces
///   rows before the analysis; `allow_design_errors: true` analyses a table
///   that fails the design check (otherwise the check stops the study).
///
/// Cache keys (runner.hpp): besides the run input and the command, every run's
/// key covers the content of the program (response.command[0], found on PATH
/// if it has no '/') and of the libclamdem it loads (program_fingerprint,
/// hashed once per study), the `depends` files, and, when the base input has
/// a top-level `model: DIR` holding model.yaml (a clamdem drop input), that
/// model's model.yaml and particles.csv. So a rebuilt clamdem or model reruns
/// the runs instead of returning stale cached results.
///
/// Outputs, in `output`: per stage `<stage>/design.csv` (coded and actual
/// units, response, e), `analysis.json`, the tables as CSV (effects,
/// coefficients, anova, path) and the plots (pareto, path, residuals,
/// predicted_vs_actual, contour_<A>_<B>.svg); `report.md`; and `report.html`,
/// one self-contained page (io::HtmlReport) with a section per stage: the
/// design table in coded and actual units, the effects / coefficient / ANOVA /
/// fit-statistics tables, the design-check findings marked, the stage's SVG
/// plots embedded by relative path, the optimum with its prediction interval
/// and the verification run with its error, and a summary. Both reports are
/// also written when a stage stops the study (e.g. a failed design check),
/// with the reason.

#include <filesystem>
#include <ostream>

namespace dem::study {

struct CalibrateOptions {
    int parallel = 0;          ///< > 0 overrides response.parallel
    bool quiet = false;        ///< no progress lines
};

/// Runs the study; writes CSV, JSON and SVG per stage, report.md and
/// report.html. Returns
/// the exit status (0 ok). InputError for a bad study file (file:line:key);
/// std::runtime_error for a failed run (with its log) or a failed check.
int run_calibration(const std::filesystem::path& study_file, const CalibrateOptions& options, std::ostream& log);

}  // namespace dem::study
