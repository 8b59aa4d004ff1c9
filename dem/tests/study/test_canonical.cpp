// Canonical analysis of a second-order surface against closed forms.
#include "dem/study/canonical.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <stdexcept>

using namespace dem::study;

namespace {
// A 3 x 3 factorial in coded units with y = f(x1, x2): a quadratic is fitted exactly.
ModelFit fitted(const std::function<double(double, double)>& f, const std::vector<Term>& terms)
{
    Rows x;
    std::vector<double> y;
    for (double a : {-1.0, 0.0, 1.0})
        for (double b : {-1.0, 0.0, 1.0}) {
            x.push_back({a, b});
            y.push_back(f(a, b));
        }
    return fit_model(x, y, terms, {"A", "B"});
}
}  // namespace

TEST_CASE("Canonical analysis: stationary point, its response and the eigenvalues of B", "[study]")
{
    // y = 5 - (A - 0.2)^2 - 2 (B + 0.1)^2 + 0.5 A B: a maximum where the gradient vanishes,
    //   -2 (A - 0.2) + 0.5 B = 0 and -4 (B + 0.1) + 0.5 A = 0 (Cramer's rule, det 7.75);
    // B = [[-1, 0.25], [0.25, -2]], eigenvalues (-3 -+ sqrt(1.25)) / 2.
    const auto f = [](double a, double b) { return 5 - (a - 0.2) * (a - 0.2) - 2 * (b + 0.1) * (b + 0.1) + 0.5 * a * b; };
    const CanonicalAnalysis c = canonical_analysis(fitted(f, quadratic_terms(2)));
    const double a_s = 1.4 / 7.75, b_s = -0.6 / 7.75;
    REQUIRE(c.stationary.size() == 2);
    CHECK(c.stationary[0] == Approx(a_s).epsilon(1e-12));
    CHECK(c.stationary[1] == Approx(b_s).epsilon(1e-12));
    CHECK(c.response == Approx(f(a_s, b_s)).epsilon(1e-12));
    REQUIRE(c.eigenvalues.size() == 2);
    CHECK(c.eigenvalues[0] == Approx((-3 - std::sqrt(1.25)) / 2).epsilon(1e-12));
    CHECK(c.eigenvalues[1] == Approx((-3 + std::sqrt(1.25)) / 2).epsilon(1e-12));
    CHECK(c.nature == "maximum");
    CHECK(c.inside);

    // A saddle: y = 1 + A^2 - B^2 + 0.6 A, stationary at (-0.3, 0).
    const CanonicalAnalysis s = canonical_analysis(fitted([](double a, double b) { return 1 + a * a - b * b + 0.6 * a; },
                                                         quadratic_terms(2)));
    CHECK(s.nature == "saddle point");
    CHECK(s.stationary[0] == Approx(-0.3).epsilon(1e-12));
    CHECK(std::abs(s.stationary[1]) < 1e-12);
    CHECK(s.eigenvalues[0] == Approx(-1).epsilon(1e-12));
    CHECK(s.eigenvalues[1] == Approx(1).epsilon(1e-12));
    // A minimum outside the box: y = (A - 2)^2 + (B - 1.5)^2.
    const CanonicalAnalysis o =
        canonical_analysis(fitted([](double a, double b) { return (a - 2) * (a - 2) + (b - 1.5) * (b - 1.5); }, quadratic_terms(2)));
    CHECK(o.nature == "minimum");
    CHECK(o.stationary[0] == Approx(2).epsilon(1e-12));
    CHECK(!o.inside);
    // No curvature along B: a ridge, no stationary point.
    const CanonicalAnalysis r = canonical_analysis(fitted([](double a, double b) { return a * a + 0.3 * b; }, quadratic_terms(2)));
    CHECK(r.nature == "ridge");
    CHECK(r.stationary.empty());
    // A first-order model has no B.
    CHECK_THROWS_AS(canonical_analysis(fitted([](double a, double b) { return a + b; }, linear_terms(2))), std::invalid_argument);
}
