// Effect bond_damping (process): the bonds dissipate energy.
//
// Every bond type gets a dashpot of damping ratio zeta added to the model's
// (parallel_bond.hpp): F_d = -2 zeta sqrt(m* k) v_rel for the normal and shear
// components. Strength s = the added zeta; s = 0 leaves the model's bonds as
// they are. The clam rings less and loses more energy: a lower rebound
// (restitution) and impulse J = m (1 + e) v.
#include "dem/effects/effect.hpp"

namespace dem::effects {

namespace {

void edit(YAML::Node& drop, const YAML::Node& physics, double s, int)
{
    for (const auto& t : physics["bonds"]["types"]) {
        const std::string name = t["pair"][0].as<std::string>() + "-" + t["pair"][1].as<std::string>();
        const double base = t["damping_ratio"] ? t["damping_ratio"].as<double>() : 0.0;
        YAML::Node b = drop_section(drop, "physics.bonds." + name);
        b["damping_ratio"] = base + s;
    }
}

}  // namespace

Effect make_bond_damping()
{
    Effect e;
    e.name = "bond_damping";
    e.kind = Kind::process;
    e.description = "a dashpot in every bond, F_d = -2 zeta sqrt(m* k) v_rel: the clam body dissipates energy";
    e.strength_unit = "added bond damping ratio zeta, -";
    e.reference_strength = 0.2;
    e.max_strength = 1;
    e.observables = {"rebound_height", "impulse", "peak_force_raw"};
    e.edit_drop = edit;
    return e;
}

}  // namespace dem::effects
