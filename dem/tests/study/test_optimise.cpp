// The target optimiser (dem/include/dem/study/optimise.hpp) against closed
// forms: on a linear model fitted to a 3 x 3 factorial, X'X = diag(9, 6, 6),
// so v(x) = 1/9 + (x1^2 + x2^2)/6 and the tie-break picks the point of the
// target line b0 + b1 x1 + b2 x2 = T nearest the centre,
//   x* = (T - b0) (b1, b2) / (b1^2 + b2^2);
// and the Derringer-Suich target desirability at hand-computed points.
#include "dem/study/model_fit.hpp"
#include "dem/study/optimise.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dem::study;

TEST_CASE("Target optimum: the point of the target line nearest the centre", "[study][optimise]")
{
    Rows x;
    std::vector<double> y;
    int i = 0;
    for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b, ++i) {
            x.push_back({double(a), double(b)});
            y.push_back(2 + 0.8 * a + 0.3 * b + 0.02 * ((i % 3) - 1));  // a residual: MSE > 0
        }
    const ModelFit m = fit_model(x, y, linear_terms(2), {"A", "B"});
    const double b0 = m.coef[0].estimate, b1 = m.coef[1].estimate, b2 = m.coef[2].estimate;
    REQUIRE(m.mse > 0);
    const double T = 2.4;
    const OptimumResult o = optimise_target(m, T);
    const double s = (T - b0) / (b1 * b1 + b2 * b2);
    CHECK(o.prediction.mean == Approx(T).margin(1e-9));
    CHECK(o.coded[0] == Approx(s * b1).margin(1e-4));
    CHECK(o.coded[1] == Approx(s * b2).margin(1e-4));
    CHECK(o.miss < 1e-9);
    CHECK(o.desirability == Approx(1).margin(1e-9));
    // A target beyond the box: the corner nearest it, |x| = 1 on both axes.
    const OptimumResult far = optimise_target(m, 10.0);
    CHECK(far.coded[0] == Approx(1).margin(1e-9));
    CHECK(far.coded[1] == Approx(1).margin(1e-9));
    CHECK(far.prediction.mean == Approx(b0 + b1 + b2).epsilon(1e-12));
}

TEST_CASE("Target desirability: Derringer-Suich, two-sided, weights 1", "[study][optimise]")
{
    // Observed range 1 .. 3, target 2.5: the two sides scale differently.
    CHECK(target_desirability(2.5, 2.5, 1, 3) == 1);
    CHECK(target_desirability(2.0, 2.5, 1, 3) == Approx(1.0 / 1.5));  // (2 - 1) / (2.5 - 1)
    CHECK(target_desirability(2.75, 2.5, 1, 3) == Approx(0.5));       // (3 - 2.75) / (3 - 2.5)
    CHECK(target_desirability(1.0, 2.5, 1, 3) == 0);
    CHECK(target_desirability(0.5, 2.5, 1, 3) == 0);
    CHECK(target_desirability(3.2, 2.5, 1, 3) == 0);
    // A target above the observed range: the lower side alone is defined.
    CHECK(target_desirability(3.5, 4.0, 1, 3) == Approx(2.5 / 3));  // (3.5 - 1) / (4 - 1)
    CHECK(target_desirability(4.5, 4.0, 1, 3) == 0);
}
