#pragma once
/// \file distributions.hpp
/// Student t and Fisher F distributions for effect and ANOVA tests, through
/// the regularised incomplete beta function.
///
///   I_x(a, b) = B(x; a, b) / B(a, b)        (continued fraction, Lentz's method,
///                                            Numerical Recipes 3rd ed. Sec. 6.4)
///   t, nu dof:  P(|T| > t)   = I_{nu/(nu+t^2)}(nu/2, 1/2)
///   F, d1, d2:  P(F <= f)    = I_{d1 f/(d1 f + d2)}(d1/2, d2/2)
/// Quantiles invert the CDFs by bisection to 1e-12 relative.
///
/// Checked against printed tables: t(0.975; 10) = 2.228, t(0.975; 3) = 3.182,
/// F(0.95; 3, 10) = 3.708, F(0.99; 5, 20) = 4.103.

namespace dem::study {

/// Regularised incomplete beta I_x(a, b), a, b > 0, 0 <= x <= 1.
double incomplete_beta(double x, double a, double b);

/// CDF of Student's t with `dof` degrees of freedom (dof > 0).
double t_cdf(double t, double dof);
/// Two-sided p value P(|T| >= |t|).
double t_two_sided_p(double t, double dof);
/// Quantile: t such that t_cdf(t, dof) = p, 0 < p < 1.
double t_quantile(double p, double dof);

/// CDF of F(d1, d2).
double f_cdf(double f, double d1, double d2);
/// Upper tail P(F >= f), the ANOVA p value.
double f_upper_p(double f, double d1, double d2);
/// Quantile: f such that f_cdf(f, d1, d2) = p.
double f_quantile(double p, double d1, double d2);

/// Upper tail of chi-square with `dof` > 0 degrees of freedom,
/// P(X >= x) = Q(dof/2, x/2), the regularised upper incomplete gamma function
/// (series for x < a + 1, continued fraction otherwise; Numerical Recipes
/// 3rd ed. Sec. 6.2). Checked: chi2(0.95; 10) = 18.307, chi2(0.99; 1) = 6.635.
double chi2_upper_p(double x, double dof);

/// Standard normal CDF and quantile.
double normal_cdf(double z);
double normal_quantile(double p);

}  // namespace dem::study
