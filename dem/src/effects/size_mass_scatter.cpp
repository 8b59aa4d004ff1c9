// Effect size_mass_scatter (specimen): the specimens differ in size.
//
// The specimen length scale L/L_0 is lognormal, ln(L/L_0) ~ N(0, s^2), and
// the mass follows L^3 (the same tissue densities). A condition is simulated
// as 2 specimens at L/L_0 = exp(+s) and exp(-s), the 2-point Gauss-Hermite
// rule for ln L, which averages any response quadratic in ln L exactly.
// Strength s = the standard deviation of ln L (about the CV of the length);
// s = 0 is one nominal specimen. Peak force and impulse scale about as L^3;
// the mean moves at second order, the specimen scatter at first.
#include "dem/effects/effect.hpp"

#include <cmath>

namespace dem::effects {

namespace {

void edit(YAML::Node& drop, const YAML::Node&, double s, int i)
{
    YAML::Node sp = drop_section(drop, "specimen");
    sp["size_scale"] = std::exp(i == 0 ? s : -s);
}

}  // namespace

Effect make_size_mass_scatter()
{
    Effect e;
    e.name = "size_mass_scatter";
    e.kind = Kind::specimen;
    e.description = "specimen size scatters, ln(L/L0) ~ N(0, s^2), mass ~ L^3 (2-point Gauss-Hermite population)";
    e.strength_unit = "standard deviation of ln(length), -";
    e.reference_strength = 0.1;
    e.max_strength = 0.5;
    e.observables = {"peak_force_measured", "peak_force_raw", "impulse"};
    e.population = 2;
    e.edit_drop = edit;
    return e;
}

}  // namespace dem::effects
