// The vector passes of the parallel-bond kernel (see bond_block.hpp;
// equations in dem/include/dem/bond/parallel_bond.hpp). Each lane computes
// one bond, operation for operation as the scalar formulas, so the results do
// not depend on the vector width.
#include "bond_block.hpp"

#include <cstddef>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dem::bond_kernel {

void gather_kinematics(BondBlock& s, int m, const std::uint32_t* a, const std::uint32_t* b, const double* x,
                       const double* v, const double* w)
{
    int j = 0;
#if defined(__SSE2__)
    // Lanes j and j + 1: (x, y) of each particle in one load, the two x and
    // the two y paired by an unpack, each pair in one store; z by halves.
    auto z2 = [](const double* p0, const double* p1) { return _mm_loadh_pd(_mm_load_sd(p0 + 2), p1 + 2); };
    auto store = [&](__m128d u, __m128d t, __m128d z, double (*out)[kBlock]) {
        _mm_storeu_pd(&out[0][j], _mm_unpacklo_pd(u, t));
        _mm_storeu_pd(&out[1][j], _mm_unpackhi_pd(u, t));
        _mm_storeu_pd(&out[2][j], z);
    };
    auto pair = [&](const double* p0, const double* p1, double (*out)[kBlock]) {
        store(_mm_loadu_pd(p0), _mm_loadu_pd(p1), z2(p0, p1), out);
    };
    for (; j + 1 < m; j += 2) {
        const std::size_t a0 = 3 * static_cast<std::size_t>(a[j]), a1 = 3 * static_cast<std::size_t>(a[j + 1]);
        const std::size_t b0 = 3 * static_cast<std::size_t>(b[j]), b1 = 3 * static_cast<std::size_t>(b[j + 1]);
        // d = x_b - x_a, component by component (the subtractions of the
        // lane-by-lane copy).
        store(_mm_sub_pd(_mm_loadu_pd(x + b0), _mm_loadu_pd(x + a0)),
              _mm_sub_pd(_mm_loadu_pd(x + b1), _mm_loadu_pd(x + a1)),
              _mm_sub_pd(z2(x + b0, x + b1), z2(x + a0, x + a1)), s.d);
        pair(v + a0, v + a1, s.va);
        pair(v + b0, v + b1, s.vb);
        pair(w + a0, w + a1, s.wa);
        pair(w + b0, w + b1, s.wb);
    }
#endif
    for (; j < m; ++j) {
        const std::size_t ia = 3 * static_cast<std::size_t>(a[j]), ib = 3 * static_cast<std::size_t>(b[j]);
        for (int c = 0; c < 3; ++c) {
            s.d[c][j] = x[ib + c] - x[ia + c];
            s.va[c][j] = v[ia + c];
            s.vb[c][j] = v[ib + c];
            s.wa[c][j] = w[ia + c];
            s.wb[c][j] = w[ib + c];
        }
    }
}

namespace {

// cos x and sin x by series, exact to double precision for x^2 < 1e-4
// (|x| < 1e-2; the first omitted terms are below 1e-24 relative). Branch
// free, so it vectorises; the caller uses libm where x^2 >= 1e-4.
inline void cos_sin_series(double x, double& c, double& s)
{
    const double x2 = x * x;
    c = 1.0 - x2 * (1.0 / 2) * (1.0 - x2 * (1.0 / 12) * (1.0 - x2 * (1.0 / 30) * (1.0 - x2 * (1.0 / 56))));
    s = x * (1.0 - x2 * (1.0 / 6) * (1.0 - x2 * (1.0 / 20) * (1.0 - x2 * (1.0 / 42) * (1.0 - x2 * (1.0 / 72)))));
}

inline void cross(double ax, double ay, double az, double bx, double by, double bz, double& cx, double& cy,
                  double& cz)
{
    cx = ay * bz - az * by;
    cy = az * bx - ax * bz;
    cz = ax * by - ay * bx;
}

inline double dot(double ax, double ay, double az, double bx, double by, double bz)
{
    return ax * bx + ay * by + az * bz;
}

template <bool Damped>
void increment_and_load_t(BondBlock& s, int m, const HistoryColumns& h, const double* rbond, double dt,
                          double abs_tension);

}  // namespace

void carry_history(BondBlock& s, int m, const HistoryColumns& h, double dt)
{
    // The rotation onto the new normal is the rotation that takes n_prev onto
    // n, in Rodrigues' form with the unnormalised axis a = n_prev x n
    // (|a| = sin, c = cos): R u = c u + a x u + a (a.u) / (1 + c); none
    // when a = 0 or n has turned over.
    // The columns as plain pointers: read through h inside the loop, GCC
    // makes gathers of them.
    const double* const Fsx = h.Fs[0];
    const double* const Fsy = h.Fs[1];
    const double* const Fsz = h.Fs[2];
    const double* const Mbx = h.Mb[0];
    const double* const Mby = h.Mb[1];
    const double* const Mbz = h.Mb[2];
    const double* const npx = h.n_prev[0];
    const double* const npy = h.n_prev[1];
    const double* const npz = h.n_prev[2];
#pragma omp simd  // [vectorised]: tests/check_vectorised.sh
    for (int j = 0; j < m; ++j) {
        const double dx = s.d[0][j], dy = s.d[1][j], dz = s.d[2][j];
        const double L = std::sqrt(dot(dx, dy, dz, dx, dy, dz));
        const double inv_L = 1.0 / L;
        const double nx = dx * inv_L, ny = dy * inv_L, nz = dz * inv_L;
        const double la = L * s.ra[j] / (s.ra[j] + s.rb[j]);
        s.n[0][j] = nx;
        s.n[1][j] = ny;
        s.n[2][j] = nz;
        s.L[j] = L;
        s.la[j] = la;
        s.lb[j] = L - la;
        const double px = npx[j], py = npy[j], pz = npz[j];
        double ax, ay, az;
        cross(px, py, pz, nx, ny, nz, ax, ay, az);
        const double c = dot(px, py, pz, nx, ny, nz);
        // Selects between values computed on every lane: no branch.
        const double a2 = dot(ax, ay, az, ax, ay, az);
        const double one_pc = 1.0 + c;
        const bool identity = (a2 == 0.0) | !(c > -1.0 + 1e-12);
        const double inv_1pc = 1.0 / (identity ? 2.0 : one_pc);
        auto align = [&](double ux, double uy, double uz, double (*out)[kBlock]) {
            double cx, cy, cz;
            cross(ax, ay, az, ux, uy, uz, cx, cy, cz);
            const double g = dot(ax, ay, az, ux, uy, uz) * inv_1pc;
            const double r0 = c * ux + cx + ax * g;
            const double r1 = c * uy + cy + ay * g;
            const double r2 = c * uz + cz + az * g;
            out[0][j] = identity ? ux : r0;
            out[1][j] = identity ? uy : r1;
            out[2][j] = identity ? uz : r2;
        };
        align(Fsx[j], Fsy[j], Fsz[j], s.Fs);
        align(Mbx[j], Mby[j], Mbz[j], s.Mb);
        // The twist of the frame about n: the mean spin.
        const double x = 0.5
                         * dot(s.wa[0][j] + s.wb[0][j], s.wa[1][j] + s.wb[1][j], s.wa[2][j] + s.wb[2][j], nx, ny,
                               nz)
                         * dt;
        s.twist[j] = x;
        cos_sin_series(x, s.ct[j], s.st[j]);
    }
    // libm for the rare large twists: a vector test of the block first.
    int big = 0;
#pragma omp simd reduction(| : big)
    for (int j = 0; j < m; ++j) big |= !(s.twist[j] * s.twist[j] < 1e-4);
    for (int j = 0; big && j < m; ++j)
        if (!(s.twist[j] * s.twist[j] < 1e-4)) {
            s.ct[j] = std::cos(s.twist[j]);
            s.st[j] = std::sin(s.twist[j]);
        }
}

namespace {

template <bool Damped>
void increment_and_load_t(BondBlock& s, int m, const HistoryColumns& h, const double* rbond, double dt,
                          double abs_tension)
{
    const double* const Fn0 = h.Fn;
    const double* const Mt0 = h.Mt;
#pragma omp simd  // [vectorised]: tests/check_vectorised.sh
    for (int j = 0; j < m; ++j) {
        const double nx = s.n[0][j], ny = s.n[1][j], nz = s.n[2][j];
        const double ct = s.ct[j], st = s.st[j];
        // Rotate about n by the twist, then drop what lies along n.
        double fx, fy, fz, mx, my, mz;
        auto twist = [&](const double (*u)[kBlock], double& rx, double& ry, double& rz) {
            const double ux = u[0][j], uy = u[1][j], uz = u[2][j];
            double cx, cy, cz;
            cross(nx, ny, nz, ux, uy, uz, cx, cy, cz);
            rx = ct * ux + st * cx;
            ry = ct * uy + st * cy;
            rz = ct * uz + st * cz;
        };
        twist(s.Fs, fx, fy, fz);
        twist(s.Mb, mx, my, mz);
        const double fsn = dot(fx, fy, fz, nx, ny, nz);
        const double mbn = dot(mx, my, mz, nx, ny, nz);
        fx -= fsn * nx;
        fy -= fsn * ny;
        fz -= fsn * nz;
        mx -= mbn * nx;
        my -= mbn * ny;
        mz -= mbn * nz;

        const double la = s.la[j], lb = s.lb[j];
        const double bx = -lb * nx, by = -lb * ny, bz = -lb * nz;  // x_c - x_b
        const double ax = la * nx, ay = la * ny, az = la * nz;     // x_c - x_a
        double cbx, cby, cbz, cax, cay, caz;
        cross(s.wb[0][j], s.wb[1][j], s.wb[2][j], bx, by, bz, cbx, cby, cbz);
        cross(s.wa[0][j], s.wa[1][j], s.wa[2][j], ax, ay, az, cax, cay, caz);
        const double vx = s.vb[0][j] + cbx - s.va[0][j] - cax;
        const double vy = s.vb[1][j] + cby - s.va[1][j] - cay;
        const double vz = s.vb[2][j] + cbz - s.va[2][j] - caz;
        const double vn = dot(vx, vy, vz, nx, ny, nz);
        const double vsx = vx - vn * nx, vsy = vy - vn * ny, vsz = vz - vn * nz;
        const double wx = s.wb[0][j] - s.wa[0][j], wy = s.wb[1][j] - s.wa[1][j], wz = s.wb[2][j] - s.wa[2][j];
        const double wt = dot(wx, wy, wz, nx, ny, nz);
        const double wbx = wx - wt * nx, wby = wy - wt * ny, wbz = wz - wt * nz;

        const double r = rbond[j];
        const double A = pi * r * r;
        const double I = 0.25 * A * r * r;
        const double J = 2.0 * I;
        const double Sn = s.Sn[j], St = s.St[j];
        const double Fn = Fn0[j] + Sn * A * vn * dt;
        const double ks = -St * A * dt;
        fx += ks * vsx;
        fy += ks * vsy;
        fz += ks * vsz;
        const double Mt = Mt0[j] - St * J * wt * dt;
        const double kb = -Sn * I * dt;
        mx += kb * wbx;
        my += kb * wby;
        mz += kb * wbz;
        // The select is on a double: a bool invariant would keep the loop scalar.
        const double Fn_abs = std::fabs(Fn);
        double sigma, tau;
        section_stress(abs_tension > 0.0 ? Fn_abs : Fn, std::sqrt(dot(fx, fy, fz, fx, fy, fz)), Mt,
                       std::sqrt(dot(mx, my, mz, mx, my, mz)), 1.0 / r, sigma, tau);
        s.sigma[j] = sigma;
        s.tau[j] = tau;
        const double us = sigma * s.inv_sig[j], ut = tau * s.inv_tau[j];
        s.u[j] = us >= ut ? us : ut;
        s.Fn[j] = Fn;
        s.Mt[j] = Mt;
        s.vn[j] = vn;
        s.Fs[0][j] = fx;
        s.Fs[1][j] = fy;
        s.Fs[2][j] = fz;
        s.Mb[0][j] = mx;
        s.Mb[1][j] = my;
        s.Mb[2][j] = mz;

        // Loads on b: F = -F_n n + F_s, M = M_t n + M_b, plus the dashpot.
        double Fx = -Fn * nx + fx, Fy = -Fn * ny + fy, Fz = -Fn * nz + fz;
        double Mx = Mt * nx + mx, My = Mt * ny + my, Mz = Mt * nz + mz;
        if constexpr (Damped) {
            const double z2 = 2.0 * s.zeta[j];
            const bool on = s.zeta[j] > 0.0;
            const double cn = -z2 * std::sqrt(s.ms[j] * Sn * A) * vn;
            const double cs = z2 * std::sqrt(s.ms[j] * St * A);
            const double cw = -z2 * std::sqrt(s.ins[j] * St * J) * wt;
            const double cb = z2 * std::sqrt(s.ins[j] * Sn * I);
            const double Fdx = cn * nx - cs * vsx, Fdy = cn * ny - cs * vsy, Fdz = cn * nz - cs * vsz;
            const double Mdx = cw * nx - cb * wbx, Mdy = cw * ny - cb * wby, Mdz = cw * nz - cb * wbz;
            s.Fd[0][j] = on ? Fdx : 0.0;
            s.Fd[1][j] = on ? Fdy : 0.0;
            s.Fd[2][j] = on ? Fdz : 0.0;
            s.Md[0][j] = on ? Mdx : 0.0;
            s.Md[1][j] = on ? Mdy : 0.0;
            s.Md[2][j] = on ? Mdz : 0.0;
            const double Fx1 = Fx + Fdx, Fy1 = Fy + Fdy, Fz1 = Fz + Fdz;
            const double Mx1 = Mx + Mdx, My1 = My + Mdy, Mz1 = Mz + Mdz;
            Fx = on ? Fx1 : Fx;
            Fy = on ? Fy1 : Fy;
            Fz = on ? Fz1 : Fz;
            Mx = on ? Mx1 : Mx;
            My = on ? My1 : My;
            Mz = on ? Mz1 : Mz;
        }
        double tbx, tby, tbz, tax, tay, taz;
        cross(bx, by, bz, Fx, Fy, Fz, tbx, tby, tbz);
        cross(ax, ay, az, -Fx, -Fy, -Fz, tax, tay, taz);
        s.F[0][j] = Fx;
        s.F[1][j] = Fy;
        s.F[2][j] = Fz;
        s.tb[0][j] = tbx + Mx;
        s.tb[1][j] = tby + My;
        s.tb[2][j] = tbz + Mz;
        s.ta[0][j] = tax - Mx;
        s.ta[1][j] = tay - My;
        s.ta[2][j] = taz - Mz;
    }
}

}  // namespace

void increment_and_load(BondBlock& s, int m, const HistoryColumns& h, const double* rbond, double dt,
                        double abs_tension, bool damped)
{
    if (damped)
        increment_and_load_t<true>(s, m, h, rbond, dt, abs_tension);
    else
        increment_and_load_t<false>(s, m, h, rbond, dt, abs_tension);
}

void store_history(BondBlock& s, int m, const HistoryColumns& h)
{
    double* const Fn = h.Fn;
    double* const Mt = h.Mt;
    double* const ut = h.utilisation;
    double* const Fsx = h.Fs[0];
    double* const Fsy = h.Fs[1];
    double* const Fsz = h.Fs[2];
    double* const Mbx = h.Mb[0];
    double* const Mby = h.Mb[1];
    double* const Mbz = h.Mb[2];
    double* const npx = h.n_prev[0];
    double* const npy = h.n_prev[1];
    double* const npz = h.n_prev[2];
    // Selects between the new and the stored value on every lane: no branch.
    // `intact` is made by a select on doubles: with `live && !(u >= 1)` GCC
    // keeps the loop scalar.
#pragma omp simd
    for (int j = 0; j < m; ++j) {
        const bool live = s.live[j] > 0.0;
        s.intact[j] = s.u[j] >= 1.0 ? 0.0 : s.live[j];
        const bool intact = s.intact[j] > 0.0;
        Fn[j] = live ? s.Fn[j] : Fn[j];
        Mt[j] = live ? s.Mt[j] : Mt[j];
        ut[j] = live ? s.u[j] : ut[j];
        Fsx[j] = live ? s.Fs[0][j] : Fsx[j];
        Fsy[j] = live ? s.Fs[1][j] : Fsy[j];
        Fsz[j] = live ? s.Fs[2][j] : Fsz[j];
        Mbx[j] = live ? s.Mb[0][j] : Mbx[j];
        Mby[j] = live ? s.Mb[1][j] : Mby[j];
        Mbz[j] = live ? s.Mb[2][j] : Mbz[j];
        npx[j] = intact ? s.n[0][j] : npx[j];
        npy[j] = intact ? s.n[1][j] : npy[j];
        npz[j] = intact ? s.n[2][j] : npz[j];
    }
}

}  // namespace dem::bond_kernel
