// Distributions against printed tables; ANOVA against Montgomery's example and
// an independent brute-force computation; CI coverage on synthetic data.
#include "dem/study/design.hpp"
#include "dem/study/distributions.hpp"
#include "dem/study/effects.hpp"
#include "dem/study/model_fit.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace dem::study;

TEST_CASE("t and F distributions match printed table values", "[study][stats]")
{
    // Student t upper quantiles (e.g. Montgomery, Table II).
    CHECK(t_quantile(0.975, 10) == Approx(2.228).margin(5e-4));
    CHECK(t_quantile(0.975, 3) == Approx(3.182).margin(5e-4));
    CHECK(t_quantile(0.975, 1) == Approx(12.706).margin(5e-4));
    CHECK(t_quantile(0.95, 20) == Approx(1.725).margin(5e-4));
    CHECK(t_quantile(0.995, 5) == Approx(4.032).margin(5e-4));
    CHECK(t_quantile(0.025, 10) == Approx(-2.228).margin(5e-4));
    CHECK(t_two_sided_p(2.228, 10) == Approx(0.05).margin(1e-4));
    CHECK(t_cdf(0, 7) == Approx(0.5));
    // F upper quantiles (Table IV).
    CHECK(f_quantile(0.95, 3, 10) == Approx(3.708).margin(5e-4));
    CHECK(f_quantile(0.95, 1, 10) == Approx(4.965).margin(5e-4));
    CHECK(f_quantile(0.99, 5, 20) == Approx(4.103).margin(5e-4));
    CHECK(f_quantile(0.95, 10, 5) == Approx(4.735).margin(5e-4));
    CHECK(f_upper_p(3.708, 3, 10) == Approx(0.05).margin(1e-4));
    // F(1, nu) = t(nu)^2.
    CHECK(f_upper_p(2.5 * 2.5, 1, 7) == Approx(t_two_sided_p(2.5, 7)).epsilon(1e-10));
    // Incomplete beta identities.
    CHECK(incomplete_beta(0.3, 1, 1) == Approx(0.3));
    CHECK(incomplete_beta(0.3, 2, 3) + incomplete_beta(0.7, 3, 2) == Approx(1.0));
    CHECK(normal_quantile(0.975) == Approx(1.959964).margin(1e-6));
    CHECK_THROWS_AS(t_quantile(1.0, 3), std::invalid_argument);
}

TEST_CASE("ANOVA reproduces Montgomery's filtration-rate example (2^4, Example 6.2)", "[study][stats]")
{
    // Montgomery, Design and Analysis of Experiments, Example 6.2: filtration
    // rate, factors A (temperature), B (pressure), C (concentration), D (stirring
    // rate), standard order. Reduced model A, C, D, AC, AD; published ANOVA:
    // Model SS 5535.81 (5 df), A 1870.56, C 390.06, D 855.56, AC 1314.06,
    // AD 1105.56, residual 195.13 (10 df), total 5730.94 (15 df), F(A) = 95.86.
    const std::vector<double> y = {45, 71, 48, 65, 68, 60, 80, 65, 43, 100, 45, 104, 75, 86, 70, 96};
    const Design d = full_factorial(4);
    const std::vector<std::string> names = {"A", "B", "C", "D"};
    const std::vector<Term> terms = {{0, 0, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}, {1, 0, 1, 0}, {1, 0, 0, 1}};
    const ModelFit m = fit_model(d.coded, y, terms, names);
    REQUIRE(m.anova.size() == 8);
    CHECK(m.anova[0].source == "Model");
    CHECK(m.anova[0].ss == Approx(5535.81).margin(0.01));
    CHECK(m.anova[0].df == 5);
    CHECK(m.anova[0].f == Approx(56.74).margin(0.01));
    CHECK(m.anova[1].source == "A");
    CHECK(m.anova[1].ss == Approx(1870.56).margin(0.01));
    CHECK(m.anova[1].f == Approx(95.86).margin(0.01));
    CHECK(m.anova[2].ss == Approx(390.06).margin(0.01));
    CHECK(m.anova[3].ss == Approx(855.56).margin(0.01));
    CHECK(m.anova[4].source == "AC");
    CHECK(m.anova[4].ss == Approx(1314.06).margin(0.01));
    CHECK(m.anova[5].ss == Approx(1105.56).margin(0.01));
    CHECK(m.anova[6].source == "Residual");
    CHECK(m.anova[6].ss == Approx(195.13).margin(0.01));
    CHECK(m.anova[6].df == 10);
    CHECK(m.anova[7].ss == Approx(5730.94).margin(0.01));
    CHECK(m.coef[0].estimate == Approx(70.06).margin(0.005));
    CHECK(m.coef[1].estimate == Approx(10.81).margin(0.005));  // A effect 21.625 / 2
    CHECK(m.anova[0].p < 1e-4);
}

namespace {
// Independent brute force: normal equations by Gauss-Jordan, PRESS by refitting
// without each run in turn.
std::vector<double> solve_normal(const Rows& X, const std::vector<double>& y)
{
    const std::size_t p = X[0].size();
    std::vector<std::vector<double>> A(p, std::vector<double>(p + 1, 0.0));
    for (std::size_t i = 0; i < X.size(); ++i)
        for (std::size_t a = 0; a < p; ++a) {
            for (std::size_t b = 0; b < p; ++b) A[a][b] += X[i][a] * X[i][b];
            A[a][p] += X[i][a] * y[i];
        }
    for (std::size_t c = 0; c < p; ++c) {
        std::size_t piv = c;
        for (std::size_t r = c + 1; r < p; ++r)
            if (std::abs(A[r][c]) > std::abs(A[piv][c])) piv = r;
        std::swap(A[c], A[piv]);
        for (std::size_t r = 0; r < p; ++r) {
            if (r == c) continue;
            const double f = A[r][c] / A[c][c];
            for (std::size_t q = c; q <= p; ++q) A[r][q] -= f * A[c][q];
        }
    }
    std::vector<double> b(p);
    for (std::size_t c = 0; c < p; ++c) b[c] = A[c][p] / A[c][c];
    return b;
}
Rows quad_rows(const Rows& coded)
{
    Rows X;
    for (const auto& x : coded) {
        std::vector<double> r{1};
        for (double v : x) r.push_back(v);
        for (std::size_t i = 0; i < x.size(); ++i)
            for (std::size_t j = i + 1; j < x.size(); ++j) r.push_back(x[i] * x[j]);
        for (double v : x) r.push_back(v * v);
        X.push_back(r);
    }
    return X;
}
double dot(const std::vector<double>& a, const std::vector<double>& b)
{
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return s;
}
}  // namespace

TEST_CASE("Quadratic fit agrees with a brute-force computation (BBD, lack of fit)", "[study][stats]")
{
    const Design d = box_behnken(3, 3);
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0, 0.3);
    std::vector<double> y;
    for (const auto& x : d.coded)
        y.push_back(5 + x[0] - 2 * x[1] + 0.5 * x[0] * x[2] - 1.5 * x[1] * x[1] + 0.3 * x[2] * x[2] * x[0] + noise(rng));
    const std::vector<std::string> names = {"A", "B", "C"};
    const ModelFit m = fit_model(d.coded, y, quadratic_terms(3), names);
    const Rows X = quad_rows(d.coded);
    const auto b = solve_normal(X, y);
    double sse = 0, sst = 0, mean = 0;
    for (double v : y) mean += v / y.size();
    for (std::size_t i = 0; i < y.size(); ++i) {
        sse += std::pow(y[i] - dot(X[i], b), 2);
        sst += std::pow(y[i] - mean, 2);
    }
    for (std::size_t t = 0; t < b.size(); ++t) CHECK(m.coef[t].estimate == Approx(b[t]).margin(1e-10));
    CHECK(m.sse == Approx(sse).epsilon(1e-10));
    CHECK(m.sst == Approx(sst).epsilon(1e-10));
    CHECK(m.r2 == Approx(1 - sse / sst).epsilon(1e-12));
    CHECK(m.adj_r2 == Approx(1 - (sse / 5) / (sst / 14)).epsilon(1e-12));
    // PRESS by leave-one-out refits.
    double press = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        Rows Xi;
        std::vector<double> yi;
        for (std::size_t r = 0; r < y.size(); ++r)
            if (r != i) {
                Xi.push_back(X[r]);
                yi.push_back(y[r]);
            }
        press += std::pow(y[i] - dot(X[i], solve_normal(Xi, yi)), 2);
    }
    CHECK(m.press == Approx(press).epsilon(1e-8));
    CHECK(m.pred_r2 == Approx(1 - press / sst).epsilon(1e-8));
    // Pure error: the three centre runs.
    const double c = (y[12] + y[13] + y[14]) / 3;
    const double sspe = std::pow(y[12] - c, 2) + std::pow(y[13] - c, 2) + std::pow(y[14] - c, 2);
    CHECK(m.df_pure_error == 2);
    CHECK(m.ss_pure_error == Approx(sspe).epsilon(1e-10));
    const auto& lof = m.anova[m.anova.size() - 3];
    CHECK(lof.source == "Lack of Fit");
    CHECK(lof.df == 3);
    CHECK(lof.ss == Approx(sse - sspe).epsilon(1e-9));
    CHECK(lof.f == Approx(((sse - sspe) / 3) / (sspe / 2)).epsilon(1e-9));
    // Partial SS of a term: SSE without it minus SSE (brute force for A^2).
    Rows Xr;
    for (const auto& r : X) {
        auto q = r;
        q.erase(q.begin() + 7);  // A^2 is term 7: 1 A B C AB AC BC A^2 B^2 C^2
        Xr.push_back(q);
    }
    const auto br = solve_normal(Xr, y);
    double sser = 0;
    for (std::size_t i = 0; i < y.size(); ++i) sser += std::pow(y[i] - dot(Xr[i], br), 2);
    CHECK(m.anova[1 + 7 - 1].source == "A^2");
    CHECK(m.anova[1 + 7 - 1].ss == Approx(sser - sse).epsilon(1e-8));
    // Adequate precision: range of fitted values over sqrt(p MSE / n).
    double lo = 1e300, hi = -1e300;
    for (double f : m.fitted) {
        lo = std::min(lo, f);
        hi = std::max(hi, f);
    }
    CHECK(m.adeq_precision == Approx((hi - lo) / std::sqrt(10 * m.mse / 15)).epsilon(1e-12));
    // Mean leverage is p/n.
    double hs = 0;
    for (double h : m.leverage) hs += h;
    CHECK(hs == Approx(10.0).epsilon(1e-10));
    // Actual-unit coefficients reproduce the coded predictions.
    std::vector<Factor> f = {{"A", "", 10, 20, Coding::linear, ""}, {"B", "", 1e11, 1e12, Coding::log, ""}, {"C", "", -3, 5, Coding::linear, ""}};
    const auto ac = m.actual_coefficients(f);
    const std::vector<double> xc = {0.3, -0.7, 0.9};
    std::vector<double> xa;
    for (int j = 0; j < 3; ++j)  // log coding: the actual-unit polynomial is in log10 a
        xa.push_back(f[j].coding == Coding::log ? std::log10(f[j].to_actual(xc[j])) : f[j].to_actual(xc[j]));
    const auto ra = quad_rows({xa})[0];
    CHECK(dot(ra, ac) == Approx(m.predict(xc)).epsilon(1e-9));
}

TEST_CASE("Synthetic data: 95% confidence intervals cover the true coefficients at the stated rate", "[study][stats]")
{
    // Known quadratic in coded units plus N(0, sigma) noise, on each design.
    struct Case {
        const char* name;
        Design d;
    };
    std::vector<Case> cases = {{"BBD k=3", box_behnken(3, 3)},
                               {"BBD k=4", box_behnken(4, 3)},
                               {"BBD k=6", box_behnken(6, 6)},
                               {"BBD k=7", box_behnken(7, 6)},
                               {"CCD face k=3", central_composite(3, CcdType::face_centred, 4)},
                               {"CCD rot k=4", central_composite(4, CcdType::rotatable, 5)}};
    std::mt19937 rng(12345);
    std::normal_distribution<double> noise(0, 0.5);
    for (const auto& c : cases) {
        const std::size_t k = c.d.factors();
        const auto terms = quadratic_terms(k);
        std::vector<double> beta(terms.size());
        for (std::size_t t = 0; t < beta.size(); ++t) beta[t] = std::sin(1.0 + t) * 2;
        std::vector<std::string> names;
        for (std::size_t j = 0; j < k; ++j) names.push_back("X" + std::to_string(j + 1));
        const int reps = k >= 6 ? 150 : 400;
        int covered = 0, total = 0;
        for (int r = 0; r < reps; ++r) {
            std::vector<double> y;
            for (const auto& x : c.d.coded) {
                double v = 0;
                for (std::size_t t = 0; t < terms.size(); ++t) {
                    double tv = beta[t];
                    for (std::size_t j = 0; j < k; ++j)
                        for (int e = 0; e < terms[t][j]; ++e) tv *= x[j];
                    v += tv;
                }
                y.push_back(v + noise(rng));
            }
            const ModelFit m = fit_model(c.d.coded, y, terms, names);
            for (std::size_t t = 0; t < terms.size(); ++t) {
                covered += m.coef[t].ci_low <= beta[t] && beta[t] <= m.coef[t].ci_high;
                ++total;
            }
        }
        const double rate = double(covered) / total;
        INFO(c.name << ": coverage " << rate << " over " << total << " intervals");
        CHECK(rate > 0.93);
        CHECK(rate < 0.97);
    }
    // Plackett-Burman main effects, error from the dummy columns.
    const Design pb = plackett_burman(12, 7);
    std::vector<std::string> names = {"A", "B", "C", "D", "E", "F", "G"};
    int covered = 0, total = 0;
    for (int r = 0; r < 600; ++r) {
        std::vector<double> y;
        for (const auto& x : pb.coded) y.push_back(3 + 0.4 * x[0] - 0.2 * x[3] + x[6] + noise(rng));
        const auto a = main_effects(pb.coded, y, names);
        const double truth[7] = {0.8, 0, 0, -0.4, 0, 0, 2};
        for (int j = 0; j < 7; ++j) {
            const auto& e = a.effects[j];
            covered += std::abs(e.effect - truth[j]) <= a.t_crit * e.se;
            ++total;
        }
    }
    INFO("PB-12 coverage " << double(covered) / total);
    CHECK(double(covered) / total > 0.93);
    CHECK(double(covered) / total < 0.97);
}
