// The vector pass of the first half-step (src/sim/drift_block.cpp) against
// the Eigen expressions of velocity Verlet's first half: every position,
// velocity, spin and orientation to the bit, for free and fixed particles,
// particles without spin, and turns large enough for the libm fix-up; and
// the displacement check.
#include "../../src/sim/drift_block.hpp"
#include "dem/core/types.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace dem;

namespace {

struct State {
    std::vector<Vec3> x, v, w, f, t, fe, te, x0;
    std::vector<Quat> q;
    std::vector<double> im, ii;
    std::vector<std::uint8_t> fixed;
};

State random_state(int n)
{
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    auto vec = [&](double s) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * s; };
    State s;
    for (int i = 0; i < n; ++i) {
        s.x.push_back(vec(1e-2));
        s.x0.push_back(s.x.back() + vec(1e-6));
        s.v.push_back(vec(3.0));
        // Spins: none, ordinary, and large turns (|w| dt/2 >= 1e-2: libm).
        s.w.push_back(i % 7 == 0 ? Vec3(Vec3::Zero()) : vec(i % 11 == 0 ? 4e5 : 2e3));
        s.f.push_back(vec(1e-2));
        s.t.push_back(vec(1e-7));
        s.fe.push_back(i % 3 == 0 ? Vec3(Vec3::Zero()) : vec(1e-3));
        s.te.push_back(i % 3 == 0 ? Vec3(Vec3::Zero()) : vec(1e-8));
        s.q.push_back(Quat(u(rng), u(rng), u(rng), u(rng)).normalized());
        s.im.push_back(1.0 / (1e-6 * (1.0 + pos(rng))));
        s.ii.push_back(1.0 / (1e-13 * (1.0 + pos(rng))));
        s.fixed.push_back(i % 13 == 0 ? 1 : 0);
    }
    return s;
}

// The loop Simulation::step had (Eigen), for particles [0, n).
double reference(State& s, double dt, double lim2, int& far)
{
    const double h = 0.5 * dt;
    double ext = 0.0;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (s.fixed[i]) {
            s.x[i] += dt * s.v[i];
        } else {
            s.v[i] += (h * s.im[i]) * s.f[i];
            s.w[i] += (h * s.ii[i]) * s.t[i];
            ext += (s.fe[i].dot(s.v[i]) + s.te[i].dot(s.w[i])) * h;
            s.x[i] += dt * s.v[i];
            const double x2 = s.w[i].squaredNorm() * (h * h);
            if (x2 > 0.0) {
                double c, sc;
                if (x2 < 1e-4) {
                    c = 1.0 - x2 * (1.0 / 2) * (1.0 - x2 * (1.0 / 12) * (1.0 - x2 * (1.0 / 30) * (1.0 - x2 * (1.0 / 56))));
                    sc = 1.0 - x2 * (1.0 / 6) * (1.0 - x2 * (1.0 / 20) * (1.0 - x2 * (1.0 / 42) * (1.0 - x2 * (1.0 / 72))));
                } else {
                    const double xx = std::sqrt(x2);
                    c = std::cos(xx);
                    sc = std::sin(xx) / xx;
                }
                const Vec3 uu = (sc * h) * s.w[i];
                const Quat dq(c, uu.x(), uu.y(), uu.z());
                Quat q = dq * s.q[i];
                q.coeffs() *= 1.5 - 0.5 * q.coeffs().squaredNorm();
                s.q[i] = q;
            }
        }
        if (!((s.x[i] - s.x0[i]).squaredNorm() <= lim2)) far = 1;
    }
    return ext;
}

double kernel(State& s, std::size_t i0, std::size_t i1, double dt, double lim2, int& far)
{
    drift_kernel::DriftArrays a;
    a.x = s.x[0].data();
    a.v = s.v[0].data();
    a.w = s.w[0].data();
    a.q = s.q[0].coeffs().data();
    a.f = s.f[0].data();
    a.t = s.t[0].data();
    a.f_ext = s.fe[0].data();
    a.t_ext = s.te[0].data();
    a.inv_mass = s.im.data();
    a.inv_inertia = s.ii.data();
    a.fixed = s.fixed.data();
    a.x0 = s.x0[0].data();
    return drift_kernel::first_half_step(a, i0, i1, dt, lim2, far);
}

}  // namespace

TEST_CASE("The drift kernel gives velocity Verlet's first half-step of the Eigen code to the bit", "[sim]")
{
    const double dt = 1e-7;
    const int n = 64 * 3 + 29;  // whole blocks and a part
    State ref = random_state(n), vec = random_state(n);
    int far_ref = 0, far_vec = 0;
    const double lim2 = 1e-12;  // some particles have moved farther than 1e-6 m, most not
    const double e_ref = reference(ref, dt, lim2, far_ref);
    // In two runs of particles, as two threads' blocks would be.
    const double e_vec = kernel(vec, 0, 100, dt, lim2, far_vec) + kernel(vec, 100, n, dt, lim2, far_vec);
    const State start = random_state(n);
    int diff = 0, turned = 0;
    for (int i = 0; i < n; ++i) {
        const bool same = ref.x[i] == vec.x[i] && ref.v[i] == vec.v[i] && ref.w[i] == vec.w[i]
                          && ref.q[i].coeffs() == vec.q[i].coeffs();
        diff += !same;
        turned += ref.q[i].coeffs() != start.q[i].coeffs();
    }
    CHECK(diff == 0);
    CHECK(turned > n / 2);  // the orientations did change
    CHECK(far_ref == 1);
    CHECK(far_vec == far_ref);
    // The work, in one call: the same sum in the same order.
    State one = random_state(n);
    int far_one = 0;
    CHECK(kernel(one, 0, n, dt, lim2, far_one) == e_ref);
    CHECK(e_vec == Approx(e_ref).epsilon(1e-12));  // in two runs: another grouping
    CHECK(e_ref != 0.0);
}

TEST_CASE("The drift kernel flags a particle that moved past the skin, or is not finite", "[sim]")
{
    State s = random_state(70);
    for (auto& x0 : s.x0) x0 = Vec3::Zero();
    s.x = s.x0;
    for (auto& v : s.v) v = Vec3(1.0, 0.0, 0.0);
    int far = 0;
    kernel(s, 0, 70, 1e-7, 1.01e-14, far);  // moved 1e-7 m, within 1.005e-7
    CHECK(far == 0);
    kernel(s, 0, 70, 1e-7, 1.01e-14, far);  // 2e-7 m
    CHECK(far == 1);
    State t = random_state(70);
    t.x0 = t.x;
    for (auto& v : t.v) v = Vec3::Zero();
    t.f[66] = Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    far = 0;
    kernel(t, 0, 70, 1e-7, 1.0, far);
    CHECK(far == 1);
}
