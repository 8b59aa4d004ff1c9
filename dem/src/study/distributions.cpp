#include "dem/study/distributions.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dem::study {

namespace {

// Continued fraction of I_x(a, b) (modified Lentz).
double beta_cf(double x, double a, double b)
{
    const double tiny = 1e-300, eps = 1e-15;
    const double qab = a + b, qap = a + 1, qam = a - 1;
    double c = 1, d = 1 - qab * x / qap;
    if (std::abs(d) < tiny) d = tiny;
    d = 1 / d;
    double h = d;
    for (int m = 1; m <= 10000; ++m) {
        const int m2 = 2 * m;
        double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
        d = 1 + aa * d;
        if (std::abs(d) < tiny) d = tiny;
        c = 1 + aa / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1 / d;
        h *= d * c;
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
        d = 1 + aa * d;
        if (std::abs(d) < tiny) d = tiny;
        c = 1 + aa / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1 / d;
        const double del = d * c;
        h *= del;
        if (std::abs(del - 1) < eps) return h;
    }
    return h;  // converged to the attainable precision
}

template <class F>
double bisect(F cdf, double p, double lo, double hi)
{
    while (cdf(hi) < p) {
        lo = hi;
        hi *= 2;
        if (hi > 1e300) return std::numeric_limits<double>::infinity();
    }
    for (int i = 0; i < 400 && hi - lo > 1e-13 * std::max(1.0, std::abs(hi)); ++i) {
        const double m = 0.5 * (lo + hi);
        (cdf(m) < p ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
}

void check_p(double p, const char* who)
{
    if (!(p > 0 && p < 1)) throw std::invalid_argument(std::string(who) + ": probability must be in (0, 1), got " + std::to_string(p));
}

}  // namespace

double incomplete_beta(double x, double a, double b)
{
    if (!(a > 0) || !(b > 0)) throw std::invalid_argument("incomplete_beta: a and b must be > 0");
    if (std::isnan(x)) return x;
    if (x <= 0) return 0;
    if (x >= 1) return 1;
    const double lbt = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
    const double bt = std::exp(lbt);
    if (x < (a + 1) / (a + b + 2)) return bt * beta_cf(x, a, b) / a;
    return 1 - bt * beta_cf(1 - x, b, a) / b;
}

double t_two_sided_p(double t, double dof)
{
    if (!(dof > 0)) throw std::invalid_argument("t distribution: degrees of freedom must be > 0");
    if (std::isnan(t)) return t;
    if (std::isinf(t)) return 0;
    return incomplete_beta(dof / (dof + t * t), 0.5 * dof, 0.5);
}

double t_cdf(double t, double dof)
{
    const double p2 = t_two_sided_p(t, dof);
    return t >= 0 ? 1 - 0.5 * p2 : 0.5 * p2;
}

double t_quantile(double p, double dof)
{
    check_p(p, "t_quantile");
    if (p == 0.5) return 0;
    if (p < 0.5) return -t_quantile(1 - p, dof);
    return bisect([&](double t) { return t_cdf(t, dof); }, p, 0.0, 2.0);
}

double f_cdf(double f, double d1, double d2)
{
    if (!(d1 > 0) || !(d2 > 0)) throw std::invalid_argument("F distribution: degrees of freedom must be > 0");
    if (std::isnan(f)) return f;
    if (f <= 0) return 0;
    if (std::isinf(f)) return 1;
    return incomplete_beta(d1 * f / (d1 * f + d2), 0.5 * d1, 0.5 * d2);
}

double f_upper_p(double f, double d1, double d2)
{
    if (!(d1 > 0) || !(d2 > 0)) throw std::invalid_argument("F distribution: degrees of freedom must be > 0");
    if (std::isnan(f)) return f;
    if (f <= 0) return 1;
    if (std::isinf(f)) return 0;
    // Complementary form keeps small p values accurate.
    return incomplete_beta(d2 / (d2 + d1 * f), 0.5 * d2, 0.5 * d1);
}

double f_quantile(double p, double d1, double d2)
{
    check_p(p, "f_quantile");
    return bisect([&](double f) { return f_cdf(f, d1, d2); }, p, 0.0, 2.0);
}

double chi2_upper_p(double x, double dof)
{
    if (!(dof > 0)) throw std::invalid_argument("chi-square distribution: degrees of freedom must be > 0");
    if (std::isnan(x)) return x;
    if (x <= 0) return 1;
    if (std::isinf(x)) return 0;
    const double a = 0.5 * dof, z = 0.5 * x;
    const double lg = std::lgamma(a);
    if (z < a + 1) {
        // P(a, z) by its series; Q = 1 - P.
        double ap = a, sum = 1.0 / a, del = sum;
        for (int n = 0; n < 10000; ++n) {
            ap += 1;
            del *= z / ap;
            sum += del;
            if (std::abs(del) < std::abs(sum) * 1e-16) break;
        }
        return 1 - sum * std::exp(-z + a * std::log(z) - lg);
    }
    // Q(a, z) by its continued fraction (modified Lentz).
    const double tiny = 1e-300;
    double b = z + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
    for (int i = 1; i < 10000; ++i) {
        const double an = -i * (i - a);
        b += 2;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1 / d;
        const double del = d * c;
        h *= del;
        if (std::abs(del - 1) < 1e-16) break;
    }
    return std::exp(-z + a * std::log(z) - lg) * h;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normal_quantile(double p)
{
    check_p(p, "normal_quantile");
    if (p < 0.5) return -normal_quantile(1 - p);
    return bisect([](double z) { return normal_cdf(z); }, p, 0.0, 2.0);
}

}  // namespace dem::study
