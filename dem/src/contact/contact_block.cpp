// The vector pass of the pair-contact kernel (see contact_block.hpp; the
// equations are in dem/include/dem/contact/hertz_mindlin.hpp). Each lane
// computes one pair, operation for operation as hertz_mindlin() and the pair
// loop of Simulation::compute_forces.
#include "contact_block.hpp"

#include <cmath>

namespace dem::contact_kernel {

namespace {

template <bool detail>
void block_pass(PairBlock& b, int m, double dt, const double* coeffs)
{
#pragma omp simd  // [vectorised]: tests/check_vectorised.sh
    for (int q = 0; q < m; ++q) {
        const int c0 = kCoeffs * b.cc[q];
        const double k_n = coeffs[c0], s_n = coeffs[c0 + 1], s_t = coeffs[c0 + 2], c_n = coeffs[c0 + 3],
                     c_tq = coeffs[c0 + 4], mu_s = coeffs[c0 + 5];
        const double dx = b.d[0][q], dy = b.d[1][q], dz = b.d[2][q];
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double delta = b.ri[q] + b.rj[q] - dist;
        const double inv = 1.0 / dist;
        const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
        const double ai = b.ri[q] - 0.5 * delta, aj = b.rj[q] - 0.5 * delta;
        // v_rel = v_i - v_j + (a_i w_i + a_j w_j) x n
        const double sx = ai * b.wi[0][q] + aj * b.wj[0][q];
        const double sy = ai * b.wi[1][q] + aj * b.wj[1][q];
        const double sz = ai * b.wi[2][q] + aj * b.wj[2][q];
        const double vx = b.dv[0][q] + (sy * nz - sz * ny);
        const double vy = b.dv[1][q] + (sz * nx - sx * nz);
        const double vz = b.dv[2][q] + (sx * ny - sy * nx);

        // Normal: F_n = max(0, k_n delta^3/2 + c_n delta^1/4 v_n).
        const double sqrt_d = std::sqrt(delta);
        const double q_d = std::sqrt(sqrt_d);
        const double vn = vx * nx + vy * ny + vz * nz;  // > 0: approaching
        const double fe = k_n * delta * sqrt_d;
        const double fn = fe + c_n * q_d * vn;
        const double Fn = fn > 0.0 ? fn : 0.0;
        const double vtx = vx - vn * nx, vty = vy - vn * ny, vtz = vz - vn * nz;

        // The spring, turned into the tangent plane with its length kept.
        double xx = b.xi[0][q], xy = b.xi[1][q], xz = b.xi[2][q];
        const double xn = xx * nx + xy * ny + xz * nz;
        const double len2 = xx * xx + xy * xy + xz * xz;
        const double px = xx - xn * nx, py = xy - xn * ny, pz = xz - xn * nz;
        const double new2 = px * px + py * py + pz * pz;
        const bool turn = xn != 0.0, scale = turn & (new2 > 0.0);
        // The arms of each select are computed on every lane, so each must be
        // finite there: OpenFOAM traps invalid operations and division by 0.
        // They are named values, computed before the select: an arm written
        // as an expression is evaluated only when taken (C++), and that
        // branch, with a floating-point operation in it, keeps the loop
        // scalar unless the vectors have masks (AVX-512).
        const double g = std::sqrt(len2 / (scale ? new2 : 1.0));
        const double gx = px * g, gy = py * g, gz = pz * g;
        xx = scale ? gx : (turn ? px : xx);
        xy = scale ? gy : (turn ? py : xy);
        xz = scale ? gz : (turn ? pz : xz);
        xx += vtx * dt;
        xy += vty * dt;
        xz += vtz * dt;

        // Tangential: F_t = -S_t xi - c_t v_t, capped at mu_s F_n.
        const double S_t = s_t * sqrt_d;
        const double c_t = c_tq * q_d;
        const double mct = -c_t;
        double ftdx = mct * vtx, ftdy = mct * vty, ftdz = mct * vtz;
        const double mst = -S_t;
        double ftx = mst * xx - c_t * vtx, fty = mst * xy - c_t * vty, ftz = mst * xz - c_t * vtz;
        const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
        const double limit = mu_s * Fn;
        const bool slip = ft2 > limit * limit;
        const double cap = limit / std::sqrt(slip ? ft2 : 1.0);
        const double cx = ftx * cap, cy = fty * cap, cz = ftz * cap;
        const double St_s = slip ? S_t : 1.0;
        const double sxx = -(cx + c_t * vtx) / St_s, sxy = -(cy + c_t * vty) / St_s, sxz = -(cz + c_t * vtz) / St_s;
        ftx = slip ? cx : ftx;
        fty = slip ? cy : fty;
        ftz = slip ? cz : ftz;
        xx = slip ? sxx : xx;
        xy = slip ? sxy : xy;
        xz = slip ? sxz : xz;
        ftdx = slip ? 0.0 : ftdx;
        ftdy = slip ? 0.0 : ftdy;
        ftdz = slip ? 0.0 : ftdz;

        b.xi[0][q] = xx;
        b.xi[1][q] = xy;
        b.xi[2][q] = xz;
        if (detail) {
            b.n[0][q] = nx;
            b.n[1][q] = ny;
            b.n[2][q] = nz;
            b.F_n[q] = Fn;
            b.S_n[q] = s_n * sqrt_d;
            b.D_n[q] = Fn - fe;
            b.E_s[q] = 0.5 * S_t * (xx * xx + xy * xy + xz * xz);
            b.F_t[0][q] = ftx;
            b.F_t[1][q] = fty;
            b.F_t[2][q] = ftz;
            b.F_td[0][q] = ftdx;
            b.F_td[1][q] = ftdy;
            b.F_td[2][q] = ftdz;
        }
        // Loads: F = -F_n n + F_t on i; torques a (n x F_t).
        const double mfn = -Fn;
        b.F[0][q] = mfn * nx + ftx;
        b.F[1][q] = mfn * ny + fty;
        b.F[2][q] = mfn * nz + ftz;
        const double tx = ny * ftz - nz * fty, ty = nz * ftx - nx * ftz, tz = nx * fty - ny * ftx;
        b.ti[0][q] = ai * tx;
        b.ti[1][q] = ai * ty;
        b.ti[2][q] = ai * tz;
        b.tj[0][q] = aj * tx;
        b.tj[1][q] = aj * ty;
        b.tj[2][q] = aj * tz;
    }
}

}  // namespace

void hertz_mindlin_block(PairBlock& b, int m, double dt, const double* coeffs, bool detail)
{
    if (detail)
        block_pass<true>(b, m, dt, coeffs);
    else
        block_pass<false>(b, m, dt, coeffs);
}

}  // namespace dem::contact_kernel
