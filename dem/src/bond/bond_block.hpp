#pragma once
// Private to dem/src/bond: the block of bonds the parallel-bond kernel works
// on, and its vector passes (bond_block.cpp). This header includes no
// Eigen and the passes use plain doubles, so bond_block.cpp alone can be
// compiled for the build machine's widest vectors (CLAMDEM_NATIVE) without
// any inline function of Eigen or of the rest of the library being compiled
// twice with different instruction sets. The formulas are those of
// dem/include/dem/bond/parallel_bond.hpp.
#include <cmath>
#include <cstdint>

namespace dem::bond_kernel {

constexpr double pi = 3.14159265358979323846;  // dem::pi

// Bonds per block. The kernel runs in passes over one block at a time, on
// structure-of-arrays scratch that stays in L1: a gather of the particle
// data, two branch-free passes that vectorise (geometry and the rotation
// onto the new normal; the increments, stresses, utilisation and loads),
// with a scalar libm fix-up of the twist between them, a scalar pass over
// the bonds with a strength modifier or that break, a branch-free store of
// the new history, and the loads onto the particles or into the store. Each
// bond is still computed on its own, operation for operation as in the
// formulas of parallel_bond.hpp, so the results do not depend on the block,
// the vector width or the thread count.
constexpr int kBlock = 64;

struct BondBlock {
    // Gathered: d = x_b - x_a, radii, velocities and spins of a and b, the
    // type's constants and inverse strengths, and 1 for a bond that was
    // intact before this update (0: broken).
    double d[3][kBlock], ra[kBlock], rb[kBlock];
    double va[3][kBlock], vb[3][kBlock], wa[3][kBlock], wb[3][kBlock];
    double Sn[kBlock], St[kBlock], zeta[kBlock], inv_sig[kBlock], inv_tau[kBlock], live[kBlock];
    double ms[kBlock], ins[kBlock];  // reduced mass and inertia (damped types only)
    // Geometry and the carried history.
    double n[3][kBlock], L[kBlock], la[kBlock], lb[kBlock];
    double Fs[3][kBlock], Mb[3][kBlock], twist[kBlock], ct[kBlock], st[kBlock];
    // New state, stresses, utilisation (u = max(sigma/sigma_c, tau/tau_c))
    // and loads; `intact`: 1 for a bond intact after this update.
    double Fn[kBlock], Mt[kBlock], vn[kBlock], sigma[kBlock], tau[kBlock], u[kBlock], intact[kBlock];
    double F[3][kBlock], ta[3][kBlock], tb[3][kBlock], Fd[3][kBlock], Md[3][kBlock];
};

// The gather of the particle kinematics: for lanes j < m with particles
// a[j], b[j], s.d = x_b - x_a and s.va, s.vb, s.wa, s.wb, from the particle
// arrays x, v, w (three packed doubles a particle). Two lanes at a time
// with 128-bit loads and stores where the target has them (half the stores
// of a lane-by-lane copy); the same values either way.
void gather_kinematics(BondBlock& s, int m, const std::uint32_t* a, const std::uint32_t* b, const double* x,
                       const double* v, const double* w);

// The bond store's history (BondStore, dem/include/dem/bond/bonds.hpp) from
// the block's first bond on, one column per component.
struct HistoryColumns {
    double* Fn;
    double* Mt;
    double* utilisation;
    double* Fs[3];
    double* Mb[3];
    double* n_prev[3];
};

// Pass 1: the normal, the contact point, and the stored F_s and M_b carried
// into the current frame: onto the new normal (from h.n_prev), then about it
// by the mean spin (cos and sin of the twist in s.ct, s.st).
void carry_history(BondBlock& s, int m, const HistoryColumns& h, double dt);

// Pass 2: the increments of the stored F_n, M_t (PC04 Eq. 5-8), the section
// stresses (Eq. 9-10), the utilisation against s.inv_sig, s.inv_tau, and the
// loads on a and b, with the dashpot when `damped`.
void increment_and_load(BondBlock& s, int m, const HistoryColumns& h, const double* rbond, double dt,
                        double abs_tension, bool damped);

// Pass 3: s.intact, and the new history into h: F_n, F_s, M_t, M_b and the
// utilisation of every bond that was intact (a bond that breaks keeps its
// state at breakage), the normal of every bond that stays intact.
void store_history(BondBlock& s, int m, const HistoryColumns& h);

// Eq. 9-10 with the section factors written through 1/R_B:
// 1/A = 1/(pi R_B^2), R_B/I = 4/(pi R_B^3) = 4 (1/A)(1/R_B), R_B/J = half that.
// Fn_term: F_n, or |F_n| with `tension: absolute`.
static inline void section_stress(double Fn_term, double Fs_norm, double Mt, double Mb_norm, double inv_rb,
                                  double& sigma, double& tau)
{
    const double inv_A = inv_rb * inv_rb * (1.0 / pi);
    const double rb_over_I = 4.0 * inv_A * inv_rb;
    sigma = Fn_term * inv_A + Mb_norm * rb_over_I;
    tau = Fs_norm * inv_A + std::fabs(Mt) * (0.5 * rb_over_I);
}

}  // namespace dem::bond_kernel
