// A bonded pair keeps its Hertz-Mindlin contact (the parallel bond acts
// beside it, as in Potyondy & Cundall and EDEM's Bonding V2; the LAMMPS
// comparison of dem/bench keeps it too): a bond that carries no load must
// leave the contact as the same pair has it unbonded, history and all.
#include "../support.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using namespace dem;

namespace {

// A 3 x 3 x 3 cluster of spheres 0.5 um into each other (spacing 1.9995 r),
// with random velocities and spins, over a floor: contacts that slip, roll
// (constant directional torque) and part. `bonded`: every touching pair is
// bonded too, with a bond so soft that its loads are below the contacts'
// last bits (S = 1e-12 N/m^3: about 1e-24 N on a contact of order 1 N).
Simulation cluster(bool bonded)
{
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.4, 0.05);
    s.settings.rolling_law = "constant_directional_torque";
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = 1e-3;
    Id id = 1;
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) {
                s.particles.add(id++, 0, Vec3(i, j, k + 0.7) * (1.9995 * r), r, 1.1 * r);
                s.particles.v.back() = Vec3(u(rng), u(rng), u(rng) - 1.0) * 0.3;
                s.particles.omega.back() = Vec3(u(rng), u(rng), u(rng)) * 100.0;
            }
    s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
    if (bonded) {
        s.bond_types.push_back(test::bond_type(1e-12, 1e-12, 1e30, 1e30));
        s.settings.form_bonds = true;
    }
    s.settings.time_step = 5e-8;
    return s;
}

}  // namespace

TEST_CASE("A bonded pair's contact is the contact of the same pair unbonded", "[sim][bond]")
{
    // With bonds that carry no load the cluster must move as the unbonded
    // one: the same contacts, springs, slip, rolling torques and partings.
    Simulation a = cluster(true), b = cluster(false);
    a.initialise();
    b.initialise();
    REQUIRE(a.bonds.size() == 54);  // the 3 x 3 x 3 lattice's nearest pairs
    REQUIRE(a.contacts_in_touch() == 54);
    double max_dev = 0.0, max_w = 0.0, max_dw = 0.0;
    std::size_t least_touching = 54;
    for (int k = 0; k < 4000; ++k) {
        a.step();
        b.step();
        least_touching = std::min(least_touching, a.contacts_in_touch());
        for (std::size_t i = 0; i < a.particles.size(); ++i) {
            max_dev = std::max(max_dev, (a.particles.x[i] - b.particles.x[i]).norm());
            max_dw = std::max(max_dw, (a.particles.omega[i] - b.particles.omega[i]).norm());
            max_w = std::max(max_w, a.particles.omega[i].norm());
        }
    }
    CHECK(a.intact_bonds() == 54);  // the bonds held
    CHECK(least_touching < 54);     // contacts parted (their history is cleared then)
    CHECK(a.contacts_in_touch() == b.contacts_in_touch());
    CHECK(max_dev < 1e-12);          // m: the same motion to round-off (the cluster moves ~mm)
    CHECK(max_dw < 1e-9 * max_w);    // rad/s
    CHECK(a.energies().contact_elastic == Approx(b.energies().contact_elastic).epsilon(1e-9));
}
