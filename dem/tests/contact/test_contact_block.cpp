// The vector pass of the pair-contact kernel (src/contact/contact_block.cpp)
// against the scalar law hertz_mindlin() and the pair loop's formulas: every
// output, to the bit, for pairs that stick, slide, separate (F_n clamped to
// 0), carry no spring, or a spring along the normal.
#include "../../src/contact/contact_block.hpp"
#include "dem/contact/hertz_mindlin.hpp"

#include "../support.hpp"

#include <catch2/catch.hpp>
#include <cfenv>
#include <omp.h>
#include <random>

using namespace dem;

namespace {

struct Case {
    Vec3 d, vi, vj, wi, wj, xi;
    double ri, rj;
    ContactCoeffs cc;
};

// Random pairs in contact (overlap up to 2 % of r_i + r_j), with springs of
// each kind in turn.
std::vector<Case> cases(int n)
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    std::vector<Case> out;
    for (int k = 0; k < n; ++k) {
        Case c;
        c.ri = 0.4e-3 + 0.4e-3 * pos(rng);
        c.rj = 0.4e-3 + 0.4e-3 * pos(rng);
        const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
        c.d = dir * (c.ri + c.rj) * (1.0 - 0.02 * pos(rng));
        c.vi = Vec3(u(rng), u(rng), u(rng)) * 2.0;
        c.vj = Vec3(u(rng), u(rng), u(rng)) * 2.0;
        c.wi = Vec3(u(rng), u(rng), u(rng)) * 1e3;
        c.wj = Vec3(u(rng), u(rng), u(rng)) * 1e3;
        switch (k % 4) {
        case 0: c.xi = Vec3::Zero(); break;                                 // a new contact
        case 1: c.xi = Vec3(u(rng), u(rng), u(rng)) * 1e-8; break;          // sticks
        case 2: c.xi = Vec3(u(rng), u(rng), u(rng)) * 1e-4; break;          // slides
        default: c.xi = dir * (1e-8 * u(rng)); break;                        // along n: nothing left
        }
        PairConstants pc;
        pc.E_star = 1e9 * (1.0 + pos(rng));
        pc.G_star = 0.4e9 * (1.0 + pos(rng));
        pc.gamma_n = 0.5 * pos(rng);
        pc.gamma_t = 0.5 * pos(rng);
        pc.mu_s = 0.6 * pos(rng);
        c.cc = contact_coeffs(pc, c.ri * c.rj / (c.ri + c.rj), 1e-6 * (1.0 + pos(rng)));
        out.push_back(c);
    }
    return out;
}

bool same(double a, double b) { return a == b || (a != a && b != b); }

// The block's inputs from cases k0 .. k0 + m - 1, as the pair loop packs
// them; lane q's constants are entry n - 1 - (k0 + q) of coeff_table(in).
void fill(contact_kernel::PairBlock& b, const std::vector<Case>& in, int k0, int m)
{
    for (int q = 0; q < m; ++q) {
        const Case& c = in[k0 + q];
        for (int e = 0; e < 3; ++e) {
            b.d[e][q] = c.d[e];
            b.dv[e][q] = c.vi[e] - c.vj[e];
            b.wi[e][q] = c.wi[e];
            b.wj[e][q] = c.wj[e];
            b.xi[e][q] = c.xi[e];
        }
        b.ri[q] = c.ri;
        b.rj[q] = c.rj;
        b.cc[q] = static_cast<int>(in.size()) - 1 - (k0 + q);
        b.pair[q] = k0 + q;
    }
}

// The cases' constants as the kernel's table (k_n, s_n, s_t, c_n, c_t, mu_s
// per case), in reverse order, so that a lane's entry is not its position.
std::vector<double> coeff_table(const std::vector<Case>& in)
{
    std::vector<double> t;
    for (auto c = in.rbegin(); c != in.rend(); ++c)
        for (double v : {c->cc.k_n, c->cc.s_n, c->cc.s_t, c->cc.c_n, c->cc.c_t, c->cc.mu_s}) t.push_back(v);
    return t;
}

}  // namespace

TEST_CASE("The contact block kernel gives the scalar Hertz-Mindlin result to the bit", "[contact]")
{
    const double dt = 1e-7;
    const int n = contact_kernel::kBlock + 37;  // one full block and a part
    const std::vector<Case> in = cases(n);
    const std::vector<double> table = coeff_table(in);
    int sliding = 0, clamped = 0, mismatches = 0;
    for (int k0 = 0; k0 < n; k0 += contact_kernel::kBlock) {
        const int m = std::min(contact_kernel::kBlock, n - k0);
        contact_kernel::PairBlock b, lean;
        fill(b, in, k0, m);
        fill(lean, in, k0, m);
        contact_kernel::hertz_mindlin_block(b, m, dt, table.data(), true);
        contact_kernel::hertz_mindlin_block(lean, m, dt, table.data(), false);  // the spring and loads only
        for (int q = 0; q < m; ++q) {
            const Case& c = in[k0 + q];
            // The scalar path, as the pair loop had it.
            const double dist = std::sqrt(c.d.squaredNorm());
            const double delta = c.ri + c.rj - dist;
            const Vec3 nn = c.d * (1.0 / dist);
            const double ai = c.ri - 0.5 * delta, aj = c.rj - 0.5 * delta;
            const Vec3 v_rel = c.vi - c.vj + (ai * c.wi + aj * c.wj).cross(nn);
            Vec3 xi = c.xi;
            const HertzMindlinResult hm = hertz_mindlin(c.cc, nn, delta, v_rel, dt, xi);
            const Vec3 F = -hm.F_n * nn + hm.F_t;
            const Vec3 tt = nn.cross(hm.F_t);
            const Vec3 ti = ai * tt, tj = aj * tt;
            sliding += hm.F_td.isZero(0) && hm.F_n > 0.0;
            clamped += hm.F_n == 0.0;
            bool ok = same(b.F_n[q], hm.F_n) && same(b.S_n[q], hm.S_n) && same(b.D_n[q], hm.D_n)
                      && same(b.E_s[q], hm.E_s);
            for (int e = 0; e < 3; ++e)
                ok = ok && same(b.n[e][q], nn[e]) && same(b.xi[e][q], xi[e]) && same(b.F_t[e][q], hm.F_t[e])
                     && same(b.F_td[e][q], hm.F_td[e]) && same(b.F[e][q], F[e]) && same(b.ti[e][q], ti[e])
                     && same(b.tj[e][q], tj[e]) && same(lean.xi[e][q], xi[e]) && same(lean.F[e][q], F[e])
                     && same(lean.ti[e][q], ti[e]) && same(lean.tj[e][q], tj[e]);
            if (!ok) {
                ++mismatches;
                UNSCOPED_INFO("pair " << k0 + q << " differs: F_n " << b.F_n[q] << " vs " << hm.F_n);
            }
        }
    }
    CHECK(mismatches == 0);
    // The cases include sliding contacts and separating ones (F_n = 0).
    CHECK(sliding > 0);
    CHECK(clamped > 0);
    CHECK(sliding + clamped < n);
}

TEST_CASE("The force kernels raise no floating-point exception (OpenFOAM traps them)", "[contact][sim]")
{
    // The flags are per thread: one thread, so that every kernel runs here.
    omp_set_num_threads(1);
    const int traps = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;  // those OpenFOAM's sigFpe enables
    std::feclearexcept(FE_ALL_EXCEPT);
    // The block kernel on new contacts without tangential motion (xi = 0,
    // F_t = 0), beside the random cases.
    std::vector<Case> in = cases(contact_kernel::kBlock);
    for (int q = 0; q < 8; ++q) {
        Case& c = in[q];
        c.xi = Vec3::Zero();
        c.wi = c.wj = Vec3::Zero();
        c.vj = c.vi + c.d.normalized() * 0.1 * (q - 4);  // head-on, approaching or separating
    }
    contact_kernel::PairBlock b;
    fill(b, in, 0, contact_kernel::kBlock);
    const std::vector<double> table = coeff_table(in);
    contact_kernel::hertz_mindlin_block(b, contact_kernel::kBlock, 1e-7, table.data(), true);
    const int after_block = std::fetestexcept(traps);
    // A whole run: touching and bonded particles at rest, rolling resistance,
    // a floor; then a push, so that contacts open, slide and bonds turn.
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 0.4, 0.5, 0.05);
    s.settings.rolling_law = "constant_directional_torque";
    const double r = 0.5e-3;
    Id id = 1;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 3; ++k) s.particles.add(id++, 0, Vec3(i, j, k + 0.6) * (1.999 * r), r, 1.1 * r);
    s.bond_types.push_back(test::bond_type(1e11, 5e10, 2e5, 2e5));
    s.settings.form_bonds = true;
    s.planes.push_back(PlaneWall{"floor", 1, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero()});
    s.settings.time_step = 5e-8;
    s.initialise();
    for (int k = 0; k < 200; ++k) s.step();
    for (auto& v : s.particles.v) v = Vec3(1.5, 0.5, -4.0);
    for (int k = 0; k < 2000; ++k) s.step();
    const int after_run = std::fetestexcept(traps);
    omp_set_num_threads(omp_get_num_procs());
    CHECK(after_block == 0);
    CHECK(after_run == 0);
    CHECK(s.break_events().size() > 0);  // the run did break bonds
}
