// Closed-form checks written by the session-21 mutation review: each one
// fails under a mutation of the code that the rest of the suite let pass
// (unequal pairs: R*, m*, the bond contact point and R_B; contacts that
// re-close; springs and bond moments turned with the pair; bending and twist
// failure; bond and plate-support dashpots at their damping ratio; pair
// rolling torque and its tally; turntables: drag, rolling work and tally; a
// sheet edge next to its corner; restarts with rolling and mesh histories;
// EPSD springs in the tangent plane). The numbers are derived in each case.
#include "../support.hpp"
#include "dem/walls/plane_support.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

using namespace dem;

namespace {
constexpr double rb = 0.5e-3;
Simulation bonded(double Sn, double St, double sig, double tau, double dt, double zeta = 0.0, double gap = 0.0)
{
    Simulation s;
    test::one_material(s, 2600, 1e9, 0.3, 0.5, 0.0, 0.0);
    s.particles.add(1, 0, Vec3(0, 0, 0), rb, 1.1 * rb);
    s.particles.add(2, 0, Vec3(2 * rb + gap, 0, 0), rb, 1.1 * rb);
    s.bond_types.push_back(test::bond_type(Sn, St, sig, tau, 1.0, zeta));
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = dt;
    s.settings.form_bonds = true;
    s.initialise();
    REQUIRE(s.bonds.size() == 1);
    return s;
}
// Turns a pair (dt 1e-7 s) rigidly about z through its centre at 1000 rad/s,
// to pi/2: positions, velocities and spins prescribed before each step.
void turn_pair_rigidly(Simulation& s)
{
    const Vec3 c = 0.5 * (s.particles.x[0] + s.particles.x[1]);
    const double w = 1000, hd = 0.5 * (s.particles.x[1] - s.particles.x[0]).norm();
    const int steps = static_cast<int>(std::lround(0.5 * pi / (w * 1e-7)));
    const double t0 = s.time();
    for (int k = 0; k < steps; ++k) {
        const double t = s.time() + 1e-7 - t0;
        for (int i = 0; i < 2; ++i) {
            const Vec3 rel = (i == 0 ? -1 : 1) * hd * Vec3(std::cos(w * t), std::sin(w * t), 0);
            s.particles.v[i] = Vec3(0, 0, w).cross(rel);
            s.particles.x[i] = c + rel - 1e-7 * s.particles.v[i];
            s.particles.omega[i] = Vec3(0, 0, w);
        }
        s.step();
    }
}

}  // namespace

TEST_CASE("unequal head-on Hertz impact (R*, m*)", "[sim][closed-form]")
{
    Simulation s;
    test::one_material(s, 2600, 1.5e9, 0.28, 1.0, 0.0, 0.0);
    const double r1 = 0.6e-3, r2 = 0.3e-3;
    s.particles.add(1, 0, Vec3(0, 0, 0), r1, r1);
    s.particles.add(2, 0, Vec3(r1 + r2 + 1e-9, 0, 0), r2, r2);
    s.particles.v[0] = Vec3(0.5, 0, 0);
    s.particles.v[1] = Vec3(-0.5, 0, 0);
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 1e-9;
    s.initialise();
    double dmax = 0, t0 = -1, t1 = -1;
    for (int k = 0; k < 200000 && t1 < 0; ++k) {
        s.step();
        const double d = r1 + r2 - (s.particles.x[1] - s.particles.x[0]).norm();
        if (d > 0 && t0 < 0) t0 = s.time();
        dmax = std::max(dmax, d);
        if (t0 >= 0 && d <= 0) t1 = s.time();
    }
    CHECK(dmax == Approx(2.33340e-6).epsilon(0.002));
    CHECK(t1 - t0 == Approx(6.8676e-6).epsilon(0.02));
}

TEST_CASE("a plane contact that re-closes starts with no spring", "[sim][closed-form]")
{
    const double r = 1e-3;
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.5, 0.0);
    s.particles.add(1, 0, Vec3(0, 0, r + 1e-7), r, r);
    s.particles.v[0] = Vec3(0.2, 0, -0.5);
    s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 1e-7;
    s.initialise();
    bool touched = false;
    int k = 0;
    for (; k < 20000; ++k) {
        s.step();
        const double d = r - s.particles.x[0].z();
        if (d > 0) touched = true;
        if (touched && d <= 0) break;
    }
    REQUIRE(touched);
    s.particles.v[0] = Vec3(0, 0, -0.3);  // back, head-on, no spin
    s.particles.omega[0].setZero();
    touched = false;
    for (k = 0; k < 20000; ++k) {
        s.step();
        const double d = r - s.particles.x[0].z();
        if (d > 0) touched = true;
        if (touched && d <= 0) break;
    }
    REQUIRE(touched);
    CHECK(std::fabs(s.particles.v[0].x()) < 1e-12);
    CHECK(s.particles.omega[0].norm() < 1e-9);
}

TEST_CASE("a pair contact that re-closes starts with no spring", "[sim][closed-form]")
{
    const double r = 1e-3;
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.5, 0.0);
    s.particles.add(1, 0, Vec3(0, 0, 0), r, r);
    s.particles.add(2, 0, Vec3(2 * r + 1e-7, 0, 0), r, r);
    s.particles.v[0] = Vec3(0.25, 0.1, 0);
    s.particles.v[1] = Vec3(-0.25, -0.1, 0);
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 1e-7;
    s.initialise();
    auto gap = [&] { return (s.particles.x[1] - s.particles.x[0]).norm() - 2 * r; };
    bool touched = false;
    for (int k = 0; k < 20000; ++k) {
        s.step();
        if (gap() < 0) touched = true;
        if (touched && gap() >= 0) break;
    }
    REQUIRE(touched);
    const Vec3 n = (s.particles.x[1] - s.particles.x[0]).normalized();
    s.particles.v[0] = 0.2 * n;
    s.particles.v[1] = -0.2 * n;
    s.particles.omega[0].setZero();
    s.particles.omega[1].setZero();
    touched = false;
    for (int k = 0; k < 20000; ++k) {
        s.step();
        if (gap() < 0) touched = true;
        if (touched && gap() >= 0) break;
    }
    REQUIRE(touched);
    for (int i = 0; i < 2; ++i) {
        const Vec3 v = s.particles.v[i];
        CHECK((v - v.dot(n) * n).norm() < 1e-12);
        CHECK(s.particles.omega[i].norm() < 1e-9);
    }
}

TEST_CASE("bending and twist break at sigma_c/(S_n R w) and tau_c/(S_t R w)", "[sim][closed-form]")
{
    const double dt = 1e-8;
    for (int twist = 0; twist < 2; ++twist) {
        Simulation s = bonded(2e12, 1e12, 5e6, 4e6, dt);
        s.particles.fixed[0] = s.particles.fixed[1] = 1;
        s.particles.omega[1] = twist ? Vec3(100, 0, 0) : Vec3(0, 0, 100);
        double t_break = -1;
        while (t_break < 0 && s.time() < 1e-3) {
            s.step();
            if (s.bonds.broken[0]) t_break = s.time();
        }
        INFO("twist " << twist);
        const double expect = twist ? 4e6 / (1e12 * rb * 100) : 5e6 / (2e12 * rb * 100);  // 8e-5 s, 5e-5 s
        CHECK(t_break == Approx(expect).margin(1.01 * dt));
        REQUIRE(s.break_events().size() == 1);
        CHECK(s.break_events()[0].mode == (twist ? BreakMode::shear : BreakMode::tension));
    }
}

TEST_CASE("stored F_s and M_b turn with the pair about the bond axis", "[sim][closed-form]")
{
    Simulation s = bonded(2e12, 1e12, 1e30, 1e30, 1e-7);
    s.bonds.Fs.set(0, Vec3(0, 1e-3, 0));
    s.bonds.Mb.set(0, Vec3(0, 0, 1e-9));
    s.particles.fixed[0] = s.particles.fixed[1] = 1;
    s.particles.omega[0] = s.particles.omega[1] = Vec3(100, 0, 0);
    for (int k = 0; k < 10000; ++k) s.step();  // 0.1 rad about x
    const Vec3 F = s.bonds.Fs.get(0), M = s.bonds.Mb.get(0);
    CHECK(F.y() == Approx(1e-3 * std::cos(0.1)).epsilon(1e-9));
    CHECK(F.z() == Approx(1e-3 * std::sin(0.1)).epsilon(1e-6));
    CHECK(M.y() == Approx(-1e-9 * std::sin(0.1)).epsilon(1e-6));
    CHECK(M.z() == Approx(1e-9 * std::cos(0.1)).epsilon(1e-9));
}

TEST_CASE("a stored M_b turns with the bond frame (rotation about z)", "[sim][closed-form]")
{
    Simulation s = bonded(2e12, 1e12, 1e30, 1e30, 1e-7);
    s.bonds.Mb.set(0, Vec3(0, 1e-9, 0));
    const double w = 1000.0;
    const Vec3 c(rb, 0, 0);
    s.particles.fixed[0] = s.particles.fixed[1] = 1;
    for (int k = 0; k < 1000; ++k) {
        const double t = s.time() + s.settings.time_step;
        for (int i = 0; i < 2; ++i) {
            const Vec3 rel = (i == 0 ? -1 : 1) * rb * Vec3(std::cos(w * t), std::sin(w * t), 0);
            s.particles.v[i] = Vec3(0, 0, w).cross(rel);
            s.particles.x[i] = c + rel - s.settings.time_step * s.particles.v[i];
            s.particles.omega[i] = Vec3(0, 0, w);
        }
        s.step();
    }
    const Vec3 n = (s.particles.x[1] - s.particles.x[0]).normalized();
    CHECK(s.bonds.Mb.get(0).norm() == Approx(1e-9).epsilon(1e-9));
    CHECK(s.bonds.Mb.get(0).dot(Vec3(0, 0, 1).cross(n)) == Approx(1e-9).epsilon(1e-9));
}

TEST_CASE("unequal bonded pair, contact point at L r_a/(r_a + r_b)", "[sim][closed-form]")
{
    Simulation s;
    test::one_material(s, 2600, 1e9, 0.3, 0.5, 0.0, 0.0);
    const double ra = 0.5e-3, rbb = 0.25e-3, L = 0.7501e-3;
    s.particles.add(1, 0, Vec3(0, 0, 0), ra, 1.1 * ra);
    s.particles.add(2, 0, Vec3(L, 0, 0), rbb, 1.1 * rbb);
    s.bond_types.push_back(test::bond_type(2e12, 1e12, 1e30, 1e30));
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 1e-8;
    s.settings.form_bonds = true;
    s.initialise();
    REQUIRE(s.bonds.size() == 1);
    s.particles.fixed[0] = s.particles.fixed[1] = 1;
    s.particles.omega[1] = Vec3(0, 0, 10);
    for (int k = 0; k < 1000; ++k) s.step();
    const double A = pi * rbb * rbb, lb = L * rbb / (ra + rbb), t = 1000 * 1e-8;
    CHECK(s.bonds.radius[0] == rbb);
    CHECK(s.bonds.Fs.get(0).norm() == Approx(1e12 * A * 10 * lb * t).epsilon(1e-9));
}

TEST_CASE("bond dashpots give the damping ratio zeta (axial and twist)", "[sim][closed-form]")
{
    const double zeta = 0.1, decay = std::exp(-2 * pi * zeta / std::sqrt(1 - zeta * zeta));  // 0.5318
    for (int twist = 0; twist < 2; ++twist) {
        Simulation s = bonded(2e12, 1e12, 1e30, 1e30, 1e-8, zeta, 1e-5);
        if (twist) {
            s.particles.omega[0] = Vec3(-0.2, 0, 0);
            s.particles.omega[1] = Vec3(0.2, 0, 0);
        } else {
            s.particles.v[0] = Vec3(-1e-3, 0, 0);
            s.particles.v[1] = Vec3(1e-3, 0, 0);
        }
        std::vector<double> peaks;
        double a = 0, b = 0;  // the last two values of the elastic load
        for (int k = 0; k < 20000 && peaks.size() < 3; ++k) {
            s.step();
            const double c = twist ? -s.bonds.Mt[0] : s.bonds.Fn[0];
            if (k > 1 && b > a && b >= c && b > 0) peaks.push_back(b);
            a = b;
            b = c;
        }
        INFO("twist " << twist);
        REQUIRE(peaks.size() == 3);
        CHECK(peaks[1] / peaks[0] == Approx(decay).epsilon(0.02));
        CHECK(peaks[2] / peaks[1] == Approx(decay).epsilon(0.02));
    }
}

TEST_CASE("pair rolling torque is mu_r F_n R*", "[sim][closed-form]")
{
    const double r = 1e-3, delta = 1e-6, mu_r = 0.2;
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.5, mu_r);
    s.settings.rolling_law = "constant_directional_torque";
    s.particles.add(1, 0, Vec3(0, 0, 0), r, r);
    s.particles.add(2, 0, Vec3(2 * r - delta, 0, 0), r, r);
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 1e-7;
    s.initialise();
    s.particles.fixed[0] = s.particles.fixed[1] = 1;
    s.particles.omega[0] = Vec3(10, 0, 0);  // spin about the normal: no tangential slip
    s.step();
    const double E = 2 * 1e8 * 1.3, Es = E / (2 * (1 - 0.09)), Rs = 0.5 * r;
    const double Fn = 4.0 / 3.0 * Es * std::sqrt(Rs) * std::pow(delta, 1.5);
    CHECK(s.particles.torque[0].x() == Approx(-mu_r * Fn * Rs).epsilon(1e-9));
    CHECK(s.particles.torque[1].x() == Approx(mu_r * Fn * Rs).epsilon(1e-9));
}

TEST_CASE("a turntable drags an off-axis sphere at mu g", "[sim][closed-form]")
{
    const double r = 1e-3, mu = 0.5, g = 9.81;
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, mu, 0.0);
    s.meshes.push_back(test::turntable(20));
    s.materials.finalise(false);
    s.particles.add(1, 0, Vec3(2e-3, 0, 0), r, r);
    s.particles.finalise(s.materials);
    const PairConstants& pc = s.materials.pair(0, 1);
    s.particles.x[0].z() = r - std::pow(s.particles.mass[0] * g / (4.0 / 3.0 * pc.E_star * std::sqrt(r)), 2.0 / 3.0);
    s.settings.time_step = 1e-7;
    s.initialise();
    while (s.time() < 5e-4) s.step();
    CHECK(s.particles.v[0].y() == Approx(mu * g * s.time()).epsilon(0.02));
}

TEST_CASE("a turntable's rolling torque does work M W t", "[sim][closed-form]")
{
    const double r = 1e-3, mu_r = 0.2, g = 9.81, W = 20;
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.5, mu_r);
    s.meshes.push_back(test::turntable(W));
    s.particles.add(1, 0, Vec3(0, 0, r - 1e-7), r, r);
    s.settings.time_step = 1e-7;
    s.settings.rolling_law = "constant_directional_torque";
    s.settings.dissipation_tally = true;
    s.initialise();
    for (int k = 0; k < 20000; ++k) s.step();
    const Energies e = s.energies();
    const double m = s.particles.mass[0];
    CHECK(e.work_in == Approx(mu_r * m * g * r * W * s.time()).epsilon(0.02));
    CHECK(e.dissipated == Approx(e.dissipated_tally()).epsilon(0.02));
}

TEST_CASE("plate support decays at its damping ratio", "[sim][closed-form]")
{
    const double k = 1e6, m = 0.1, w = std::sqrt(k / m), zeta = 0.1;
    const double dt = 2 * pi / w / 400;
    PlaneWall wall{"plate", 0, Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()};
    SupportedPlane sp(PlaneSupport{k, m, zeta}, wall, dt);
    double t = 0;
    auto step = [&](const Vec3& F) {
        sp.kick(F, 0.5 * dt);
        sp.drift(wall, t + dt);
        t += dt;
        sp.kick(F, 0.5 * dt);
    };
    step(Vec3(0, 0, -1e3));
    std::vector<double> peaks;
    double a = 0, b = sp.displacement();
    for (int i = 0; i < 4000 && peaks.size() < 3; ++i) {
        step(Vec3::Zero());
        const double c = -sp.displacement();
        if (i > 0 && b > a && b >= c && b > 0) peaks.push_back(b);
        a = b;
        b = c;
    }
    REQUIRE(peaks.size() == 3);
    CHECK(peaks[1] / peaks[0] == Approx(std::exp(-2 * pi * zeta / std::sqrt(1 - zeta * zeta))).epsilon(0.01));
}

TEST_CASE("the pair spring turns with a rigidly rotating pair", "[sim][closed-form]")
{
    const double r = 1e-3, delta = 1e-6;
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 1.0, 10.0, 0.0);
    s.particles.add(1, 0, Vec3(0, 0, 0), r, r);
    s.particles.add(2, 0, Vec3(2 * r - delta, 0, 0), r, r);
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 1e-7;
    s.initialise();
    s.particles.fixed[0] = s.particles.fixed[1] = 1;
    s.particles.v[1] = Vec3(0, 1e-3, 0);  // build a spring along y
    for (int k = 0; k < 10; ++k) s.step();
    s.particles.v[1] = Vec3::Zero();
    s.step();  // the spring alone
    const Vec3 n0 = (s.particles.x[1] - s.particles.x[0]).normalized();
    const Vec3 ft0 = s.particles.f[0] - s.particles.f[0].dot(n0) * n0;
    const double fn0 = s.particles.f[0].dot(n0);
    REQUIRE(ft0.norm() > 0);
    // Rigid rotation about z through the centre, w = 1000 rad/s, to pi/2.
    turn_pair_rigidly(s);
    const Vec3 n = (s.particles.x[1] - s.particles.x[0]).normalized();
    const Vec3 ft = s.particles.f[0] - s.particles.f[0].dot(n) * n;
    CHECK(s.particles.f[0].dot(n) == Approx(fn0).epsilon(1e-6));
    CHECK(ft.norm() == Approx(ft0.norm()).epsilon(1e-6));
}

TEST_CASE("unequal head-on pair keeps its restitution (m* in the dashpot)", "[sim][closed-form]")
{
    for (double e : {0.3, 0.7}) {
        Simulation s;
        test::one_material(s, 2600, 1.5e9, 0.28, e, 0.0, 0.0);
        const double r1 = 0.6e-3, r2 = 0.3e-3;
        s.particles.add(1, 0, Vec3(0, 0, 0), r1, r1);
        s.particles.add(2, 0, Vec3(r1 + r2 + 1e-9, 0, 0), r2, r2);
        s.particles.v[0] = Vec3(0.5, 0, 0);
        s.particles.v[1] = Vec3(-0.5, 0, 0);
        s.settings.gravity = Vec3::Zero();
        s.settings.time_step = 1e-9;
        s.initialise();
        bool touched = false;
        for (int k = 0; k < 200000; ++k) {
            s.step();
            const double d = r1 + r2 - (s.particles.x[1] - s.particles.x[0]).norm();
            if (d > 0) touched = true;
            if (touched && d <= 0) break;
        }
        INFO("e = " << e);
        CHECK((s.particles.v[1].x() - s.particles.v[0].x()) / 1.0 == Approx(e).epsilon(0.02));
    }
}

TEST_CASE("a spinning sphere's rolling torque reaches its plane", "[sim][closed-form]")
{
    const double r = 1e-3, mu_r = 0.1, g = 9.81;
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 0.3, 0.5, mu_r);
    s.settings.rolling_law = "constant_directional_torque";
    s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
    s.materials.finalise(false);
    s.particles.add(1, 0, Vec3(0, 0, 0), r, r);
    s.particles.finalise(s.materials);
    const PairConstants& pc = s.materials.pair(0, 1);
    const double m = s.particles.mass[0];
    s.particles.x[0].z() = r - std::pow(m * g / (4.0 / 3.0 * pc.E_star * std::sqrt(r)), 2.0 / 3.0);
    s.particles.omega[0] = Vec3(0, 0, 50);  // about the normal: no slip
    s.settings.time_step = 1e-7;
    s.initialise();
    for (int k = 0; k < 1000; ++k) s.step();
    CHECK(s.particles.omega[0].z() > 0);  // still turning
    CHECK(s.wall_loads()[0].torque.z() == Approx(mu_r * m * g * r).epsilon(1e-6));
}

TEST_CASE("the tally follows pair rolling resistance", "[sim][closed-form]")
{
    const double r = 1e-3;
    Simulation s;
    s.settings.dissipation_tally = true;
    test::one_material(s, 2600, 1e8, 0.3, 1.0, 0.0, 0.2);
    s.settings.rolling_law = "constant_directional_torque";
    s.particles.add(1, 0, Vec3(0, 0, 0), r, r);
    s.particles.add(2, 0, Vec3(2 * r + 1e-9, 0, 0), r, r);
    s.particles.v[0] = Vec3(0.2, 0, 0);
    s.particles.v[1] = Vec3(-0.2, 0, 0);
    s.particles.omega[0] = Vec3(300, 0, 0);  // spin about the normal: rolling torque only
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 1e-8;
    s.initialise();
    const double E0 = s.energies().mechanical();
    for (int k = 0; k < 20000; ++k) s.step();
    const Energies e = s.energies();
    INFO("rolling " << e.dissipated_rolling << " residual " << e.dissipated);
    CHECK(e.dissipated > 1e-3 * E0);
    CHECK(e.dissipated_tally() == Approx(e.dissipated).epsilon(1e-3));
}

TEST_CASE("a sphere on a sheet's edge next to its corner makes one contact", "[sim][closed-form]")
{
    const double r = 1e-3, L = 5e-3, v = 0.5;
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 1.0, 0.0, 0.0);
    MeshWall m;
    m.name = "sheet";
    m.material = 1;
    m.vertices0 = {Vec3(-L, -L, 0), Vec3(L, -L, 0), Vec3(L, L, 0), Vec3(-L, L, 0)};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    m.centre0 = Vec3::Zero();
    s.meshes.push_back(m);
    const Vec3 target(L, L - 0.1e-3, 0), dir = Vec3(1, 0, 1).normalized();
    s.particles.add(1, 0, target + (r + 1e-7) * dir, r, r);
    s.particles.v[0] = -v * dir;
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 2e-8;
    s.initialise();
    double dmax = 0;
    for (int k = 0; k < 20000; ++k) {
        s.step();
        dmax = std::max(dmax, r - (s.particles.x[0] - target).norm());
    }
    const double E = 2 * 1e8 * 1.3, Es = E / (2 * (1 - 0.09));
    const double mass = s.particles.mass[0];
    const double expect = std::pow(15 * mass * v * v / (16 * Es * std::sqrt(r)), 0.4);
    CHECK(dmax == Approx(expect).epsilon(0.002));
    CHECK((s.particles.v[0] - v * dir).norm() < 1e-3 * v);
}

TEST_CASE("the tally follows pair friction", "[sim][closed-form]")
{
    const double r = 1e-3;
    Simulation s;
    s.settings.dissipation_tally = true;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.3, 0.0);
    s.particles.add(1, 0, Vec3(0, 0, 0), r, r);
    s.particles.add(2, 0, Vec3(2 * r + 1e-9, 0, 0), r, r);
    s.particles.v[0] = Vec3(0.2, 0.3, 0);
    s.particles.v[1] = Vec3(-0.2, -0.3, 0);
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 1e-8;
    s.initialise();
    for (int k = 0; k < 20000; ++k) s.step();
    const Energies e = s.energies();
    INFO("friction " << e.dissipated_friction << " normal " << e.dissipated_normal << " residual " << e.dissipated);
    CHECK(std::fabs(e.dissipated_friction) > 0.05 * e.dissipated);
    CHECK(e.dissipated_tally() == Approx(e.dissipated).epsilon(1e-3));
}

TEST_CASE("a restart keeps the rolling and mesh histories", "[sim][closed-form]")
{
    auto make = [] {
        Simulation s;
        test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.5, 0.2);
        s.settings.rolling_law = "epsd_type_c";
        MeshWall m;
        m.name = "floor";
        m.material = 1;
        const double L = 10e-3;
        m.vertices0 = {Vec3(-L, -L, 0), Vec3(L, -L, 0), Vec3(L, L, 0), Vec3(-L, L, 0)};
        m.triangles = {{0, 1, 2}, {0, 2, 3}};
        m.centre0 = Vec3::Zero();
        s.meshes.push_back(m);
        s.materials.finalise(false);
        const double r = 1e-3;
        s.particles.add(1, 0, Vec3(0, 0, 0), r, r);
        s.particles.add(2, 0, Vec3(2 * r - 1e-8, 0, 0), r, r);
        s.particles.finalise(s.materials);
        const double kn = 4.0 / 3.0 * s.materials.pair(0, 1).E_star * std::sqrt(r);
        const double z = r - std::pow(s.particles.mass[0] * 9.81 / kn, 2.0 / 3.0);
        s.particles.x[0].z() = s.particles.x[1].z() = z;
        s.particles.omega[0] = Vec3(0, 5, 0);
        s.particles.omega[1] = Vec3(0, 0, 5);
        s.settings.time_step = 1e-7;
        return s;
    };
    const auto file = std::filesystem::temp_directory_path() / "clamdem_review_ck.bin";
    Simulation full = make();
    full.initialise();
    for (int k = 0; k < 3000; ++k) full.step();
    full.write_checkpoint(file);
    for (int k = 0; k < 3000; ++k) full.step();
    Simulation rest = make();
    rest.initialise();
    rest.read_checkpoint(file);
    for (int k = 0; k < 3000; ++k) rest.step();
    for (int i = 0; i < 2; ++i) {
        CHECK(rest.particles.x[i] == full.particles.x[i]);
        CHECK(rest.particles.omega[i] == full.particles.omega[i]);
    }
    std::filesystem::remove(file);
}

TEST_CASE("an EPSD rolling spring stays in the tangent plane of a turning pair", "[sim][closed-form]")
{
    const double r = 1e-3, delta = 1e-6;
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 1.0, 0.0, 0.2);  // frictionless: the torque is the rolling torque alone
    s.settings.rolling_law = "epsd_type_c";
    s.settings.rolling_coeffs = {{"damping_ratio", 0.0}};
    s.particles.add(1, 0, Vec3(0, 0, 0), r, r);
    s.particles.add(2, 0, Vec3(2 * r - delta, 0, 0), r, r);
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 1e-7;
    s.initialise();
    s.particles.fixed[0] = s.particles.fixed[1] = 1;
    s.particles.omega[0] = Vec3(0, 1, 0);  // a small relative roll: M_k along -y, elastic
    for (int k = 0; k < 10; ++k) s.step();
    s.particles.omega[0].setZero();
    s.step();
    const double M0 = s.particles.torque[0].norm();
    REQUIRE(M0 > 0);
    turn_pair_rigidly(s);
    const Vec3 n = (s.particles.x[1] - s.particles.x[0]).normalized();
    CHECK(std::fabs(s.particles.torque[0].dot(n)) < 1e-6 * M0);
    CHECK(s.particles.torque[0].norm() == Approx(M0).epsilon(1e-3));
}
