#pragma once
/// \file splitmix.hpp
/// A small portable random stream: splitmix64 (Steele, Lea & Flood 2014),
/// with a uniform in (0, 1) and a Box–Muller standard normal. The numbers are
/// the same on every platform and compiler, which the std distributions do
/// not promise; batch runs, synthetic data and resampling use it so that a
/// seed reproduces a study exactly.
#include "dem/core/types.hpp"

#include <cmath>
#include <cstdint>

namespace dem {

/// The splitmix64 output function: a bijective 64-bit mixer of z + the
/// golden-ratio increment (the stream's next() of state z, and a hash).
inline std::uint64_t splitmix64_mix(std::uint64_t z)
{
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/// Uniform in (0, 1) from 64 bits: the top 53, centred in their interval.
inline double unit_open_interval(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

struct SplitMix64 {
    std::uint64_t s;  ///< state; seed it directly

    /// Next 64-bit output.
    std::uint64_t next()
    {
        const std::uint64_t z = splitmix64_mix(s);
        s += 0x9E3779B97F4A7C15ull;
        return z;
    }
    /// Uniform in (0, 1).
    double uniform() { return unit_open_interval(next()); }
    /// Standard normal (Box–Muller, one of the pair).
    double normal()
    {
        const double u1 = uniform(), u2 = uniform();
        return std::sqrt(-2 * std::log(u1)) * std::cos(2 * pi * u2);
    }
};

}  // namespace dem
