#pragma once
/// \file steepest.hpp
/// Path of steepest ascent or descent from a first-order model in coded units.
///
/// With first-order coefficients b_j (coded), the base factor is the one with
/// the largest |b_j|. Direction (per unit step of the base factor):
///   d_j = s b_j / |b_base|,  s = +1 ascent, -1 descent,
/// point k:  x_k = x_0 + k * step * d   (k = 0 .. n_steps), coded units.
/// "step" is the move of the base factor per step, in coded units; each
/// other factor moves step * |d_j|. The points may leave the [-1, 1] box: that
/// is the purpose of the path.
///
/// The calibration minimises the relative error e = |F_exp - F_sim| / F_exp.
/// On a response F that should reach F_exp, the path therefore ascends F when
/// the centre response is below the target and descends otherwise
/// (direction_for_target).

#include <string>
#include <vector>

namespace dem::study {

struct SteepestPath {
    std::vector<std::string> factors;
    std::vector<double> coefficients;  ///< the b_j used
    std::vector<double> direction;     ///< d_j (base factor: +-1)
    std::size_t base = 0;
    double step = 0;
    bool ascent = true;
    std::vector<std::vector<double>> coded;  ///< the points, k = 0 .. n_steps
    std::string description() const;          ///< direction and step in words
};

SteepestPath steepest_path(const std::vector<std::string>& factors, const std::vector<double>& coefficients,
                           bool ascent, double step, int n_steps, const std::vector<double>& origin);

/// e = |F_exp - F_sim| / F_exp (F_exp != 0).
double relative_error(double f_sim, double f_exp);

/// True (ascent) when the response at the start is below the target.
inline bool direction_for_target(double response_at_start, double target) { return response_at_start < target; }

}  // namespace dem::study
