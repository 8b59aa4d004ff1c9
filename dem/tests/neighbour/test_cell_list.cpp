// Linked cells + Verlet skin against brute force.
#include "dem/neighbour/cell_list.hpp"

#include <catch2/catch.hpp>
#include <random>

using namespace dem;

TEST_CASE("Cell-list pairs equal brute force, in global-id order", "[neighbour]")
{
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 4; ++trial) {
        const int n = 400 + 300 * trial;
        std::vector<Vec3> x(n);
        std::vector<double> s(n);
        std::vector<Id> id(n);
        for (int i = 0; i < n; ++i) {
            x[i] = Vec3(u(rng), u(rng), 0.3 * u(rng)) * 0.02;
            s[i] = (0.3 + 0.7 * u(rng)) * 1e-3;  // polydisperse
            id[i] = static_cast<Id>(n - i) * 7 + 3;  // ids not in storage order
        }
        const double skin = 1e-4 * trial;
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
