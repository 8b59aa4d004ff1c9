// Effect measurement_chain (measurement): the force gauge does not report the
// contact force but the response of the plate on its load cell.
//
// The plate and load cell form a mass-spring-damper (measurement_chain.hpp,
// stage 1): x'' + 2 zeta w_n x' + w_n^2 x = F/m_p, reported force
// F_c = m_p w_n^2 x, with w_n = 1/tau and zeta = 0.7 (a well-damped cell).
// Strength s = tau in ms, the response time of the cell; s = 0 is an ideal
// gauge. A short impact (duration T) is low-passed: for T << tau the
// reported peak is that of the cell's impulse response, J w_n e^(-zeta w_n t)
// sin(w_d t) / sqrt(1 - zeta^2) at tan(w_d t) = sqrt(1 - zeta^2)/zeta: about
// 0.46 J/tau at zeta = 0.7 (J the impulse), far below the contact peak.
// It moves the measured peak force only; impulse, duration and rebound are
// properties of the contact. It replaces the load-cell stage of the chain the
// model already has; filter and sampling stay as they are.
#include "dem/core/types.hpp"
#include "dem/effects/effect.hpp"

namespace dem::effects {

namespace {

void edit(experiments::MeasurementChain& c, double s)
{
    c.load_cell.enabled = true;
    c.load_cell.natural_frequency = 1.0 / (2 * pi * s * 1e-3);
    c.load_cell.damping_ratio = 0.7;
}

}  // namespace

Effect make_measurement_chain()
{
    Effect e;
    e.name = "measurement_chain";
    e.kind = Kind::measurement;
    e.description = "plate and load cell as a mass-spring-damper (zeta 0.7) of response time tau = 1/w_n: the gauge "
                    "reports a low-passed force, about 0.46 J/tau for impacts shorter than tau";
    e.strength_unit = "response time tau, ms";
    e.reference_strength = 0.05;
    e.max_strength = 100;
    e.observables = {"peak_force_measured"};
    e.edit_chain = edit;
    return e;
}

}  // namespace dem::effects
