// The gather of the parallel-bond kernel (src/bond/bond_block.cpp): two
// lanes at a time with 128-bit loads and stores, against the lane-by-lane
// copy it replaces, to the bit, for blocks of odd and even length and for
// bonds to the last particle of the arrays (whose z is the arrays' last
// double: a wider load there would read past the end).
#include "../../src/bond/bond_block.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

using namespace dem::bond_kernel;

TEST_CASE("Bond block: the paired gather gives the lane-by-lane copy to the bit", "[bond][kernel]")
{
    constexpr int n = 40;  // particles
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // Each array exactly 3 n doubles, so that a read past particle n - 1
    // would leave the allocation (and fail under a memory checker).
    std::vector<double> x(3 * n), v(3 * n), w(3 * n);
    for (int i = 0; i < 3 * n; ++i) {
        x[i] = 1e-3 * u(rng) + 0.01 * (i / 3);  // far apart: d has its own round-off
        v[i] = u(rng);
        w[i] = 1e3 * u(rng);
    }
    std::uniform_int_distribution<std::uint32_t> pick(0, n - 1);
    for (int m : {1, 2, 3, 17, 63, kBlock}) {
        std::vector<std::uint32_t> a(m), b(m);
        for (int j = 0; j < m; ++j) {
            a[j] = pick(rng);
            b[j] = pick(rng);
        }
        a[m - 1] = n - 1;  // the last particle, as a and as b
        b[0] = n - 1;
        BondBlock s;
        std::memset(&s, 0, sizeof s);
        gather_kinematics(s, m, a.data(), b.data(), x.data(), v.data(), w.data());
        for (int j = 0; j < m; ++j) {
            INFO("m = " << m << ", lane " << j);
            for (int c = 0; c < 3; ++c) {
                const double d = x[3 * b[j] + c] - x[3 * a[j] + c];
                CHECK(std::memcmp(&s.d[c][j], &d, sizeof d) == 0);
                CHECK(s.va[c][j] == v[3 * a[j] + c]);
                CHECK(s.vb[c][j] == v[3 * b[j] + c]);
                CHECK(s.wa[c][j] == w[3 * a[j] + c]);
                CHECK(s.wb[c][j] == w[3 * b[j] + c]);
            }
        }
        // Nothing beyond lane m is written.
        for (int j = m; j < kBlock; ++j)
            for (int c = 0; c < 3; ++c)
                CHECK((s.d[c][j] == 0.0 && s.va[c][j] == 0.0 && s.vb[c][j] == 0.0 && s.wa[c][j] == 0.0
                       && s.wb[c][j] == 0.0));
    }
}
