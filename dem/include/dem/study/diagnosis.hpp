#pragma once
/// \file diagnosis.hpp
/// Which missing physical effect explains the residuals of a model against
/// measurements (`clamdem diagnose`; ../shared/DESIGN.md, "Physical effects
/// and the model-measurement loop"). Pure linear algebra on standardised
/// quantities, so it is tested on closed-form cases; the simulations that
/// feed it are in apps/clamdem/diagnose.cpp.
///
/// Inputs, all divided by each record's standard uncertainty u_i:
///   r     (N)    residuals, measured minus predicted;
///   J     (N x p) sensitivities of the predictions to the model's own
///                parameters, per unit relative change;
///   S_k   (N)    signature of candidate effect k: the change of the
///                predictions per unit of its strength, (m(s_ref) - m(0))/s_ref.
/// Method:
///  1. Recalibration. P = I - Q Q^T with Q an orthonormal basis of range(J)
///     (column-pivoted QR; parameters without effect drop out). The
///     recalibrated residuals are P r; chi2 = |P r|^2 on N - rank(J) degrees
///     of freedom. The lack-of-fit p value is chi2_upper_p.
///  2. Identifiability. S_k,perp = P S_k is the part of the signature that no
///     recalibration can absorb; iota_k = |P S_k| / |S_k| in [0, 1]. The
///     parameter whose sensitivity has the largest |cos| with S_k is the one
///     it is "confounded with" when iota_k is small.
///  3. Sparse fit. For every subset T of at most `max_terms` candidates,
///     least squares of P r on the columns P S_k, k in T, with every strength
///     inside its [lower, upper] bounds (a subset whose free optimum leaves the
///     bounds is not admissible; a single term is clamped). Score by the
///     extended BIC (Chen & Chen 2008, gamma = 1), which guards against
///     spurious terms when there are many candidates K:
///       EBIC = chi2_T + (rank J + |T|) ln N + 2 ln C(K, |T|);
///     a pair is considered only when the best single term (by EBIC) leaves
///     a misfit (lack-of-fit p < alpha), and must lower the EBIC further.
///  4. Bagging (stability selection, Meinshausen & Buehlmann 2010). The
///     selection is repeated on `bootstrap` random halves of the records
///     (drawn without replacement, P recomputed each time); the inclusion
///     probability of k is the fraction of resamples whose selection holds k.
///  5. Strength interval: s_hat +- 1.96 se from the fit, inside [lower, upper] (se^2 the diagonal of
///     (S_T^T S_T)^-1), widened to the 2.5-97.5 % range of the bootstrap
///     estimates on the halves.
/// Verdict (alpha = `alpha`):
///   no_misfit    the model as given is within the scatter (p >= alpha);
///   absorbed     recalibrating the parameters removes the misfit;
///   confounded   ... and a candidate with iota < identifiability_min explains
///                the raw residuals on its own (p >= alpha): the data cannot
///                tell it from the parameter;
///   explained    the robust part of the selection (members with inclusion
///                >= claim_inclusion) leaves residuals within the scatter
///                (p >= alpha);
///   unexplained  the misfit survives recalibration and no admissible subset
///                brings it within the scatter: "no candidate explains the
///                residuals" (the best partial candidate is still reported).

#include <Eigen/Dense>

#include <cstdint>
#include <string>
#include <vector>

namespace dem::study {

struct Candidate {
    std::string name;
    Eigen::VectorXd signature;   ///< per unit strength, standardised
    double lower = 0, upper = 1; ///< admissible added strength
};

struct DiagnosisOptions {
    double alpha = 0.01;
    int bootstrap = 200;          ///< resamples for the inclusion probabilities
    double subsample = 0.5;       ///< fraction of the records in each resample
    std::uint64_t seed = 1;
    int max_terms = 2;
    double identifiability_min = 0.3;
    double claim_inclusion = 0.5;
};

struct CandidateResult {
    std::string name;
    double inclusion = 0;             ///< bagged inclusion probability
    double strength = 0, se = 0;      ///< single-term fit after recalibration
    double lo = 0, hi = 0;            ///< 95 % interval (see the file comment)
    double identifiability = 0;       ///< iota in [0, 1]
    std::string closest_parameter;    ///< largest |cos| with S_k ("" if p = 0)
    double closest_cosine = 0;
    double chi2 = 0, p = 0;           ///< recalibrated model plus this effect alone
    double delta_bic = 0;             ///< EBIC against the recalibrated baseline (< 0: better)
    double chi2_raw_alone = 0, p_raw_alone = 0;  ///< this effect alone, no recalibration
    double reach = 0;                 ///< |P S_k| * max(|lower|, |upper|): the largest misfit (in sigma) it can explain
};

enum class Verdict { no_misfit, absorbed, confounded, explained, unexplained };
const char* to_string(Verdict v);

struct Diagnosis {
    std::size_t n = 0, rank = 0;
    double chi2_baseline = 0, p_baseline = 1;
    double chi2_recalibrated = 0, dof_recalibrated = 0, p_recalibrated = 1;
    Eigen::VectorXd recalibration;        ///< parameter changes (relative) that minimise |r - J d|
    Eigen::VectorXd recalibration_with_selected;  ///< the same, fitted together with the selected effects
    std::vector<CandidateResult> ranked;  ///< by inclusion, then delta BIC
    std::vector<std::string> selected;    ///< the best subset on all the records
    Eigen::VectorXd selected_strength;
    double chi2_selected = 0, p_selected = 1;
    Verdict verdict = Verdict::no_misfit;
    std::vector<std::string> confounded;  ///< "EFFECT~PARAMETER" for the confounded verdict
};

Diagnosis diagnose(const Eigen::VectorXd& r, const Eigen::MatrixXd& J, const std::vector<std::string>& parameters,
                   const std::vector<Candidate>& candidates, const DiagnosisOptions& options = {});

/// Standard uncertainty of a mean from the range of n specimens:
/// (max - min) / (d2(n) sqrt(n)), d2 the mean range of n standard normals
/// (Tippett 1925; tabulated for n = 2..25, a logarithmic extrapolation beyond).
double uncertainty_from_range(double range, int n);

/// Variance of a residual standardised by a replicate-based uncertainty of a
/// mean of n: it follows Student's t with n - 1 dof, so its variance is
/// (n - 1)/(n - 3) for n > 3 (infinite otherwise; this returns the n = 4
/// value, 3, for n <= 4). Dividing by its square root makes chi2 tests valid.
double replicate_variance_factor(int n);

}  // namespace dem::study
