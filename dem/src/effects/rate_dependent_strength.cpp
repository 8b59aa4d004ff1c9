// Effect rate_dependent_strength (process): bonds are stronger when loaded fast.
//
// sigma_c,eff = sigma_c (1 + C ln(max(1, rate / rate_0))), the same factor on
// the shear strength (bonds.hpp), with rate = |relative normal velocity| /
// bond length and rate_0 = 1 1/s. Strength s = C; s = 0 is rate-independent.
// Impacts load the shell at 10^2-10^3 1/s: fewer bonds break, and less at the
// greater heights than a rate-independent strength would predict.
#include "dem/effects/effect.hpp"

namespace dem::effects {

namespace {

void edit(YAML::Node& drop, const YAML::Node& physics, double s, int)
{
    for (const auto& t : physics["bonds"]["types"]) {
        const std::string name = t["pair"][0].as<std::string>() + "-" + t["pair"][1].as<std::string>();
        YAML::Node b = drop_section(drop, "physics.bonds." + name);
        b["rate_coefficient"] = s;
        b["reference_rate"] = 1.0;
    }
}

}  // namespace

Effect make_rate_dependent_strength()
{
    Effect e;
    e.name = "rate_dependent_strength";
    e.kind = Kind::process;
    e.description = "bond strength grows with strain rate: sigma_c (1 + C ln(rate/rate_0)), rate_0 = 1 1/s";
    e.strength_unit = "rate coefficient C, -";
    e.reference_strength = 0.05;
    e.max_strength = 1;
    e.observables = {"broken_shell_bonds", "fracture_rate", "fractured"};
    e.edit_drop = edit;
    return e;
}

}  // namespace dem::effects
