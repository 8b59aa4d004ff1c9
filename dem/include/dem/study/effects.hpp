#pragma once
/// \file effects.hpp
/// Main effects of a two-level design (Plackett-Burman, factorials).
///
/// With coded levels +-1 and the model y = b0 + sum b_j x_j:
///   effect_j = mean(y | x_j = +1) - mean(y | x_j = -1) = 2 b_j   (balanced columns)
///   se(effect_j) = 2 se(b_j),  t_j = b_j / se(b_j),  df = n - k - 1
/// The error estimate comes from the residual of that model, which for a
/// Plackett-Burman design is exactly the sum of squares of its unused
/// ("dummy") columns: they span the orthogonal complement of the factors.
/// p values are two-sided Student t; t_crit = t(1 - alpha/2, df).
/// Contribution % = SS_j / SST with SS_j = n b_j^2.

#include "dem/study/model_fit.hpp"

#include <string>
#include <vector>

namespace dem::study {

struct Effect {
    std::string factor;
    double effect = 0, coefficient = 0, se = 0, t = 0, p = 0;
    double ss = 0, contribution_percent = 0;
    int rank = 0;  ///< 1 = largest |effect|
};

struct EffectsAnalysis {
    std::vector<Effect> effects;  ///< in factor order
    std::vector<std::size_t> by_size;  ///< factor indices by decreasing |effect|
    double df_error = 0, mse = 0, t_crit = 0, alpha = 0.05;
    ModelFit fit;
};

/// Main effects with t and p values; throws std::invalid_argument when there
/// are no error degrees of freedom left (n <= k + 1).
EffectsAnalysis main_effects(const Rows& coded, const std::vector<double>& y, const std::vector<std::string>& names,
                             double alpha = 0.05);

}  // namespace dem::study
