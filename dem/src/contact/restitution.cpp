#include "dem/contact/restitution.hpp"

#include "dem/core/types.hpp"

#include <cmath>
#include <string>

namespace dem {

double restitution_beta(double e)
{
    if (e >= 1.0) return 0.0;
    const double l = std::log(e);
    return l / std::sqrt(l * l + pi * pi);
}

double edem_gamma_n(double e) { return std::sqrt(5.0) * std::fabs(restitution_beta(e)); }

namespace {

// Right-hand side of the scaled equation: x'' = -max(0, x^1.5 + g x^0.25 x').
double accel(double x, double v, double g)
{
    if (x <= 0.0) return 0.0;
    const double f = x * std::sqrt(x) + g * std::sqrt(std::sqrt(x)) * v;
    return f > 0.0 ? -f : 0.0;
}

}  // namespace

double restitution_of_gamma(double g)
{
    // RK4 in scaled time; the elastic contact lasts about 3.2 units.
    const double h = 1.0e-4;  // restitution converges to ~1e-7 at this step
    double x = 0.0, v = 1.0;
    for (long n = 0; n < 50000000L; ++n) {
        const double k1x = v, k1v = accel(x, v, g);
        const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v, g);
        const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v, g);
        const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v, g);
        const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
        const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (n > 0 && xn <= 0.0) {
            // Interpolate the velocity at the crossing x = 0.
            const double s = x / (x - xn);
            return -(v + s * (vn - v));
        }
        if (xn <= 0.0 && n == 0) return 0.0;
        x = xn;
        v = vn;
        // With clamping, once the force vanishes the bodies separate freely.
        if (v < 0.0 && accel(x, v, g) == 0.0) return -v;
    }
    return 0.0;
}

double gamma_n_for_restitution(double e)
{
    if (!(e > 0.0 && e <= 1.0))
        throw InputError("restitution " + std::to_string(e) + " is outside the accepted range (0, 1]");
    if (e == 1.0) return 0.0;
    // The result is that of bisection on [0, hi] (hi: the first power of two
    // with r(hi) <= e) to a width of 1e-10 hi, which takes about 34 solves
    // of the scaled equation. r decreases with gamma, so a bisection step at
    // `mid` is decided, without a solve, by any solved point: r(mid) > e if
    // mid <= A (the largest gamma solved with r > e), r(mid) <= e if mid >= B
    // (the smallest with r <= e). Regula falsi (Illinois) first narrows
    // [A, B] to 1e-11 hi in a few solves; the bisection then solves only the
    // midpoints inside [A, B], so it takes the same steps and gives the same
    // bits. (r is monotone to the last bit near the root: checked at steps of
    // 1e-13 gamma, and against plain bisection in tests/contact.)
    double A = 0.0, B = 0.0, fA = 1.0 - e, fB = 0.0;  // r(0) = 1 (undamped), not solved
    bool have_B = false;
    auto solve = [&](double g) {
        const double f = restitution_of_gamma(g) - e;
        if (f > 0.0 && g > A) {
            A = g;
            fA = f;
        } else if (f <= 0.0 && (!have_B || g < B)) {
            B = g;
            fB = f;
            have_B = true;
        }
        return f > 0.0;
    };
    double hi = 1.0;
    while (solve(hi)) {
        hi *= 2.0;
        if (hi > 1e4) throw InputError("restitution " + std::to_string(e) + " is too small to reach with viscous damping");
    }
    int side = 0;
    for (int it = 0; it < 40 && B - A > 1e-11 * hi; ++it) {
        double g = (A * fB - B * fA) / (fB - fA);
        if (!(g > A && g < B)) g = 0.5 * (A + B);
        if (solve(g)) {
            if (side > 0) fB *= 0.5;
            side = 1;
        } else {
            if (side < 0) fA *= 0.5;
            side = -1;
        }
    }
    double lo = 0.0;
    for (int it = 0; it < 60 && hi - lo > 1e-10 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        const bool above = mid <= A || (mid < B && solve(mid));
        (above ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace dem
