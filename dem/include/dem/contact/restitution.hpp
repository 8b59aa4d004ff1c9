#pragma once
/// \file restitution.hpp
/// Damping of the Hertzian normal contact from a coefficient of restitution.
///
/// The normal force on a Hertz contact with viscous damping is (Tsuji 1992)
///   F_n = max(0, k_n delta^{3/2} + gamma_n sqrt(m* k_n) delta^{1/4} d(delta)/dt),
///   k_n = 4/3 E* sqrt(R*).
/// Scaling delta = L x and t = T tau with T = sqrt(m*/k_n) L^{-1/4} and
/// L chosen so that dx/dtau = 1 at impact turns the equation of motion into
///   x'' = -max(0, x^{3/2} + gamma_n x^{1/4} x'),  x(0) = 0, x'(0) = 1,
/// so the coefficient of restitution e = -x'(tau_end) depends on gamma_n
/// only, not on the impact speed, radius or modulus.
///
/// Two mappings e -> gamma_n are offered:
/// - exact (default): gamma_n is found by bisection on the scaled equation
///   above, solved with RK4, so that the simulated restitution equals the
///   input e (to about 1e-6); regula falsi first brackets the root, so most
///   bisection steps need no solve (same result, about 2.5x faster);
/// - edem: EDEM's Hertz-Mindlin formula F_d = -2 sqrt(5/6) beta sqrt(S_n m*) v_n
///   with beta = ln e / sqrt(ln^2 e + pi^2) and S_n = 2 E* sqrt(R* delta),
///   i.e. gamma_n = sqrt(5) |beta|. Its restitution differs from e (for
///   example e = 0.1, 0.3, 0.5, 0.9 give 0.253, 0.397, 0.550, 0.902); see
///   restitution_of_gamma().
///
/// The tangential dashpot uses EDEM's form in both cases:
///   F_t,d = -2 sqrt(5/6) |beta| sqrt(S_t m*) v_t,  S_t = 8 G* sqrt(R* delta).
namespace dem {

/// beta = ln e / sqrt(ln^2 e + pi^2) (negative for e < 1, 0 for e = 1).
double restitution_beta(double e);

/// EDEM's normal damping factor gamma_n = sqrt(5) |beta(e)|.
double edem_gamma_n(double e);

/// Restitution that the damped Hertz law produces for a damping factor
/// gamma_n (solves the scaled equation of motion).
double restitution_of_gamma(double gamma_n);

/// The damping factor gamma_n whose restitution is e (exact mapping).
/// Throws InputError unless 0 < e <= 1.
double gamma_n_for_restitution(double e);

}  // namespace dem
