// Energy and momentum conservation, time reversibility, determinism
// (storage order and thread count), checkpoint/restart, input guards.
#include "../support.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <omp.h>
#include <random>
#include <sstream>

using namespace dem;

namespace {

// A loose random cluster of N spheres with random velocities, in a box of
// six planes; elastic, frictionless unless told otherwise.
Simulation gas(int N, double e, double mu, bool walls, unsigned seed = 7, bool bonded = false)
{
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, e, mu, 0.0);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = 1e-3, a = bonded ? 2.0 * r : 2.4 * r;
    int side = 1;
    while (side * side * side < N) ++side;
    int k = 0;
    for (int ix = 0; ix < side && k < N; ++ix)
        for (int iy = 0; iy < side && k < N; ++iy)
            for (int iz = 0; iz < side && k < N; ++iz, ++k) {
                s.particles.add(static_cast<Id>(k + 1), 0, Vec3(ix, iy, iz) * a, r, 1.05 * r);
                s.particles.v.back() = Vec3(u(rng), u(rng), u(rng)) * 0.2;
                s.particles.omega.back() = Vec3(u(rng), u(rng), u(rng)) * 50.0;
            }
    if (walls) {
        const double lo = -2 * r, hi = side * a + 2 * r;
        s.planes.push_back(PlaneWall{"x-", 1, Vec3(lo, 0, 0), Vec3(1, 0, 0), Vec3::Zero()});
        s.planes.push_back(PlaneWall{"x+", 1, Vec3(hi, 0, 0), Vec3(-1, 0, 0), Vec3::Zero()});
        s.planes.push_back(PlaneWall{"y-", 1, Vec3(0, lo, 0), Vec3(0, 1, 0), Vec3::Zero()});
        s.planes.push_back(PlaneWall{"y+", 1, Vec3(0, hi, 0), Vec3(0, -1, 0), Vec3::Zero()});
        s.planes.push_back(PlaneWall{"z-", 1, Vec3(0, 0, lo), Vec3(0, 0, 1), Vec3::Zero()});
        s.planes.push_back(PlaneWall{"z+", 1, Vec3(0, 0, hi), Vec3(0, 0, -1), Vec3::Zero()});
    }
    if (bonded) {
        s.bond_types.push_back(test::bond_type(1e11, 5e10, 1e30, 1e30));
        s.settings.form_bonds = true;
    }
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = bonded ? 2e-8 : 5e-8;
    return s;
}

double total_energy(const Simulation& s)
{
    const Energies e = s.energies();
    return e.mechanical();
}

}  // namespace

TEST_CASE("Undamped granular gas conserves energy: drift < 1e-4 over 1e5 steps", "[sim]")
{
    Simulation s = gas(27, 1.0, 0.0, true);
    s.initialise();
    const double E0 = total_energy(s);
    double worst = 0;
    std::size_t steps_in_touch = 0;  // steps with a particle-particle contact
    for (int k = 0; k < 100000; ++k) {
        s.step();
        steps_in_touch += s.contacts_in_touch() > 0;
        if (k % 1000 == 999) worst = std::max(worst, std::fabs(total_energy(s) - E0) / E0);
    }
    CHECK(steps_in_touch > 1000);  // the gas collides: the drift covers contacts
    CHECK(worst < 1e-4);
}

TEST_CASE("Undamped bonded cluster conserves energy: drift < 1e-4 over 1e5 steps", "[sim]")
{
    Simulation s = gas(27, 1.0, 0.0, false, 7, true);
    s.initialise();
    REQUIRE(s.bonds.size() == 54);
    const double E0 = total_energy(s);
    double worst = 0;
    for (int k = 0; k < 100000; ++k) {
        s.step();
        if (k % 1000 == 999) worst = std::max(worst, std::fabs(total_energy(s) - E0) / E0);
    }
    CHECK(s.energies().bond_elastic > 1e-3 * E0);  // the bonds really work
    CHECK(worst < 1e-4);
}

TEST_CASE("Forces are equal and opposite: momentum and angular momentum are conserved", "[sim]")
{
    Simulation s = gas(64, 0.5, 0.5, false, 11);
    s.settings.rolling_law = "epsd_type_c";
    s.materials.set_interaction(0, 0, Interaction{0.5, 0.5, 0.1});
    for (auto& v : s.particles.v) v *= 5.0;  // enough collisions within the run
    s.initialise();
    auto momenta = [&](Vec3& P, Vec3& L) {
        P.setZero();
        L.setZero();
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            P += s.particles.mass[i] * s.particles.v[i];
            L += s.particles.x[i].cross(s.particles.mass[i] * s.particles.v[i])
                 + s.particles.inertia[i] * s.particles.omega[i];
        }
    };
    Vec3 P0, L0, P1, L1;
    momenta(P0, L0);
    for (int k = 0; k < 20000; ++k) s.step();
    momenta(P1, L1);
    double pscale = 0, lscale = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        pscale += s.particles.mass[i] * s.particles.v[i].norm();
        lscale += s.particles.inertia[i] * s.particles.omega[i].norm();
    }
    CHECK(s.energies().dissipated > 0);  // there were real, damped contacts
    CHECK((P1 - P0).norm() < 1e-12 * pscale + 1e-15);
    CHECK((L1 - L0).norm() < 1e-10 * (lscale + pscale * 0.01));
}

TEST_CASE("Velocity Verlet is time-reversible", "[sim]")
{
    Simulation s = gas(27, 1.0, 0.0, true, 3);
    s.initialise();
    const std::vector<Vec3> x0 = s.particles.x;
    for (int k = 0; k < 20000; ++k) s.step();
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        s.particles.v[i] = -s.particles.v[i];
        s.particles.omega[i] = -s.particles.omega[i];
    }
    // Re-evaluate nothing: forces at x(t) are position-only for this elastic,
    // frictionless system, so the stored forces are valid for the reversed run.
    for (int k = 0; k < 20000; ++k) s.step();
    double err = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) err = std::max(err, (s.particles.x[i] - x0[i]).norm());
    CHECK(err < 1e-12);
}

namespace {
// Runs a damped, frictional, bonded-and-contact system and returns its state by id.
std::vector<Vec3> run_mixed(int threads, bool reversed_storage, int steps, bool* direct = nullptr,
                            bool api_bonds = false, bool fused = false, bool readd = false)
{
    omp_set_num_threads(threads);
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 0.4, 0.5, 0.05);
    s.settings.rolling_law = "constant_directional_torque";
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<std::pair<Id, Vec3>> pts;
    for (int k = 0; k < 200; ++k) pts.push_back({static_cast<Id>(k + 1), Vec3(u(rng), u(rng), u(rng) + 1.2) * 5e-3});
    if (reversed_storage) std::reverse(pts.begin(), pts.end());
    for (auto& [id, x] : pts) s.particles.add(id, 0, x, 0.6e-3, 0.8e-3);
    s.bond_types.push_back(test::bond_type(1e11, 5e10, 2e5, 2e5));
    s.settings.form_bonds = !api_bonds;
    if (api_bonds) {  // the bonds create_bonds() would make, added through the API in reverse
        // order, every other one with the higher id first
        const ParticleStore& p = s.particles;
        for (std::size_t i = p.size(); i-- > 0;)
            for (std::size_t j = p.size(); j-- > 0;) {
                const double c = p.contact_radius[i] + p.contact_radius[j];
                if (!(p.id[i] < p.id[j] && (p.x[j] - p.x[i]).squaredNorm() < c * c)) continue;
                const bool turned = (i + j) % 2 == 1;
                const std::size_t a = turned ? j : i, b = turned ? i : j;
                s.bonds.add(a, b, 0, std::min(p.radius[i], p.radius[j]), p.x[a], p.x[b]);
            }
    }
    s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
    s.settings.time_step = 5e-8;
    s.initialise();
    if (readd) {  // the same bonds again, cleared and added in reverse order, every other one turned round
        const BondStore old = s.bonds;
        s.bonds.clear();
        for (std::size_t k = old.size(); k-- > 0;) {
            const bool turned = k % 2 == 1;
            const Index a = turned ? old.b[k] : old.a[k], b = turned ? old.a[k] : old.b[k];
            s.bonds.add(a, b, old.type[k], old.radius[k], s.particles.x[a], s.particles.x[b]);
        }
    }
    for (auto& v : s.particles.v) v = Vec3(0, 0, -1.5);
    if (fused) {  // advance() in unequal runs
        for (int done = 0, n = 1; done < steps; done += n, n = 3 * n + 1) s.advance(std::min(n, steps - done));
    } else {
        for (int k = 0; k < steps; ++k) s.step();
    }
    if (direct) *direct = s.direct_loads();
    omp_set_num_threads(omp_get_num_procs());
    return test::state_by_id(s, 200);
}
}  // namespace

TEST_CASE("Bonds added through the API are indexed like those of create_bonds()", "[sim]")
{
    // Both load paths: one thread (direct) and two threads on the reversed
    // storage (the gather, which needs the bond index).
    const auto made = run_mixed(1, false, 3000);
    bool direct = true;
    const auto api_1 = run_mixed(1, false, 3000, nullptr, true);
    const auto api_2 = run_mixed(2, true, 3000, &direct, true);
    CHECK_FALSE(direct);
    CHECK(made[0].x() > 0);  // bonds survive
    CHECK(made[0].y() > 0);  // and some broke
    CHECK(made == api_1);
    CHECK(made == api_2);
}

TEST_CASE("A bond store cleared and refilled with as many bonds is indexed again", "[sim]")
{
    // After initialise() the bonds are cleared and the same ones added in
    // another order: the count is unchanged, so only the store's edit count
    // tells the simulation to sort and index them again.
    const auto made = run_mixed(1, false, 3000);
    bool direct = true;
    const auto readd_1 = run_mixed(1, false, 3000, nullptr, false, false, true);
    const auto readd_2 = run_mixed(2, true, 3000, &direct, false, false, true);
    CHECK_FALSE(direct);
    CHECK(made[0].y() > 0);  // some bonds broke
    CHECK(made == readd_1);
    CHECK(made == readd_2);
}

TEST_CASE("Results are bit-identical for any storage order and thread count", "[sim]")
{
    const auto a = run_mixed(1, false, 3000);
    const auto b = run_mixed(1, true, 3000);
    bool direct = true;
    const auto c = run_mixed(2, false, 3000, &direct);
    CHECK_FALSE(direct);          // random storage: the two threads' parts share many particles, so the gather
    CHECK(a[0].y() > 0);          // bonds did break: the test exercises breakage
    CHECK(a[0].x() > 0);          // and some survive
    bool same_order = true, same_threads = true;
    for (std::size_t k = 0; k < a.size(); ++k) {
        same_order = same_order && a[k] == b[k];
        same_threads = same_threads && a[k] == c[k];
    }
    CHECK(same_order);
    CHECK(same_threads);
}

namespace {
// A bonded block of 5 x 5 x 40 particles (ids 1-1000) stored in lattice (id)
// order, over a floor, with rolling resistance; not initialised.
void bonded_lattice(Simulation& s)
{
    test::one_material(s, 2600, 1e8, 0.3, 0.4, 0.5, 0.05);
    s.settings.rolling_law = "constant_directional_torque";
    const double r = 0.5e-3;
    Id id = 1;
    for (int k = 0; k < 40; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i) s.particles.add(id++, 0, Vec3(i, j, k + 0.6) * (1.999 * r), r, 1.1 * r);
    s.bond_types.push_back(test::bond_type(1e11, 5e10, 2e4, 2e4));
    s.settings.form_bonds = true;
    s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
    s.settings.time_step = 5e-8;
}

// The lattice thrown at the floor; its state by id, and whether the loads
// went straight onto the particles.
std::vector<Vec3> run_lattice(int threads, bool& direct, std::size_t& waiting)
{
    omp_set_num_threads(threads);
    Simulation s;
    bonded_lattice(s);
    s.initialise();
    for (auto& v : s.particles.v) v = Vec3(0.3, 0.1, -5.0);
    for (int k = 0; k < 2000; ++k) s.step();
    direct = s.direct_loads();
    waiting = s.waiting_loads();
    omp_set_num_threads(omp_get_num_procs());
    return test::state_by_id(s, 1000);
}
}  // namespace

TEST_CASE("Loads added straight onto the particles by several threads give the one-thread bits", "[sim]")
{
    // Each thread takes a part of the pair and bond lists; a particle that an
    // earlier part also loads gets the later terms after that part, in order.
    bool d1 = false, d2 = false, d3 = false, d4 = false;
    std::size_t w1 = 0, w2 = 0, w3 = 0, w4 = 0;
    const auto a = run_lattice(1, d1, w1), b = run_lattice(2, d2, w2), c = run_lattice(3, d3, w3),
               d = run_lattice(4, d4, w4);
    CHECK(d1);
    CHECK(d2);
    CHECK(d3);
    CHECK(d4);
    CHECK(w1 == 0);  // one part: nothing waits
    CHECK(w2 > 0);   // the later parts' terms for shared particles wait
    CHECK(w4 > w2);
    CHECK(a[0].y() > 0);  // bonds broke
    CHECK(a[0].x() > 0);  // and some are left
    CHECK(a == b);
    CHECK(a == c);
    CHECK(a == d);
}

TEST_CASE("advance(n) gives the bits of n calls of step(), with the kicks fused", "[sim]")
{
    // The lattice hits a floor that moves up, with external loads on some
    // particles (so the walls and the loads do work); advance() in unequal
    // runs against step() after step().
    auto run = [](int threads, bool fused, bool tally, bool ext = true) {
        omp_set_num_threads(threads);
        Simulation s;
        bonded_lattice(s);
        s.planes[0].velocity = Vec3(0.0, 0.0, 0.2);
        // A side wall as a mesh that the block presses on (x = 4.49 mm, the
        // block's surface at 4.498 mm), and a few fixed particles.
        MeshWall side;
        side.name = "side";
        side.material = 1;
        const double xw = 4.49e-3;
        side.vertices0 = {Vec3(xw, -2e-3, 0), Vec3(xw, 4e-3, 0), Vec3(xw, 4e-3, 25e-3), Vec3(xw, -2e-3, 25e-3)};
        side.triangles = {{0, 1, 2}, {0, 2, 3}};
        side.centre0 = Vec3(xw, 1e-3, 12.5e-3);
        side.vertices = side.vertices0;
        s.meshes.push_back(side);
        for (std::size_t i = 0; i < s.particles.size(); i += 97) s.particles.fixed[i] = 1;
        s.settings.dissipation_tally = tally;
        s.settings.orientation = true;  // so that q is compared too
        s.initialise();
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            s.particles.v[i] = Vec3(0.3, 0.1, -5.0);
            if (ext && i % 7 == 0) {
                s.particles.f_ext[i] = Vec3(1e-4, -2e-4, 3e-4);
                s.particles.t_ext[i] = Vec3(2e-9, 1e-9, -3e-9);
            }
        }
        s.reset_wall_peaks();
        if (fused) {
            for (long n : {1L, 700L, 2L, 1297L}) s.advance(n);
        } else {
            for (int k = 0; k < 2000; ++k) s.step();
        }
        omp_set_num_threads(omp_get_num_procs());
        return s;
    };
    auto same = [](const Simulation& a, const Simulation& b) {
        const ParticleStore &p = a.particles, &q = b.particles;
        bool eq = a.step_index() == b.step_index() && a.intact_bonds() == b.intact_bonds();
        for (std::size_t i = 0; i < p.size(); ++i)
            eq = eq && p.x[i] == q.x[i] && p.v[i] == q.v[i] && p.omega[i] == q.omega[i]
                 && p.q[i].coeffs() == q.q[i].coeffs() && p.f[i] == q.f[i] && p.torque[i] == q.torque[i];
        const Energies ea = a.energies(), eb = b.energies();
        eq = eq && ea.work_in == eb.work_in && ea.dissipated == eb.dissipated;
        for (std::size_t w = 0; w < a.wall_loads().size(); ++w)
            eq = eq && a.wall_loads()[w].force == b.wall_loads()[w].force
                 && a.wall_loads()[w].torque == b.wall_loads()[w].torque
                 && a.wall_peaks()[w].force == b.wall_peaks()[w].force && a.wall_peaks()[w].time == b.wall_peaks()[w].time;
        return eq;
    };
    for (int threads : {1, 2}) {
        INFO(threads << " threads");
        const Simulation stepped = run(threads, false, false), fused = run(threads, true, false);
        CHECK(stepped.break_events().size() > 0);   // bonds broke
        CHECK(stepped.energies().work_in != 0.0);   // the floor and the loads did work
        CHECK(stepped.wall_peaks()[0].magnitude > 0.0);
        CHECK(stepped.wall_peaks()[0].time > 0.0);
        CHECK(stepped.wall_peaks()[1].magnitude > 0.0);  // the mesh was touched
        CHECK(same(stepped, fused));
        // With the tally, advance() kicks every step (the tally needs it).
        const Simulation tallied = run(threads, true, true);
        CHECK(same(stepped, tallied));
        CHECK(tallied.energies().dissipated_tally() > 0.0);
        // Without external loads, advance() does not read them (all +0.0).
        const Simulation bare = run(threads, false, false, false), bare_fused = run(threads, true, false, false);
        CHECK(same(bare, bare_fused));
        CHECK_FALSE(same(bare, stepped));  // the loads did change the result
    }
    // The gather path (two threads, reversed storage), with breaking bonds.
    bool direct = true;
    const auto gathered = run_mixed(2, true, 3000, &direct), gathered_fused = run_mixed(2, true, 3000, nullptr, false, true);
    CHECK_FALSE(direct);
    CHECK(gathered[0].y() > 0);  // bonds broke
    CHECK(gathered == gathered_fused);
}

TEST_CASE("A simulation without particles steps", "[sim]")
{
    for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        Simulation s;
        test::one_material(s, 2600, 1e8, 0.3, 0.4, 0.5, 0.05);
        s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
        s.settings.time_step = 1e-7;
        s.initialise();
        for (int k = 0; k < 3; ++k) s.step();
        CHECK(s.time() == Approx(3e-7));
        CHECK(s.contacts_in_touch() == 0);
    }
    omp_set_num_threads(omp_get_num_procs());
}

TEST_CASE("Pair constants from the class table are those computed per pair", "[sim][contact]")
{
    // Eight radii: the pair constants come from a table of the pairs of
    // classes. A ninth class (one fixed particle, apart from the others)
    // makes the table one entry per pair; the others must move to the same bits.
    auto run = [](bool ninth) {
        Simulation s;
        test::one_material(s, 2600, 1e8, 0.3, 0.4, 0.5, 0.05);
        std::mt19937_64 rng(9);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int k = 0; k < 80; ++k)  // a 4 x 4 x 5 grid, 1.4 mm apart, just above the floor
            s.particles.add(static_cast<Id>(k + 1), 0, Vec3(k % 4, (k / 4) % 4, k / 16 + 0.5) * 1.4e-3,
                            0.5e-3 * (1.0 + 0.05 * (k % 8)), 0.55e-3 * (1.0 + 0.05 * (k % 8)));
        if (ninth) {
            s.particles.add(1000, 0, Vec3(0.0, 0.0, 12e-3), 0.5e-3 * 1.025, 0.55e-3 * 1.025);
            s.particles.fixed.back() = 1;
        }
        s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
        s.settings.time_step = 5e-8;
        s.initialise();
        for (int k = 0; k < 80; ++k) s.particles.v[k] = Vec3(0.3 * u(rng), 0.3 * u(rng), -2.0);
        for (int k = 0; k < 8000; ++k) s.step();
        std::vector<Vec3> out;
        for (int k = 0; k < 80; ++k) out.push_back(s.particles.x[k] + s.particles.omega[k]);
        out.push_back(Vec3(static_cast<double>(s.contacts_in_touch()), 0, 0));
        return out;
    };
    const auto a = run(false), b = run(true);
    CHECK(a.back().x() > 10);  // the particles touch
    CHECK(a == b);
}

TEST_CASE("A run restarted from a checkpoint ends in the same state, to the bit", "[sim]")
{
    auto make = [] {
        Simulation s = gas(64, 0.5, 0.5, true, 9, true);
        s.bond_types[0].normal_strength = s.bond_types[0].shear_strength = 5e5;
        s.settings.dissipation_tally = true;
        s.settings.orientation = true;
        return s;
    };
    const auto file = std::filesystem::temp_directory_path() / "clamdem_test_checkpoint.bin";
    Simulation full = make();
    full.initialise();
    for (int k = 0; k < 4000; ++k) full.step();
    full.write_checkpoint(file);
    for (int k = 0; k < 4000; ++k) full.step();

    Simulation rest = make();
    rest.initialise();
    rest.read_checkpoint(file);
    CHECK(rest.step_index() == 4000);
    // The header alone gives the time and step (the coupling's test for an
    // initial state); a file that is not a checkpoint is named.
    const auto head = Simulation::read_checkpoint_header(file);
    CHECK(head.step == 4000);
    CHECK(head.time == rest.time());
    CHECK(head.time > 0);
    {
        const auto junk = std::filesystem::temp_directory_path() / "clamdem_test_not_a_checkpoint.bin";
        std::ofstream(junk) << "CLAMDEM";
        CHECK_THROWS_WITH(Simulation::read_checkpoint_header(junk), Catch::Contains("not a clamdem checkpoint"));
        std::filesystem::remove(junk);
    }

    for (int k = 0; k < 4000; ++k) rest.step();
    bool same = true;
    for (std::size_t i = 0; i < full.particles.size(); ++i)
        same = same && full.particles.x[i] == rest.particles.x[i] && full.particles.v[i] == rest.particles.v[i]
               && full.particles.omega[i] == rest.particles.omega[i]
               && full.particles.q[i].coeffs() == rest.particles.q[i].coeffs();
    CHECK(same);
    CHECK(full.particles.q[0].coeffs() != Quat::Identity().coeffs());  // the orientations did turn
    CHECK(full.break_events().size() == rest.break_events().size());
    CHECK(full.energies().dissipated == rest.energies().dissipated);
    // The dissipation tally continues to the bit as well (checkpoint trailing block).
    const Energies ef = full.energies(), er = rest.energies();
    CHECK(ef.dissipated_tally() > 0);
    CHECK(ef.dissipated_normal == er.dissipated_normal);
    CHECK(ef.dissipated_friction == er.dissipated_friction);
    CHECK(ef.fracture == er.fracture);
    CHECK(ef.dissipated_tally() == er.dissipated_tally());
    std::filesystem::remove(file);
}

TEST_CASE("A checkpoint belongs to its case: other particles are refused, other parameters named", "[sim]")
{
    auto make = [] {
        Simulation s = gas(27, 0.5, 0.5, true, 9, true);
        s.bond_types[0].normal_strength = s.bond_types[0].shear_strength = 5e5;
        return s;
    };
    const auto file = std::filesystem::temp_directory_path() / "clamdem_test_checkpoint_case.bin";
    Simulation full = make();
    full.initialise();
    for (int k = 0; k < 200; ++k) full.step();
    full.write_checkpoint(file);
    // What the restart prints on stderr.
    auto restart = [&](Simulation& s) {
        const test::CerrCapture err;
        s.initialise();
        s.read_checkpoint(file);
        return err.str();
    };
    {   // the same case: no word
        Simulation s = make();
        CHECK(restart(s).empty());
        CHECK(s.step_index() == 200);
    }
    {   // particle 14 a little larger: refused, naming it and both radii
        Simulation s = make();
        s.particles.radius[13] = 1.02e-3;
        CHECK_THROWS_WITH(restart(s), Catch::Contains("written for another case: particle 14 has radius 0.001 m in the "
                                                      "checkpoint and 0.00102 m in the case"));
    }
    {   // smaller: refused by the same check, before the state is read (not by a lost contact)
        Simulation s = make();
        s.particles.radius[13] = 0.9e-3;
        CHECK_THROWS_WITH(restart(s), Catch::Contains("particle 14 has radius 0.001 m in the checkpoint and 0.0009 m"));
        CHECK(s.step_index() == 0);  // nothing of the checkpoint's state was taken
    }
    {   // a bond type in front of the stored one: the stored bonds would change type
        Simulation s = make();
        BondType t = s.bond_types[0];
        t.name = "m-wall";
        t.material_b = 1;
        s.bond_types.insert(s.bond_types.begin(), t);
        CHECK_THROWS_WITH(restart(s), Catch::Contains("bond type 1 is m-m in the checkpoint and m-wall in the case"));
    }
    {   // one after it: allowed, and named as new
        Simulation s = make();
        BondType t = s.bond_types[0];
        t.name = "wall-m";  // the pair in the other order: the same pair
        t.material_a = 1;
        s.bond_types.push_back(t);
        CHECK_THAT(restart(s), Catch::Contains("bonds.wall-m.normal_stiffness = 1e+11 is new"));
    }
    {   // another density: the masses differ
        Simulation s = make();
        s.materials = MaterialTable{};
        test::one_material(s, 2700, 1e8, 0.3, 0.5, 0.5, 0.0);
        CHECK_THROWS_WITH(restart(s), Catch::Contains("particle 1 has mass"));
    }
    {   // a stronger bond: allowed, and named
        Simulation s = make();
        s.bond_types[0].normal_strength = 6e5;
        s.settings.gravity = Vec3(0, 0, -9.81);
        const std::string err = restart(s);
        CHECK_THAT(err, Catch::Contains("bonds.m-m.normal_strength = 500000 in the checkpoint, 600000 in the case; the "
                                        "run continues with the case's values"));
        CHECK_THAT(err, Catch::Contains("gravity[2] = 0 in the checkpoint, -9.81 in the case"));
        CHECK(s.step_index() == 200);
        // The same warnings into a stream of the caller's, and none on stderr.
        Simulation t = make();
        t.bond_types[0].normal_strength = 6e5;
        t.settings.gravity = Vec3(0, 0, -9.81);
        t.initialise();
        std::ostringstream mine;
        const test::CerrCapture cerr_text;
        t.read_checkpoint(file, mine);
        CHECK(mine.str() == err);
        CHECK(cerr_text.str().empty());
        CHECK(t.step_index() == 200);
    }
    std::filesystem::remove(file);
}

TEST_CASE("The wall peaks are kept in a checkpoint", "[sim]")
{
    // A sphere hits a plane and rebounds; the checkpoint comes after the
    // impact, so a restart that started the peaks again would report ~0.
    auto make = [] {
        Simulation s;
        test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.3, 0.0);
        s.particles.add(1, 0, Vec3(0, 0, 1.05e-3), 1e-3, 1.05e-3);
        s.particles.v.back() = Vec3(0, 0, -1.0);
        s.planes.push_back(PlaneWall{"floor", 0, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
        s.settings.gravity = Vec3::Zero();
        s.settings.time_step = 5e-8;
        return s;
    };
    const auto file = std::filesystem::temp_directory_path() / "clamdem_test_checkpoint_peaks.bin";
    Simulation full = make();
    full.initialise();
    for (int k = 0; k < 4000; ++k) full.step();
    REQUIRE(full.particles.v[0].z() > 0);  // rebounded: the impact lies before the checkpoint
    full.write_checkpoint(file);
    const WallPeak before = full.wall_peaks().at(0);
    for (int k = 0; k < 1000; ++k) full.step();
    Simulation rest = make();
    rest.initialise();
    rest.read_checkpoint(file);
    for (int k = 0; k < 1000; ++k) rest.step();
    const WallPeak& pf = full.wall_peaks().at(0);
    const WallPeak& pr = rest.wall_peaks().at(0);
    CHECK(before.magnitude > 0.1);  // N: a real impact (Hertz: about 0.46 N here)
    CHECK(before.time < 4000 * 5e-8);
    CHECK(pf.magnitude == before.magnitude);
    CHECK(pr.magnitude == pf.magnitude);
    CHECK(pr.time == pf.time);
    CHECK(pr.force == pf.force);
    std::filesystem::remove(file);
}

TEST_CASE("Orientation: a free spinning sphere turns by |w| t about w; off, q is left and nothing else changes",
          "[sim]")
{
    // No loads on a free sphere: w stays, and q(t) = (cos(|w| t/2),
    // sin(|w| t/2) w/|w|) q(0) exactly; the integrator composes the exact
    // increments, so only rounding (and the renormalisation) separates them.
    // |w| dt/2 = 0.0195 > 1e-2 takes the libm branch on one sphere and
    // 2.5e-5 the series on the other.
    auto run = [](bool orientation) {
        Simulation s;
        test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.3, 0.0);
        s.particles.add(1, 0, Vec3(0, 0, 0), 1e-3, 1.05e-3);
        s.particles.add(2, 0, Vec3(1e-2, 0, 0), 1e-3, 1.05e-3);
        s.particles.omega[0] = Vec3(1800.0, -2400.0, 7200.0);  // |w| = 7800 rad/s
        s.particles.omega[1] = Vec3(0.0, 6.0, 8.0);            // |w| = 10 rad/s
        s.particles.v[1] = Vec3(0.1, 0.2, -0.3);
        s.settings.gravity = Vec3(0.0, 0.0, -9.81);
        s.settings.time_step = 5e-6;  // |w| dt/2 = 0.0195 and 2.5e-5
        s.settings.orientation = orientation;
        s.initialise();
        s.advance(5000);
        return s;
    };
    const Simulation on = run(true), off = run(false);
    const double t = on.time();
    for (int i = 0; i < 2; ++i) {
        const Vec3 w = on.particles.omega[i];
        const Quat exact(Eigen::AngleAxisd(w.norm() * t, w.normalized()));
        // The same rotation (q and -q are one rotation).
        const Eigen::Vector4d c = on.particles.q[i].coeffs();
        CHECK(std::min((c - exact.coeffs()).norm(), (c + exact.coeffs()).norm()) < 1e-11);
        CHECK(std::fabs(on.particles.q[i].norm() - 1.0) < 1e-14);
        CHECK(off.particles.q[i].coeffs() == Quat::Identity().coeffs());
        CHECK(on.particles.x[i] == off.particles.x[i]);
        CHECK(on.particles.v[i] == off.particles.v[i]);
        CHECK(on.particles.omega[i] == off.particles.omega[i]);
    }
    CHECK(on.particles.omega[0].norm() * t > 50.0);  // many turns
}

TEST_CASE("Phase timers: every phase that runs is timed, within the loop's time, and the bits do not change",
          "[sim]")
{
    auto run = [](bool timers, double& loop_s) {
        Simulation s = gas(64, 0.5, 0.5, true, 9, true);
        s.bond_types[0].normal_strength = s.bond_types[0].shear_strength = 5e4;  // some break
        s.settings.dissipation_tally = true;
        s.settings.phase_timers = timers;
        s.initialise();
        CHECK(s.phase_times().total() == 0.0);  // initialise() is not counted
        const auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < 2000; ++k) s.step();
        loop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return s;
    };
    double loop_on = 0, loop_off = 0;
    const Simulation on = run(true, loop_on), off = run(false, loop_off);
    const PhaseTimes& t = on.phase_times();
    CHECK(t.first_pass > 0.0);
    CHECK(t.rebuild >= 0.0);
    CHECK(t.pairs > 0.0);
    CHECK(t.bonds > 0.0);
    CHECK(t.walls > 0.0);
    CHECK(t.tally > 0.0);
    // Laps of one clock: they cannot add up to more than the loop, and only
    // call overheads lie between them.
    CHECK(t.total() <= loop_on);
    CHECK(t.total() > 0.5 * loop_on);
    CHECK(off.phase_times().total() == 0.0);
    CHECK(on.break_events().size() > 0);
    bool same = on.break_events().size() == off.break_events().size();
    for (std::size_t i = 0; i < on.particles.size(); ++i)
        same = same && on.particles.x[i] == off.particles.x[i] && on.particles.v[i] == off.particles.v[i];
    CHECK(same);
}

TEST_CASE("Input guards: time step, radius, NaN, missing interaction", "[sim]")
{
    SECTION("a time step above the bond limit is refused, naming the bond type")
    {
        Simulation s = gas(8, 1.0, 0.0, false, 1, true);
        s.settings.time_step = 5e-6;  // below the Rayleigh limit, above the bond limit
        CHECK_THROWS_WITH(s.initialise(), Catch::Contains("bond limit") && Catch::Contains("bond type 'm-m'")
                                              && Catch::Contains("time.allow_unsafe"));
    }
    SECTION("an allowed unsafe time step warns once, and prepare() alone does not check it")
    {
        auto make = [] {
            Simulation s = gas(8, 1.0, 0.0, false, 1, true);
            s.settings.time_step = 5e-6;  // above the bond limit
            s.settings.allow_unsafe_time_step = true;
            return s;
        };
        auto warnings = [](const std::string& w) {
            std::size_t count = 0;
            for (std::size_t at = w.find("warning: time.step"); at != std::string::npos;
                 at = w.find("warning: time.step", at + 1))
                ++count;
            return count;
        };
        std::ostringstream err_prepare, err_init;
        std::streambuf* old = std::cerr.rdbuf(err_prepare.rdbuf());
        Simulation a = make();
        a.prepare();  // forms the bonds, no guard
        std::cerr.rdbuf(err_init.rdbuf());
        Simulation b = make();
        b.initialise();  // forms the bonds, then the guard once
        std::cerr.rdbuf(old);
        CHECK(a.bonds.size() > 0);
        CHECK(a.bonds.size() == b.bonds.size());
        CHECK(a.time_step_report().allowed == b.time_step_report().allowed);
        CHECK(a.time_step_report().allowed < 5e-6);
        CHECK(warnings(err_prepare.str()) == 0);
        CHECK(warnings(err_init.str()) == 1);
    }
    SECTION("a time step above the Rayleigh step is refused, naming the material")
    {
        Simulation s = gas(8, 1.0, 0.0, false);
        s.settings.time_step = 1e-5;
        CHECK_THROWS_WITH(s.initialise(), Catch::Contains("Rayleigh") && Catch::Contains("material 'm'"));
        s.settings.allow_unsafe_time_step = true;
        CHECK_NOTHROW(s.initialise());
    }
    SECTION("a negative radius is refused")
    {
        Simulation s = gas(8, 1.0, 0.0, false);
        s.particles.radius[3] = -1e-3;
        CHECK_THROWS_WITH(s.initialise(), Catch::Contains("particle 4") && Catch::Contains("radius"));
    }
    SECTION("NaN in the state stops the run")
    {
        Simulation s = gas(8, 1.0, 0.0, false);
        s.initialise();
        s.particles.v[2].x() = std::nan("");
        s.step();
        CHECK_THROWS_WITH(s.check_finite(), Catch::Contains("non-finite") && Catch::Contains("particle 3"));
    }
    SECTION("a material pair without an interaction is refused")
    {
        Simulation s;
        s.materials.add(Material{"a", 1000, 1e8, 0.3});
        s.materials.add(Material{"b", 1000, 1e8, 0.3});
        s.materials.set_interaction(0, 0, Interaction{0.5, 0.5, 0});
        s.particles.add(1, 0, Vec3::Zero(), 1e-3, 1e-3);
        s.particles.add(2, 1, Vec3(1, 0, 0), 1e-3, 1e-3);
        s.settings.time_step = 1e-7;
        CHECK_THROWS_WITH(s.initialise(), Catch::Contains("[a, b]"));
    }
}

TEST_CASE("The steps to an end time: a summed clock's round-off adds no step", "[sim]")
{
    // The clock after 8000 steps of 5e-8 s (as Simulation sums it) lies
    // below 8000 x 5e-8 = 4e-4 s; to 4.5e-4 s there are 1000 steps, as in
    // the uninterrupted run of 9000 (a restart from the 8000th ran 1001).
    double t = 0;
    for (int k = 0; k < 8000; ++k) t += 5e-8;
    REQUIRE(t != 4e-4);
    CHECK(steps_until(4.5e-4, t, 5e-8) == 1000);
    CHECK(steps_until(4.5e-4, 0.0, 5e-8) == 9000);
    // Not a whole number of steps: the last one reaches past the end.
    CHECK(steps_until(4.5e-4 + 1e-9, t, 5e-8) == 1001);
    CHECK(steps_until(1e-7, 0.0, 3e-8) == 4);
    // Nothing left.
    CHECK(steps_until(4e-4, 4e-4, 5e-8) == 0);
    CHECK(steps_until(3e-4, 4e-4, 5e-8) == 0);
}
