// Effect air_drag (process): the clam falls through air.
//
// Quadratic drag from rest over the drop height h (drop_test.hpp):
//   v_impact = v_t sqrt(1 - exp(-2 g h / v_t^2)),  v_t = sqrt(2 m g / (rho C_d A)),
// rho = 1.204 kg/m^3 (air at 20 C), A the clam's projected area on the plate.
// Strength s = drag coefficient C_d; s = 0 is the vacuum fall v = sqrt(2 g h).
// For the 15 g clam v_t is about 20 m/s, so the impact speed at 1.3 m falls by
// about 1.5 % per unit C_d: impulse, peak force and rebound all fall, more at
// greater heights.
#include "dem/effects/effect.hpp"

namespace dem::effects {

namespace {

void edit(YAML::Node& drop, const YAML::Node&, double s, int)
{
    YAML::Node a = drop_section(drop, "air_drag");
    a["drag_coefficient"] = s;
}

}  // namespace

Effect make_air_drag()
{
    Effect e;
    e.name = "air_drag";
    e.kind = Kind::process;
    e.description = "quadratic air drag during the fall: v = v_t sqrt(1 - exp(-2gh/v_t^2)), "
                    "v_t = sqrt(2mg/(rho C_d A))";
    e.strength_unit = "drag coefficient C_d, -";
    e.reference_strength = 1.0;
    e.max_strength = 3;
    e.observables = {"peak_force_measured", "peak_force_raw", "impulse", "rebound_height"};
    e.edit_drop = edit;
    return e;
}

}  // namespace dem::effects
