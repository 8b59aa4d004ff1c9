#pragma once
/// \file strength_scatter.hpp
/// Key: strength_weibull_modulus (per bond type), scatter_seed (bonds level).
/// Bond strength scatter: each bond's normal and shear strengths are
/// multiplied by one factor w drawn from a Weibull distribution of modulus m
/// scaled to mean 1:
///   w = lambda (-ln U)^(1/m),   lambda = 1 / Gamma(1 + 1/m),
///   E[w] = 1,   CV[w] = sqrt(Gamma(1 + 2/m) / Gamma(1 + 1/m)^2 - 1),
/// so sigma_c,bond = w sigma_c and tau_c,bond = w tau_c (one factor: a weak
/// bond is weak in tension and shear alike).
/// U in (0, 1) comes from a counter-based hash (splitmix64 rounds) of
/// (scatter_seed, lower particle id, higher particle id): the draw of a bond
/// does not depend on the bond order, the storage order or the thread count,
/// and a restart re-derives it exactly.
/// Parameters: m [-], 0 = off (w = 1), else [1, 100] (m = 1: exponential,
/// CV 1; m = 10: CV 0.12); scatter_seed: integer, default 1.
/// Example YAML:
///   bonds:
///     scatter_seed: 3
///     types:
///       - {pair: [shell, shell], ..., strength_weibull_modulus: 8}
/// See also: parallel_bond.hpp (failure check), rate_strength.hpp.
#include "dem/core/types.hpp"

#include <cstdint>

namespace dem {

/// U in (0, 1) for the pair (id_a, id_b) (either order) and a seed.
double bond_uniform(std::uint64_t seed, Id id_a, Id id_b);

/// The strength factor w of one bond (above); m = 0 gives 1. InputError for
/// m outside {0} u [1, 100].
double bond_strength_factor(std::uint64_t seed, Id id_a, Id id_b, double m);

/// Mean-1 scale lambda = 1 / Gamma(1 + 1/m) and the CV of w for modulus m.
double weibull_unit_mean_scale(double m);
double weibull_cv(double m);

}  // namespace dem
