#pragma once
/// \file strength_refinement.hpp
/// The strength of one effect, refined on its simulated, nonlinear response
/// (`clamdem diagnose`, step 4 of study/diagnosis.hpp). A candidate's
/// signature is the secant (m(s_ref) - m(0))/s_ref; effects respond
/// nonlinearly (a gauge peak to its response time, the mean over a size
/// population to s^2), so the linear estimate is only a start.
///
/// Inputs, standardised as in diagnosis.hpp: the residuals r (N), the
/// sensitivities J (N x p) of the model's own parameters, and samples
/// (s_j, D_j) of the effect's response, D(s) = (m(s) - m(0))/u, D(0) = 0.
/// Method:
///   D^(s)  the Lagrange interpolant through the (at most) 3 samples nearest s
///          (quadratic; linear with two samples);
///   chi2(s) = |P (r - D^(s))|^2, P = I - Q Q^T, Q an orthonormal basis of
///          range(J) (Householder QR), i.e. the parameters refitted alongside;
///   se(s)  = sqrt([(A^T A)^-1]_ss), A = [J, dD^/ds(s)]: the standard error of
///          s from the local slope, with the parameters free;
///   iterate: simulate at the current estimate (a new sample), minimise
///          chi2 over [0, min(s_max, 4 max_j s_j)] (a 400-point scan, then a
///          golden-section polish), until the new estimate lies within
///          max(1e-3 s, se/4) of the last simulated strength, or after
///          max_iter simulations;
///   result: the simulated sample within that tolerance of the estimate (one
///          more simulation if none is), and se there.
/// Closed-form tests: tests/study/test_strength_refinement.cpp.
#include <Eigen/Dense>

#include <functional>
#include <vector>

namespace dem::study {

struct StrengthSample {
    double s = 0;       ///< strength
    Eigen::VectorXd D;  ///< standardised change of the predictions at s
};

struct StrengthRefinement {
    double strength = 0;      ///< of the chosen simulated sample
    double se = 0;            ///< standard error at it
    std::size_t sample = 0;   ///< its index in the samples
    int simulations = 0;      ///< new samples simulated
};

/// Refines the strength from s_start. `samples` holds the known samples (at
/// least s = 0 and one more) and gets the new ones appended in the order
/// `simulate(s)` is called; simulate returns D(s).
StrengthRefinement refine_strength(const Eigen::VectorXd& r, const Eigen::MatrixXd& J,
                                   std::vector<StrengthSample>& samples, double s_start, double s_max, int max_iter,
                                   const std::function<Eigen::VectorXd(double)>& simulate);

}  // namespace dem::study
