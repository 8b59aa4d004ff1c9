// Bond strength scatter (definitions in strength_scatter.hpp).
#include "dem/bond/strength_scatter.hpp"

#include "dem/core/splitmix.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace dem {

double bond_uniform(std::uint64_t seed, Id id_a, Id id_b)
{
    const std::uint64_t lo = static_cast<std::uint64_t>(std::min(id_a, id_b));
    const std::uint64_t hi = static_cast<std::uint64_t>(std::max(id_a, id_b));
    const std::uint64_t h = splitmix64_mix(splitmix64_mix(splitmix64_mix(seed) ^ lo) ^ hi);
    return unit_open_interval(h);  // (0, 1), never 0 or 1
}

double weibull_unit_mean_scale(double m) { return 1.0 / std::tgamma(1.0 + 1.0 / m); }

double weibull_cv(double m)
{
    const double g1 = std::tgamma(1.0 + 1.0 / m);
    return std::sqrt(std::tgamma(1.0 + 2.0 / m) / (g1 * g1) - 1.0);
}

double bond_strength_factor(std::uint64_t seed, Id id_a, Id id_b, double m)
{
    if (m == 0.0) return 1.0;
    if (!(m >= 1.0 && m <= 100.0))
        throw InputError("strength_weibull_modulus = " + std::to_string(m) + " is outside the accepted range: 0 (off) or [1, 100]");
    const double u = bond_uniform(seed, id_a, id_b);
    return weibull_unit_mean_scale(m) * std::pow(-std::log(u), 1.0 / m);
}

}  // namespace dem
