#include "dem/bond/parallel_bond.hpp"

#include <cmath>

namespace dem {

namespace {

// Rotates u by the rotation that takes unit vector from onto unit vector to.
inline Vec3 rotate_between(const Vec3& u, const Vec3& from, const Vec3& to)
{
    const Vec3 axis = from.cross(to);
    const double s = axis.norm();
    const double c = from.dot(to);
    if (s < 1e-300) return u;
    const Vec3 k = axis / s;
    // Rodrigues: u cos + (k x u) sin + k (k.u)(1 - cos)
    return u * c + k.cross(u) * s + k * (k.dot(u) * (1.0 - c));
}

inline Vec3 rotate_about(const Vec3& u, const Vec3& k, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return u * c + k.cross(u) * s + k * (k.dot(u) * (1.0 - c));
}

}  // namespace

BondStress parallel_bond_stress(double Fn, const Vec3& Fs, double Mt, const Vec3& Mb, double rb,
                                const BondType& t, bool absolute_tension)
{
    const double A = pi * rb * rb;
    const double I = 0.25 * pi * rb * rb * rb * rb;
    const double J = 2.0 * I;
    BondStress s;
    s.sigma = (absolute_tension ? std::fabs(Fn) : Fn) / A + Mb.norm() * rb / I;
    s.tau = Fs.norm() / A + std::fabs(Mt) * rb / J;
    const double us = s.sigma / t.normal_strength;
    const double ut = s.tau / t.shear_strength;
    s.utilisation = us >= ut ? us : ut;
    s.mode = us >= ut ? BreakMode::tension : BreakMode::shear;
    return s;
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
                                  const ParallelBondOptions& opt)
{
    const long nb = static_cast<long>(bonds.size());
    std::size_t n_broken = 0;
#pragma omp parallel for schedule(static) reduction(+ : n_broken)
    for (long k = 0; k < nb; ++k) {
        if (bonds.broken[k]) continue;
        const Index ia = bonds.a[k], ib = bonds.b[k];
        const BondType& t = types[bonds.type[k]];
        const double rb = bonds.radius[k];
        const double A = pi * rb * rb;
        const double I = 0.25 * pi * rb * rb * rb * rb;
        const double J = 2.0 * I;

        const Vec3 d = p.x[ib] - p.x[ia];
        const double L = d.norm();
        const Vec3 n = d / L;
        const double la = L * p.radius[ia] / (p.radius[ia] + p.radius[ib]);
        const double lb = L - la;

        // Carry the stored shear force and bending moment into the current frame.
        Vec3 Fs = rotate_between(bonds.Fs[k], bonds.n_prev[k], n);
        Vec3 Mb = rotate_between(bonds.Mb[k], bonds.n_prev[k], n);
        const double twist = 0.5 * (p.omega[ia] + p.omega[ib]).dot(n) * dt;
        Fs = rotate_about(Fs, n, twist);
        Mb = rotate_about(Mb, n, twist);
        Fs -= Fs.dot(n) * n;
        Mb -= Mb.dot(n) * n;

        const Vec3 v = p.v[ib] + p.omega[ib].cross(-lb * n) - p.v[ia] - p.omega[ia].cross(la * n);
        const double vn = v.dot(n);
        const Vec3 vs = v - vn * n;
        const Vec3 w = p.omega[ib] - p.omega[ia];
        const double wt = w.dot(n);
        const Vec3 wb = w - wt * n;

        double Fn = bonds.Fn[k] + t.normal_stiffness * A * vn * dt;
        Fs += -t.shear_stiffness * A * vs * dt;
        double Mt = bonds.Mt[k] - t.shear_stiffness * J * wt * dt;
        Mb += -t.normal_stiffness * I * wb * dt;

        const BondStress st = parallel_bond_stress(Fn, Fs, Mt, Mb, rb, t, opt.absolute_tension);
        bonds.utilisation[k] = st.utilisation;
        if (st.utilisation >= 1.0) {
            bonds.broken[k] = 1;
            bonds.force_b[k].setZero();
            bonds.torque_a[k].setZero();
            bonds.torque_b[k].setZero();
            bonds.Fn[k] = Fn;  // the state at breakage, for the event record
            bonds.Fs[k] = Fs;
            bonds.Mt[k] = Mt;
            bonds.Mb[k] = Mb;
            ++n_broken;
            continue;
        }
        bonds.Fn[k] = Fn;
        bonds.Fs[k] = Fs;
        bonds.Mt[k] = Mt;
        bonds.Mb[k] = Mb;
        bonds.n_prev[k] = n;

        Vec3 F = -Fn * n + Fs;  // on b
        Vec3 M = Mt * n + Mb;   // on b
        if (t.damping_ratio > 0.0) {
            const double ms = p.mass[ia] * p.mass[ib] / (p.mass[ia] + p.mass[ib]);
            const double is = p.inertia[ia] * p.inertia[ib] / (p.inertia[ia] + p.inertia[ib]);
            const double z2 = 2.0 * t.damping_ratio;
            F += -z2 * std::sqrt(ms * t.normal_stiffness * A) * vn * n
                 - z2 * std::sqrt(ms * t.shear_stiffness * A) * vs;
            M += -z2 * std::sqrt(is * t.shear_stiffness * J) * wt * n
                 - z2 * std::sqrt(is * t.normal_stiffness * I) * wb;
        }
        bonds.force_b[k] = F;
        bonds.torque_b[k] = (-lb * n).cross(F) + M;
        bonds.torque_a[k] = (la * n).cross(-F) - M;
    }
    return n_broken;
}

}  // namespace dem
