#include "dem/bond/parallel_bond.hpp"

#include "dem/bond/rate_strength.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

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

// Eq. 9-10 with the section factors written through 1/R_B:
// 1/A = 1/(pi R_B^2), R_B/I = 4/(pi R_B^3) = 4 (1/A)(1/R_B), R_B/J = half that.
// Fn_term: F_n, or |F_n| with `tension: absolute`.
inline void section_stress(double Fn_term, double Fs_norm, double Mt, double Mb_norm, double inv_rb, double& sigma,
                           double& tau)
{
    const double inv_A = inv_rb * inv_rb * (1.0 / pi);
    const double rb_over_I = 4.0 * inv_A * inv_rb;
    sigma = Fn_term * inv_A + Mb_norm * rb_over_I;
    tau = Fs_norm * inv_A + std::fabs(Mt) * (0.5 * rb_over_I);
}

inline BondStress stress_against(double sigma, double tau, double inv_sig, double inv_tau)
{
    BondStress s;
    s.sigma = sigma;
    s.tau = tau;
    const double us = sigma * inv_sig;
    const double ut = tau * inv_tau;
    s.utilisation = us >= ut ? us : ut;
    s.mode = us >= ut ? BreakMode::tension : BreakMode::shear;
    return s;
}

}  // namespace

BondStress parallel_bond_stress(double Fn, const Vec3& Fs, double Mt, const Vec3& Mb, double rb,
                                const BondType& t, bool absolute_tension)
{
    double sigma, tau;
    section_stress(absolute_tension ? std::fabs(Fn) : Fn, Fs.norm(), Mt, Mb.norm(), 1.0 / rb, sigma, tau);
    return stress_against(sigma, tau, 1.0 / t.normal_strength, 1.0 / t.shear_strength);
}

double parallel_bond_energy(double Fn, const Vec3& Fs, double Mt, const Vec3& Mb, double rb,
                            const BondType& t)
{
    const double A = pi * rb * rb;
    const double I = 0.25 * pi * rb * rb * rb * rb;
    const double J = 2.0 * I;
    return 0.5 * (Fn * Fn / (t.normal_stiffness * A) + Fs.squaredNorm() / (t.shear_stiffness * A)
                  + Mt * Mt / (t.shear_stiffness * J) + Mb.squaredNorm() / (t.normal_stiffness * I));
}

namespace {

// Bonds per block. The kernel runs in passes over one block at a time, on
// structure-of-arrays scratch that stays in L1: a gather of the particle
// data, two branch-free passes that vectorise (geometry and the rotation
// onto the new normal; the increments, stresses and loads), with a scalar
// libm fix-up of the twist between them, and a scalar commit of the bonds
// that are intact. Each bond is still computed on its own, operation for
// operation as in the formulas of parallel_bond.hpp, so the results do not
// depend on the block, the vector width or the thread count.
constexpr int kBlock = 64;

struct BondBlock {
    // Gathered: d = x_b - x_a, radii, velocities and spins of a and b, and
    // the type's constants.
    double d[3][kBlock], ra[kBlock], rb[kBlock];
    double va[3][kBlock], vb[3][kBlock], wa[3][kBlock], wb[3][kBlock];
    double Sn[kBlock], St[kBlock], zeta[kBlock];
    double ms[kBlock], ins[kBlock];  // reduced mass and inertia (damped types only)
    // Geometry and the carried history.
    double n[3][kBlock], L[kBlock], la[kBlock], lb[kBlock];
    double Fs[3][kBlock], Mb[3][kBlock], twist[kBlock], ct[kBlock], st[kBlock];
    // New state, stresses and loads.
    double Fn[kBlock], Mt[kBlock], vn[kBlock], sigma[kBlock], tau[kBlock];
    double F[3][kBlock], ta[3][kBlock], tb[3][kBlock], Fd[3][kBlock], Md[3][kBlock];
};

// The columns of a std::vector<Vec3> as one double array (x0 y0 z0 x1 ...).
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
inline const double* flat(const std::vector<Vec3>& v) { return v.empty() ? nullptr : v[0].data(); }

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

// Pass 1: the normal, the contact point, and the stored F_s and M_b (Fs0,
// Mb0: the block's first entries) carried into the current frame: onto the
// new normal, then about it by the mean spin (cos and sin of the twist in
// s.ct, s.st).
void carry_history(BondBlock& s, int m, const double* Fs0, const double* Mb0, const double* np0, double dt)
{
    // The rotation onto the new normal is the rotation that takes n_prev onto
    // n, in Rodrigues' form with the unnormalised axis a = n_prev x n
    // (|a| = sin, c = cos): R u = c u + a x u + a (a.u) / (1 + c); none
    // when a = 0 or n has turned over.
#pragma omp simd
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
        const double px = np0[3 * j], py = np0[3 * j + 1], pz = np0[3 * j + 2];
        double ax, ay, az;
        cross(px, py, pz, nx, ny, nz, ax, ay, az);
        const double c = dot(px, py, pz, nx, ny, nz);
        // Selects between values computed on every lane: no branch.
        const double a2 = dot(ax, ay, az, ax, ay, az);
        const double one_pc = 1.0 + c;
        const bool identity = (a2 == 0.0) | !(c > -1.0 + 1e-12);
        const double inv_1pc = 1.0 / (identity ? 2.0 : one_pc);
        auto align = [&](const double* u, double (*out)[kBlock]) {
            double cx, cy, cz;
            cross(ax, ay, az, u[0], u[1], u[2], cx, cy, cz);
            const double g = dot(ax, ay, az, u[0], u[1], u[2]) * inv_1pc;
            const double r0 = c * u[0] + cx + ax * g;
            const double r1 = c * u[1] + cy + ay * g;
            const double r2 = c * u[2] + cz + az * g;
            out[0][j] = identity ? u[0] : r0;
            out[1][j] = identity ? u[1] : r1;
            out[2][j] = identity ? u[2] : r2;
        };
        align(Fs0 + 3 * j, s.Fs);
        align(Mb0 + 3 * j, s.Mb);
        // The twist of the frame about n: the mean spin.
        const double x = 0.5
                         * dot(s.wa[0][j] + s.wb[0][j], s.wa[1][j] + s.wb[1][j], s.wa[2][j] + s.wb[2][j], nx, ny,
                               nz)
                         * dt;
        s.twist[j] = x;
        cos_sin_series(x, s.ct[j], s.st[j]);
    }
    for (int j = 0; j < m; ++j)
        if (!(s.twist[j] * s.twist[j] < 1e-4)) {
            s.ct[j] = std::cos(s.twist[j]);
            s.st[j] = std::sin(s.twist[j]);
        }
}

// Pass 2: the increments (PC04 Eq. 5-8), the section stresses (Eq. 9-10)
// and the loads on a and b, with the dashpot when Damped.
template <bool Damped>
void increment_and_load(BondBlock& s, int m, const double* Fn0, const double* Mt0, const double* rbond, double dt,
                        double abs_tension)
{
#pragma omp simd
    for (int j = 0; j < m; ++j) {
        const double nx = s.n[0][j], ny = s.n[1][j], nz = s.n[2][j];
        const double ct = s.ct[j], st = s.st[j];
        // Rotate about n by the twist, then drop what lies along n.
        double fx, fy, fz, mx, my, mz;
        {
            const double ux = s.Fs[0][j], uy = s.Fs[1][j], uz = s.Fs[2][j];
            double cx, cy, cz;
            cross(nx, ny, nz, ux, uy, uz, cx, cy, cz);
            fx = ct * ux + st * cx;
            fy = ct * uy + st * cy;
            fz = ct * uz + st * cz;
        }
        {
            const double ux = s.Mb[0][j], uy = s.Mb[1][j], uz = s.Mb[2][j];
            double cx, cy, cz;
            cross(nx, ny, nz, ux, uy, uz, cx, cy, cz);
            mx = ct * ux + st * cx;
            my = ct * uy + st * cy;
            mz = ct * uz + st * cz;
        }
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
        section_stress(abs_tension > 0.0 ? Fn_abs : Fn, std::sqrt(dot(fx, fy, fz, fx, fy, fz)), Mt,
                       std::sqrt(dot(mx, my, mz, mx, my, mz)), 1.0 / r, s.sigma[j], s.tau[j]);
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

std::size_t update_parallel_bonds(BondStore& bonds, const ParticleStore& p,
                                  const std::vector<BondType>& types, double dt,
                                  const ParallelBondOptions& opt, std::vector<Vec3>* damp_force,
                                  std::vector<Vec3>* damp_moment, std::vector<double>* energy_before)
{
    if (energy_before && energy_before->size() != bonds.size()) energy_before->resize(bonds.size(), 0.0);
    const bool want_damp = damp_force && damp_moment;
    if (want_damp) {
        damp_force->resize(bonds.size());
        damp_moment->resize(bonds.size());
    }
    const long nb = static_cast<long>(bonds.size());
    // Inverse strengths per type, without allocating (a few types in practice).
    constexpr std::size_t max_cached = 64;
    double inv_sig[max_cached], inv_tau[max_cached];
    const std::size_t ncache = std::min(types.size(), max_cached);
    for (std::size_t t = 0; t < ncache; ++t) {
        inv_sig[t] = 1.0 / types[t].normal_strength;
        inv_tau[t] = 1.0 / types[t].shear_strength;
    }
    // Strength modifiers and dashpots: skipped when off.
    const bool scatter = !bonds.strength_factor.empty();
    bool any_rate = false, any_damping = false;
    for (const BondType& t : types) {
        any_rate = any_rate || t.rate_coefficient > 0.0;
        any_damping = any_damping || t.damping_ratio > 0.0;
    }
    const double abs_tension = opt.absolute_tension ? 1.0 : 0.0;
    const double* X = flat(p.x);
    const double* V = flat(p.v);
    const double* W = flat(p.omega);
    const long nblk = (nb + kBlock - 1) / kBlock;
    std::size_t n_broken = 0;
#pragma omp parallel for schedule(static) reduction(+ : n_broken)
    for (long blk = 0; blk < nblk; ++blk) {
        const long k0 = blk * kBlock;
        const int m = static_cast<int>(std::min<long>(kBlock, nb - k0));
        BondBlock s;
        for (int j = 0; j < m; ++j) {
            const Index ia = bonds.a[k0 + j], ib = bonds.b[k0 + j];
            const BondType& t = types[bonds.type[k0 + j]];
            for (int c = 0; c < 3; ++c) {
                s.d[c][j] = X[3 * ib + c] - X[3 * ia + c];
                s.va[c][j] = V[3 * ia + c];
                s.vb[c][j] = V[3 * ib + c];
                s.wa[c][j] = W[3 * ia + c];
                s.wb[c][j] = W[3 * ib + c];
            }
            s.ra[j] = p.radius[ia];
            s.rb[j] = p.radius[ib];
            s.Sn[j] = t.normal_stiffness;
            s.St[j] = t.shear_stiffness;
            s.zeta[j] = t.damping_ratio;
            if (any_damping) {
                s.ms[j] = p.mass[ia] * p.mass[ib] / (p.mass[ia] + p.mass[ib]);
                s.ins[j] = p.inertia[ia] * p.inertia[ib] / (p.inertia[ia] + p.inertia[ib]);
            }
        }
        carry_history(s, m, bonds.Fs[k0].data(), bonds.Mb[k0].data(), bonds.n_prev[k0].data(), dt);
        if (any_damping)
            increment_and_load<true>(s, m, &bonds.Fn[k0], &bonds.Mt[k0], &bonds.radius[k0], dt, abs_tension);
        else
            increment_and_load<false>(s, m, &bonds.Fn[k0], &bonds.Mt[k0], &bonds.radius[k0], dt, abs_tension);
        // Commit: strengths (with their modifiers), breakage, the new state.
        for (int j = 0; j < m; ++j) {
            const long k = k0 + j;
            if (bonds.broken[k]) continue;
            const int ty = bonds.type[k];
            const BondType& t = types[ty];
            double is = static_cast<std::size_t>(ty) < ncache ? inv_sig[ty] : 1.0 / t.normal_strength;
            double it = static_cast<std::size_t>(ty) < ncache ? inv_tau[ty] : 1.0 / t.shear_strength;
            if (scatter || any_rate) {
                double f = scatter ? bonds.strength_factor[k] : 1.0;
                if (any_rate && t.rate_coefficient > 0.0)
                    f *= rate_strength_factor(t.rate_coefficient, std::fabs(s.vn[j]) / s.L[j], t.reference_rate);
                if (f != 1.0) {
                    const double g = 1.0 / f;
                    is *= g;
                    it *= g;
                }
            }
            const double u = stress_against(s.sigma[j], s.tau[j], is, it).utilisation;
            if (u >= 1.0 && energy_before)
                (*energy_before)[k] = parallel_bond_energy(bonds.Fn[k], bonds.Fs[k], bonds.Mt[k], bonds.Mb[k],
                                                           bonds.radius[k], t);
            bonds.utilisation[k] = u;
            bonds.Fn[k] = s.Fn[j];
            bonds.Fs[k] = Vec3(s.Fs[0][j], s.Fs[1][j], s.Fs[2][j]);
            bonds.Mt[k] = s.Mt[j];
            bonds.Mb[k] = Vec3(s.Mb[0][j], s.Mb[1][j], s.Mb[2][j]);
            if (u >= 1.0) {
                // The state at breakage is kept for the event record.
                bonds.broken[k] = 1;
                bonds.force_b[k].setZero();
                bonds.torque_a[k].setZero();
                bonds.torque_b[k].setZero();
                ++n_broken;
                continue;
            }
            bonds.n_prev[k] = Vec3(s.n[0][j], s.n[1][j], s.n[2][j]);
            if (want_damp) {
                (*damp_force)[k] = any_damping ? Vec3(s.Fd[0][j], s.Fd[1][j], s.Fd[2][j]) : Vec3::Zero();
                (*damp_moment)[k] = any_damping ? Vec3(s.Md[0][j], s.Md[1][j], s.Md[2][j]) : Vec3::Zero();
            }
            bonds.force_b[k] = Vec3(s.F[0][j], s.F[1][j], s.F[2][j]);
            bonds.torque_a[k] = Vec3(s.ta[0][j], s.ta[1][j], s.ta[2][j]);
            bonds.torque_b[k] = Vec3(s.tb[0][j], s.tb[1][j], s.tb[2][j]);
        }
    }
    return n_broken;
}

}  // namespace dem
