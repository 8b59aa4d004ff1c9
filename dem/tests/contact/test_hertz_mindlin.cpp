// Hertz-Mindlin: force-overlap law, restitution, contact duration,
// sphere on a plane (sliding to rolling), rolling resistance.
#include "../support.hpp"
#include "dem/contact/hertz_mindlin.hpp"
#include "dem/contact/restitution.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

using namespace dem;

namespace {

struct Impact {
    double restitution, duration, max_overlap;
    std::vector<std::pair<double, double>> curve;  // (overlap, |F|) on loading
};

// Two equal spheres head-on at relative speed 2*v0, no gravity.
Impact head_on(double e, double v0, bool edem = false, double contact_factor = 1.0)
{
    Simulation s;
    test::one_material(s, 2600, 1.5e9, 0.28, e, 0.0, 0.0);
    const double r = 0.6e-3;
    test::head_on_pair(s, r, v0, contact_factor * r);
    s.settings.time_step = 1e-9;
    s.settings.edem_damping = edem;
    s.initialise();
    Impact out{0, 0, 0, {}};
    double t_start = -1, t_end = -1;
    for (int k = 0; k < 200000 && t_end < 0; ++k) {
        s.step();
        const double d = 2 * r - (s.particles.x[1] - s.particles.x[0]).norm();
        if (d > 0 && t_start < 0) t_start = s.time();
        if (d > out.max_overlap) {
            out.max_overlap = d;
            out.curve.emplace_back(d, s.particles.f[1].norm());
        }
        if (t_start >= 0 && d <= 0) t_end = s.time();
    }
    out.duration = t_end - t_start;
    out.restitution = (s.particles.v[1].x() - s.particles.v[0].x()) / (2 * v0);
    return out;
}

}  // namespace

TEST_CASE("Hertz normal force follows 4/3 E* sqrt(R*) delta^1.5", "[contact]")
{
    PairConstants pc;
    pc.E_star = 1.0e9;
    pc.G_star = 0.4e9;
    const double R = 0.5e-3;
    for (double delta : {1e-7, 1e-6, 5e-6}) {
        Vec3 xi = Vec3::Zero();
        const auto r = hertz_mindlin(pc, Vec3(1, 0, 0), delta, Vec3::Zero(), R, 1e-6, 1e-8, xi);
        CHECK(r.F_n == Approx(4.0 / 3.0 * 1e9 * std::sqrt(R) * std::pow(delta, 1.5)).epsilon(1e-12));
        CHECK(r.S_n == Approx(2.0 * 1e9 * std::sqrt(R * delta)).epsilon(1e-12));
    }
}

TEST_CASE("Undamped head-on impact matches Hertz theory (force curve, overlap, duration)", "[contact]")
{
    const double v0 = 0.5;
    // Also with the contact radius 1.1 r (the default of case files): the
    // force acts on the physical overlap, so nothing changes.
    for (double rc : {1.0, 1.1}) {
        INFO("contact radius " << rc << " r");
        const Impact im = head_on(1.0, v0, false, rc);
        const double E = 2 * 1.5e9 * 1.28, nu = 0.28;
        const double E_star = 1.0 / (2 * (1 - nu * nu) / E);
        const double R_star = 0.3e-3;
        const double m = 2600 * 4.0 / 3.0 * pi * std::pow(0.6e-3, 3);
        const double m_star = m / 2;
        const double v = 2 * v0;
        const double dmax = std::pow(15 * m_star * v * v / (16 * E_star * std::sqrt(R_star)), 0.4);
        CHECK(im.max_overlap == Approx(dmax).epsilon(0.002));
        CHECK(im.duration == Approx(2.9432 * dmax / v).epsilon(0.02));
        CHECK(im.restitution == Approx(1.0).epsilon(1e-4));
        for (const auto& [d, f] : im.curve)
            if (d > 0.1 * dmax) CHECK(f == Approx(4.0 / 3.0 * E_star * std::sqrt(R_star) * std::pow(d, 1.5)).epsilon(0.01));
    }
}

TEST_CASE("Restitution is reproduced within 2% (exact damping mapping)", "[contact]")
{
    for (double e : {0.1, 0.28, 0.5, 0.9}) {
        INFO("e = " << e);
        CHECK(head_on(e, 0.5).restitution == Approx(e).epsilon(0.02));
        CHECK(head_on(e, 2.0).restitution == Approx(e).epsilon(0.02));  // speed-independent
        CHECK(restitution_of_gamma(gamma_n_for_restitution(e)) == Approx(e).epsilon(1e-6));
    }
}

TEST_CASE("The exact damping mapping gives the bits of plain bisection", "[contact]")
{
    // gamma_n_for_restitution decides most bisection steps from solved
    // points (restitution.cpp); plain bisection on [0, hi], hi the first
    // power of two with r(hi) <= e, to a width of 1e-10 hi, must agree to
    // the last bit. The restitutions of the bench, Table 2 and the tests.
    auto plain = [](double e) {
        double lo = 0.0, hi = 1.0;
        while (restitution_of_gamma(hi) > e) hi *= 2.0;
        for (int it = 0; it < 60 && hi - lo > 1e-10 * hi; ++it) {
            const double mid = 0.5 * (lo + hi);
            (restitution_of_gamma(mid) > e ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    };
    for (double e : {0.01, 0.08, 0.1, 0.15, 0.22, 0.28, 0.308, 0.5, 0.9, 0.999}) {
        INFO("e = " << e);
        CHECK(gamma_n_for_restitution(e) == plain(e));
    }
}

TEST_CASE("EDEM's damping formula gives a restitution that differs from its input", "[contact]")
{
    // Documented in restitution.hpp: EDEM's form is not the exact inverse.
    // gamma_n = sqrt(5) |beta|, beta = ln e / sqrt(ln^2 e + pi^2): 0.48177
    // for e = 0.5, and an independent Verlet integration of EDEM's force
    // (session 20's review) gives the restitution 0.5503.
    const double b = std::log(0.5) / std::sqrt(std::log(0.5) * std::log(0.5) + pi * pi);
    CHECK(edem_gamma_n(0.5) == Approx(std::sqrt(5.0) * std::fabs(b)).epsilon(1e-12));
    CHECK(edem_gamma_n(0.5) == Approx(0.48177).margin(1e-5));
    CHECK(restitution_of_gamma(edem_gamma_n(0.5)) == Approx(0.5503).margin(5e-4));
    const double got = head_on(0.5, 0.5, true).restitution;
    CHECK(got == Approx(0.5503).margin(0.005));
    CHECK(std::fabs(got - 0.5) > 0.02);
}

TEST_CASE("Mindlin's tangential law: S_t = 8 G* sqrt(R* delta), G* from G and nu, EDEM's dashpot", "[contact]")
{
    // Two materials; the effective moduli by hand:
    //   1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2, E = 2 G (1 + nu),
    //   1/G* = (2 - nu1)/G1 + (2 - nu2)/G2,
    // gamma_t = 2 sqrt(5/6) |beta| (restitution.hpp, both damping modes).
    MaterialTable mt;
    const double G1 = 1.5e9, nu1 = 0.28, G2 = 7.8e10, nu2 = 0.3, e = 0.3;
    mt.add(Material{"a", 2600, G1, nu1});
    mt.add(Material{"b", 7800, G2, nu2});
    const Interaction in{e, 0.5, 0.0};
    mt.set_interaction(0, 0, in);
    mt.set_interaction(0, 1, in);
    mt.set_interaction(1, 1, in);
    mt.finalise(false);
    const PairConstants& pc = mt.pair(0, 1);
    const double E1 = 2 * G1 * (1 + nu1), E2 = 2 * G2 * (1 + nu2);
    CHECK(pc.E_star == Approx(1 / ((1 - nu1 * nu1) / E1 + (1 - nu2 * nu2) / E2)).epsilon(1e-12));
    CHECK(pc.G_star == Approx(1 / ((2 - nu1) / G1 + (2 - nu2) / G2)).epsilon(1e-12));
    const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + pi * pi);
    CHECK(pc.gamma_t == Approx(2 * std::sqrt(5.0 / 6.0) * std::fabs(beta)).epsilon(1e-12));
    // One step of tangential motion u for dt at overlap delta: xi = u dt,
    // F_t = -S_t xi - gamma_t sqrt(S_t m*) u, with S_t = 8 G* sqrt(R* delta).
    const double R = 0.6e-3, m = 2e-6, delta = 2e-6, dt = 1e-8;
    const Vec3 u(0, 0.01, 0);
    Vec3 xi = Vec3::Zero();
    const auto r = hertz_mindlin(pc, Vec3(1, 0, 0), delta, u, R, m, dt, xi);
    const double St = 8 * pc.G_star * std::sqrt(R * delta);
    CHECK(xi.y() == Approx(u.y() * dt).epsilon(1e-12));
    CHECK(r.F_t.y() == Approx(-St * u.y() * dt - pc.gamma_t * std::sqrt(St * m) * u.y()).epsilon(1e-12));
    CHECK(r.E_s == Approx(0.5 * St * (u.y() * dt) * (u.y() * dt)).epsilon(1e-12));
    CHECK(r.F_t.x() == 0.0);
}

TEST_CASE("A sliding sphere on a plane starts rolling at 5/7 v0", "[contact]")
{
    Simulation s;
    const double mu = 0.3, g = 9.81, r = 1e-3, v0 = 0.1;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, mu, 0.0);
    s.particles.add(1, 0, Vec3(0, 0, r), r, r);
    s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
    s.settings.time_step = 1e-6;
    s.initialise();
    // Settle on the floor first, then launch.
    for (int k = 0; k < 5000; ++k) s.step();
    s.particles.v[0] = Vec3(v0, 0, 0);
    s.particles.omega[0].setZero();
    const double t0 = s.time();
    double t_roll = -1;
    while (s.time() - t0 < 3 * 2 * v0 / (7 * mu * g)) {
        s.step();
        const double slip = s.particles.v[0].x() - s.particles.omega[0].y() * r;
        if (t_roll < 0 && slip < 1e-3 * v0) t_roll = s.time() - t0;
    }
    CHECK(s.particles.v[0].x() == Approx(5.0 / 7.0 * v0).epsilon(0.005));
    CHECK(t_roll == Approx(2 * v0 / (7 * mu * g)).epsilon(0.02));
}

TEST_CASE("Rolling resistance (constant directional torque; EPSD type C, mobilised) stops a rolling sphere at t = 7 v / (5 mu_r g)", "[contact]")
{
    const double mu_r = 0.2, g = 9.81, r = 1e-3, v0 = 0.05;
    for (const char* law : {"constant_directional_torque", "epsd_type_c"}) {
        INFO("law " << law);
        Simulation s;
        test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.5, mu_r);
        s.particles.add(1, 0, Vec3(0, 0, r), r, r);
        s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
        s.settings.time_step = 1e-6;
        s.settings.rolling_law = law;
        s.initialise();
        for (int k = 0; k < 5000; ++k) s.step();
        s.particles.v[0] = Vec3(v0, 0, 0);
        s.particles.omega[0] = Vec3(0, v0 / r, 0);
        const double t0 = s.time(), x0 = s.particles.x[0].x();
        double t_stop = -1;
        while (t_stop < 0 && s.time() - t0 < 0.1) {
            s.step();
            if (s.particles.v[0].x() < 1e-4 * v0) t_stop = s.time() - t0;
        }
        const double a = 5.0 / 7.0 * mu_r * g;
        CHECK(t_stop == Approx(v0 / a).epsilon(0.02));
        CHECK(s.particles.x[0].x() - x0 == Approx(v0 * v0 / (2 * a)).epsilon(0.02));
    }
}

TEST_CASE("EPSD type C, elastic: a resting sphere rocks as its rolling spring k_r = 2.25 S_n mu_r^2 R*^2 says", "[contact]")
{
    // Below the mobilised torque mu_r R* F_n the law is a rolling spring
    // (Ai et al. Eq. 19). Without its dashpot a sphere resting on a plane
    // and given a small roll rocks. Its centre x and turn theta are held by
    // the tangential spring S_t on the slip x + a theta (a = r - delta, the
    // lever arm) and by k_r on theta:
    //   m x'' = -S_t (x + a theta),  I theta'' = -S_t a (x + a theta) - k_r theta,
    // whose lower mode, m I w^4 - (S_t I + m (S_t a^2 + k_r)) w^2 + S_t k_r = 0,
    // tends to k_r / (I + m a^2) for a stiff S_t (2.8 % lower here).
    // S_n = 2 E* sqrt(r delta), S_t = 8 G* sqrt(r delta) at the static
    // overlap. With the dashpot (eta_r = 0.3) the rocking decays, by about
    // exp(-2 pi eta_r / sqrt(1 - eta_r^2)) a period (the dashpot is sized
    // for the stiff-S_t mode, so within 20 %).
    const double mu_r = 0.2, r = 1e-3;
    auto rock = [&](double eta, std::vector<double>& peaks) {
        Simulation s;
        test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.5, mu_r);
        s.particles.add(1, 0, Vec3(0, 0, r), r, r);
        s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
        s.settings.time_step = 2e-7;
        s.settings.rolling_law = "epsd_type_c";
        s.settings.rolling_coeffs = {{"damping_ratio", eta}};
        s.initialise();
        for (int k = 0; k < 40000; ++k) s.step();  // settled (normal bounce damped by e = 0.5)
        const double delta = r - s.particles.x[0].z(), a = r - delta;
        const double m = s.particles.mass[0], I = s.particles.inertia[0];
        const PairConstants& pc = s.materials.pair(0, 1);
        const double Sn = 2 * pc.E_star * std::sqrt(r * delta), St = 8 * pc.G_star * std::sqrt(r * delta);
        const double kr = 2.25 * Sn * mu_r * mu_r * r * r;
        const double B = St * I + m * (St * a * a + kr);
        const double w_n = std::sqrt((B - std::sqrt(B * B - 4 * m * I * St * kr)) / (2 * m * I));
        // A roll small enough to stay elastic: k_r theta_max = 0.2 M_m.
        const double w0 = 0.2 * mu_r * r * m * 9.81 / kr * w_n;
        s.particles.omega[0] = Vec3(0, w0, 0);
        s.particles.v[0] = Vec3(w0 * a, 0, 0);
        std::vector<double> up;  // times of upward zero crossings of the spin
        double prev = w0, peak = 0;
        while (up.size() < 4 && s.time() < 1.0) {
            s.step();
            const double w = s.particles.omega[0].y();
            peak = std::max(peak, std::fabs(w));
            if (prev < 0 && w >= 0) {
                up.push_back(s.time());
                peaks.push_back(peak);
                peak = 0;
            }
            prev = w;
        }
        REQUIRE(up.size() == 4);
        return std::make_pair((up[3] - up[1]) / 2, 2 * pi / w_n);
    };
    std::vector<double> p0, p3;
    const auto [T, T_theory] = rock(0.0, p0);
    CHECK(T == Approx(T_theory).epsilon(0.01));
    CHECK(p0[3] == Approx(p0[1]).epsilon(0.05));  // undamped: the amplitude holds
    rock(0.3, p3);
    const double decay = std::exp(-2 * pi * 0.3 / std::sqrt(1 - 0.09));
    CHECK(p3[2] / p3[1] == Approx(decay).epsilon(0.2));
    CHECK(p3[2] / p3[1] < 0.5 * p0[2] / p0[1]);  // the dashpot does damp it
}

TEST_CASE("Rolling-law registry knows every key and rejects unknown ones", "[contact]")
{
    for (const auto& k : rolling_law_keys()) CHECK_NOTHROW(make_rolling_law(k, {}, "test"));
    CHECK_THROWS_WITH(make_rolling_law("sticky", {}, "contact.rolling"),
                      Catch::Contains("unknown rolling law 'sticky'") && Catch::Contains("epsd_type_c"));
}

TEST_CASE("Rolling laws: the block form gives the bits of torque() lane by lane", "[contact]")
{
    // Lanes at rest (w = 0), with the torque limited by I_spin |w| / dt and
    // not, with and without history.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double dt = 1e-7;
    for (const auto& key : rolling_law_keys()) {
        const auto law = make_rolling_law(key, {}, "test");
        if (!law) continue;
        INFO("law " << key);
        RollingBlock b;
        std::vector<RollingInput> in(RollingBlock::kSize);
        std::vector<Vec3> hist_block(RollingBlock::kSize), hist_lane(RollingBlock::kSize);
        for (int q = 0; q < RollingBlock::kSize; ++q) {
            RollingInput& c = in[q];
            c.n = Vec3(u(rng), u(rng), u(rng)).normalized();
            const double spin = q % 4 == 0 ? 0.0 : std::pow(10.0, 3 * u(rng));  // rad/s
            c.w_rel = spin * Vec3(u(rng), u(rng), u(rng));
            c.F_n = 10 * (1.5 + u(rng));
            c.S_n = 1e6 * (1.5 + u(rng));
            c.R_star = 2.5e-4 * (1.5 + u(rng));
            c.I_roll = 1e-11 * (1.5 + u(rng));
            c.I_spin = 1e-12 * (1.5 + u(rng));
            c.mu_r = 0.3 * (1.0 + u(rng));
            c.dt = dt;
            hist_block[q] = hist_lane[q] = q % 3 ? Vec3(Vec3::Zero()) : Vec3(1e-6 * Vec3(u(rng), u(rng), u(rng)));
            for (int e = 0; e < 3; ++e) {
                b.n[e][q] = c.n[e];
                b.w_rel[e][q] = c.w_rel[e];
            }
            b.F_n[q] = c.F_n;
            b.S_n[q] = c.S_n;
            b.R_star[q] = c.R_star;
            b.I_roll[q] = c.I_roll;
            b.I_spin[q] = c.I_spin;
            b.mu_r[q] = c.mu_r;
            b.history[q] = &hist_block[q];
        }
        law->torque_block(b, RollingBlock::kSize, dt);
        int limited = 0;
        for (int q = 0; q < RollingBlock::kSize; ++q) {
            INFO("lane " << q);
            const Vec3 M = law->torque(in[q], hist_lane[q]);
            for (int e = 0; e < 3; ++e) CHECK(b.M[e][q] == M[e]);
            CHECK(hist_block[q] == hist_lane[q]);
            const double w = in[q].w_rel.norm();
            if (w > 0 && in[q].mu_r * in[q].F_n * in[q].R_star > in[q].I_spin * w / dt) ++limited;
        }
        CHECK(limited > 0);                         // the spin limit is exercised
        CHECK(limited < RollingBlock::kSize * 3 / 4);  // and the full torque too
    }
}
