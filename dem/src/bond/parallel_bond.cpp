#include "dem/bond/parallel_bond.hpp"

#include "dem/bond/rate_strength.hpp"

#include "bond_block.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dem {

namespace {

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
    bond_kernel::section_stress(absolute_tension ? std::fabs(Fn) : Fn, Fs.norm(), Mt, Mb.norm(), 1.0 / rb, sigma, tau);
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

static_assert(bond_kernel::pi == pi, "the kernel's pi is dem::pi");

namespace {

// The columns of a std::vector<Vec3> as one double array (x0 y0 z0 x1 ...).
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
inline const double* flat(const std::vector<Vec3>& v) { return v.empty() ? nullptr : v[0].data(); }

}  // namespace

std::size_t update_parallel_bonds(BondStore& bonds, const ParticleStore& p,
                                  const std::vector<BondType>& types, double dt,
                                  const ParallelBondOptions& opt, std::vector<Vec3>* damp_force,
                                  std::vector<Vec3>* damp_moment, std::vector<double>* energy_before,
                                  Vec3* add_force, Vec3* add_torque)
{
    if ((add_force == nullptr) != (add_torque == nullptr))
        throw std::invalid_argument("update_parallel_bonds: add_force and add_torque go together");
    const bool accumulate = add_force != nullptr;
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
    constexpr int kBlock = bond_kernel::kBlock;
    const long nblk = (nb + kBlock - 1) / kBlock;
    std::size_t n_broken = 0;
#pragma omp parallel for schedule(static) reduction(+ : n_broken) if (!accumulate)
    for (long blk = 0; blk < nblk; ++blk) {
        const long k0 = blk * kBlock;
        const int m = static_cast<int>(std::min<long>(kBlock, nb - k0));
        bond_kernel::BondBlock s;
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
        bond_kernel::carry_history(s, m, bonds.Fs[k0].data(), bonds.Mb[k0].data(), bonds.n_prev[k0].data(), dt);
        bond_kernel::increment_and_load(s, m, &bonds.Fn[k0], &bonds.Mt[k0], &bonds.radius[k0], dt, abs_tension,
                                        any_damping);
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
            const Vec3 F(s.F[0][j], s.F[1][j], s.F[2][j]);
            const Vec3 ta(s.ta[0][j], s.ta[1][j], s.ta[2][j]);
            const Vec3 tb(s.tb[0][j], s.tb[1][j], s.tb[2][j]);
            if (accumulate) {
                const Index ia = bonds.a[k], ib = bonds.b[k];
                add_force[ia] -= F;
                add_torque[ia] += ta;
                add_force[ib] += F;
                add_torque[ib] += tb;
            } else {
                bonds.force_b[k] = F;
                bonds.torque_a[k] = ta;
                bonds.torque_b[k] = tb;
            }
        }
    }
    return n_broken;
}

}  // namespace dem
