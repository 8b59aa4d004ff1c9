#pragma once
/// \file optimise.hpp
/// The factor setting inside the coded box |x_j| <= 1 whose predicted response
/// hits a target.
///
/// Objective, minimised by Nelder-Mead from the centre, the 2^k half-way
/// corners and 20 seeded random starts (points clamped to the box):
///   J(x) = (yhat(x) - T)^2 + 1e-3 * MSE * v(x),   v(x) = x'(X'X)^-1 x
/// The second term, 1e-3 of the variance of the mean prediction, only breaks
/// ties: a target is usually hit on a whole surface of settings, and among
/// them this picks the one whose prediction is most precise (narrowest
/// interval). The result gives the predicted response with its 95 %
/// prediction interval, and Derringer's two-sided target desirability
///   d = 1 - |yhat - T| / max(T - lo, hi - T)   (lo, hi: the observed range),
/// clamped to [0, 1].

#include "dem/study/model_fit.hpp"

namespace dem::study {

struct OptimumResult {
    std::vector<double> coded;
    Prediction prediction;
    double target = 0, miss = 0;  ///< |yhat - T|
    double desirability = 0;
};

OptimumResult optimise_target(const ModelFit& model, double target, unsigned seed = 1);

}  // namespace dem::study
