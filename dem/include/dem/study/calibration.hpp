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

#include <filesystem>
#include <ostream>

namespace dem::study {

struct CalibrateOptions {
    int parallel = 0;          ///< > 0 overrides response.parallel
    bool quiet = false;        ///< no progress lines
};

/// Runs the study; writes CSV, JSON and SVG per stage and report.md. Returns
/// the exit status (0 ok). InputError for a bad study file (file:line:key);
/// std::runtime_error for a failed run (with its log) or a failed check.
int run_calibration(const std::filesystem::path& study_file, const CalibrateOptions& options, std::ostream& log);

}  // namespace dem::study
