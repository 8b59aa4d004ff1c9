// Effect orientation_scatter (specimen): the clams do not land exactly in the
// nominal orientation.
//
// The landing attitude is tilted from the nominal one by a small random
// rotation about a horizontal axis, an isotropic 2-D Gaussian tilt vector of
// RMS magnitude s. A condition is simulated as 4 specimens tilted by s at
// azimuths 0, 90, 180 and 270 degrees (the 4-point rule that matches the
// second moment of the tilt vector), and the observables are their mean.
// Strength s = RMS tilt in degrees; s = 0 is the nominal landing. A tilted
// clam first touches on a smaller patch: a lower, later peak and a longer
// contact.
#include "dem/effects/effect.hpp"

namespace dem::effects {

namespace {

void edit(YAML::Node& drop, const YAML::Node&, double s, int i)
{
    YAML::Node t = drop_section(drop, "tilt");
    t["angle"] = s;
    t["azimuth"] = 90.0 * i;
}

}  // namespace

Effect make_orientation_scatter()
{
    Effect e;
    e.name = "orientation_scatter";
    e.kind = Kind::specimen;
    e.description = "landing attitude tilted by an isotropic random rotation of RMS angle s (4-point population)";
    e.strength_unit = "RMS tilt, degrees";
    e.reference_strength = 10;
    e.max_strength = 45;
    e.observables = {"peak_force_measured", "peak_force_raw", "contact_duration", "rebound_height"};
    e.population = 4;
    e.edit_drop = edit;
    return e;
}

}  // namespace dem::effects
