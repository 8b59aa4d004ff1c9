#include "dem/study/optimise.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace dem::study {

namespace {
using Vec = std::vector<double>;

Vec clamp_box(Vec x)
{
    for (double& v : x) v = std::clamp(v, -1.0, 1.0);
    return x;
}

template <class F>
Vec nelder_mead(F f, Vec x0, double scale, int iters)
{
    const std::size_t n = x0.size();
    std::vector<Vec> s(n + 1, x0);
    for (std::size_t i = 0; i < n; ++i) s[i + 1][i] += (x0[i] > 0 ? -scale : scale);
    std::vector<double> fv(n + 1);
    for (std::size_t i = 0; i <= n; ++i) fv[i] = f(clamp_box(s[i]));
    for (int it = 0; it < iters; ++it) {
        std::vector<std::size_t> o(n + 1);
        for (std::size_t i = 0; i <= n; ++i) o[i] = i;
        std::sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return fv[a] < fv[b]; });
        const std::size_t best = o[0], worst = o[n], second = o[n - 1];
        if (std::abs(fv[worst] - fv[best]) < 1e-18 * (1 + std::abs(fv[best]))) break;
        Vec c(n, 0.0);
        for (std::size_t i = 0; i <= n; ++i)
            if (i != worst)
                for (std::size_t j = 0; j < n; ++j) c[j] += s[i][j] / n;
        const auto along = [&](double t) {
            Vec p(n);
            for (std::size_t j = 0; j < n; ++j) p[j] = c[j] + t * (s[worst][j] - c[j]);
            return clamp_box(p);
        };
        const Vec r = along(-1);
        const double fr = f(r);
        if (fr < fv[best]) {
            const Vec e = along(-2);
            const double fe = f(e);
            if (fe < fr) {
                s[worst] = e;
                fv[worst] = fe;
            } else {
                s[worst] = r;
                fv[worst] = fr;
            }
        } else if (fr < fv[second]) {
            s[worst] = r;
            fv[worst] = fr;
        } else {
            const Vec k = along(0.5);
            const double fk = f(k);
            if (fk < fv[worst]) {
                s[worst] = k;
                fv[worst] = fk;
            } else {
                for (std::size_t i = 0; i <= n; ++i)
                    if (i != best) {
                        for (std::size_t j = 0; j < n; ++j) s[i][j] = s[best][j] + 0.5 * (s[i][j] - s[best][j]);
                        s[i] = clamp_box(s[i]);
                        fv[i] = f(s[i]);
                    }
            }
        }
    }
    std::size_t b = 0;
    for (std::size_t i = 1; i <= n; ++i)
        if (fv[i] < fv[b]) b = i;
    return clamp_box(s[b]);
}
}  // namespace

double target_desirability(double y, double target, double lo, double hi)
{
    if (y == target) return 1.0;
    if (y < target) return lo < target && y > lo ? (y - lo) / (target - lo) : 0.0;
    return hi > target && y < hi ? (hi - y) / (hi - target) : 0.0;
}

OptimumResult optimise_target(const ModelFit& m, double target, unsigned seed)
{
    const std::size_t k = m.factor_names.size();
    const double tol = 1e-12 * (1 + std::abs(target));
    // Onto the target surface: Newton steps along the gradient of yhat
    // (central differences), inside the box; where the box stops it, the
    // point of closest approach on that face.
    const auto project = [&](Vec x) {
        x = clamp_box(x);
        for (int it = 0; it < 60; ++it) {
            const double d = m.predict(x) - target;
            if (std::abs(d) <= tol) break;
            Vec g(k);
            double g2 = 0;
            for (std::size_t j = 0; j < k; ++j) {
                Vec a = x, b = x;
                a[j] = std::min(a[j] + 1e-6, 1.0);
                b[j] = std::max(b[j] - 1e-6, -1.0);
                g[j] = (m.predict(a) - m.predict(b)) / (a[j] - b[j]);
                // A coordinate at a bound that the step would push out stays.
                if ((x[j] >= 1.0 && -d * g[j] > 0) || (x[j] <= -1.0 && -d * g[j] < 0)) g[j] = 0;
                g2 += g[j] * g[j];
            }
            if (!(g2 > 0)) break;
            Vec nx(k);
            for (std::size_t j = 0; j < k; ++j) nx[j] = x[j] - d * g[j] / g2;
            nx = clamp_box(nx);
            if (nx == x) break;
            x = nx;
        }
        return x;
    };
    // Lexicographic: the miss first (weighted far above any v), then v.
    const double big = 1e12 / (1 + target * target);
    const auto J = [&](const Vec& x0) {
        const Vec x = project(x0);
        const Eigen::VectorXd r = m.row(x);
        const double d = m.predict(x) - target;
        return big * d * d + r.dot(m.xtx_inv * r);
    };
    std::vector<Vec> starts{Vec(k, 0.0)};
    if (k <= 10)
        for (unsigned c = 0; c < (1u << k); ++c) {
            Vec x(k);
            for (std::size_t j = 0; j < k; ++j) x[j] = (c >> j) & 1 ? 0.5 : -0.5;
            starts.push_back(x);
        }
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 20; ++i) {
        Vec x(k);
        for (double& v : x) v = u(rng);
        starts.push_back(x);
    }
    Vec best;
    double fb = std::numeric_limits<double>::infinity();
    for (const auto& s0 : starts) {
        Vec x = nelder_mead(J, s0, 0.25, 400);
        x = nelder_mead(J, x, 0.05, 400);  // restart: Nelder-Mead can stall
        const double f = J(x);
        if (f < fb) {
            fb = f;
            best = x;
        }
    }
    OptimumResult o;
    o.coded = project(best);
    o.prediction = m.predict_interval(o.coded);
    o.target = target;
    o.miss = std::abs(o.prediction.mean - target);
    const double lo = *std::min_element(m.y.begin(), m.y.end()), hi = *std::max_element(m.y.begin(), m.y.end());
    o.desirability = target_desirability(o.prediction.mean, target, lo, hi);
    return o;
}

}  // namespace dem::study
