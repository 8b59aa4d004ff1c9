#pragma once
/// \file optimise.hpp
/// The factor setting inside the coded box |x_j| <= 1 whose predicted response
/// hits a target.
///
/// Lexicographic objective: hit the target first, then the most precise
/// prediction. Each trial point x is moved onto the target surface
/// yhat = T by Newton steps along the gradient of yhat, inside the box (a
/// target the box cannot reach leaves the point of closest approach), P(x);
/// Nelder-Mead from the centre, the 2^k half-way corners and 20 seeded random
/// starts then minimises
///   J(x) = 1e12 (yhat(P(x)) - T)^2 / (1 + T^2) + v(P(x)),   v = x'(X'X)^-1 x,
/// v (times MSE) being the variance of the mean prediction. A target is
/// usually hit on a whole surface of settings, and among them this picks one
/// whose prediction is most precise. That need not be unique: in a rotatable
/// or nearly rotatable design v depends on the distance from the centre
/// alone, so the most precise settings on the target surface can form a
/// family, and which member the search returns is arbitrary (the target alone
/// does not fix the parameters). The result gives the predicted
/// response with its 95 % prediction interval, and the Derringer-Suich
/// two-sided target desirability (weights 1; lo, hi: the observed range):
///   d = (yhat - lo) / (T - lo)  for lo <= yhat <= T,
///   d = (hi - yhat) / (hi - T)  for T <= yhat <= hi,   0 outside.

#include "dem/study/model_fit.hpp"

namespace dem::study {

struct OptimumResult {
    std::vector<double> coded;
    Prediction prediction;
    double target = 0, miss = 0;  ///< |yhat - T|
    double desirability = 0;
};

/// The Derringer-Suich target desirability of y (above).
double target_desirability(double y, double target, double lo, double hi);

OptimumResult optimise_target(const ModelFit& model, double target, unsigned seed = 1);

}  // namespace dem::study
