// Parallel bond: closed forms for a single bond, rigid rotation, breakage at
// utilisation 1 (independent of dt) with its break record, cantilever and
// axial wave speed.
#include "../support.hpp"

#include "dem/io/breaks.hpp"
#include "dem/io/csv.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

using namespace dem;

namespace {

constexpr double r = 0.5e-3;

// Two bonded spheres along x; no gravity, no contact overlap (gap 0).
Simulation bonded_pair(double Sn, double St, double sig, double tau, double dt = 1e-8)
{
    Simulation s;
    test::one_material(s, 2600, 1e9, 0.3, 0.5, 0.0, 0.0);
    s.particles.add(1, 0, Vec3(0, 0, 0), r, 1.1 * r);
    s.particles.add(2, 0, Vec3(2 * r, 0, 0), r, 1.1 * r);
    s.bond_types.push_back(test::bond_type(Sn, St, sig, tau));
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = dt;
    s.settings.form_bonds = true;
    s.initialise();
    REQUIRE(s.bonds.size() == 1);
    return s;
}

// Moves particle 2 kinematically with velocity v and spin w for n steps
// (particle 1 held), so the bond sees a prescribed relative motion.
void drive(Simulation& s, const Vec3& v, const Vec3& w, int n)
{
    s.particles.fixed[0] = s.particles.fixed[1] = 1;
    s.particles.v[1] = v;
    s.particles.omega[1] = w;
    for (int k = 0; k < n; ++k) s.step();
}

// Places the pair on its rigid rotation (about z through c, rate w) so
// that after the step's drift x += dt v both sit on the circle at time t.
void set_rigid_rotation(Simulation& s, const Vec3& c, double w, double t)
{
    for (int i = 0; i < 2; ++i) {
        const Vec3 rel = (i == 0 ? -1 : 1) * r * Vec3(std::cos(w * t), std::sin(w * t), 0);
        s.particles.v[i] = Vec3(0, 0, w).cross(rel);
        s.particles.x[i] = c + rel - s.settings.time_step * s.particles.v[i];
        s.particles.omega[i] = Vec3(0, 0, w);
    }
}

}  // namespace

TEST_CASE("Single bond in tension, shear, twist and bending matches closed forms", "[bond]")
{
    const double Sn = 2e12, St = 1e12;
    const double A = pi * r * r, I = pi * std::pow(r, 4) / 4, J = 2 * I;
    const double dt = 1e-8;
    const int n = 1000;
    SECTION("axial: F = S_n A du")
    {
        Simulation s = bonded_pair(Sn, St, 1e30, 1e30, dt);
        drive(s, Vec3(1e-3, 0, 0), Vec3::Zero(), n);
        const double du = 1e-3 * n * dt;
        CHECK(s.bonds.Fn[0] == Approx(Sn * A * du).epsilon(1e-9));
        CHECK(s.particles.f[1].x() == Approx(-Sn * A * du).epsilon(1e-9));
        CHECK(s.particles.f[0].x() == Approx(Sn * A * du).epsilon(1e-9));
    }
    SECTION("shear: F_s = S_t A ds (plus the moment of the lever arm)")
    {
        Simulation s = bonded_pair(Sn, St, 1e30, 1e30, dt);
        drive(s, Vec3(0, 1e-4, 0), Vec3::Zero(), n);
        const double ds = 1e-4 * n * dt;
        // Small rotation of the axis: ds/L ~ 1e-6, so the closed form holds to ~1e-6.
        CHECK(s.bonds.Fs.get(0).norm() == Approx(St * A * ds).epsilon(1e-5));
        CHECK(s.bonds.Fs.get(0).y() < 0);
    }
    SECTION("twist: M_t = S_t J dtheta")
    {
        Simulation s = bonded_pair(Sn, St, 1e30, 1e30, dt);
        drive(s, Vec3::Zero(), Vec3(1.0, 0, 0), n);
        const double th = 1.0 * n * dt;
        CHECK(s.bonds.Mt[0] == Approx(-St * J * th).epsilon(1e-9));
        CHECK(s.particles.torque[1].x() == Approx(-St * J * th).epsilon(1e-6));
        CHECK(s.particles.torque[0].x() == Approx(St * J * th).epsilon(1e-6));
    }
    SECTION("bending: M_b = S_n I dtheta")
    {
        Simulation s = bonded_pair(Sn, St, 1e30, 1e30, dt);
        drive(s, Vec3::Zero(), Vec3(0, 0, 1.0), n);
        const double th = 1.0 * n * dt;
        CHECK(s.bonds.Mb.get(0).norm() == Approx(Sn * I * th).epsilon(1e-6));
    }
}

TEST_CASE("A rigidly rotating bonded pair carries no bond force", "[bond]")
{
    Simulation s = bonded_pair(2e12, 1e12, 1e30, 1e30, 1e-7);
    // Impose the rigid rotation w about z through the centre, kinematically.
    const double w = 200.0;
    const Vec3 c(r, 0, 0);
    s.particles.fixed[0] = s.particles.fixed[1] = 1;
    double fmax = 0, mmax = 0;
    for (int k = 0; k < 2000; ++k) {
        set_rigid_rotation(s, c, w, s.time() + s.settings.time_step);
        s.step();
        fmax = std::max(fmax, std::fabs(s.bonds.Fn[0]) + s.bonds.Fs.get(0).norm());
        mmax = std::max(mmax, std::fabs(s.bonds.Mt[0]) + s.bonds.Mb.get(0).norm());
    }
    // Zero up to round-off; compare with a bond force at a strain of 1e-12.
    const double A = pi * r * r;
    CHECK(fmax < 2e12 * A * 2 * r * 1e-12);
    CHECK(mmax < 1e-20);
}

TEST_CASE("A stored shear force turns with the bond frame", "[bond]")
{
    Simulation s = bonded_pair(2e12, 1e12, 1e30, 1e30, 1e-7);
    s.bonds.Fs.set(0, Vec3(0, 1e-3, 0));
    const double w = 100.0;
    const Vec3 c(r, 0, 0);
    s.particles.fixed[0] = s.particles.fixed[1] = 1;
    for (int k = 0; k < 1000; ++k) {
        set_rigid_rotation(s, c, w, s.time() + s.settings.time_step);
        s.step();
    }
    const Vec3 n = (s.particles.x[1] - s.particles.x[0]).normalized();
    CHECK(s.bonds.Fs.get(0).norm() == Approx(1e-3).epsilon(1e-9));
    CHECK(std::fabs(s.bonds.Fs.get(0).dot(n)) < 1e-12);
    CHECK(s.bonds.Fs.get(0).dot(Vec3(0, 0, 1).cross(n)) == Approx(1e-3).epsilon(1e-6));
}

TEST_CASE("A bond breaks when its utilisation reaches 1, also with dt halved", "[bond]")
{
    const double Sn = 2e12, St = 1e12, sig = 5e6, tau = 4e6;
    const double v = 1e-2;
    for (double dt : {1e-8, 5e-9}) {
        INFO("dt = " << dt);
        {
            Simulation s = bonded_pair(Sn, St, sig, tau, dt);
            s.particles.fixed[0] = s.particles.fixed[1] = 1;
            s.particles.v[1] = Vec3(v, 0, 0);
            s.particles.region[1] = 3;  // particle 1 has none (-1): the event takes 2's
            double t_break = -1, u_before = 0;
            while (t_break < 0 && s.time() < 1e-3) {
                u_before = s.bonds.utilisation[0];
                s.step();
                if (s.bonds.broken[0]) t_break = s.time();
            }
            const double du_c = sig / Sn;  // sigma = S_n du
            CHECK(t_break == Approx(du_c / v).margin(1.01 * dt));
            CHECK(u_before < 1.0);
            REQUIRE(s.break_events().size() == 1);
            CHECK(s.break_events()[0].mode == BreakMode::tension);
            CHECK(s.particles.f[1].norm() == 0.0);  // a broken bond carries nothing
            // The event's record: when, which bond, where, its stresses.
            const BreakEvent& e = s.break_events()[0];
            CHECK(e.time == t_break);
            CHECK(e.id_a == 1);
            CHECK(e.id_b == 2);
            CHECK(e.bond_type == 0);
            CHECK(e.region == 3);
            CHECK(e.position == 0.5 * (s.particles.x[0] + s.particles.x[1]));  // the bond centre
            CHECK(e.position.x() == Approx(0.5 * (2 * r + v * t_break)).epsilon(1e-9));
            CHECK(e.position.y() == 0.0);
            CHECK(e.sigma >= sig);                      // utilisation >= 1 ...
            CHECK(e.sigma < sig + 1.01 * Sn * v * dt);  // ... reached in this step
            CHECK(e.tau < 1e-9 * tau);                  // pure tension
            // breaks.csv carries the same record.
            const auto csv = std::filesystem::temp_directory_path() / "clamdem_test_breaks.csv";
            io::write_breaks(s, csv);
            const io::CsvRecords rows(csv);
            REQUIRE(rows.size() == 1);
            CHECK(rows.number(0, "time_s") == e.time);
            CHECK(rows.text(0, "id_a") == "1");
            CHECK(rows.text(0, "id_b") == "2");
            CHECK(rows.number(0, "x_m") == e.position.x());
            CHECK(rows.text(0, "mode") == "tension");
            CHECK(rows.text(0, "bond_type") == s.bond_types[0].name);
            CHECK(rows.text(0, "region") == "3");
            CHECK(rows.number(0, "sigma_Pa") == e.sigma);
            std::filesystem::remove(csv);
        }
        {
            Simulation s = bonded_pair(Sn, St, sig, tau, dt);
            s.particles.fixed[0] = s.particles.fixed[1] = 1;
            s.particles.v[1] = Vec3(0, 0, v);
            double t_break = -1;
            while (t_break < 0 && s.time() < 1e-3) {
                s.step();
                if (s.bonds.broken[0]) t_break = s.time();
            }
            // Pure shear at the contact point (plus the bending it induces):
            // tau = S_t ds; the bending term is of order ds/L smaller.
            const double ds_c = tau / St;
            CHECK(t_break == Approx(ds_c / v).epsilon(2e-3));
            REQUIRE(s.break_events().size() == 1);
            CHECK(s.break_events()[0].mode == BreakMode::shear);
        }
    }
}

TEST_CASE("The paper's |F_n| switch makes compression break a bond", "[bond]")
{
    for (bool absolute : {false, true}) {
        Simulation s = bonded_pair(2e12, 1e12, 5e6, 1e30, 1e-8);
        s.settings.bond_options.absolute_tension = absolute;
        s.particles.fixed[0] = s.particles.fixed[1] = 1;
        s.particles.v[1] = Vec3(-1e-2, 0, 0);  // compress
        for (int k = 0; k < 40000 && !s.bonds.broken[0]; ++k) s.step();
        CHECK(static_cast<bool>(s.bonds.broken[0]) == absolute);
    }
}

TEST_CASE("Bonded chain cantilever: tip deflection matches Euler-Bernoulli within 5%", "[bond]")
{
    const int N = 20;  // bonds
    const double Sn = 1e11, St = 1e11;
    Simulation s;
    // A soft contact modulus lets dt follow the (looser) bond limit.
    test::one_material(s, 2600, 1e7, 0.3, 0.5, 0.0, 0.0);
    for (int k = 0; k <= N; ++k) s.particles.add(k + 1, 0, Vec3(2 * r * k, 0, 0), r, 1.1 * r);
    s.bond_types.push_back(test::bond_type(Sn, St, 1e30, 1e30, 1.0, 0.7));
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 2.5e-7;  // the guard's limit with the dashpots (zeta 0.7): 2.63e-7 s
    s.settings.form_bonds = true;
    s.initialise();
    REQUIRE(s.bonds.size() == static_cast<std::size_t>(N));
    s.particles.fixed[0] = 1;  // clamped: no translation, no rotation
    const double I = pi * std::pow(r, 4) / 4, l = 2 * r, L = N * l;
    const double EI = Sn * I * l;
    const double P = 1e-4;  // small: deflection << L
    // Quasi-static: ramp the tip load over ~3 periods of the first bending
    // mode (12 ms), then hold while the bond dashpots remove the rest.
    const double t_ramp = 0.04, t_end = 0.4;
    // The static deflection is the mean of the (damped) oscillation that
    // remains over the hold, sampled every step.
    double sum = 0;
    long count = 0;
    while (s.time() < t_end) {
        s.particles.f_ext[N] = Vec3(0, -P * std::min(1.0, s.time() / t_ramp), 0);
        s.step();
        if (s.time() > 0.1) {
            sum += -s.particles.x[N].y();
            ++count;
        }
    }
    const double deflection = sum / static_cast<double>(count);
    const double theory = P * L * L * L / (3 * EI);
    INFO("tip deflection " << deflection << " m, Euler-Bernoulli " << theory << " m");
    CHECK(deflection == Approx(theory).epsilon(0.05));
    CHECK(theory < 0.02 * L);
}

TEST_CASE("Bonded chain: axial wave speed matches l sqrt(k/m)", "[bond]")
{
    const int N = 20;  // particles, free-free
    const double Sn = 1e11;
    Simulation s;
    test::one_material(s, 2600, 1e9, 0.3, 0.5, 0.0, 0.0);
    for (int k = 0; k < N; ++k) s.particles.add(k + 1, 0, Vec3(2 * r * k, 0, 0), r, 1.1 * r);
    s.bond_types.push_back(test::bond_type(Sn, Sn, 1e30, 1e30));
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 2e-8;
    s.settings.form_bonds = true;
    s.initialise();
    // Excite the first free-free mode: v_k = v0 cos(pi (k + 1/2) / N).
    for (int k = 0; k < N; ++k) s.particles.v[k] = Vec3(1e-3 * std::cos(pi * (k + 0.5) / N), 0, 0);
    std::vector<double> crossings;
    double prev = s.particles.v[0].x();
    for (int k = 0; k < 200000 && crossings.size() < 5; ++k) {
        s.step();
        const double now = s.particles.v[0].x();
        if ((prev > 0) != (now > 0)) crossings.push_back(s.time() - s.settings.time_step * now / (now - prev));
        prev = now;
    }
    REQUIRE(crossings.size() == 5);
    const double period = (crossings[4] - crossings[0]) / 2;
    const double l = 2 * r, m = s.particles.mass[0], k_ax = Sn * pi * r * r;
    const double c_theory = l * std::sqrt(k_ax / m);
    const double c_measured = 2 * N * l / period;  // f1 = c / (2 L)
    CHECK(c_measured == Approx(c_theory).epsilon(0.01));
}

TEST_CASE("A bond from a particle to itself is refused", "[bond]")
{
    BondStore b;
    CHECK_THROWS_WITH(b.add(3, 3, 0, 1e-4, Vec3::Zero(), Vec3::Zero()), Catch::Contains("both ends are particle 3"));
    b.add(3, 4, 0, 1e-4, Vec3::Zero(), Vec3(1e-3, 0, 0));
    CHECK(b.size() == 1);
    CHECK(b.length0[0] == 1e-3);
}
