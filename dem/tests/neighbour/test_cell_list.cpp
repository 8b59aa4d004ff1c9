// Linked cells + Verlet skin against brute force.
#include "dem/neighbour/cell_list.hpp"

#include <catch2/catch.hpp>
#include <omp.h>
#include <random>

using namespace dem;

TEST_CASE("Cell-list pairs equal brute force, in global-id order", "[neighbour]")
{
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // Ids against storage order (a full sort) and along it (each particle's
    // run sorted), on one and two threads.
    for (int trial = 0; trial < 8; ++trial) {
        const bool in_order = trial >= 4;
        omp_set_num_threads(1 + trial % 2);
        const int n = 400 + 300 * (trial % 4);
        std::vector<Vec3> x(n);
        std::vector<double> s(n);
        std::vector<Id> id(n);
        for (int i = 0; i < n; ++i) {
            x[i] = Vec3(u(rng), u(rng), 0.3 * u(rng)) * 0.02;
            s[i] = (0.3 + 0.7 * u(rng)) * 1e-3;  // polydisperse
            id[i] = in_order ? static_cast<Id>(i) * 5 + 1 : static_cast<Id>(n - i) * 7 + 3;
        }
        const double skin = 1e-4 * (trial % 4);
        CellList cl;
        std::vector<Pair> fast;
        cl.find_pairs(x, s, id, skin, fast);
        const std::vector<Pair> ref = find_pairs_brute_force(x, s, id, skin);
        REQUIRE(fast.size() == ref.size());
        REQUIRE(!ref.empty());
        for (std::size_t k = 0; k < ref.size(); ++k) {
            CHECK(fast[k].i == ref[k].i);
            CHECK(fast[k].j == ref[k].j);
        }
    }
    omp_set_num_threads(omp_get_num_procs());
}

TEST_CASE("Verlet tracker asks for a rebuild past half the skin", "[neighbour]")
{
    std::vector<Vec3> x{Vec3(0, 0, 0), Vec3(1, 0, 0)};
    VerletTracker t;
    t.reset(x);
    x[1].x() += 0.49e-3;
    CHECK_FALSE(t.needs_rebuild(x, 1e-3));
    x[1].x() += 0.02e-3;
    CHECK(t.needs_rebuild(x, 1e-3));
}
