// The vector pass of the first half-step (see drift_block.hpp).
#include "drift_block.hpp"

#include <algorithm>
#include <cmath>

namespace dem::drift_kernel {

namespace {

constexpr int kBlock = 64;

// cos x and sin(x)/x from x^2 by their series, exact to double precision for
// x^2 < 1e-4 (the first omitted terms are below 1e-24).
inline void cos_sinc_series(double x2, double& c, double& sc)
{
    c = 1.0 - x2 * (1.0 / 2) * (1.0 - x2 * (1.0 / 12) * (1.0 - x2 * (1.0 / 30) * (1.0 - x2 * (1.0 / 56))));
    sc = 1.0 - x2 * (1.0 / 6) * (1.0 - x2 * (1.0 / 20) * (1.0 - x2 * (1.0 / 42) * (1.0 - x2 * (1.0 / 72))));
}

// The block in structure-of-arrays form: GCC 12 vectorises the interleaved
// (x, y, z) accesses, and the selects, but not both in one loop, so the
// arrays are copied in, computed on, and copied out by separate loops.
struct Scratch {
    double x[3][kBlock], v[3][kBlock], w[3][kBlock], q[4][kBlock];
    double f[3][kBlock], t[3][kBlock], fe[3][kBlock], te[3][kBlock];
    double free[kBlock], work[kBlock], x2[kBlock], c[kBlock], sc[kBlock];
};

void load3(double (*to)[kBlock], const double* from, int m)
{
#pragma omp simd
    for (int q = 0; q < m; ++q) {
        to[0][q] = from[3 * q];
        to[1][q] = from[3 * q + 1];
        to[2][q] = from[3 * q + 2];
    }
}

// Without external loads (null arrays), the scratch holds +0.0 for them:
// the same arithmetic as on loaded zeros, without the reads.
void zero_unless(double (*to)[kBlock], const double* from)
{
    if (from) return;
    for (int e = 0; e < 3; ++e)
        for (int q = 0; q < kBlock; ++q) to[e][q] = 0.0;
}

void store3(double* to, const double (*from)[kBlock], int m)
{
#pragma omp simd
    for (int q = 0; q < m; ++q) {
        to[3 * q] = from[0][q];
        to[3 * q + 1] = from[1][q];
        to[3 * q + 2] = from[2][q];
    }
}

// A half-kick of the lanes with on[q] != 0: v += (h/m) F, w += (h/I) T, and
// their external work (f_ext.v + t_ext.w) h in work[q] (every lane).
using Col3 = double[3][kBlock];
inline __attribute__((always_inline)) void half_kick(Col3& V, Col3& W, const Col3& F, const Col3& T, const Col3& FE,
                                                     const Col3& TE, const double* on, double* work, int m,
                                                     const double* IM, const double* II, double h)
{
#pragma omp simd  // [vectorised]: tests/check_vectorised.sh
    for (int q = 0; q < m; ++q) {
        const bool kick = on[q] != 0.0;
        const double sv = h * IM[q], sw = h * II[q];
        double v[3], w[3];
        for (int e = 0; e < 3; ++e) {
            // Both arms are values computed on every lane (kernel rule, see
            // contact_block.cpp): an arm that is an expression is a branch.
            const double vk = V[e][q] + sv * F[e][q], wk = W[e][q] + sw * T[e][q];
            v[e] = kick ? vk : V[e][q];
            w[e] = kick ? wk : W[e][q];
            V[e][q] = v[e];
            W[e][q] = w[e];
        }
        const double fv = (FE[0][q] * v[0] + FE[1][q] * v[1]) + FE[2][q] * v[2];
        const double tw = (TE[0][q] * w[0] + TE[1][q] * w[1]) + TE[2][q] * w[2];
        work[q] = (fv + tw) * h;
    }
}

// Pass 1: kick (the work term in s.work), drift and, with `Turn`, |w|^2 h^2
// (0 for a fixed particle) and its series.
template <bool Turn>
void kick_drift(Scratch& s, int m, const double* IM, const double* II, double dt, double h)
{
    half_kick(s.v, s.w, s.f, s.t, s.fe, s.te, s.free, s.work, m, IM, II, h);
#pragma omp simd  // [vectorised]: tests/check_vectorised.sh
    for (int q = 0; q < m; ++q) {
        const bool free = s.free[q] != 0.0;
        for (int e = 0; e < 3; ++e) s.x[e][q] += dt * s.v[e][q];
        if constexpr (Turn) {
            const double x2 = ((s.w[0][q] * s.w[0][q] + s.w[1][q] * s.w[1][q]) + s.w[2][q] * s.w[2][q]) * (h * h);
            s.x2[q] = free ? x2 : 0.0;
            // The series only where it is used (free particles, small turns),
            // so that no discarded lane can overflow: OpenFOAM traps it.
            double c, sc;
            cos_sinc_series(free & (x2 < 1e-4) ? x2 : 0.0, c, sc);
            s.c[q] = c;
            s.sc[q] = sc;
        }
    }
}

// Pass 2: the rotation, q <- dq q (Eigen's SSE2 product), renormalised.
void rotate(Scratch& s, int m, double h)
{
#pragma omp simd  // [vectorised]: tests/check_vectorised.sh
    for (int q = 0; q < m; ++q) {
        const bool turn = s.x2[q] > 0.0;
        const double f = s.sc[q] * h;
        const double aw = s.c[q], ax = f * s.w[0][q], ay = f * s.w[1][q], az = f * s.w[2][q];
        const double bx = s.q[0][q], by = s.q[1][q], bz = s.q[2][q], bw = s.q[3][q];
        const double rx = (aw * bx + ay * bz) - (az * by - ax * bw);
        const double ry = (aw * by + ay * bw) + (az * bx - ax * bz);
        const double rz = (aw * bz - ay * bx) + (az * bw + ax * by);
        const double rw = (aw * bw - ay * by) - (az * bz + ax * bx);
        const double g = 1.5 - 0.5 * ((rx * rx + rz * rz) + (ry * ry + rw * rw));
        const double gx = rx * g, gy = ry * g, gz = rz * g, gw = rw * g;
        s.q[0][q] = turn ? gx : bx;
        s.q[1][q] = turn ? gy : by;
        s.q[2][q] = turn ? gz : bz;
        s.q[3][q] = turn ? gw : bw;
    }
}

// 1 when a particle is farther than sqrt(lim2) from x0 (NaN counts as far).
int far_from(const Scratch& s, int m, const double* X0, double lim2)
{
    int far = 0;
#pragma omp simd reduction(| : far)
    for (int q = 0; q < m; ++q) {
        const double dx = s.x[0][q] - X0[3 * q], dy = s.x[1][q] - X0[3 * q + 1], dz = s.x[2][q] - X0[3 * q + 2];
        far |= !(((dx * dx + dy * dy) + dz * dz) <= lim2);
    }
    return far;
}

// The second kick's block.
struct KickScratch {
    double v[3][kBlock], w[3][kBlock], f[3][kBlock], t[3][kBlock], fe[3][kBlock], te[3][kBlock];
    double on[kBlock], work[kBlock];
};

// v, w, the loads and (unless null) the external loads of particles
// [b0, b0 + m) into a scratch (Scratch or KickScratch).
template <class S>
void load_kick_inputs(S& s, const DriftArrays& a, std::size_t b0, int m)
{
    load3(s.v, a.v + 3 * b0, m);
    load3(s.w, a.w + 3 * b0, m);
    load3(s.f, a.f + 3 * b0, m);
    load3(s.t, a.t + 3 * b0, m);
    if (a.f_ext) load3(s.fe, a.f_ext + 3 * b0, m);
    if (a.t_ext) load3(s.te, a.t_ext + 3 * b0, m);
}

}  // namespace

void mark_off_plane(const double* x, const double* radius, std::size_t i0, int m, const double* point,
                    const double* normal, const std::uint8_t* hist, std::size_t stride, std::uint8_t* mark)
{
    const double* const X = x + 3 * i0;
    const double* const R = radius + i0;
    const double p0 = point[0], p1 = point[1], p2 = point[2], n0 = normal[0], n1 = normal[1], n2 = normal[2];
#pragma omp simd
    for (int q = 0; q < m; ++q) {
        const double s = ((X[3 * q] - p0) * n0 + (X[3 * q + 1] - p1) * n1) + (X[3 * q + 2] - p2) * n2;
        const bool clear = !(R[q] - s > 0.0) && hist[(i0 + q) * stride] == 0;
        mark[q] = clear ? mark[q] : 0;
    }
}

void second_half_kick(const DriftArrays& a, std::size_t i0, int m, const std::uint8_t* mark, double h,
                      double* work)
{
    KickScratch s;
    zero_unless(s.fe, a.f_ext);
    zero_unless(s.te, a.t_ext);
    for (int c0 = 0; c0 < m; c0 += kBlock) {
        const int k = std::min(kBlock, m - c0);
        const std::size_t b0 = i0 + c0;
        const std::uint8_t* const fixed = a.fixed + b0;
        int any = 0;
        for (int q = 0; q < k; ++q) {
            const bool on = mark[c0 + q] && !fixed[q];
            s.on[q] = on ? 1.0 : 0.0;
            any |= on;
        }
        if (!any) continue;
        load_kick_inputs(s, a, b0, k);
        half_kick(s.v, s.w, s.f, s.t, s.fe, s.te, s.on, s.work, k, a.inv_mass + b0, a.inv_inertia + b0, h);
        store3(a.v + 3 * b0, s.v, k);
        store3(a.w + 3 * b0, s.w, k);
        for (int q = 0; q < k; ++q)
            if (s.on[q] != 0.0) work[c0 + q] = s.work[q];
    }
}

double first_half_step(const DriftArrays& a, std::size_t i0, std::size_t i1, double dt, double lim2,
                       int& moved_far, double& kick_work)
{
    double kwork = 0.0;  // a local: through the reference it would be stored on every add
    const double h = 0.5 * dt;
    double ext = 0.0;
    Scratch s;
    zero_unless(s.fe, a.f_ext);
    zero_unless(s.te, a.t_ext);
    // Without external loads every lane's work is +0.0 or -0.0, and so
    // their sums are +0.0: the sums (scalar, in particle order) are skipped.
    const bool ext_loads = a.f_ext || a.t_ext;
    for (std::size_t b0 = i0; b0 < i1; b0 += kBlock) {
        const int m = static_cast<int>(std::min<std::size_t>(kBlock, i1 - b0));
        const std::uint8_t* const fixed = a.fixed + b0;
        for (int q = 0; q < m; ++q) s.free[q] = fixed[q] ? 0.0 : 1.0;
        load3(s.x, a.x + 3 * b0, m);
        load_kick_inputs(s, a, b0, m);
        if (a.q) {
            const double* const Q = a.q + 4 * b0;
#pragma omp simd
            for (int q = 0; q < m; ++q)
                for (int e = 0; e < 4; ++e) s.q[e][q] = Q[4 * q + e];
        }
        if (a.pre_kick) {  // the last step's second half-kick, with the same loads
            half_kick(s.v, s.w, s.f, s.t, s.fe, s.te, s.free, s.work, m, a.inv_mass + b0, a.inv_inertia + b0, h);
            for (int q = 0; ext_loads && q < m; ++q)
                if (!fixed[q]) kwork += s.work[q];
        }
        if (a.q)
            kick_drift<true>(s, m, a.inv_mass + b0, a.inv_inertia + b0, dt, h);
        else
            kick_drift<false>(s, m, a.inv_mass + b0, a.inv_inertia + b0, dt, h);
        // The work, in particle order.
        for (int q = 0; ext_loads && q < m; ++q)
            if (!fixed[q]) ext += s.work[q];
        if (a.q) {
            // libm for the rare large turns.
            int big = 0;
#pragma omp simd reduction(| : big)
            for (int q = 0; q < m; ++q) big |= !(s.x2[q] < 1e-4);
            for (int q = 0; big && q < m; ++q) {
                if (!(s.x2[q] < 1e-4)) {
                    const double x = std::sqrt(s.x2[q]);
                    s.c[q] = std::cos(x);
                    s.sc[q] = std::sin(x) / x;
                }
            }
            rotate(s, m, h);
        }
        // The next loads start at F = m g + f_ext, T = t_ext.
        const double* const M = a.mass + b0;
#pragma omp simd
        for (int q = 0; q < m; ++q)
            for (int e = 0; e < 3; ++e) s.f[e][q] = M[q] * a.g[e] + s.fe[e][q];
        store3(a.f + 3 * b0, s.f, m);
        store3(a.t + 3 * b0, s.te, m);
        store3(a.x + 3 * b0, s.x, m);
        store3(a.v + 3 * b0, s.v, m);
        store3(a.w + 3 * b0, s.w, m);
        if (a.q) {
            double* const Qo = a.q + 4 * b0;
#pragma omp simd
            for (int q = 0; q < m; ++q)
                for (int e = 0; e < 4; ++e) Qo[4 * q + e] = s.q[e][q];
        }
        if (a.x0) moved_far |= far_from(s, m, a.x0 + 3 * b0, lim2);
    }
    kick_work = kwork;
    return ext;
}

}  // namespace dem::drift_kernel
