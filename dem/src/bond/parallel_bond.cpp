#include "dem/bond/parallel_bond.hpp"

#include "dem/bond/rate_strength.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

namespace {

// The rotation that takes unit vector `from` onto unit vector `to`, in
// Rodrigues' form with the unnormalised axis a = from x to (|a| = sin,
// c = cos): R u = c u + a x u + a (a.u) / (1 + c). Exact, one division,
// no square root; shared by the shear force and the bending moment.
struct AlignRotation {
    Vec3 a;
    double c = 1, inv_1pc = 0.5;
    bool identity = true;
    AlignRotation(const Vec3& from, const Vec3& to)
    {
        a = from.cross(to);
        c = from.dot(to);
        identity = a.squaredNorm() == 0.0 || !(c > -1.0 + 1e-12);
        if (!identity) inv_1pc = 1.0 / (1.0 + c);
    }
    Vec3 operator()(const Vec3& u) const
    {
        if (identity) return u;
        return c * u + a.cross(u) + a * (a.dot(u) * inv_1pc);
    }
};

// cos x and sin x, exact to double precision for |x| < 1e-2 (the first
// omitted terms are below 1e-24 relative); libm beyond.
inline void cos_sin(double x, double& c, double& s)
{
    const double x2 = x * x;
    if (x2 < 1e-4) {
        c = 1.0 - x2 * (1.0 / 2) * (1.0 - x2 * (1.0 / 12) * (1.0 - x2 * (1.0 / 30) * (1.0 - x2 * (1.0 / 56))));
        s = x * (1.0 - x2 * (1.0 / 6) * (1.0 - x2 * (1.0 / 20) * (1.0 - x2 * (1.0 / 42) * (1.0 - x2 * (1.0 / 72)))));
        return;
    }
    c = std::cos(x);
    s = std::sin(x);
}

// Eq. 9-10 with the section factors written through 1/R_B:
// 1/A = 1/(pi R_B^2), R_B/I = 4/(pi R_B^3) = 4 (1/A)(1/R_B), R_B/J = half that.
inline BondStress stress_of(double Fn, double Fs_norm, double Mt, double Mb_norm, double inv_rb, double inv_sig,
                            double inv_tau, bool absolute_tension)
{
    const double inv_A = inv_rb * inv_rb * (1.0 / pi);
    const double rb_over_I = 4.0 * inv_A * inv_rb;
    BondStress s;
    s.sigma = (absolute_tension ? std::fabs(Fn) : Fn) * inv_A + Mb_norm * rb_over_I;
    s.tau = Fs_norm * inv_A + std::fabs(Mt) * (0.5 * rb_over_I);
    const double us = s.sigma * inv_sig;
    const double ut = s.tau * inv_tau;
    s.utilisation = us >= ut ? us : ut;
    s.mode = us >= ut ? BreakMode::tension : BreakMode::shear;
    return s;
}

}  // namespace

BondStress parallel_bond_stress(double Fn, const Vec3& Fs, double Mt, const Vec3& Mb, double rb,
                                const BondType& t, bool absolute_tension)
{
    return stress_of(Fn, Fs.norm(), Mt, Mb.norm(), 1.0 / rb, 1.0 / t.normal_strength, 1.0 / t.shear_strength,
                     absolute_tension);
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
    // Strength modifiers: both branches are skipped when off.
    const bool scatter = !bonds.strength_factor.empty();
    bool any_rate = false;
    for (const BondType& t : types) any_rate = any_rate || t.rate_coefficient > 0.0;
    std::size_t n_broken = 0;
#pragma omp parallel for schedule(static) reduction(+ : n_broken)
    for (long k = 0; k < nb; ++k) {
        if (bonds.broken[k]) continue;
        const Index ia = bonds.a[k], ib = bonds.b[k];
        const int ty = bonds.type[k];
        const BondType& t = types[ty];
        const double rb = bonds.radius[k];
        const double A = pi * rb * rb;
        const double I = 0.25 * A * rb * rb;
        const double J = 2.0 * I;

        const Vec3 d = p.x[ib] - p.x[ia];
        const double L = d.norm();
        const Vec3 n = d * (1.0 / L);
        const double la = L * p.radius[ia] / (p.radius[ia] + p.radius[ib]);
        const double lb = L - la;

        // Carry the stored shear force and bending moment into the current
        // frame: onto the new normal, then about it by the mean spin.
        const AlignRotation align(bonds.n_prev[k], n);
        Vec3 Fs = align(bonds.Fs[k]);
        Vec3 Mb = align(bonds.Mb[k]);
        double ct, st;
        cos_sin(0.5 * (p.omega[ia] + p.omega[ib]).dot(n) * dt, ct, st);
        Fs = ct * Fs + st * n.cross(Fs);  // the n-component is removed just below
        Mb = ct * Mb + st * n.cross(Mb);
        Fs -= Fs.dot(n) * n;
        Mb -= Mb.dot(n) * n;

        const Vec3 v = p.v[ib] + p.omega[ib].cross(-lb * n) - p.v[ia] - p.omega[ia].cross(la * n);
        const double vn = v.dot(n);
        const Vec3 vs = v - vn * n;
        const Vec3 w = p.omega[ib] - p.omega[ia];
        const double wt = w.dot(n);
        const Vec3 wb = w - wt * n;

        const double Fn = bonds.Fn[k] + t.normal_stiffness * A * vn * dt;
        Fs += -t.shear_stiffness * A * dt * vs;
        const double Mt = bonds.Mt[k] - t.shear_stiffness * J * wt * dt;
        Mb += -t.normal_stiffness * I * dt * wb;

        double is = static_cast<std::size_t>(ty) < ncache ? inv_sig[ty] : 1.0 / t.normal_strength;
        double it = static_cast<std::size_t>(ty) < ncache ? inv_tau[ty] : 1.0 / t.shear_strength;
        if (scatter || any_rate) {
            double f = scatter ? bonds.strength_factor[k] : 1.0;
            if (any_rate && t.rate_coefficient > 0.0)
                f *= rate_strength_factor(t.rate_coefficient, std::fabs(vn) / L, t.reference_rate);
            if (f != 1.0) {
                const double g = 1.0 / f;
                is *= g;
                it *= g;
            }
        }
        const BondStress st_ = stress_of(Fn, Fs.norm(), Mt, Mb.norm(), 1.0 / rb, is, it, opt.absolute_tension);
        if (st_.utilisation >= 1.0 && energy_before)
            (*energy_before)[k] = parallel_bond_energy(bonds.Fn[k], bonds.Fs[k], bonds.Mt[k], bonds.Mb[k], rb, t);
        bonds.utilisation[k] = st_.utilisation;
        bonds.Fn[k] = Fn;
        bonds.Fs[k] = Fs;
        bonds.Mt[k] = Mt;
        bonds.Mb[k] = Mb;
        if (st_.utilisation >= 1.0) {
            // The state at breakage is kept for the event record.
            bonds.broken[k] = 1;
            bonds.force_b[k].setZero();
            bonds.torque_a[k].setZero();
            bonds.torque_b[k].setZero();
            ++n_broken;
            continue;
        }
        bonds.n_prev[k] = n;

        Vec3 F = -Fn * n + Fs;  // on b
        Vec3 M = Mt * n + Mb;   // on b
        if (t.damping_ratio > 0.0) {
            const double ms = p.mass[ia] * p.mass[ib] / (p.mass[ia] + p.mass[ib]);
            const double ins = p.inertia[ia] * p.inertia[ib] / (p.inertia[ia] + p.inertia[ib]);
            const double z2 = 2.0 * t.damping_ratio;
            const Vec3 Fd = -z2 * std::sqrt(ms * t.normal_stiffness * A) * vn * n
                            - z2 * std::sqrt(ms * t.shear_stiffness * A) * vs;
            const Vec3 Md = -z2 * std::sqrt(ins * t.shear_stiffness * J) * wt * n
                            - z2 * std::sqrt(ins * t.normal_stiffness * I) * wb;
            F += Fd;
            M += Md;
            if (want_damp) {
                (*damp_force)[k] = Fd;
                (*damp_moment)[k] = Md;
            }
        } else if (want_damp) {
            (*damp_force)[k].setZero();
            (*damp_moment)[k].setZero();
        }
        bonds.force_b[k] = F;
        bonds.torque_b[k] = (-lb * n).cross(F) + M;
        bonds.torque_a[k] = (la * n).cross(-F) - M;
    }
    return n_broken;
}

}  // namespace dem
