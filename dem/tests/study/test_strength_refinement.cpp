// Strength refinement (strength_refinement.hpp) on closed-form responses:
// with a quadratic response D(s) = g s + h s^2 the interpolant is exact once
// three samples are known, so the refined strength must be the true one; with
// a linear response the standard error must be 1/|P g| (P projects out the
// parameters' sensitivities J).
#include "dem/study/strength_refinement.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dem::study;

namespace {

constexpr int N = 30;

Eigen::VectorXd wave(double a, double b, double c)
{
    Eigen::VectorXd v(N);
    for (int i = 0; i < N; ++i) v[i] = a + b * std::sin(0.37 * i) + c * std::cos(0.91 * i + 0.2);
    return v;
}

}  // namespace

TEST_CASE("Strength refinement: a quadratic response gives the true strength", "[diagnosis][refinement]")
{
    const Eigen::VectorXd g = wave(1.0, 0.5, 0.2), h = wave(0.3, -0.4, 0.6);
    Eigen::MatrixXd J(N, 2);
    J.col(0) = wave(0.2, 1.0, 0.0);
    J.col(1) = wave(-0.5, 0.0, 1.0);
    auto D = [&](double s) { return Eigen::VectorXd(g * s + h * s * s); };
    const double s_true = 3.7, s_ref = 1.0;
    // Residuals: the effect at s_true plus a parameter shift, which the
    // refinement must see through (it refits the parameters alongside).
    const Eigen::VectorXd r = D(s_true) + J * Eigen::Vector2d(0.8, -1.3);
    std::vector<StrengthSample> smp = {{0, Eigen::VectorXd::Zero(N)}, {s_ref, D(s_ref)}};
    int calls = 0;
    // Start from the secant estimate (too high or low: the response curves).
    const StrengthRefinement out = refine_strength(r, J, smp, 2.0, 20.0, 5, [&](double s) {
        ++calls;
        return D(s);
    });
    INFO("strength " << out.strength << " after " << out.simulations << " simulations");
    CHECK(out.strength == Approx(s_true).epsilon(2e-3));
    CHECK(out.simulations == calls);
    CHECK(smp.size() == 2u + static_cast<std::size_t>(calls));
    CHECK(smp[out.sample].s == out.strength);  // a simulated sample
    CHECK(out.simulations <= 3);
}

TEST_CASE("Strength refinement: the standard error of a linear response is 1/|P g|", "[diagnosis][refinement]")
{
    const Eigen::VectorXd g = wave(0.5, 1.0, -0.7);
    Eigen::MatrixXd J(N, 1);
    J.col(0) = wave(1.0, 0.3, 0.0);
    const double s_true = 0.8;
    const Eigen::VectorXd r = g * s_true;
    std::vector<StrengthSample> smp = {{0, Eigen::VectorXd::Zero(N)}, {1.0, g}};
    const StrengthRefinement out =
        refine_strength(r, J, smp, 0.8, 5.0, 5, [&](double s) { return Eigen::VectorXd(g * s); });
    // P g = g - J (J^T J)^-1 J^T g
    const Eigen::VectorXd Pg = g - J * (J.transpose() * J).ldlt().solve(J.transpose() * g);
    CHECK(out.strength == Approx(s_true).epsilon(1e-3));
    CHECK(out.se == Approx(1.0 / Pg.norm()).epsilon(1e-9));
    // Already simulated at the start value: nothing new is needed.
    CHECK(out.simulations == 1);
}

TEST_CASE("Strength refinement: bad input", "[diagnosis][refinement]")
{
    std::vector<StrengthSample> one = {{0, Eigen::VectorXd::Zero(N)}};
    CHECK_THROWS_WITH(refine_strength(Eigen::VectorXd::Zero(N), Eigen::MatrixXd(N, 0), one, 1, 2, 3,
                                      [](double) { return Eigen::VectorXd::Zero(N); }),
                      Catch::Contains("needs the samples at 0"));
}
