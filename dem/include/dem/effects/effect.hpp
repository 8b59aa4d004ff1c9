#pragma once
/// \file effect.hpp
/// Switchable physical effects for the model-against-measurement loop
/// (`clamdem compare`, `clamdem diagnose`; ../shared/DESIGN.md, "Physical
/// effects and the model-measurement loop").
///
/// An effect is one source file in dem/src/effects/ plus one row in
/// dem/src/effects/effects.def. It has
///   - a name and a kind:
///       process      changes the simulation (edits the drop input of a run);
///       specimen     changes the population: one condition is simulated as
///                    `population` specimens (deterministic quadrature points of
///                    the scatter distribution) and the observables are their mean;
///       measurement  changes what the sensor reports; it edits the measurement
///                    chain applied to the stored plate-force history, so it
///                    costs no simulation;
///   - a strength s >= 0 with a unit; s = 0 is off and leaves every input
///     untouched (bit-identical runs, same cache keys);
///   - `reference_strength`, where `clamdem diagnose` builds its signature,
///     and `max_strength`, the largest physically sensible value;
///   - a short physical description with the equation, and the observables it
///     is expected to move.
/// The physics of each effect is in the header comment of its source file.

#include "dem/experiments/measurement_chain.hpp"

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace dem::effects {

enum class Kind { process, specimen, measurement };
const char* to_string(Kind k);

struct Effect {
    std::string name;
    Kind kind = Kind::process;
    std::string description;       ///< the physics, one or two sentences with the equation
    std::string strength_unit;     ///< what s is, with its unit
    double reference_strength = 1; ///< signature strength (> 0)
    double max_strength = 1;       ///< accepted range is [0, max_strength]
    std::vector<std::string> observables;  ///< expected to move
    int population = 1;            ///< specimens per condition (specimen effects)
    /// Process and specimen effects: edits the drop input (the YAML keys of
    /// `clamdem drop`) of specimen `i` of `population`, for s > 0. `physics`
    /// is the clam model's physics (materials, interactions, bonds), for
    /// effects that add to a model value.
    void (*edit_drop)(YAML::Node& drop, const YAML::Node& physics, double s, int i) = nullptr;
    /// Measurement effects: edits the chain, for s > 0.
    void (*edit_chain)(experiments::MeasurementChain& chain, double s) = nullptr;
};

/// Every registered effect, in the order of effects.def.
const std::vector<Effect>& registry();

/// The effect called `name`; else an InputError listing the effects, after
/// `where` ("file:line: key", as YamlNode::where()) when given.
const Effect& find(const std::string& name, const std::string& where = "");

/// Checks 0 <= s <= max_strength; InputError naming `where`, the effect and the range.
void check_strength(const Effect& e, double s, const std::string& where);

/// Helpers for effect files: the map node at a dotted path of the drop input,
/// created when missing (e.g. "physics.bonds.shell-shell").
YAML::Node drop_section(YAML::Node& drop, const std::string& dotted);

}  // namespace dem::effects
