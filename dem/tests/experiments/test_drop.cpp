// The drop test: momentum (impulse) balance, energy bookkeeping and the
// convergence of the peak force with the time step.
#include "../clam/clam_fixture.hpp"

#include "dem/experiments/drop_test.hpp"
#include "dem/io/config.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace dem;

namespace {

experiments::DropResult drop(const experiments::DropSettings& s, double dt_fraction, const std::string& over,
                             const char* tag)
{
    const auto dir = std::filesystem::temp_directory_path() / (std::string("clamdem_test_drop_") + tag);
    std::filesystem::remove_all(dir);
    const auto& c = test::small_clam();
    Simulation probe;
    io::load_case(experiments::write_drop_case(c.model, s, over, 1e-12, dir), probe);
    probe.initialise();
    const double dt = dt_fraction * probe.time_step_report().allowed;
    Simulation sim;
    io::load_case(experiments::write_drop_case(c.model, s, over, dt, dir), sim);
    sim.initialise();
    auto r = experiments::run_drop(sim, s);
    std::filesystem::remove_all(dir);
    return r;
}

}  // namespace

TEST_CASE("Drop test: impulse equals m v (1 + e_eff), the momentum balance, the energy tally", "[drop]")
{
    experiments::DropSettings s;
    s.height = 1.0;
    s.max_time = 1.5e-3;
    s.settle_time = 5e-5;
    const auto r = drop(s, 1.0, "", "impulse");
    REQUIRE(r.separated);
    CHECK(r.v_before == Approx(-std::sqrt(2 * 9.81 * 1.0)).epsilon(1e-6));
    // J = m (v_after - v_before) + m g t exactly (momentum). With e_eff =
    // v_after / v0 the drop-test form m v0 (1 + e_eff) differs from it by
    // the gravity impulse m g t only: the second check says that it is
    // below 2 % over this window (not a check of e_eff itself).
    CHECK(r.impulse == Approx(r.mass * (r.v_after - r.v_before) + r.mass * 9.81 * r.end_time).epsilon(1e-3));
    CHECK(r.impulse == Approx(r.mass * -r.v_before * (1 + r.e_eff)).epsilon(0.02));
    CHECK(r.e_eff > 0);
    CHECK(r.e_eff < 1);
    CHECK(r.contact_end > r.contact_start);
    // The recorded (interval-averaged) history carries the same impulse.
    double J = 0;
    for (double f : r.force) J += f * r.force_dt;
    CHECK(J == Approx(r.impulse).epsilon(1e-9));
    // Energy budget with the engine's independent tally of dissipation and
    // fracture (not the residual): kinetic before + gravity work = kinetic
    // after + stored + dissipated + fracture, within 2%.
    const auto& b = r.energy_before;
    const auto& a = r.energy_after;
    const double before = b.kinetic_translational + b.kinetic_rotational + (b.gravity_potential - a.gravity_potential);
    const double stored = a.bond_elastic + a.contact_elastic - b.bond_elastic - b.contact_elastic;
    const double tally = a.dissipated_tally() - b.dissipated_tally();
    const double after = a.kinetic_translational + a.kinetic_rotational + stored + tally;
    INFO("before " << before << " J; kinetic after " << a.kinetic_translational + a.kinetic_rotational
                   << " stored " << stored << " normal " << a.dissipated_normal << " tangential "
                   << a.dissipated_tangential << " friction " << a.dissipated_friction << " rolling "
                   << a.dissipated_rolling << " bond " << a.dissipated_bond << " fracture " << a.fracture
                   << " residual " << a.dissipated - b.dissipated << "; bond " << b.bond_elastic << " -> "
                   << a.bond_elastic << ", contact " << b.contact_elastic << " -> " << a.contact_elastic);
    CHECK(after == Approx(before).epsilon(0.02));
    CHECK(tally > 0.1 * before);  // the impact does dissipate: the check is not empty
    CHECK(a.dissipated_normal > 0);
    // The tally and the balance residual agree.
    CHECK(tally == Approx(a.dissipated - b.dissipated).epsilon(0.02 * before / tally));

    // The tally switched off (output.dissipation_tally: false) changes no other
    // result, to the bit: the force record, the state and its energies.
    s.dissipation_tally = false;
    const auto off = drop(s, 1.0, "", "impulse_no_tally");
    CHECK(off.energy_after.dissipated_tally() == 0.0);  // not summed
    CHECK(off.force == r.force);
    CHECK(off.impulse == r.impulse);
    CHECK(off.v_final == r.v_final);
    CHECK(off.steps == r.steps);
    CHECK(off.energy_after.kinetic_translational == a.kinetic_translational);
    CHECK(off.energy_after.kinetic_rotational == a.kinetic_rotational);
    CHECK(off.energy_after.bond_elastic == a.bond_elastic);
    CHECK(off.energy_after.contact_elastic == a.contact_elastic);
    CHECK(off.energy_after.dissipated == a.dissipated);  // the balance residual
}

TEST_CASE("Drop test: the peak force converges as the time step is halved", "[drop]")
{
    experiments::DropSettings s;
    s.height = 0.5;
    s.max_time = 1.5e-4;  // through the force peak
    // Unbreakable bonds: convergence of the contact mechanics alone.
    const std::string strong = "bonds: {shell-shell: {normal_strength: 1e30, shear_strength: 1e30}, "
                               "shell-flesh: {normal_strength: 1e30, shear_strength: 1e30}}";
    const double p1 = drop(s, 1.0, strong, "dt1").measured.peak_raw;
    const double p2 = drop(s, 0.5, strong, "dt2").measured.peak_raw;
    INFO("peaks " << p1 << " " << p2);
    CHECK(p1 > 10);
    CHECK(std::abs(p1 - p2) < 0.01 * p2);
}

TEST_CASE("Drop test orientations are proper rotations; unknown ones are refused", "[drop]")
{
    for (const char* o : {"flat", "anterior", "posterior", "dorsal", "ventral", "random"}) {
        const auto R = experiments::drop_orientation(o, 3);
        CHECK((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
        CHECK(R.determinant() == Approx(1.0));
    }
    // Flat: the valve axis (model y) points down.
    CHECK((experiments::drop_orientation("flat", 0) * Vec3::UnitY() - Vec3(0, 0, -1)).norm() < 1e-12);
    CHECK((experiments::drop_orientation("anterior", 0) * Vec3(-1, 0, 0) - Vec3(0, 0, -1)).norm() < 1e-12);
    CHECK_THROWS_WITH(experiments::drop_orientation("sideways", 0), Catch::Contains("flat") && Catch::Contains("random"));
}

TEST_CASE("A drop's physics override naming no bond type or pair of the model lists the model's", "[drop]")
{
    const auto dir = std::filesystem::temp_directory_path() / "clamdem_test_drop_override";
    const auto& c = test::small_clam();
    experiments::DropSettings s;
    CHECK_THROWS_WITH(experiments::write_drop_case(c.model, s, "bonds:\n  shell-sheel: {normal_strength: 1.0e7}\n", 1e-12, dir),
                      Catch::Contains("physics override bonds.shell-sheel: no such bond type in the model (its bond "
                                      "types: ") && Catch::Contains("shell-shell"));
    CHECK_THROWS_WITH(experiments::write_drop_case(c.model, s, "interactions:\n  shell-steel: {restitution: 0.3}\n", 1e-12, dir),
                      Catch::Contains("interactions.shell-steel: the model has no interactions entry for this material "
                                      "pair (its pairs: ") && Catch::Contains("shell-stainless_steel"));
    std::filesystem::remove_all(dir);
}
