// The time-step guard in numbers (simulation.hpp, "Time-step guard"): the
// Rayleigh step and the two bond limits against their closed forms, the
// damping factor f = sqrt(1 + (4 zeta)^2) - 4 zeta, the cap on the safety
// factor, and runs at the allowed step of damped bonded clusters, which must
// not gain energy (at the undamped limits an FCC cluster with zeta = 0.2
// blew up: its critical step is 0.48 of them).
#include "dem/sim/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using namespace dem;

namespace {

BondType bond_type(double Sn, double St, double zeta)
{
    BondType t;
    t.name = "m-m";
    t.material_a = t.material_b = 0;
    t.normal_stiffness = Sn;
    t.shear_stiffness = St;
    t.normal_strength = t.shear_strength = 1e30;
    t.damping_ratio = zeta;
    return t;
}

// Particles of r = 0.5 mm at `x`, bonded to their touching neighbours, no
// gravity, a small random motion.
Simulation cluster(const std::vector<Vec3>& x, double Sn, double St, double zeta)
{
    Simulation s;
    s.materials.add(Material{"m", 2600, 1e5, 0.3});
    s.materials.set_interaction(0, 0, Interaction{1.0, 0.0, 0.0});
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    const double r = 0.5e-3;
    for (std::size_t k = 0; k < x.size(); ++k) {
        s.particles.add(k + 1, 0, x[k], r, 1.1 * r);
        s.particles.v[k] = 1e-4 * Vec3(u(rng), u(rng), u(rng));
        s.particles.omega[k] = 0.2 * Vec3(u(rng), u(rng), u(rng));
    }
    s.bond_types.push_back(bond_type(Sn, St, zeta));
    s.settings.gravity = Vec3::Zero();
    s.settings.form_bonds = true;
    return s;
}

std::vector<Vec3> fcc(int cells, double r)
{
    std::vector<Vec3> p;
    const double a = 2 * r * std::sqrt(2.0);
    for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j)
            for (int k = 0; k < cells; ++k) {
                const Vec3 o(i * a, j * a, k * a);
                p.push_back(o);
                p.push_back(o + Vec3(a / 2, a / 2, 0));
                p.push_back(o + Vec3(a / 2, 0, a / 2));
                p.push_back(o + Vec3(0, a / 2, a / 2));
            }
    return p;
}

}  // namespace

TEST_CASE("Time-step guard: the limits against their closed forms", "[sim][guard]")
{
    const double r = 0.5e-3, Sn = 1e11, St = 4e10;
    const std::vector<Vec3> pair = {Vec3(0, 0, 0), Vec3(2 * r, 0, 0)};
    const double m = 2600 * 4.0 / 3.0 * pi * r * r * r, I = 0.4 * m * r * r;
    const double A = pi * r * r, Ib = 0.25 * pi * r * r * r * r, J = 2 * Ib;  // R_B = r
    for (double zeta : {0.0, 0.1, 0.5}) {
        Simulation s = cluster(pair, Sn, St, zeta);
        s.settings.time_step = 1e-12;
        s.initialise();
        REQUIRE(s.bonds.size() == 1);
        const TimeStepReport t = s.time_step_report();
        const double f = std::sqrt(1 + 16 * zeta * zeta) - 4 * zeta;
        INFO("zeta " << zeta);
        CHECK(t.rayleigh.value == Approx(pi * r * std::sqrt(2600 / 1e5) / (0.1631 * 0.3 + 0.8766)).epsilon(1e-12));
        CHECK(t.bond_translational.value == Approx(2 * std::sqrt(m / (Sn * A)) * f).epsilon(1e-12));
        CHECK(t.bond_rotational.value == Approx(2 * std::sqrt(I / (std::max(Sn * Ib, St * J) + Sn * A * r * r)) * f).epsilon(1e-12));
        CHECK(t.allowed == Approx(0.5 * std::min({t.rayleigh.value, t.bond_translational.value, t.bond_rotational.value})));
    }
    // limit() is the limit that `limiting` names and `allowed` comes from:
    // stiff bonds (above) are limited by rotation, soft ones by Rayleigh.
    for (double S : {Sn, 1e3}) {
        Simulation s = cluster(pair, S, S, 0.0);
        s.settings.time_step = 1e-12;
        s.initialise();
        const TimeStepReport t = s.time_step_report();
        INFO("S = " << S);
        const bool stiff = S == Sn;
        CHECK(&t.limit() == (stiff ? &t.bond_rotational : &t.rayleigh));
        CHECK(t.limiting == (stiff ? "rotational bond limit" : "Rayleigh time step"));
        CHECK(t.allowed == 0.5 * t.limit().value);
        CHECK_THAT(t.limit().set_by, Catch::StartsWith(stiff ? "bond type " : "material "));
    }
    // The safety factor is capped below a pair's critical 0.73 of the limits.
    Simulation s = cluster(pair, Sn, St, 0.0);
    s.settings.time_step = 1e-12;
    s.settings.safety_factor = 0.8;
    CHECK_THROWS_WITH(s.initialise(), Catch::Contains("time.safety_factor = 0.8 is outside (0, 0.6]"));
}

TEST_CASE("Time-step guard: damped bonded clusters gain no energy at the allowed step", "[sim][guard]")
{
    const std::vector<Vec3> x = fcc(3, 0.5e-3);  // 108 particles, 12 bonds each inside
    for (double zeta : {0.2, 0.5, 1.0}) {
        Simulation probe = cluster(x, 1e11, 1e11, zeta);
        probe.settings.time_step = 1e-12;
        probe.initialise();
        Simulation s = cluster(x, 1e11, 1e11, zeta);
        s.settings.time_step = probe.time_step_report().allowed;
        s.initialise();
        const double E0 = s.energies().mechanical();
        double Emax = E0;
        for (int k = 0; k < 4000; ++k) {
            s.step();
            Emax = std::max(Emax, s.energies().mechanical());
        }
        INFO("zeta " << zeta << ", dt " << s.settings.time_step << " s");
        CHECK(Emax <= E0 * (1 + 1e-6));
        CHECK(s.energies().mechanical() < 0.5 * E0);  // the dashpots did work
    }
}

TEST_CASE("Time-step guard: a run above the critical step ends in a StateError", "[sim][guard]")
{
    // allow_unsafe lets a step 4 x the allowed through: the cluster blows
    // up, and the run stops with a state error (not a failed allocation of
    // the neighbour grid, as it did when the positions were finite but huge).
    const std::vector<Vec3> x = fcc(3, 0.5e-3);
    Simulation probe = cluster(x, 1e11, 1e11, 0.5);
    probe.settings.time_step = 1e-12;
    probe.initialise();
    Simulation s = cluster(x, 1e11, 1e11, 0.5);
    s.settings.time_step = 4 * probe.time_step_report().allowed;
    s.settings.allow_unsafe_time_step = true;
    s.initialise();
    CHECK_THROWS_AS(
        [&] {
            for (int k = 0; k < 100000; ++k) s.step();
        }(),
        StateError);
}
