// Effect rolling_resistance (process): more rolling resistance at the plate.
//
// The rolling friction coefficient mu_r of every clam-material-plate pair is
// raised by s over the model's value (constant directional torque,
// M_r = -mu_r R* F_n w_rel/|w_rel|, contact/rolling). Strength s = the added
// mu_r; s = 0 is the model as it is. It resists the particles rolling on the
// plate as the shell flattens: a stiffer-looking contact and a different
// rebound.
#include "dem/effects/effect.hpp"

namespace dem::effects {

namespace {

void edit(YAML::Node& drop, const YAML::Node& physics, double s, int)
{
    const std::string plate = drop["plate"] && drop["plate"]["material"] ? drop["plate"]["material"].as<std::string>()
                                                                          : "stainless_steel";
    for (const auto& it : physics["interactions"]) {
        const std::string a = it["pair"][0].as<std::string>(), b = it["pair"][1].as<std::string>();
        if (a != plate && b != plate) continue;
        const double base = it["rolling_friction"] ? it["rolling_friction"].as<double>() : 0.0;
        YAML::Node n = drop_section(drop, "physics.interactions." + a + "-" + b);
        n["rolling_friction"] = base + s;
    }
}

}  // namespace

Effect make_rolling_resistance()
{
    Effect e;
    e.name = "rolling_resistance";
    e.kind = Kind::process;
    e.description = "rolling friction of the clam on the plate raised by s: M_r = -mu_r R* F_n w/|w|";
    e.strength_unit = "added rolling friction coefficient, -";
    e.reference_strength = 0.2;
    e.max_strength = 1;
    e.observables = {"rebound_height", "contact_duration"};
    e.edit_drop = edit;
    return e;
}

}  // namespace dem::effects
