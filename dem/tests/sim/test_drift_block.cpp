// The vector pass of the first half-step (src/sim/drift_block.cpp) against
// the Eigen expressions of velocity Verlet's first half: every position,
// velocity, spin and orientation to the bit, for free and fixed particles,
// particles without spin, and turns large enough for the libm fix-up; and
// the displacement check.
#include "../../src/sim/drift_block.hpp"
#include "dem/core/types.hpp"

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace dem;

namespace {

struct State {
    std::vector<Vec3> x, v, w, f, t, fe, te, x0;
    std::vector<Quat> q;
    std::vector<double> im, ii, m;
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
        s.m.push_back(1e-6 * (1.0 + pos(rng)));
        s.im.push_back(1.0 / s.m.back());
        s.ii.push_back(1.0 / (1e-13 * (1.0 + pos(rng))));
        s.fixed.push_back(i % 13 == 0 ? 1 : 0);
    }
    return s;
}

// The loops Simulation::step and compute_forces had (Eigen), for particles
// [0, n): with pre_kick, the second half-kick of compute_forces first (its
// work in kick_work); then the first half-step; then the loads started.
double reference(State& s, double dt, double lim2, int& far, bool pre_kick, double& kick_work, const Vec3& g)
{
    const double h = 0.5 * dt;
    double ext = 0.0;
    kick_work = 0.0;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (pre_kick && !s.fixed[i]) {
            s.v[i] += (h * s.im[i]) * s.f[i];
            s.w[i] += (h * s.ii[i]) * s.t[i];
            kick_work += (s.fe[i].dot(s.v[i]) + s.te[i].dot(s.w[i])) * h;
        }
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
        s.f[i] = s.m[i] * g + s.fe[i];
        s.t[i] = s.te[i];
    }
    return ext;
}

drift_kernel::DriftArrays arrays_of(State& s)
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
    a.mass = s.m.data();
    return a;
}

const Vec3 gravity(0.3, -0.2, -9.81);

double kernel(State& s, std::size_t i0, std::size_t i1, double dt, double lim2, int& far, bool pre_kick,
              double& kick_work)
{
    drift_kernel::DriftArrays a = arrays_of(s);
    a.pre_kick = pre_kick;
    for (int e = 0; e < 3; ++e) a.g[e] = gravity[e];
    return drift_kernel::first_half_step(a, i0, i1, dt, lim2, far, kick_work);
}

double kernel(State& s, std::size_t i0, std::size_t i1, double dt, double lim2, int& far)
{
    double kw = 0.0;
    return kernel(s, i0, i1, dt, lim2, far, false, kw);
}

bool same_state(const State& a, const State& b, int i)
{
    return a.x[i] == b.x[i] && a.v[i] == b.v[i] && a.w[i] == b.w[i] && a.q[i].coeffs() == b.q[i].coeffs()
           && a.f[i] == b.f[i] && a.t[i] == b.t[i];
}

}  // namespace

TEST_CASE("The drift kernel gives velocity Verlet's first half-step of the Eigen code to the bit, and starts "
          "the loads",
          "[sim]")
{
    const double dt = 1e-7;
    const int n = 64 * 3 + 29;  // whole blocks and a part
    State ref = random_state(n), vec = random_state(n);
    int far_ref = 0, far_vec = 0;
    const double lim2 = 1e-12;  // some particles have moved farther than 1e-6 m, most not
    double kw_ref = 0.0;
    const double e_ref = reference(ref, dt, lim2, far_ref, false, kw_ref, gravity);
    // In two runs of particles, as two threads' blocks would be.
    const double e_vec = kernel(vec, 0, 100, dt, lim2, far_vec) + kernel(vec, 100, n, dt, lim2, far_vec);
    const State start = random_state(n);
    int diff = 0, turned = 0;
    for (int i = 0; i < n; ++i) {
        diff += !same_state(ref, vec, i);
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

TEST_CASE("The drift kernel's pre-kick and the second-kick kernel give the Eigen second half-kick to the bit",
          "[sim]")
{
    const double dt = 1e-7, h = 0.5 * dt;
    const int n = 64 * 2 + 37;
    const double lim2 = 1e-12;
    SECTION("pre-kick, then the first half-step, in one pass")
    {
        State ref = random_state(n), vec = random_state(n);
        int far_ref = 0, far_vec = 0;
        double kw_ref = 0.0, kw_vec = 0.0;
        const double e_ref = reference(ref, dt, lim2, far_ref, true, kw_ref, gravity);
        const double e_vec = kernel(vec, 0, n, dt, lim2, far_vec, true, kw_vec);
        int diff = 0;
        for (int i = 0; i < n; ++i) diff += !same_state(ref, vec, i);
        CHECK(diff == 0);
        CHECK(e_vec == e_ref);
        CHECK(kw_vec == kw_ref);
        CHECK(kw_ref != 0.0);
        // Without the pre-kick the velocities differ (the kick did something).
        State plain = random_state(n);
        int far_plain = 0;
        kernel(plain, 0, n, dt, lim2, far_plain);
        int moved = 0;
        for (int i = 0; i < n; ++i) moved += !(plain.v[i] == vec.v[i]);
        CHECK(moved > n / 2);
    }
    SECTION("the second kick of marked particles")
    {
        State ref = random_state(n), vec = random_state(n);
        std::vector<std::uint8_t> mark(n);
        std::vector<double> work(n, -1.0), work_ref(n, -1.0);
        for (int i = 0; i < n; ++i) mark[i] = i % 5 != 2;
        for (int i = 0; i < n; ++i) {
            if (!mark[i] || ref.fixed[i]) continue;
            ref.v[i] += (h * ref.im[i]) * ref.f[i];
            ref.w[i] += (h * ref.ii[i]) * ref.t[i];
            work_ref[i] = (ref.fe[i].dot(ref.v[i]) + ref.te[i].dot(ref.w[i])) * h;
        }
        const drift_kernel::DriftArrays a = arrays_of(vec);
        drift_kernel::second_half_kick(a, 0, n, mark.data(), h, work.data());
        int diff = 0, kicked = 0;
        for (int i = 0; i < n; ++i) {
            diff += !same_state(ref, vec, i) || !(work[i] == work_ref[i]);
            kicked += work[i] != -1.0;
        }
        CHECK(diff == 0);
        const int fixed = static_cast<int>(std::count(vec.fixed.begin(), vec.fixed.end(), 1));
        CHECK(kicked > n / 2);
        CHECK(kicked <= n - fixed);
    }
}

TEST_CASE("The plane test of the kick pass finds each particle that touches a plane or has a history on it",
          "[sim]")
{
    // Particles of radius 1 mm at heights around the plane z = 0.1 m (point
    // (0.2, 0.3, 0.1), normal +z), one plane of two (stride 2).
    const int n = 100;
    std::vector<Vec3> x(n);
    std::vector<double> r(n, 1e-3);
    std::vector<std::uint8_t> hist(2 * n, 0), mark(n, 1);
    for (int i = 0; i < n; ++i) x[i] = Vec3(0.01 * i, -0.02 * i, 0.1 + 1e-3 + 4e-5 * (i - 50));
    hist[2 * 77 + 1] = 1;  // particle 77 has a history on this plane
    hist[2 * 78] = 1;      // and 78 on the other
    const Vec3 point(0.2, 0.3, 0.1), normal(0.0, 0.0, 1.0);
    drift_kernel::mark_off_plane(x[0].data(), r.data(), 0, n, point.data(), normal.data(), hist.data() + 1, 2,
                                 mark.data());
    for (int i = 0; i < n; ++i) {
        const bool touch = r[i] - (x[i] - point).dot(normal) > 0.0;
        INFO("particle " << i);
        CHECK(static_cast<bool>(mark[i]) == (!touch && i != 77));
    }
    CHECK(mark[49] == 0);  // 2e-6 m into the plane (touch)
    CHECK(mark[51] == 1);
    CHECK(mark[78] == 1);
}
