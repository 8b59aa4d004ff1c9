// The independent dissipation tally (simulation.hpp, Energies::dissipated_*):
// closed forms for a damped head-on impact and a sphere sliding into
// rolling, rolling resistance, bond dashpots, fracture, and determinism.
#include "../support.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <omp.h>
#include <random>

using namespace dem;

namespace {

double kinetic(const Energies& e) { return e.kinetic_translational + e.kinetic_rotational; }

}  // namespace

TEST_CASE("Tally: a damped Hertz head-on impact dissipates 1/2 m* v^2 (1 - e^2)", "[sim][dissipation]")
{
    for (double e : {0.3, 0.6, 0.9}) {
        INFO("e = " << e);
        Simulation s;
        s.settings.dissipation_tally = true;
        test::one_material(s, 2600, 1.5e9, 0.28, e, 0.0, 0.0);
        const double r = 0.6e-3, v0 = 0.5;
        test::head_on_pair(s, r, v0);
        s.settings.time_step = 1e-9;
        s.initialise();
        bool touched = false;
        for (int k = 0; k < 200000; ++k) {
            s.step();
            const double d = 2 * r - (s.particles.x[1] - s.particles.x[0]).norm();
            if (d > 0) touched = true;
            if (touched && d <= 0) break;
        }
        REQUIRE(touched);
        const double m = s.particles.mass[0], m_star = 0.5 * m, v = 2 * v0;
        const double e_sim = (s.particles.v[1].x() - s.particles.v[0].x()) / v;
        const Energies en = s.energies();
        const double W = en.dissipated_tally();
        // Closed form with the input restitution (the exact damping mapping),
        // and with the simulated one (then it is the kinetic energy lost).
        CHECK(W == Approx(0.5 * m_star * v * v * (1 - e * e)).epsilon(0.01));
        CHECK(W == Approx(0.5 * m_star * v * v * (1 - e_sim * e_sim)).epsilon(1e-4));
        CHECK(en.dissipated_normal == Approx(W).epsilon(1e-12));
        CHECK(std::fabs(en.dissipated_tangential) < 1e-12 * W);
        CHECK(std::fabs(en.dissipated_friction) < 1e-12 * W);
        // The independent tally and the balance residual agree.
        CHECK(en.dissipated == Approx(W).epsilon(1e-4));
    }
}

TEST_CASE("Tally converges at second order in the time step", "[sim][dissipation]")
{
    // Impact error |W - (K0 - K1)| for dt and dt/2: the ratio is about 4.
    auto err = [](double dt) {
        Simulation s;
        s.settings.dissipation_tally = true;
        test::one_material(s, 2600, 1.5e9, 0.28, 0.5, 0.0, 0.0);
        const double r = 0.6e-3, v0 = 0.5;
        test::head_on_pair(s, r, v0);
        s.settings.time_step = dt;
        s.initialise();
        const double K0 = kinetic(s.energies());
        bool touched = false;
        for (int k = 0; k < 2000000; ++k) {
            s.step();
            const double d = 2 * r - (s.particles.x[1] - s.particles.x[0]).norm();
            if (d > 0) touched = true;
            if (touched && d <= 0) break;
        }
        const Energies en = s.energies();
        return std::fabs(en.dissipated_tally() - (K0 - kinetic(en))) / K0;
    };
    const double e1 = err(8e-9), e2 = err(4e-9);
    INFO("errors " << e1 << " " << e2);
    CHECK(e1 < 1e-3);
    CHECK(e2 < e1 / 3);
}

TEST_CASE("Tally: friction work of a sphere sliding into rolling is the kinetic energy lost, 2/7 K0",
          "[sim][dissipation]")
{
    Simulation s;
    s.settings.dissipation_tally = true;
    const double mu = 0.3, g = 9.81, r = 1e-3, v0 = 0.1;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, mu, 0.0);
    s.particles.add(1, 0, Vec3(0, 0, r), r, r);
    s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
    s.settings.time_step = 1e-6;
    s.initialise();
    for (int k = 0; k < 20000; ++k) s.step();  // settle on the floor
    s.particles.v[0] = Vec3(v0, 0, 0);
    s.particles.omega[0].setZero();
    const Energies e0 = s.energies();
    const double K0 = kinetic(e0);
    while (s.time() < 0.02 + 3 * 2 * v0 / (7 * mu * g)) s.step();
    const Energies e1 = s.energies();
    const double lost = K0 - kinetic(e1) + (e0.gravity_potential - e1.gravity_potential)
                        + (e0.contact_elastic - e1.contact_elastic);
    const double friction = (e1.dissipated_friction - e0.dissipated_friction)
                            + (e1.dissipated_tangential - e0.dissipated_tangential);
    const double normal = e1.dissipated_normal - e0.dissipated_normal;
    INFO("K0 " << K0 << " lost " << lost << " friction " << friction << " normal " << normal);
    CHECK(friction == Approx(lost).epsilon(0.01));
    CHECK(friction == Approx(2.0 / 7.0 * K0).epsilon(0.01));
    CHECK(e1.dissipated_friction - e0.dissipated_friction > 0.95 * friction);  // mostly Coulomb slip
    CHECK(std::fabs(normal) < 1e-3 * friction);
}

TEST_CASE("Tally: constant directional torque turns the rolling energy into rolling dissipation",
          "[sim][dissipation]")
{
    const double mu_r = 0.2, r = 1e-3, v0 = 0.05;
    Simulation s;
    s.settings.dissipation_tally = true;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.5, mu_r);
    s.particles.add(1, 0, Vec3(0, 0, r), r, r);
    s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
    s.settings.time_step = 1e-6;
    s.settings.rolling_law = "constant_directional_torque";
    s.initialise();
    for (int k = 0; k < 20000; ++k) s.step();
    s.particles.v[0] = Vec3(v0, 0, 0);
    s.particles.omega[0] = Vec3(0, v0 / r, 0);
    const Energies e0 = s.energies();
    const double K0 = kinetic(e0);
    while (s.particles.v[0].x() > 1e-4 * v0 && s.time() < 0.2) s.step();
    const Energies e1 = s.energies();
    const double W = e1.dissipated_tally() - e0.dissipated_tally();
    const double lost = K0 - kinetic(e1) + (e0.gravity_potential - e1.gravity_potential)
                        + (e0.contact_elastic - e1.contact_elastic);
    INFO("K0 " << K0 << " rolling " << e1.dissipated_rolling - e0.dissipated_rolling << " all " << W);
    CHECK(W == Approx(lost).epsilon(0.01));
    CHECK(e1.dissipated_rolling - e0.dissipated_rolling > 0.9 * K0);
}

namespace {

// A bonded cube of 27 spheres, shaken (random velocities up to `speed`
// m/s and 250 speed rad/s), no gravity.
Simulation shaken_cluster(double zeta, double strength, double e, double mu, double speed)
{
    Simulation s;
    s.settings.dissipation_tally = true;
    test::one_material(s, 2600, 1e8, 0.3, e, mu, 0.0);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = 1e-3;
    int k = 0;
    for (int ix = 0; ix < 3; ++ix)
        for (int iy = 0; iy < 3; ++iy)
            for (int iz = 0; iz < 3; ++iz, ++k) {
                s.particles.add(static_cast<Id>(k + 1), 0, Vec3(ix, iy, iz) * 2.0 * r, r, 1.05 * r);
                s.particles.v.back() = Vec3(u(rng), u(rng), u(rng)) * speed;
                s.particles.omega.back() = Vec3(u(rng), u(rng), u(rng)) * 250.0 * speed;
            }
    s.bond_types.push_back(test::bond_type(1e11, 5e10, strength, strength, 1.0, zeta));
    s.settings.form_bonds = true;
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 2e-8;
    return s;
}

// Runs s with step dt to t = 4e-4 s; E0 is its mechanical energy at the start.
Energies run_shaken(Simulation& s, double dt, double& E0)
{
    s.settings.time_step = dt;
    s.initialise();
    E0 = s.energies().mechanical();
    const int steps = static_cast<int>(std::lround(4e-4 / dt));
    for (int k = 0; k < steps; ++k) s.step();
    return s.energies();
}

}  // namespace

TEST_CASE("Tally: bond dashpots dissipate what the mechanical energy loses", "[sim][dissipation]")
{
    // Elastic, frictionless contacts: the bond dashpots are the only loss.
    // The tally and the balance residual differ by the O(dt^2) energy error
    // of velocity Verlet for the vibrating bonds: a quarter for dt/2.
    auto run = [](double dt, double& rel) {
        Simulation s = shaken_cluster(0.2, 1e30, 1.0, 0.0, 0.2);
        double E0 = 0;
        const Energies e = run_shaken(s, dt, E0);
        INFO("dt " << dt << " E0 " << E0 << " bond " << e.dissipated_bond << " residual " << e.dissipated);
        CHECK(e.dissipated_bond > 0.9 * E0);
        CHECK(e.dissipated_bond == Approx(e.dissipated_tally()).epsilon(1e-12));
        rel = (e.dissipated - e.dissipated_tally()) / E0;
    };
    double r1 = 0, r2 = 0;
    run(2e-8, r1);
    run(1e-8, r2);
    INFO("relative differences " << r1 << " " << r2);
    CHECK(std::fabs(r1) < 5e-5);  // 5.2e-6 measured (dem/README.md)
    CHECK(std::fabs(r2) < std::fabs(r1) / 3);
}

TEST_CASE("Tally: broken bonds release their elastic energy as fracture", "[sim][dissipation]")
{
    // Elastic, frictionless contacts and undamped bonds: fracture is the only
    // loss. The release is the mean of the bond energies before and in the
    // step it broke in, so the tally and the residual differ at O(dt^2).
    auto run = [](double dt, double& rel) {
        Simulation s = shaken_cluster(0.0, 2e5, 1.0, 0.0, 2.0);
        double E0 = 0;
        const Energies e = run_shaken(s, dt, E0);
        INFO("dt " << dt << " broken " << s.break_events().size() << " residual " << e.dissipated << " fracture "
                   << e.fracture);
        REQUIRE(!s.break_events().empty());
        CHECK(e.fracture > 0.01 * E0);
        CHECK(e.fracture == Approx(e.dissipated_tally()).epsilon(1e-12));  // nothing else dissipates
        rel = (e.dissipated - e.dissipated_tally()) / e.dissipated_tally();
    };
    double r1 = 0, r2 = 0;
    run(2e-8, r1);
    run(1e-8, r2);
    INFO("relative differences " << r1 << " " << r2);
    CHECK(std::fabs(r1) < 5e-4);  // 7.7e-5 measured (dem/README.md)
    CHECK(std::fabs(r2) < std::fabs(r1) / 3);
}

TEST_CASE("Tally is bit-identical for any thread count and leaves the trajectory unchanged", "[sim][dissipation]")
{
    auto run = [](int threads) {
        omp_set_num_threads(threads);
        Simulation s = shaken_cluster(0.1, 3e5, 0.5, 0.5, 1.0);
        s.planes.push_back(PlaneWall{"floor", 1, Vec3(0, 0, -1.2e-3), Vec3(0, 0, 1), Vec3::Zero()});
        s.settings.gravity = Vec3(0, 0, -9.81);
        s.initialise();
        for (int k = 0; k < 5000; ++k) s.step();
        omp_set_num_threads(omp_get_num_procs());
        const Energies e = s.energies();
        return std::vector<double>{e.dissipated_normal, e.dissipated_tangential, e.dissipated_friction,
                                   e.dissipated_bond,   e.fracture,              s.particles.x[5].x()};
    };
    const auto a = run(1), b = run(2);
    CHECK(a == b);
    CHECK(a[0] > 0);
}
