#pragma once
/// \file input_template.hpp
/// Inputs for runnable study stages: a base YAML file with values substituted
/// at "model key" paths, and JSON paths into a run's summary.
///
/// Key paths are dot-separated. A segment is
///   - a mapping key:                     `time.step`
///   - a sequence index:                  `walls.0.velocity`
///   - a sequence element selected by one of its fields, `name[field=value]`:
///       `bonds.types[pair=shell,flesh].normal_stiffness`
///     where a sequence field (pair: [shell, flesh]) compares as its items
///     joined by ','.
/// The addressed key must already exist in the base file (a typo is an
/// error, not a new key), except its last segment when `create` is true.
/// Values are written with 17 significant digits.
///
/// JSON paths (`peak_force.measured`, `walls.0.force`) use the same dots and
/// indices.

#include "dem/io/json.hpp"

#include <string>
#include <utility>
#include <vector>

namespace dem::study {

/// Returns the YAML text of `base_text` with each (path, value) set. Errors
/// (InputError) name `base_name`, the path and the keys available where the
/// path stopped.
std::string substitute_yaml(const std::string& base_text, const std::string& base_name,
                            const std::vector<std::pair<std::string, double>>& values, bool create = false);

/// The value at a JSON path; throws std::runtime_error naming the path, the
/// segment that failed and the keys present there.
const io::Json& json_at_path(const io::Json& j, const std::string& path);

}  // namespace dem::study
