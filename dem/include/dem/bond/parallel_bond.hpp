#pragma once
/// \file parallel_bond.hpp
/// Key: parallel_bond. The parallel bond of "Hertz-Mindlin with Bonding V2"
/// (Potyondy & Cundall 2004), updated incrementally.
///
/// Geometry (fixed at creation): R_B = lambda min(r_a, r_b),
///   A = pi R_B^2,  I = pi R_B^4 / 4,  J = pi R_B^4 / 2.
/// Kinematics (n: unit normal a->b; contact point x_c on the centre line at
/// distance L r_a/(r_a + r_b) from a): the relative velocity of b's
/// contact point to a's, v = v_b + omega_b x (x_c - x_b) - v_a - omega_a x (x_c - x_a),
/// and w = omega_b - omega_a, split into normal (v_n, w_t) and tangential
/// (v_s, w_b) parts. A rigid motion of the pair gives v = 0, w = 0.
/// Increments per step (PC04 Eq. 5-8):
///   F_n += S_n A v_n dt        (scalar, tension positive)
///   F_s += -S_t A v_s dt       (force on b)
///   M_t += -S_t J w_t dt       (twist on b about n)
///   M_b += -S_n I w_b dt       (bending on b)
/// Before the increment the stored F_s and M_b are rotated into the current
/// frame: by the rotation that takes the previous normal onto the current
/// one, then about n by the mean spin (omega_a + omega_b).n dt / 2.
/// Loads: force on b  F = -F_n n + F_s, on a  -F;
///   torque on b  (x_c - x_b) x F + M_t n + M_b,  on a  (x_c - x_a) x (-F) - M_t n - M_b,
/// which conserves linear and angular momentum exactly.
/// Optional dashpot (bond damping, off by default, zeta = damping_ratio):
///   F_d = -2 zeta sqrt(m* k) v per component with k = S A (forces) and
///   k = S I, S J with I* (moments); not stored in the history.
/// Failure (PC04 Eq. 9-10):
///   sigma = F_n / A + |M_b| R_B / I >= sigma_c   (tension: "tension" mode)
///   tau   = |F_s| / A + |M_t| R_B / J >= tau_c   (shear: "shear" mode)
/// utilisation u = max(sigma/sigma_c, tau/tau_c); the bond breaks in the
/// step where u >= 1 and carries no load from that step on. With
/// `tension: absolute` the normal term is |F_n|/A (the seed paper's Eq. 1 and
/// EDEM's example code): compression then also counts towards failure.
/// Strength modifiers (both off by default): the strengths in the check are
///   sigma_c,k = w_k f_k sigma_c,   tau_c,k = w_k f_k tau_c,
/// with w_k the bond's Weibull factor (strength_scatter.hpp) and
/// f_k = 1 + C ln(max(1, |v_n| / (L rate_ref))) the rate factor
/// (rate_strength.hpp), v_n and L of this step. u is stored against them.
///
/// Parameters per bond type (bonds.hpp): S_n, S_t [N/m^3], sigma_c, tau_c
/// [Pa], lambda [-] (default 1), damping_ratio [-] (default 0),
/// strength_weibull_modulus [-] (default 0), rate_coefficient [-] (default 0),
/// reference_rate [1/s] (default 1); bonds level: scatter_seed (default 1).
/// History: F_n, F_s, M_t, M_b, previous normal; kept in checkpoints.
/// Validity: small rotations per step; bonds carry load in compression too.
/// Example YAML:
///   bonds:
///     formation_time: 0.0
///     tension: signed
///     types:
///       - {pair: [shell, shell], normal_stiffness: 4.55e12, shear_stiffness: 3.23e12,
///          normal_strength: 8.35e6, shear_strength: 4.55e7, radius_factor: 1.0}
/// See also: contact/hertz_mindlin.hpp; Potyondy & Cundall (2004)
/// Int. J. Rock Mech. Min. Sci. 41, 1329.
#include "dem/bond/bonds.hpp"
#include "dem/core/particles.hpp"

#include <cstdint>
#include <vector>

namespace dem {

struct ParallelBondOptions {
    bool absolute_tension = false;  ///< the paper's |F_n| form
    std::uint64_t scatter_seed = 1; ///< seed of the Weibull strength factors
};

/// A load kept for later: force and torque for particle p.
struct DeferredLoad {
    Index p;
    double f[3], t[3];
};
/// Loads added straight onto the particles. The items (bonds, or contact
/// pairs) are split into `parts` consecutive ranges, which may run on
/// different threads. A particle's terms from part owner[p] (the first part
/// with a term for it) are added at once; those of later parts wait in
/// deferred[part], in item order, and are added after all parts, part by
/// part. So each particle receives its terms in item order, and no two
/// threads write the same particle. The caller computes the owners over all
/// items (broken or not) with the same partition (bond_part_range for
/// bonds), and gives each buffer room for all of its part's terms for
/// particles it does not own: nothing checks this in the loop.
struct DirectLoads {
    Vec3* force = nullptr;
    Vec3* torque = nullptr;
    const int* owner = nullptr;  ///< per particle (-1: no term); not read with one part
    int parts = 1;
    /// `parts` buffers (scratch), each with room for every term of its part
    /// that may wait (no allocation, and no call, in the loop).
    std::vector<DeferredLoad>* deferred = nullptr;
    /// Optional, per part: its last bond with a particle that an earlier part
    /// owns (-1: none). The blocks after it skip the owner tests (the same
    /// operations); null: every block tests.
    const long* last_shared = nullptr;
};
/// Adds the waiting terms of parts 1 .. parts-1 (count[part] each), part by
/// part and in order, onto force and torque: the end of a DirectLoads phase.
void add_waiting_loads(Vec3* force, Vec3* torque, const std::vector<DeferredLoad>* deferred,
                       const std::size_t* count, int parts);
/// Part `part` of `parts` of n bonds: [first, last), whole blocks of the kernel.
void bond_part_range(std::size_t n, int parts, int part, std::size_t& first, std::size_t& last);

/// Updates every intact bond by one step dt, writes its loads into
/// bonds.force_b / torque_a / torque_b and flags the bonds that break.
/// Returns the number of bonds that broke in this call. Thread-parallel;
/// every bond is computed independently, so results do not depend on the
/// thread count.
/// With `damp_force` and `damp_moment` (both or neither), the dashpot force
/// F_d and moment M_d on b of every intact bond are written there (zero for
/// undamped types; the vectors are resized to the bond count), for the
/// dissipation tally of the simulation. With `energy_before`, a bond that
/// breaks in this call gets there its elastic energy in the state before the
/// call (resized to the bond count; other entries are left as they are).
/// With `direct`, the loads are not stored in force_b / torque_a / torque_b:
/// each intact bond adds them onto its two particles, -F and t_a onto a, +F
/// and t_b onto b, so that each particle receives its terms in bond order
/// (see DirectLoads). That gives each particle the same sums, in the same
/// order, as adding the stored loads bond by bond.
std::size_t update_parallel_bonds(BondStore& bonds, const ParticleStore& p,
                                  const std::vector<BondType>& types, double dt,
                                  const ParallelBondOptions& opt, std::vector<Vec3>* damp_force = nullptr,
                                  std::vector<Vec3>* damp_moment = nullptr,
                                  std::vector<double>* energy_before = nullptr,
                                  const DirectLoads* direct = nullptr);

/// Stresses of one bond state (for output and tests).
struct BondStress {
    double sigma = 0, tau = 0, utilisation = 0;
    BreakMode mode = BreakMode::tension;
};
BondStress parallel_bond_stress(double Fn, const Vec3& Fs, double Mt, const Vec3& Mb, double rb,
                                const BondType& t, bool absolute_tension);

/// Elastic energy stored in one bond, J:
/// F_n^2/(2 S_n A) + |F_s|^2/(2 S_t A) + M_t^2/(2 S_t J) + |M_b|^2/(2 S_n I).
double parallel_bond_energy(double Fn, const Vec3& Fs, double Mt, const Vec3& Mb, double rb,
                            const BondType& t);

}  // namespace dem
