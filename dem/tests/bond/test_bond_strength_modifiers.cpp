// Bond strength modifiers: the Weibull scatter (sample mean 1 and the
// closed-form CV, determinism) and the rate-dependent strength (a bond
// pulled at constant speed breaks at the predicted tension).
#include "../support.hpp"

#include "dem/bond/rate_strength.hpp"
#include "dem/bond/strength_scatter.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

using namespace dem;

namespace {

constexpr double r = 0.5e-3;

// Two bonded spheres along x, both held and pulled apart at relative speed
// u; returns the break event (runs until the bond breaks).
BreakEvent pull(double u, double sig, double C, double rate_ref, double weibull_m, std::uint64_t seed, double dt,
                Id id_a = 1, Id id_b = 2)
{
    Simulation s;
    test::one_material(s, 2600, 1e9, 0.3, 0.5, 0.0, 0.0);
    s.particles.add(id_a, 0, Vec3(0, 0, 0), r, 1.1 * r);
    s.particles.add(id_b, 0, Vec3(2 * r, 0, 0), r, 1.1 * r);
    BondType t = test::bond_type(1e12, 1e12, sig, 10 * sig);
    t.rate_coefficient = C;
    t.reference_rate = rate_ref;
    t.strength_weibull_modulus = weibull_m;
    s.bond_types.push_back(t);
    s.settings.bond_options.scatter_seed = seed;
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = dt;
    s.settings.form_bonds = true;
    for (int i = 0; i < 2; ++i) {
        s.particles.fixed[i] = 1;
        s.particles.v[i] = Vec3((i == 0 ? -0.5 : 0.5) * u, 0, 0);
    }
    s.initialise();
    REQUIRE(s.bonds.size() == 1);
    for (int k = 0; k < 1000000 && s.break_events().empty(); ++k) s.step();
    REQUIRE(s.break_events().size() == 1);
    return s.break_events()[0];
}

}  // namespace

TEST_CASE("Weibull strength factors: mean 1 and the closed-form CV", "[effects-hooks][bond]")
{
    const int n = 200000;
    for (double m : {1.0, 3.0, 10.0}) {
        double sum = 0, sum2 = 0;
        for (int k = 0; k < n; ++k) {
            const double w = bond_strength_factor(11, static_cast<Id>(k), static_cast<Id>(k + 1), m);
            sum += w;
            sum2 += w * w;
        }
        const double mean = sum / n;
        const double cv = std::sqrt(sum2 / n - mean * mean) / mean;
        const double cv_exact = std::sqrt(std::tgamma(1 + 2 / m) / std::pow(std::tgamma(1 + 1 / m), 2) - 1);
        INFO("m " << m << ": mean " << mean << ", CV " << cv << " (exact " << cv_exact << ")");
        CHECK(weibull_cv(m) == Approx(cv_exact));
        CHECK(std::abs(mean - 1) < 5 * cv_exact / std::sqrt(n));
        CHECK(cv == Approx(cv_exact).epsilon(m == 1.0 ? 0.03 : 0.01));
    }
    CHECK(bond_strength_factor(11, 5, 9, 0.0) == 1.0);
    CHECK_THROWS_WITH(bond_strength_factor(11, 5, 9, 0.5), Catch::Contains("strength_weibull_modulus") && Catch::Contains("[1, 100]"));
}

TEST_CASE("Weibull strength factors depend on the seed and the id pair only", "[effects-hooks][bond]")
{
    CHECK(bond_strength_factor(3, 17, 42, 5) == bond_strength_factor(3, 42, 17, 5));
    CHECK(bond_strength_factor(3, 17, 42, 5) != bond_strength_factor(4, 17, 42, 5));
    CHECK(bond_strength_factor(3, 17, 42, 5) != bond_strength_factor(3, 17, 43, 5));
    // A lattice built in two storage orders: the same factor per id pair.
    auto factors = [](bool reversed) {
        Simulation s;
        test::one_material(s, 2600, 1e9, 0.3, 0.5, 0.0, 0.0);
        const int nx = 6;
        for (int q = 0; q < nx * nx; ++q) {
            const int k = reversed ? nx * nx - 1 - q : q;
            s.particles.add(static_cast<Id>(100 + 7 * k), 0, Vec3(2 * r * (k % nx), 2 * r * (k / nx), 0), r, 1.1 * r);
        }
        BondType t = test::bond_type(1e12, 1e12, 1e6, 1e6);
        t.strength_weibull_modulus = 4;
        s.bond_types.push_back(t);
        s.settings.bond_options.scatter_seed = 9;
        s.settings.gravity = Vec3::Zero();
        s.settings.time_step = 1e-9;
        s.settings.form_bonds = true;
        s.initialise();
        std::map<std::pair<Id, Id>, double> f;
        REQUIRE(s.bonds.strength_factor.size() == s.bonds.size());
        for (std::size_t k = 0; k < s.bonds.size(); ++k) {
            const Id a = s.particles.id[s.bonds.a[k]], b = s.particles.id[s.bonds.b[k]];
            f[{std::min(a, b), std::max(a, b)}] = s.bonds.strength_factor[k];
            CHECK(s.bonds.strength_factor[k] == bond_strength_factor(9, a, b, 4));
        }
        return f;
    };
    const auto f1 = factors(false), f2 = factors(true);
    CHECK(f1.size() == 60);
    CHECK(f1 == f2);
    // No scatter: nothing is stored per bond.
    Simulation s;
    test::one_material(s, 2600, 1e9, 0.3, 0.5, 0.0, 0.0);
    s.particles.add(1, 0, Vec3(0, 0, 0), r, 1.1 * r);
    s.particles.add(2, 0, Vec3(2 * r, 0, 0), r, 1.1 * r);
    s.bond_types.push_back(test::bond_type(1e12, 1e12, 1e6, 1e6));
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 1e-9;
    s.settings.form_bonds = true;
    s.initialise();
    CHECK(s.bonds.size() == 1);
    CHECK(s.bonds.strength_factor.empty());
}

TEST_CASE("A bond with a Weibull factor breaks at w sigma_c", "[effects-hooks][bond]")
{
    const double u = 0.1, sig = 1e6, dt = 1e-9, Sn = 1e12;
    const double w = bond_strength_factor(5, 1, 2, 3);
    const BreakEvent e = pull(u, sig, 0, 1, 3, 5, dt);
    INFO("w " << w << ", sigma at break " << e.sigma);
    CHECK(e.sigma >= w * sig);
    CHECK(e.sigma < w * sig + Sn * u * dt * 1.001);
}

TEST_CASE("Rate-dependent strength: a bond pulled at constant speed breaks at the predicted tension",
          "[effects-hooks][bond]")
{
    const double sig = 1e6, Sn = 1e12, dt = 1e-9, A = pi * r * r;
    CHECK(rate_strength_factor(0.2, 0.5, 1.0) == 1.0);
    CHECK(rate_strength_factor(0.2, std::exp(2.0), 1.0) == Approx(1.4));
    for (double C : {0.0, 0.05, 0.2}) {
        for (double u : {0.2, 1.0}) {
            const BreakEvent e = pull(u, sig, C, 10.0, 0, 1, dt);
            // F_n grows by S_n A u dt per step: the break tension is the first
            // above sigma_c (1 + C ln(rate/rate_ref)), rate = u / L at the break.
            const double L = 2 * r + u * e.time;
            const double sig_eff = sig * (1 + C * std::log(std::max(1.0, u / L / 10.0)));
            INFO("C " << C << ", u " << u << " m/s: rate " << u / L << " 1/s, sigma at break " << e.sigma
                      << ", predicted " << sig_eff);
            CHECK(e.sigma * A >= sig_eff * A * (1 - 1e-12));
            CHECK(e.sigma * A < (sig_eff + Sn * u * dt * 1.001) * A);
            if (C > 0) CHECK(e.sigma > 1.05 * sig);
        }
    }
}
