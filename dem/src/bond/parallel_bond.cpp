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


// The constants of one bond type that the kernel gathers per bond.
struct TypeConstants {
    double Sn, St, zeta, inv_sig, inv_tau;
};

bond_kernel::HistoryColumns history_from(BondStore& b, long k0)
{
    return {&b.Fn[k0],
            &b.Mt[k0],
            &b.utilisation[k0],
            {&b.Fs.x[k0], &b.Fs.y[k0], &b.Fs.z[k0]},
            {&b.Mb.x[k0], &b.Mb.y[k0], &b.Mb.z[k0]},
            {&b.n_prev.x[k0], &b.n_prev.y[k0], &b.n_prev.z[k0]}};
}

// The loads of a block's intact bonds, added onto the particles (DirectLoads):
// -F and t_a onto a, +F and t_b onto b. The loads of a run of bonds with the
// same a (the store is sorted by the id pair) are summed onto a's force and
// torque in registers, in bond order; b != a, so the terms and their order
// are those of adding each one onto force[a] and torque[a] in turn. `Shared`:
// a particle that an earlier part owns gets its term later, in order, from
// `wait`. (A function of its own: inline in the bond loop, its registers
// spilled.)
template <bool Shared>
void add_block_loads(const bond_kernel::BondBlock& s, int m, const Index* A, const Index* B, Vec3* force,
                     Vec3* torque, const int* owner, int part, DeferredLoad* wait, std::size_t& n_wait)
{
    Index cur = 0;
    Vec3 f_cur = Vec3::Zero(), t_cur = Vec3::Zero();
    bool have = false;
    for (int j = 0; j < m; ++j) {
        if (!(s.intact[j] > 0.0)) continue;
        const Vec3 F(s.F[0][j], s.F[1][j], s.F[2][j]);
        const Vec3 ta(s.ta[0][j], s.ta[1][j], s.ta[2][j]);
        const Vec3 tb(s.tb[0][j], s.tb[1][j], s.tb[2][j]);
        const Index ia = A[j], ib = B[j];
        if (Shared && owner[ia] != part) {
            wait[n_wait++] = DeferredLoad{ia, {-F[0], -F[1], -F[2]}, {ta[0], ta[1], ta[2]}};
        } else {
            if (!have || ia != cur) {
                if (have) {
                    force[cur] = f_cur;
                    torque[cur] = t_cur;
                }
                cur = ia;
                f_cur = force[ia];
                t_cur = torque[ia];
                have = true;
            }
            f_cur -= F;
            t_cur += ta;
        }
        if (Shared && owner[ib] != part) {
            wait[n_wait++] = DeferredLoad{ib, {F[0], F[1], F[2]}, {tb[0], tb[1], tb[2]}};
        } else if (Shared && have && ib == cur) {  // b is held in registers (its a waits)
            f_cur += F;
            t_cur += tb;
        } else {
            force[ib] += F;
            torque[ib] += tb;
        }
    }
    if (have) {
        force[cur] = f_cur;
        torque[cur] = t_cur;
    }
}

}  // namespace

void bond_part_range(std::size_t n, int parts, int part, std::size_t& first, std::size_t& last)
{
    const std::size_t kb = static_cast<std::size_t>(bond_kernel::kBlock);
    const std::size_t nblk = (n + kb - 1) / kb;
    const std::size_t np = static_cast<std::size_t>(parts), k = static_cast<std::size_t>(part);
    first = std::min(n, kb * (nblk * k / np));
    last = std::min(n, kb * (nblk * (k + 1) / np));
}

std::size_t update_parallel_bonds(BondStore& bonds, const ParticleStore& p,
                                  const std::vector<BondType>& types, double dt,
                                  const ParallelBondOptions& opt, std::vector<Vec3>* damp_force,
                                  std::vector<Vec3>* damp_moment, std::vector<double>* energy_before,
                                  const DirectLoads* direct)
{
    if (direct && (!direct->force || !direct->torque || !direct->deferred || direct->parts < 1
                   || (direct->parts > 1 && !direct->owner)))
        throw std::invalid_argument(
            "update_parallel_bonds: DirectLoads needs force, torque, deferred, parts >= 1 and, with parts > 1, owner");
    Vec3* const add_force = direct ? direct->force : nullptr;
    Vec3* const add_torque = direct ? direct->torque : nullptr;
    if (energy_before && energy_before->size() != bonds.size()) energy_before->resize(bonds.size(), 0.0);
    const bool want_damp = damp_force && damp_moment;
    if (want_damp) {
        damp_force->resize(bonds.size());
        damp_moment->resize(bonds.size());
    }
    if (bonds.size() == 0) return 0;  // nothing to do, not even the threads' start
    const long nb = static_cast<long>(bonds.size());
    // The per-type constants; the buffer grows once (no allocation per step).
    static thread_local std::vector<TypeConstants> tc_buffer;
    tc_buffer.resize(types.size());
    TypeConstants* const tc = tc_buffer.data();  // the caller's buffer, shared by the threads below
    for (std::size_t t = 0; t < types.size(); ++t)
        tc[t] = {types[t].normal_stiffness, types[t].shear_stiffness, types[t].damping_ratio,
                 1.0 / types[t].normal_strength, 1.0 / types[t].shear_strength};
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
    const double* const radius = p.radius.data();
    const bool one_type = types.size() == 1;
    constexpr int kBlock = bond_kernel::kBlock;
    const long nblk = (nb + kBlock - 1) / kBlock;
    // A load for a particle that an earlier part owns: kept, in order, for
    // later (the buffers have room for all of them, see DirectLoads).
    static thread_local std::vector<std::size_t> n_deferred_buffer;  // one per part; grows once
    std::size_t* n_deferred = nullptr;
    if (direct) {
        n_deferred_buffer.assign(direct->parts, 0);
        n_deferred = n_deferred_buffer.data();
    }
    const int parts = direct ? direct->parts : 1;
    const bool shared = direct && parts > 1;  // a particle may belong to another part
    // The work items: the parts (direct), each a run of whole blocks, or the blocks.
    const long items = direct ? parts : nblk;
    std::size_t n_broken = 0;
#pragma omp parallel for schedule(static) reduction(+ : n_broken) if (!direct || parts > 1)
    for (long it = 0; it < items; ++it) {
        const int part = direct ? static_cast<int>(it) : -1;
        long blk_begin = it, blk_end = it + 1;
        DeferredLoad* const wait = direct ? direct->deferred[part].data() : nullptr;
        std::size_t n_wait = 0;
        if (direct) {
            std::size_t first, last;
            bond_part_range(bonds.size(), parts, part, first, last);
            blk_begin = static_cast<long>(first) / kBlock;
            blk_end = (static_cast<long>(last) + kBlock - 1) / kBlock;
        }
        for (long blk = blk_begin; blk < blk_end; ++blk) {
            const long k0 = blk * kBlock;
            const int m = static_cast<int>(std::min<long>(kBlock, nb - k0));
            bond_kernel::BondBlock s;
            static_assert(sizeof(Index) == sizeof(std::uint32_t), "the gather takes 32-bit indices");
            bond_kernel::gather_kinematics(s, m, &bonds.a[k0], &bonds.b[k0], X, V, W);
            for (int j = 0; j < m; ++j) {
                const Index ia = bonds.a[k0 + j], ib = bonds.b[k0 + j];
                s.ra[j] = radius[ia];
                s.rb[j] = radius[ib];
                if (any_damping) {
                    s.ms[j] = p.mass[ia] * p.mass[ib] / (p.mass[ia] + p.mass[ib]);
                    s.ins[j] = p.inertia[ia] * p.inertia[ib] / (p.inertia[ia] + p.inertia[ib]);
                }
            }
            const std::uint8_t* const broken = &bonds.broken[k0];
#pragma omp simd
            for (int j = 0; j < m; ++j) s.live[j] = broken[j] ? 0.0 : 1.0;
            // The type's constants: one type is a fill.
            auto put = [&s](int j, const TypeConstants& t) {
                s.Sn[j] = t.Sn;
                s.St[j] = t.St;
                s.zeta[j] = t.zeta;
                s.inv_sig[j] = t.inv_sig;
                s.inv_tau[j] = t.inv_tau;
            };
            if (one_type) {
#pragma omp simd
                for (int j = 0; j < m; ++j) put(j, tc[0]);
            } else {
                for (int j = 0; j < m; ++j) put(j, tc[bonds.type[k0 + j]]);
            }
            const bond_kernel::HistoryColumns h = history_from(bonds, k0);
            bond_kernel::carry_history(s, m, h, dt);
            bond_kernel::increment_and_load(s, m, h, &bonds.radius[k0], dt, abs_tension, any_damping);
            // The strengths with their modifiers, and breakage, on this
            // update's stresses (s.u); the energy a broken bond releases is
            // that of its history before this update (bonds.Fn, .Fs, .Mt, .Mb,
            // which store_history then overwrites).
            // Without modifiers, a vector test finds the blocks where no bond breaks.
            int breaking = scatter || any_rate;
            if (!breaking) {
#pragma omp simd reduction(| : breaking)
                for (int j = 0; j < m; ++j) breaking |= (s.live[j] > 0.0) & (s.u[j] >= 1.0);
            }
            for (int j = 0; breaking && j < m; ++j) {
                if (!(s.live[j] > 0.0)) continue;
                const long k = k0 + j;
                if (scatter || any_rate) {
                    const BondType& t = types[bonds.type[k]];
                    double f = scatter ? bonds.strength_factor[k] : 1.0;
                    if (any_rate && t.rate_coefficient > 0.0)
                        f *= rate_strength_factor(t.rate_coefficient, std::fabs(s.vn[j]) / s.L[j], t.reference_rate);
                    if (f != 1.0) {
                        const double g = 1.0 / f;
                        s.u[j] = stress_against(s.sigma[j], s.tau[j], s.inv_sig[j] * g, s.inv_tau[j] * g).utilisation;
                    }
                }
                if (s.u[j] >= 1.0) {
                    if (energy_before)
                        (*energy_before)[k] = parallel_bond_energy(bonds.Fn[k], bonds.Fs.get(k), bonds.Mt[k],
                                                                   bonds.Mb.get(k), bonds.radius[k],
                                                                   types[bonds.type[k]]);
                    bonds.broken[k] = 1;
                    bonds.force_b[k].setZero();
                    bonds.torque_a[k].setZero();
                    bonds.torque_b[k].setZero();
                    ++n_broken;
                }
            }
            bond_kernel::store_history(s, m, h);
            // The loads of the bonds that stay intact.
            for (int j = 0; want_damp && j < m; ++j) {
                if (!(s.intact[j] > 0.0)) continue;
                const long k = k0 + j;
                (*damp_force)[k] = any_damping ? Vec3(s.Fd[0][j], s.Fd[1][j], s.Fd[2][j]) : Vec3::Zero();
                (*damp_moment)[k] = any_damping ? Vec3(s.Md[0][j], s.Md[1][j], s.Md[2][j]) : Vec3::Zero();
            }
            if (!direct) {
                for (int j = 0; j < m; ++j) {
                    if (!(s.intact[j] > 0.0)) continue;
                    const long k = k0 + j;
                    bonds.force_b[k] = Vec3(s.F[0][j], s.F[1][j], s.F[2][j]);
                    bonds.torque_a[k] = Vec3(s.ta[0][j], s.ta[1][j], s.ta[2][j]);
                    bonds.torque_b[k] = Vec3(s.tb[0][j], s.tb[1][j], s.tb[2][j]);
                }
            } else if (shared && !(direct->last_shared && k0 > direct->last_shared[part])) {
                add_block_loads<true>(s, m, &bonds.a[k0], &bonds.b[k0], add_force, add_torque, direct->owner, part, wait,
                                      n_wait);
            } else {
                add_block_loads<false>(s, m, &bonds.a[k0], &bonds.b[k0], add_force, add_torque, nullptr, part, wait,
                                       n_wait);
            }
        }
        if (direct) n_deferred[part] = n_wait;
    }
    if (direct) add_waiting_loads(add_force, add_torque, direct->deferred, n_deferred, parts);
    return n_broken;
}

void add_waiting_loads(Vec3* force, Vec3* torque, const std::vector<DeferredLoad>* deferred,
                       const std::size_t* count, int parts)
{
    for (int part = 1; part < parts; ++part)
        for (std::size_t q = 0; q < count[part]; ++q) {
            const DeferredLoad& d = deferred[part][q];
            for (int e = 0; e < 3; ++e) {
                force[d.p][e] += d.f[e];
                torque[d.p][e] += d.t[e];
            }
        }
}

}  // namespace dem
