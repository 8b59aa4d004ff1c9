// Effect bond_strength_scatter (process): bond strengths scatter (Weibull).
//
// Each bond's normal and shear strength is multiplied by w, Weibull of
// modulus m scaled to mean 1 (bonds.hpp): P(w > x) = exp(-(x/lambda)^m),
// lambda = 1/Gamma(1 + 1/m), so the coefficient of variation is about 1.2/m.
// Strength s = 1/m (m = 1/s, capped at 100); s = 0 is uniform strength.
// The weakest bonds fail first: more broken bonds and fracture at lower
// heights, with little change in the elastic response.
#include "dem/effects/effect.hpp"

#include <algorithm>

namespace dem::effects {

namespace {

void edit(YAML::Node& drop, const YAML::Node& physics, double s, int)
{
    const double m = std::min(100.0, 1.0 / s);
    for (const auto& t : physics["bonds"]["types"]) {
        const std::string name = t["pair"][0].as<std::string>() + "-" + t["pair"][1].as<std::string>();
        YAML::Node b = drop_section(drop, "physics.bonds." + name);
        b["strength_weibull_modulus"] = m;
    }
}

}  // namespace

Effect make_bond_strength_scatter()
{
    Effect e;
    e.name = "bond_strength_scatter";
    e.kind = Kind::process;
    e.description = "bond strengths scatter as Weibull(m) with mean 1 (CV about 1.2/m): weak bonds fail first";
    e.strength_unit = "inverse Weibull modulus 1/m, -";
    e.reference_strength = 0.2;
    e.max_strength = 1;
    e.observables = {"broken_shell_bonds", "fracture_rate", "fractured"};
    e.edit_drop = edit;
    return e;
}

}  // namespace dem::effects
