#pragma once
/// \file measurements.hpp
/// Measurements to compare a model with: a YAML file that describes one or
/// more CSV tables, with units.
///
/// File (keys; [req] = required; units SI, `unit` is the observable's):
///   format: clamfoam-measurements   [req]
///   version: 1                      [req]
///   source: TEXT                    where the numbers come from
///   experiment: drop_test|jet_impact [req]
///   specimen: {mass, length, height, width}   kg, m (nominal specimen)
///   chain: TEXT                     the measurement chain, as reported
///   tables:                         [req] one or more
///     - file: CSV                   [req] relative to the YAML file
///       observable: NAME            [req] e.g. fracture_rate, peak_force_measured,
///                                   impulse, contact_duration, rebound_height,
///                                   crack_region, holder_force
///       unit: TEXT                  [req] "1" (or "%") for ratios; N, kN, mN; N s,
///                                   mN s; s, ms, us; m, cm, mm; kg, g; m/s; count.
///                                   Values are converted to SI; a unit that is
///                                   not the observable's quantity is an error
///       value: COLUMN               [req] the measured value (the mean for replicates)
///       uncertainty: COLUMN         standard uncertainty of the value
///       minimum / maximum: COLUMN   range over the specimens
///       count: COLUMN               specimens showing the event (rates)
///       n_specimens: COLUMN         [req] specimens behind the value
///       conditions: {NAME: {column: COLUMN [req], unit: TEXT [req]}}
///                                   units as above, converted to SI (height: a
///                                   length)
///                                   unit `text`: a named condition (e.g.
///                                   orientation: flat), kept in `labels`
/// Every row of every table becomes one Measurement. A missing column, a
/// non-number, n < 1, or a rate outside [0, 1] is an InputError naming the
/// file, line and column.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace dem::study {

struct Measurement {
    std::string experiment, observable, unit;  ///< unit: the SI unit of the values (converted on reading)
    std::map<std::string, double> conditions;  ///< SI values by name
    std::map<std::string, std::string> labels; ///< text conditions (unit: text)
    double value = 0;
    double uncertainty = -1;                   ///< < 0: not given
    double minimum = -1, maximum = -1;         ///< NaN-free: -1 with has_range false
    bool has_range = false;
    double count = -1;                         ///< < 0: not given
    int n_specimens = 1;
    std::string where;                         ///< file:line it came from
    std::string observable_where;              ///< file:line: key of its observable's name
};

struct MeasurementSet {
    std::string source, experiment, chain;
    std::map<std::string, double> specimen;   ///< mass, length, ...
    std::vector<Measurement> records;
};

MeasurementSet read_measurements(const std::filesystem::path& yaml);

}  // namespace dem::study
