#pragma once
/// \file canonical.hpp
/// Canonical analysis of a fitted second-order response surface (Box and
/// Wilson; Myers, Montgomery and Anderson-Cook, "Response Surface
/// Methodology", ch. 6), in coded units:
///   yhat(x) = b0 + x'b + x'B x,  B symmetric, B_jj = b_jj, B_jk = b_jk / 2,
///   stationary point x_s = -B^-1 b / 2,  yhat_s = b0 + x_s'b / 2,
///   yhat(x_s + w) = yhat_s + sum_i lambda_i z_i^2 with lambda_i the
///   eigenvalues of B (z = M'w, M its eigenvectors).
/// All lambda < 0: a maximum; all > 0: a minimum; mixed signs: a saddle
/// point. An eigenvalue near 0 (|lambda| <= 1e-6 max|lambda|) is a ridge: the
/// response hardly changes along its eigenvector, and x_s is not defined.
/// Where a calibration seeks a target T inside the range of yhat, the set
/// yhat(x) = T is a (k-1)-dimensional surface: one target does not identify
/// k parameters.

#include "dem/study/model_fit.hpp"

#include <string>
#include <vector>

namespace dem::study {

struct CanonicalAnalysis {
    std::vector<double> stationary;   ///< x_s, coded (empty for a ridge)
    double response = 0;              ///< yhat(x_s)
    std::vector<double> eigenvalues;  ///< of B, ascending
    std::string nature;               ///< "maximum", "minimum", "saddle point" or "ridge"
    bool inside = false;              ///< x_s inside the coded box |x_j| <= 1
};

/// Throws std::invalid_argument unless the model has the intercept, every
/// first-order term, every two-factor interaction and every square term
/// (quadratic_terms()).
CanonicalAnalysis canonical_analysis(const ModelFit& model);

}  // namespace dem::study
