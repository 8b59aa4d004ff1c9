#pragma once
/// \file rate_strength.hpp
/// Key: rate_coefficient, reference_rate (per bond type).
/// Rate-dependent bond strength (a Johnson-Cook-like logarithmic law):
///   sigma_c,eff = sigma_c (1 + C ln(max(1, rate / rate_ref))),
///   tau_c,eff   = tau_c   (same factor),
/// with rate = |v_n| / L: the relative normal velocity of the two particles
/// along the bond axis, (v_b - v_a).n, over the current centre distance,
/// taken in the step of the failure check (parallel_bond.hpp).
/// Parameters: C [-] in [0, 10], 0 = off (no cost when every type has
/// C = 0); rate_ref [1/s] > 0, default 1.
/// Validity: a strength law only; the bond stiffness stays rate independent.
/// Example YAML: types: [{pair: [shell, shell], ..., rate_coefficient: 0.05,
///   reference_rate: 1.0}]
/// See also: strength_scatter.hpp.
#include <algorithm>
#include <cmath>

namespace dem {

/// 1 + C ln(max(1, rate / rate_ref)).
inline double rate_strength_factor(double C, double rate, double rate_ref)
{
    const double x = rate / rate_ref;
    return x > 1.0 ? 1.0 + C * std::log(x) : 1.0;
}

}  // namespace dem
