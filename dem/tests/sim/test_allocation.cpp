// No allocation in the time loop: the global operator new of this test
// binary counts its calls while a window is open, and a run with every part
// of the step (pairs in touch, bonds, a plane and a mesh wall, rolling
// resistance, neighbour-list rebuilds) must make none once its buffers have
// grown.
#include "../count_allocations.hpp"
#include "../support.hpp"

#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <utility>
#include <vector>

using count_allocations::allocations;
using count_allocations::counting;

namespace {
using namespace dem;

// A bonded 6 x 6 x 8 block (overlapping neighbours, as in the benchmark)
// gliding at 2 m/s along x without gravity, over a floor plane and along a
// mesh side wall that its layers touch (0.1 um); the walls are frictionless,
// so the steps see a steady state: list rebuilds every ~125 steps and the
// same contacts.
void gliding_block(Simulation& s, bool tally, bool shuffled)
{
    test::one_material(s, 2600, 1.5e9, 0.28, 0.5, 0.4, 0.05);
    s.materials.set_interaction(0, 1, Interaction{0.5, 0.0, 0.0});  // walls: no friction
    s.settings.rolling_law = "constant_directional_torque";
    s.settings.gravity = Vec3::Zero();
    s.settings.dissipation_tally = tally;
    const double r = 0.5e-3, a = 0.9999 * 2 * r;
    std::vector<std::pair<Id, Vec3>> pts;
    Id id = 1;
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 6; ++j)
            for (int i = 0; i < 6; ++i) pts.push_back({id++, Vec3(i * a, j * a, r + k * a)});
    // Shuffled: the ids dealt out at random over the lattice, so that the
    // pairs and bonds (in id order) of two threads' parts share many
    // particles and the loads take the gather path.
    if (shuffled) {
        std::vector<Id> ids;
        for (const auto& pt : pts) ids.push_back(pt.first);
        std::shuffle(ids.begin(), ids.end(), std::mt19937_64(7));
        for (std::size_t q = 0; q < pts.size(); ++q) pts[q].first = ids[q];
    }
    for (const auto& [pid, x] : pts) s.particles.add(pid, 0, x, r, 1.01 * r);
    s.bond_types.push_back(test::bond_type(1.9e12, 1.9e12, 1e30, 1e30));
    s.settings.form_bonds = true;
    s.planes.push_back(PlaneWall{"floor", 1, Vec3(0, 0, 1e-7), Vec3(0, 0, 1), Vec3::Zero()});
    MeshWall side;  // the plane y = -r, overlapping the side layer by 0.1 um, long in x
    side.name = "side";
    side.material = 1;
    const double y = -r + 1e-7;
    side.vertices0 = {Vec3(-0.05, y, -0.01), Vec3(0.05, y, -0.01), Vec3(0.05, y, 0.02), Vec3(-0.05, y, 0.02)};
    side.triangles = {{0, 2, 1}, {0, 3, 2}};
    side.centre0 = Vec3(0, y, 0.005);
    side.vertices = side.vertices0;
    s.meshes.push_back(side);
    s.settings.time_step = 1e-7;
    s.initialise();
    for (auto& v : s.particles.v) v = Vec3(2.0, 0.0, 0.0);
}
}  // namespace

TEST_CASE("The time loop allocates nothing once its buffers have grown", "[sim]")
{
    struct Variant {
        int threads;
        bool tally, shuffled;
    };
    for (const Variant& var : {Variant{1, false, false}, Variant{1, true, false}, Variant{2, false, false},
                               Variant{2, true, false}, Variant{2, false, true}}) {
        omp_set_num_threads(var.threads);
        Simulation s;
        gliding_block(s, var.tally, var.shuffled);
        s.advance(3000);  // the buffers grow to the run's needs
        const std::size_t builds0 = s.list_builds();
        allocations = 0;
        counting = true;
        s.advance(1500);
        for (int k = 0; k < 500; ++k) s.step();
        counting = false;
        INFO("threads " << var.threads << ", tally " << var.tally << ", shuffled " << var.shuffled);
        if (var.shuffled) CHECK_FALSE(s.direct_loads());  // the gather path
        CHECK(s.list_builds() >= builds0 + 4);             // the window saw rebuilds
        CHECK(s.contacts_in_touch() > 500);                // and pairs in touch
        CHECK(s.intact_bonds() == s.bonds.size());
        CHECK(allocations.load() == 0);
    }
    omp_set_num_threads(omp_get_num_procs());
}

TEST_CASE("The allocation counter of this test binary counts", "[sim]")
{
    // The check above is only as good as the counter: a vector that grows
    // inside the window must be counted.
    std::vector<double> v;
    allocations = 0;
    counting = true;
    v.resize(1000);
    counting = false;
    CHECK(allocations.load() >= 1);
}
