// Effect plate_compliance (process): the steel plate is not rigid but a mass
// on a compliant support.
//
// The plate (mass m_p, default 0.1 kg, from the drop input's
// plate.support.mass if given) rests on a spring of stiffness k = 1/s and a
// light dashpot (zeta 0.05): m_p z'' = -F_contact - k z - c z'
// (drop_test.hpp). Strength s = support compliance in um/N (k = 1e6/s N/m);
// s = 0 is the rigid plate. A compliant plate yields during the impact: the
// peak contact force falls, the contact lasts longer, and the plate keeps
// some of the energy (a lower rebound).
#include "dem/effects/effect.hpp"

namespace dem::effects {

namespace {

void edit(YAML::Node& drop, const YAML::Node&, double s, int)
{
    YAML::Node sup = drop_section(drop, "plate.support");
    sup["stiffness"] = 1e6 / s;
    if (!sup["mass"]) sup["mass"] = 0.1;
    if (!sup["damping_ratio"]) sup["damping_ratio"] = 0.05;
}

}  // namespace

Effect make_plate_compliance()
{
    Effect e;
    e.name = "plate_compliance";
    e.kind = Kind::process;
    e.description = "the plate is a 0.1 kg mass on a support spring of compliance s (k = 1/s): "
                    "m_p z'' = -F - k z - c z'; it yields during impact";
    e.strength_unit = "support compliance, um/N";
    e.reference_strength = 0.1;
    e.max_strength = 100;
    e.observables = {"peak_force_measured", "peak_force_raw", "contact_duration", "rebound_height"};
    e.edit_drop = edit;
    return e;
}

}  // namespace dem::effects
