// Drop-test hooks for the physical effects (issue 7): air drag, specimen
// scaling, tilt, the physics override of interactions and the compliant
// plate, each against a closed form.
#include "../clam/clam_fixture.hpp"

#include "dem/experiments/air_drag.hpp"
#include "dem/experiments/drop_test.hpp"
#include "dem/io/config.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace dem;

namespace {

std::filesystem::path tmp_dir(const char* tag)
{
    const auto dir = std::filesystem::temp_directory_path() / (std::string("clamdem_test_hooks_") + tag);
    std::filesystem::remove_all(dir);
    return dir;
}

// Loads the drop case into `sim` (initialised) and returns the total mass.
double load_drop(const experiments::DropSettings& s, const std::string& over, const char* tag, Simulation& sim,
                 double dt = 1e-12)
{
    const auto dir = tmp_dir(tag);
    io::load_case(experiments::write_drop_case(test::small_clam().model, s, over, dt, dir), sim);
    sim.initialise();
    std::filesystem::remove_all(dir);
    double m = 0;
    for (double mi : sim.particles.mass) m += mi;
    return m;
}

experiments::DropResult run(const experiments::DropSettings& s, const char* tag)
{
    Simulation probe;
    load_drop(s, "", tag, probe);
    Simulation sim;
    load_drop(s, "", tag, sim, probe.time_step_report().allowed);
    return experiments::run_drop(sim, s);
}

}  // namespace

TEST_CASE("Air drag: impact speed from the quadratic-drag closed form", "[effects-hooks]")
{
    const double g = 9.81, h = 1.3, m = 3e-3, rho = 1.204, A = 2e-4;
    // C_d = 0 is free fall exactly; C_d -> 0 approaches it smoothly.
    CHECK(experiments::impact_speed(h, m, g, 0.0, rho, A) == std::sqrt(2 * g * h));
    CHECK(experiments::impact_speed(h, m, g, 1e-12, rho, A) == Approx(std::sqrt(2 * g * h)).epsilon(1e-12));
    CHECK(std::isinf(experiments::terminal_speed(m, g, 0.0, rho, A)));
    // Against m dv/dt = m g - rho C_d A v^2 / 2 integrated by RK4 to z = h.
    for (double cd : {0.3, 1.0, 5.0}) {
        const double k = 0.5 * rho * cd * A / m;
        auto acc = [&](double v) { return g - k * v * v; };
        double z = 0, v = 0;
        const double dt = 1e-5;
        while (true) {
            const double k1v = acc(v), k1z = v;
            const double k2v = acc(v + 0.5 * dt * k1v), k2z = v + 0.5 * dt * k1v;
            const double k3v = acc(v + 0.5 * dt * k2v), k3z = v + 0.5 * dt * k2v;
            const double k4v = acc(v + dt * k3v), k4z = v + dt * k3v;
            const double z1 = z + dt / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
            const double v1 = v + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
            if (z1 >= h) {  // v at z = h: one more step in z, dv/dz = acc/v
                v = v + (h - z) * acc(v) / v;
                break;
            }
            z = z1;
            v = v1;
        }
        const double vt = experiments::terminal_speed(m, g, cd, rho, A);
        INFO("C_d " << cd << ": ODE " << v << ", closed form " << experiments::impact_speed(h, m, g, cd, rho, A));
        CHECK(vt == Approx(std::sqrt(2 * m * g / (rho * cd * A))));
        CHECK(experiments::impact_speed(h, m, g, cd, rho, A) == Approx(v).epsilon(1e-6));
        CHECK(experiments::impact_speed(h, m, g, cd, rho, A) < std::sqrt(2 * g * h));
    }
}

TEST_CASE("Air drag in the drop case: projected area and the initial velocity", "[effects-hooks]")
{
    experiments::DropSettings s;
    s.air_drag.drag_coefficient = 2.0;
    s.air_drag.air_density = 5.0;
    Simulation sim;
    const double mass = load_drop(s, "", "drag", sim);
    const auto I = experiments::drop_impact(test::small_clam().model, s, "");
    Vec3 lo = Vec3::Constant(1e30), hi = Vec3::Constant(-1e30);
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        const Vec3 r = Vec3::Constant(sim.particles.radius[i]);
        lo = lo.cwiseMin(sim.particles.x[i] - r);
        hi = hi.cwiseMax(sim.particles.x[i] + r);
    }
    CHECK(I.area_from_clam);
    CHECK(I.frontal_area == Approx(pi / 4 * (hi.x() - lo.x()) * (hi.y() - lo.y())).epsilon(1e-12));
    CHECK(I.mass == Approx(mass).epsilon(1e-12));
    CHECK(I.speed == Approx(experiments::impact_speed(s.height, mass, 9.81, 2.0, 5.0, I.frontal_area)).epsilon(1e-12));
    CHECK(I.speed < I.free_fall_speed);
    for (const Vec3& v : sim.particles.v) CHECK(v.z() == Approx(-I.speed).epsilon(1e-15));
    s.air_drag.frontal_area = 1e-3;
    CHECK(experiments::drop_impact(test::small_clam().model, s, "").frontal_area == 1e-3);
    s.air_drag.drag_coefficient = 6;
    CHECK_THROWS_WITH(experiments::drop_impact(test::small_clam().model, s, ""),
                      Catch::Contains("air_drag.drag_coefficient") && Catch::Contains("[0"));
}

TEST_CASE("Specimen scaling: the mass is s^3 d times the model's", "[effects-hooks]")
{
    experiments::DropSettings s;
    Simulation base;
    const double m0 = load_drop(s, "", "scale0", base);
    s.size_scale = 1.3;
    s.density_scale = 0.7;
    Simulation sc;
    const double m1 = load_drop(s, "", "scale1", sc);
    CHECK(m1 == Approx(1.3 * 1.3 * 1.3 * 0.7 * m0).epsilon(1e-13));
    CHECK(experiments::drop_impact(test::small_clam().model, s, "").mass == Approx(m1).epsilon(1e-13));
    // The plate's material is untouched; the clam's lowest point keeps the gap.
    const int steel = sc.materials.find("stainless_steel");
    REQUIRE(steel >= 0);
    CHECK(sc.materials[steel].density == base.materials[steel].density);
    double zmin = 1e30;
    for (std::size_t i = 0; i < sc.particles.size(); ++i) {
        CHECK(sc.particles.radius[i] == Approx(1.3 * base.particles.radius[i]).epsilon(1e-15));
        zmin = std::min(zmin, sc.particles.x[i].z() - sc.particles.radius[i]);
    }
    CHECK(zmin == Approx(s.gap).epsilon(1e-9));
    CHECK(sc.bonds.size() == base.bonds.size());  // same topology
    s.size_scale = 2.5;
    CHECK_THROWS_WITH(experiments::drop_impact(test::small_clam().model, s, ""), Catch::Contains("specimen.size_scale"));
}

TEST_CASE("Orientation tilt rotates about the horizontal axis (cos az, sin az, 0)", "[effects-hooks]")
{
    using experiments::drop_tilt;
    CHECK((drop_tilt(0, 123) - Eigen::Matrix3d::Identity()).norm() == 0);
    // About x by 90 degrees: z -> -y.
    CHECK((drop_tilt(90, 0) * Vec3::UnitZ() - Vec3(0, -1, 0)).norm() < 1e-15);
    // About y by 30 degrees: z -> (sin 30, 0, cos 30).
    CHECK((drop_tilt(30, 90) * Vec3::UnitZ() - Vec3(0.5, 0, std::sqrt(3.0) / 2)).norm() < 1e-15);
    // The axis is invariant; azimuth 45, angle 60: z -> (sin a sin t, -cos a sin t, cos t).
    const double a = pi / 4, t = pi / 3;
    CHECK((drop_tilt(60, 45) * Vec3(std::cos(a), std::sin(a), 0) - Vec3(std::cos(a), std::sin(a), 0)).norm() < 1e-15);
    CHECK((drop_tilt(60, 45) * Vec3::UnitZ() - Vec3(std::sin(a) * std::sin(t), -std::cos(a) * std::sin(t), std::cos(t))).norm()
          < 1e-15);
    // Applied after the named orientation.
    experiments::DropSettings s;
    s.orientation = "flat";
    s.tilt_angle = 20;
    s.tilt_azimuth = 200;
    CHECK((experiments::drop_rotation(s) - drop_tilt(20, 200) * experiments::drop_orientation("flat", 1)).norm() < 1e-15);
    CHECK_THROWS_WITH(drop_tilt(91, 0), Catch::Contains("tilt.angle") && Catch::Contains("[0, 90]"));
    CHECK_THROWS_WITH(drop_tilt(10, 360), Catch::Contains("tilt.azimuth") && Catch::Contains("[0, 360)"));
}

TEST_CASE("Physics override of interactions by material pair, either order", "[effects-hooks]")
{
    experiments::DropSettings s;
    Simulation sim;
    load_drop(s, "interactions: {stainless_steel-shell: {rolling_friction: 0.3, restitution: 0.55}}", "inter", sim);
    const int shell = sim.materials.find("shell"), steel = sim.materials.find("stainless_steel");
    REQUIRE(shell >= 0);
    REQUIRE(steel >= 0);
    CHECK(sim.materials.interaction(shell, steel).rolling_friction == 0.3);
    CHECK(sim.materials.interaction(steel, shell).restitution == 0.55);
    Simulation plain;
    load_drop(s, "", "inter0", plain);
    CHECK(sim.materials.interaction(shell, steel).static_friction == plain.materials.interaction(shell, steel).static_friction);
    CHECK(sim.materials.interaction(shell, shell).rolling_friction == plain.materials.interaction(shell, shell).rolling_friction);
    Simulation bad;
    CHECK_THROWS_WITH(load_drop(s, "interactions: {shell-glass: {rolling_friction: 0.3}}", "inter1", bad),
                      Catch::Contains("interactions.shell-glass"));
}

TEST_CASE("Compliant plate: a stiff support approaches the rigid plate; momentum balances", "[effects-hooks][drop]")
{
    experiments::DropSettings s;
    s.height = 0.5;
    s.max_time = 1.0e-3;
    s.settle_time = 2e-5;
    const auto rigid = run(s, "rigid");
    s.plate_support.stiffness = 1e12;
    s.plate_support.mass = 0.1;
    const auto stiff = run(s, "stiff");
    REQUIRE(rigid.separated);
    REQUIRE(stiff.separated);
    INFO("rigid: J " << rigid.impulse << " e " << rigid.e_eff << " peak " << rigid.measured.peak_raw
                     << "; stiff: J " << stiff.impulse << " e " << stiff.e_eff << " peak " << stiff.measured.peak_raw);
    CHECK(stiff.impulse == Approx(rigid.impulse).epsilon(2e-3));
    CHECK(stiff.e_eff == Approx(rigid.e_eff).epsilon(5e-3));
    CHECK(stiff.measured.peak_raw == Approx(rigid.measured.peak_raw).epsilon(5e-3));
    CHECK(std::abs(stiff.plate_min_displacement) < 1e-9);
    // A soft, damped support: the plate moves and clam + plate momentum
    // balances with gravity and the support impulse.
    s.plate_support.stiffness = 2e5;
    s.plate_support.mass = 0.02;
    s.plate_support.damping_ratio = 0.3;
    const auto soft = run(s, "soft");
    const double P0 = soft.mass * -soft.v_before;
    const double balance = soft.mass * (soft.v_final - soft.v_before) + s.plate_support.mass * soft.plate_velocity
                           + soft.mass * 9.81 * soft.end_time - soft.support_impulse;
    INFO("soft: plate u_min " << soft.plate_min_displacement << " m, J_s " << soft.support_impulse << ", balance " << balance);
    CHECK(soft.plate_min_displacement < -1e-7);
    CHECK(std::abs(balance) < 1e-9 * P0);
    CHECK(std::abs(soft.impulse - rigid.impulse) > 1e-3 * rigid.impulse);  // the support matters
}
