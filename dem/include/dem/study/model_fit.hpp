#pragma once
/// \file model_fit.hpp
/// Polynomial response-surface models in coded units, fitted by least squares
/// (Eigen column-pivoting QR), with the ANOVA and fit statistics of
/// Design-Expert.
///
/// Model: y = X b + e, X[i][t] = prod_j x_ij^p_tj for term t with powers p_t
/// (the intercept has all powers 0). With n runs and p terms:
///   b = (X'X)^-1 X'y,  residual e = y - X b,  SSE = e'e,  df_E = n - p,
///   MSE = SSE / df_E,  se(b_t) = sqrt(MSE [(X'X)^-1]_tt),  t = b_t / se,
///   p value 2 P(T_dfE > |t|),  95 % CI b_t +- t(0.975, df_E) se.
///   SST = sum (y - ybar)^2; model: SS = SST - SSE, df = p - 1, F = MS/MSE.
///   Term SS are partial ("type III"): SSE(model without t) - SSE; df 1;
///   F = SS/MSE (equal to t^2).
///   Pure error: groups of identical coded rows, SS_PE = sum (y - group mean)^2,
///   df_PE = sum (n_g - 1); lack of fit SS_LOF = SSE - SS_PE, df = df_E - df_PE,
///   F = MS_LOF / MS_PE.
///   R^2 = 1 - SSE/SST;  adj R^2 = 1 - (SSE/df_E) / (SST/(n-1));
///   hat matrix H = X (X'X)^-1 X', leverage h_ii; PRESS = sum (e_i/(1-h_ii))^2;
///   predicted R^2 = 1 - PRESS/SST;
///   adequate precision = (max yhat - min yhat) / sqrt(p MSE / n) over the runs
///   (Design-Expert: the mean prediction variance over the design is p MSE/n;
///   above 4 is "adequate").
///   Prediction at x0: yhat = x0'b, var(mean) = MSE x0'(X'X)^-1 x0,
///   95 % prediction interval yhat +- t(0.975, df_E) sqrt(MSE (1 + x0'(X'X)^-1 x0)).
///   Internally studentised residual r_i = e_i / sqrt(MSE (1 - h_ii)).
///
/// Coefficients in actual units: x_j = (a_j - m_j)/h_j (or with log10 a_j, see
/// factor.hpp) is substituted and the polynomial expanded.

#include "dem/study/design.hpp"
#include "dem/study/factor.hpp"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace dem::study {

/// A term: the power of each factor (all 0 = intercept).
using Term = std::vector<int>;

/// Intercept + main effects.
std::vector<Term> linear_terms(std::size_t k);
/// Intercept + main effects + two-factor interactions.
std::vector<Term> interaction_terms(std::size_t k);
/// Full quadratic in Design-Expert's order: 1, A.., AB, AC.., A^2, B^2 ...
std::vector<Term> quadratic_terms(std::size_t k);
/// "Intercept", "X1", "X1X3", "X1^2" from the factor names.
std::string term_name(const Term& t, const std::vector<std::string>& names);

struct Coefficient {
    std::string term;
    double estimate = 0, se = 0, t = 0, p = 0, ci_low = 0, ci_high = 0;
    double vif = 1;  ///< variance inflation factor (1 for an orthogonal design)
};

struct AnovaRow {
    std::string source;
    double ss = 0, df = 0, ms = 0, f = 0, p = 0;  ///< f, p NaN where not defined
};

struct Prediction {
    double mean = 0;                 ///< yhat
    double se_mean = 0;              ///< standard error of the mean prediction
    double pi_low = 0, pi_high = 0;  ///< prediction interval of a new run
    double ci_low = 0, ci_high = 0;  ///< confidence interval of the mean
};

struct ModelFit {
    std::vector<std::string> factor_names;
    std::vector<Term> terms;
    std::vector<Coefficient> coef;       ///< coded units, one per term
    std::vector<AnovaRow> anova;         ///< Model, terms, Residual, [Lack of Fit, Pure Error], Cor Total
    std::size_t n = 0, p = 0;
    double df_error = 0, sse = 0, mse = 0, sst = 0, mean = 0;
    double r2 = 0, adj_r2 = 0, pred_r2 = 0, press = 0, adeq_precision = 0, std_dev = 0, cv_percent = 0;
    double df_pure_error = 0, ss_pure_error = 0;  ///< 0 when there are no replicates
    std::vector<double> y, fitted, residual, leverage, studentized;
    Eigen::MatrixXd xtx_inv;
    Rows coded;

    /// Model row of x (coded).
    Eigen::VectorXd row(const std::vector<double>& x) const;
    double predict(const std::vector<double>& x) const;
    Prediction predict_interval(const std::vector<double>& x, double level = 0.95) const;
    /// Coefficient of each term in actual units (same term list; log coding:
    /// in log10 of the actual values).
    std::vector<double> actual_coefficients(const std::vector<Factor>& f) const;
};

/// Fits y ~ terms on the coded rows. Throws std::invalid_argument when the
/// model matrix is singular, naming the aliased terms, or when n < p.
ModelFit fit_model(const Rows& coded, const std::vector<double>& y, const std::vector<Term>& terms,
                   const std::vector<std::string>& factor_names);

/// Terms whose column is (numerically) a linear combination of the earlier
/// ones: the aliased terms of a singular model. Empty if X has full rank.
std::vector<std::string> aliased_terms(const Rows& coded, const std::vector<Term>& terms,
                                       const std::vector<std::string>& factor_names);

}  // namespace dem::study
